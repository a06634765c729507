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
# The AVX2 loop of true colours to RGB565 alone, with the variants tried
# instead of it (x86-64 only; it says so and measures nothing without AVX2).
if host_machine.cpu_family() == 'x86_64'
  bench_pack565 = executable('bench-pack565', 'bench-pack565.c',
    include_directories : [public_inc],
    override_options : ['buildtype=release'])
  test('bench-pack565-smoke', bench_pack565, args : ['4', '1'], suite : 'bench')
endif
