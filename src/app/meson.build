# bgilab: the lab's command line and kiosk.
# bgilab_sources: also built statically for the qemu tests (tests/qemu/meson.build).
# play.h has KEY_* of its own: not graphics.h's WinBGIm ones
# kiosk_conf.c alone: its unit test and fuzz target.
kiosk_conf_src = files('kiosk_conf.c')
app_inc = include_directories('.')
bgilab_sources = files('main.c', 'cli.c', 'render.c', 'play.c', 'kiosk.c',
  'check.c', 'check_spec.c', 'check_ref.c', 'check_run.c', 'check_pic.c', 'check_class.c',
  'screen.c', 'report.c', 'ui.c') + kiosk_conf_src
bgilab_sources += files('args.c')
# the kiosk's settings file (systemd/kiosk.conf installs there)
kiosk_conf_path = get_option('prefix') / get_option('sysconfdir') / 'bgilab' / 'kiosk.conf'
bgilab_c_args = ['-DBAREBGI_NO_WINBGIM_KEYS', '-DBGILAB_KIOSK_CONF="' + kiosk_conf_path + '"']
# the no-display help tells of the terminal only when the library has that backend
bgilab_c_args += '-DBGILAB_HAVE_TERM=' + (chafa_dep.found() ? '1' : '0')
bgilab = executable('bgilab', bgilab_sources,
  c_args : bgilab_c_args,
  include_directories : [lab_inc],
  link_with : liblab,
  dependencies : [barebgi_dep, m_dep],
  install : true)
