install_man('bgilab.1', 'barebgi.3', 'bgilab-kiosk-enable.8')
