# Syllabus extras (src/lab/extras/): the pure parts, exactly.
extras_test_inc = [lab_extras_inc, include_directories('.')]
foreach t : ['colorspace', 'image', 'motion']
  exe = executable('test_' + t, 'test_' + t + '.c', lab_extras_pure,
    include_directories : extras_test_inc,
    dependencies : [barebgi_static_dep, m_dep, png_dep])
  test('extras-' + t, exe, suite : 'lab-extras', workdir : meson.current_build_dir())
endforeach

test_scenes = executable('test_scenes', 'test_scenes.c',
  include_directories : extras_test_inc + [lab_inc],
  link_with : liblab,
  dependencies : [barebgi_static_dep, m_dep, png_dep])
test('extras-scenes', test_scenes, suite : 'lab-extras',
  env : ['BGI_BACKEND=memory'], workdir : meson.current_build_dir())
