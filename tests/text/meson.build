# Text room tests: DEFAULT_FONT bits against the console fonts, exact pixels
# of the text calls, Hershey parsing (also of corrupted files), stroked fonts.
text_test_inc = [internal_inc, public_inc, config_inc]
text_test_common = files('tctx.c')
text_test_env = ['BGI_FONTDIR=' + get_option('hershey_dir'), 'BGI_BACKEND=memory']

exe = executable('test_text_font8x8', 'test_font8x8.c', text_psf_src, 'tctx.c',
  include_directories : text_test_inc,
  link_with : libbarebgi_static,
  dependencies : lib_deps + [dependency('zlib')])
test('text_font8x8', exe, args : text_rom_args + [text_consolefont] + text_consolefont_supplements,
  suite : 'text')

foreach t : ['bitmap', 'jhf', 'stroke', 'api', 'borland']
  exe = executable('test_text_' + t, 'test_' + t + '.c', text_test_common,
    include_directories : text_test_inc,
    link_with : libbarebgi_static,
    dependencies : lib_deps)
  test('text_' + t, exe, env : text_test_env, suite : 'text', timeout : 30)
endforeach

# Borland .CHR fonts: mkchr (test-only) writes .CHR files from Hershey
# glyphs, since Borland's own cannot be in the repository; the fixture is
# Roman triplex at TRIP.CHR's metrics, which must draw exactly like the
# Hershey stand-in. test_chrfiles finds .CHR files the way programs do.
text_chrgen_src = files('chrgen.c')
text_mkchr = executable('mkchr', 'mkchr.c', text_chrgen_src,
  include_directories : text_test_inc,
  link_with : libbarebgi_static,
  dependencies : lib_deps,
  install : false)
text_trip_chr = custom_target('TRIP.CHR',
  input : get_option('hershey_dir') / 'rowmant.jhf',
  output : 'TRIP.CHR',
  command : [text_mkchr, '--name', 'TRIP', '--cap', '24', '--dec', '-6', '@INPUT@', '@OUTPUT@'])
foreach t : ['chr', 'chrfiles']
  exe = executable('test_text_' + t, 'test_' + t + '.c', text_test_common, text_chrgen_src,
    include_directories : text_test_inc,
    link_with : libbarebgi_static,
    dependencies : lib_deps)
  test('text_' + t, exe, args : [text_trip_chr], env : text_test_env, suite : 'text', timeout : 60)
endforeach

# A font path that is a FIFO, a directory or a device: never blocks, says what it is.
exe = executable('test_text_fifo', 'test_fifo.c',
  include_directories : text_test_inc,
  link_with : libbarebgi_static,
  dependencies : lib_deps)
test('text_fifo', exe, env : text_test_env, suite : 'text', timeout : 30)
