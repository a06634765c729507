# The kiosk's unit, its user and its configuration (bgilab(1) documents them).
# The unit names the installed bgilab (ExecStart from the prefix); with the
# /usr prefix the directories are systemd's own (systemd.pc), else under the
# prefix, so that `meson install` as a user never writes outside it.
systemd_pc = dependency('systemd', required : false)
unitdir = get_option('systemdunitdir')
sysusersdir = get_option('sysusersdir')
if unitdir == ''
  unitdir = get_option('prefix') == '/usr' and systemd_pc.found() ? \
    systemd_pc.get_variable(pkgconfig : 'systemdsystemunitdir') : get_option('prefix') / 'lib/systemd/system'
endif
if sysusersdir == ''
  sysusersdir = get_option('prefix') == '/usr' and systemd_pc.found() ? \
    systemd_pc.get_variable(pkgconfig : 'sysusersdir') : get_option('prefix') / 'lib/sysusers.d'
endif
kiosk_unit = configure_file(input : 'bgilab-kiosk@.service.in', output : 'bgilab-kiosk@.service',
  configuration : {'bindir' : get_option('prefix') / get_option('bindir')},
  install_dir : unitdir)
install_data('bgilab.sysusers', rename : 'bgilab.conf', install_dir : sysusersdir)
install_data('kiosk.conf', install_dir : get_option('sysconfdir') / 'bgilab')
kiosk_enable = configure_file(input : 'bgilab-kiosk-enable.in', output : 'bgilab-kiosk-enable',
  configuration : {'sysusersdir' : sysusersdir}, install_dir : get_option('sbindir'),
  install_mode : 'rwxr-xr-x')
install_data('bgilab-kiosk-giveup@.service', install_dir : unitdir)
