# The benchmark: `ninja -C build bench` or `build/tests/bench/bench [scale]`.
bench = executable('bench', 'bench.c',
  include_directories : [internal_inc, public_inc, config_inc],
  link_with : libbarebgi_static, dependencies : lib_deps,
  override_options : ['buildtype=release'])
run_target('bench', command : [bench])
# A short run proves it works; it asserts nothing about speed.
test('bench-smoke', bench, args : ['0.01'], suite : 'bench', env : {'BGI_BACKEND' : 'memory'})
# The terminal backend's present (sixel, kitty, symbols) beside the chafa command.
if chafa_dep.found()
  bench_term = executable('bench-term', 'bench-term.c',
    include_directories : [internal_inc, public_inc, config_inc],
    link_with : libbarebgi_static, dependencies : lib_deps,
    override_options : ['buildtype=release'])
  run_target('bench-term', command : [bench_term])
  test('bench-term-smoke', bench_term, args : ['0.01'], suite : 'bench', timeout : 120)
endif
