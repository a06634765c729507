# What `meson install` puts where, and the kiosk's unit and user (suite 'install').
test('test_units', find_program('test_units.sh'),
  args : [kiosk_unit, bgilab.full_path(), get_option('prefix') / get_option('bindir'),
          meson.project_source_root() / 'systemd/bgilab.sysusers',
          meson.project_source_root() / 'systemd/bgilab-kiosk-giveup@.service'],
  depends : bgilab, suite : 'install', timeout : 60)
test('test_install', find_program('test_install.sh'),
  args : [meson.project_build_root(), get_option('prefix'), get_option('sysconfdir')],
  depends : [bgilab, libbarebgi], suite : 'install', timeout : 120)
