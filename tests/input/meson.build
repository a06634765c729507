# The input room's tests (suite 'input'): fast, deterministic, no devices needed.
input_tests = {
  'keyq' : 'test-keyq.c',
  'script' : 'test-script.c',
  'stdin' : 'test-stdin.c',
  'keymap' : 'test-keymap.c',
  'termesc' : 'test-termesc.c',
  'tty' : 'test-tty.c',
  'kbd' : 'test-kbd.c',
  'mouse' : 'test-mouse.c',
  'uinput' : 'test-uinput.c',
}
foreach name, src : input_tests
  exe = executable('test-input-' + name, src,
    include_directories : [config_inc, internal_inc],
    dependencies : barebgi_static_dep)
  test(name, exe, suite : 'input', timeout : 30)
endforeach

# Guest programs for the QEMU harness (see qemu/README.md): built, not run here.
executable('input-qemu-keyecho', 'qemu/keyecho.c',
  include_directories : [config_inc, internal_inc],
  dependencies : barebgi_static_dep)
