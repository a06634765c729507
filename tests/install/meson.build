# What `meson install` puts where, and the kiosk's unit and user (suite 'install').
test('test_units', find_program('test_units.sh'),
  args : [kiosk_unit, bgilab.full_path(), get_option('prefix') / get_option('bindir'),
          meson.project_source_root() / 'systemd/bgilab.sysusers',
          meson.project_source_root() / 'systemd/bgilab-kiosk-giveup@.service'],
  depends : bgilab, suite : 'install', timeout : 60)
test('test_install', find_program('test_install.sh'),
  args : [meson.project_build_root(), get_option('prefix'), get_option('sysconfdir'),
          get_option('default_library')],
  depends : [bgilab, libbarebgi], suite : 'install', timeout : 120)
# -Ddefault_library=static and =shared, each configured, built (what is
# installed only), installed into a prefix of its own and used through its
# barebgi.pc by a small program (test_pkgconfig.sh). About a minute of CPU
# for both; not in sanitizer builds (the program links the plain library),
# nor in cross builds (the nested builds are the build machine's own).
if get_option('b_sanitize') == 'none' and not meson.is_cross_build()
  test('test_pkgconfig', find_program('test_pkgconfig.sh'),
    args : [meson.project_source_root(), meson.current_build_dir() / 'pkgconfig-work',
            find_program('meson').full_path(), 'static', 'shared'],
    env : {'CC' : ' '.join(cc.cmd_array())},
    suite : 'install', timeout : 900)
endif
