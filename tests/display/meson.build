display_test_args = { 'include_directories' : [internal_inc, config_inc],
  'dependencies' : barebgi_static_dep }
foreach t : ['test-convert', 'test-cursor', 'test-open']
  test(t, executable(t, t + '.c', kwargs : display_test_args), suite : 'display',
    timeout : 300)
endforeach
# The DRM pixel format chosen from a plane's list (an RGB565-only driver, which
# no QEMU device is) and BGI_DRM_FORMAT.
if drm_dep.found()
  test('test-drmformat', executable('test-drmformat', 'test-drmformat.c',
    kwargs : display_test_args), suite : 'display')
endif
# The converter's portable build (no AVX2 or SSSE3 rows; what aarch64 compiles):
# convert.c is linked in itself, so the library's copy is not used.
test('test-convert-portable',
  executable('test-convert-portable', 'test-convert.c', '../../src/display/convert.c',
    c_args : ['-DBGI_PORTABLE'], kwargs : display_test_args),
  suite : 'display', timeout : 300)
