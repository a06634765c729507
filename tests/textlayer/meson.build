# The text layer's tests (suite 'textlayer'): fast, deterministic, no devices.
# check.h: the input tests' assertions (one copy, not another).
textlayer_test = executable('test-textlayer', 'test-textlayer.c',
  include_directories : [config_inc, internal_inc, include_directories('../input')],
  dependencies : barebgi_static_dep)
test('textlayer', textlayer_test, suite : 'textlayer', timeout : 30)
