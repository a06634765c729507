# Core tests: the BGI layer on the memory backend.
core_env = environment({'BGI_BACKEND' : 'memory'})
core_env.set('BGI_FONTDIR', fontdir)
core_inc = [internal_inc, public_inc, config_inc]
core_tests = ['init', 'palette', 'keys', 'textkeys', 'viewport', 'badinput', 'behaviour', 'cells',
  'memtext']
core_tests += ['beforeinit', 'fallback', 'rgbrows']
foreach t : core_tests
  exe = executable('test-core-' + t, 'test_' + t + '.c',
    include_directories : core_inc,
    link_with : libbarebgi_static,
    dependencies : lib_deps)
  test('core-' + t, exe, env : core_env, suite : 'core', timeout : 60)
endforeach

unattended = executable('test-core-unattended', 'test_unattended.c',
  include_directories : core_inc, link_with : libbarebgi_static, dependencies : lib_deps)
test('core-unattended', find_program('unattended.sh'), args : [unattended], env : core_env,
  suite : 'core', timeout : 60)

# A lab program under a slightly wrong environment (BGI_INPUT, BGI_SIZE,
# BGI_SNAPSHOT, signals): what it is told, and its exit status.
envcheck = executable('test-core-envcheck', 'envcheck.c',
  include_directories : public_inc, link_with : libbarebgi_static, dependencies : lib_deps)
test('core-environment', find_program('envcheck.py'), args : [envcheck], suite : 'core', timeout : 120)

test('core-symbols', find_program('symbols.sh'),
  args : [libbarebgi_shared, meson.project_source_root() / 'include'],
  suite : 'core')

# Header compile tests: C89 -pedantic and C++.
c89 = executable('test-core-headers-c89', 'headers_c89.c',
  include_directories : public_inc, link_with : libbarebgi_static, dependencies : lib_deps,
  override_options : ['c_std=c89', 'warning_level=3', 'werror=true'])
test('core-headers-c89', c89, env : core_env, suite : 'core')
turboc_random = executable('test-core-turboc-random', 'turboc_random.c',
  include_directories : public_inc, link_with : libbarebgi_static, dependencies : lib_deps,
  override_options : ['c_std=c89', 'warning_level=3', 'werror=true'])
test('core-turboc-random', turboc_random, env : core_env, suite : 'core')
if add_languages('cpp', required : false, native : false)
  cxx = executable('test-core-headers-cxx', 'headers_cxx.cpp',
    include_directories : public_inc, link_with : libbarebgi_static, dependencies : lib_deps,
    override_options : ['cpp_std=c++11', 'warning_level=3', 'werror=true'])
  test('core-headers-cxx', cxx, env : core_env, suite : 'core')
endif

golden = executable('test-core-golden', 'test_golden.c',
  include_directories : core_inc, link_with : libbarebgi_static, dependencies : lib_deps)
test('core-golden', golden, args : [meson.current_source_dir() / 'golden.txt'], env : core_env,
  suite : 'core', workdir : meson.current_build_dir())

test('core-gallery-current', find_program('gallery.sh'),
  args : [bgilab, meson.project_source_root() / 'docs' / 'gallery'], suite : 'core', timeout : 120)
