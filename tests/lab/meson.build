# The lab's tests (suite 'lab'): algorithms against their mathematics and the
# manual's worked questions, the bgilab command line, golden scene checksums.
foreach t : ['test_registry', 'test_raster', 'test_geometry', 'test_grade', 'test_views',
             'test_views_shown']
  exe = executable(t, t + '.c',
    include_directories : [lab_inc, public_inc],
    link_with : [liblab, libbarebgi_static],
    dependencies : lib_deps)
  test(t, exe, suite : 'lab', timeout : 60)
endforeach
# bgilab as a target (not a path): meson then gives the scripts its exe_wrapper
# (MESON_EXE_WRAPPER) in a cross build, tests/exewrap.sh
test('test_cli', find_program('test_cli.sh'),
  args : [bgilab, meson.current_source_dir() / 'golden.txt', chafa_dep.found() ? 'term' : 'noterm'],
  depends : bgilab, suite : 'lab', timeout : 60)
test('test_cli_input', find_program('test_cli_input.sh'), args : [bgilab],
  depends : bgilab, suite : 'lab', timeout : 60)
# The kiosk driven by key scripts (snapshots before every key).
test_kiosk = executable('test_kiosk', 'test_kiosk.c',
  include_directories : [lab_inc, public_inc],
  link_with : [liblab, libbarebgi_static],
  dependencies : lib_deps)
test('test_kiosk', test_kiosk, args : [bgilab.full_path()],
  depends : bgilab, suite : 'lab', timeout : 60)
# bgilab check on students' programs (compiled by the test with cc). Suite
# native-only: bgilab starts the student's program itself (execv), which
# qemu-aarch64 user emulation cannot do without binfmt_misc (the cross
# build's run in .ci/run leaves it out).
test('test_check', find_program('test_check.sh'),
  args : [bgilab.full_path(), meson.current_source_dir() / 'students',
          meson.project_source_root() / 'include', meson.project_build_root(),
          get_option('b_sanitize') != 'none' ? '-fsanitize=' + get_option('b_sanitize') : ''],
  depends : [bgilab, libbarebgi_shared], suite : ['lab', 'native-only'], timeout : 600)
# /etc/bgilab/kiosk.conf: the parser, then the kiosk reading a file.
test_kiosk_conf = executable('test_kiosk_conf', 'test_kiosk_conf.c', kiosk_conf_src,
  include_directories : [lab_inc, app_inc, public_inc],
  c_args : ['-DSHIPPED_CONF="' + (meson.project_source_root() / 'systemd/kiosk.conf') + '"'],
  link_with : [liblab, libbarebgi_static],
  dependencies : lib_deps)
test('test_kiosk_conf', test_kiosk_conf, suite : 'lab', timeout : 60)
test('test_kiosk_conf_run', find_program('test_kiosk_conf_run.sh'), args : [bgilab],
  depends : bgilab, suite : 'lab', timeout : 60)
