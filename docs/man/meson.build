install_man('bgilab.1', 'barebgi.3')
