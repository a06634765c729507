# The image-file room (src/imageio/) and readimagefile/writeimagefile.
exe = executable('test_imagefile', 'test_imagefile.c',
  include_directories : include_directories('../lab-extras'),
  dependencies : [barebgi_static_dep, png_dep, m_dep])
test('imagefile', exe, suite : 'imageio', env : ['BGI_BACKEND=memory'],
  workdir : meson.current_build_dir(), timeout : 60)
# Snapshots (BGI_SNAPSHOT, bgi_snapshot) through the same writers.
exe = executable('test_snapshot', 'test_snapshot.c',
  include_directories : include_directories('../lab-extras'),
  dependencies : [barebgi_static_dep])
test('snapshot', exe, suite : 'imageio', env : ['BGI_BACKEND=memory'],
  workdir : meson.current_build_dir(), timeout : 60)
