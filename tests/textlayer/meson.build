# The text layer's tests (suite 'textlayer'): fast, deterministic, no devices.
# check.h: the input tests' assertions (one copy, not another).
textlayer_test = executable('test-textlayer', 'test-textlayer.c',
  include_directories : [config_inc, internal_inc, include_directories('../input')],
  dependencies : barebgi_static_dep)
test('textlayer', textlayer_test, suite : 'textlayer', timeout : 30)
# The text screen model both renderers (graphics page, ANSI terminal) share.
screen_test = executable('test-screen', 'test-screen.c',
  include_directories : [config_inc, internal_inc, include_directories('../input')],
  dependencies : barebgi_static_dep)
test('screen', screen_test, suite : 'textlayer', timeout : 30)
# Its ANSI terminal renderer: the bytes on a pty, and plain text in a pipe.
ansi_test = executable('test-ansi', 'test-ansi.c',
  include_directories : [config_inc, internal_inc, include_directories('../input')],
  dependencies : barebgi_static_dep)
test('ansi', ansi_test, suite : 'textlayer', timeout : 30)
