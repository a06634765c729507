# Raster room tests: exact small scenes and randomised properties, on byte
# cells and again on 32-bit cells (T_WIDE: every test canvas widened first).
raster_tests = ['span', 'line', 'ellipse', 'poly', 'flood', 'nomem']
foreach t : raster_tests
  foreach w : [['', []], ['-wide', ['-DT_WIDE=1']]]
    exe = executable('test_raster_' + t + w[0], 'test_' + t + '.c',
      c_args : w[1],
      include_directories : [internal_inc, public_inc, config_inc],
      link_with : libbarebgi_static,
      dependencies : lib_deps)
    # native-only: qemu-aarch64 user emulation accepts setrlimit(RLIMIT_AS)
    # but does not enforce it, so test_nomem's memory never runs out there
    test('raster_' + t + w[0], exe, suite : t == 'nomem' ? ['raster', 'native-only'] : 'raster',
      timeout : 60)
  endforeach
endforeach
