project('barebgi', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=debugoptimized',
                     'default_library=both'])

cc = meson.get_compiler('c')

# ---- flags ----
add_project_arguments('-D_GNU_SOURCE', '-fvisibility=hidden', language : 'c')
add_project_arguments(cc.get_supported_arguments(['-Wno-unused-parameter', '-Wshadow',
  '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wpointer-arith', '-fno-strict-aliasing']),
  language : 'c')

# A fuzz build (tests/fuzz/README.md): clang, with libFuzzer's coverage in
# everything the targets link, and sanitizer reports fatal so libFuzzer
# sees them as findings.
if get_option('fuzz').enabled()
  if cc.get_id() != 'clang'
    error('-Dfuzz=enabled needs clang (CC=clang meson setup ...; see tests/fuzz/README.md)')
  endif
  if not get_option('b_sanitize').contains('address')
    error('-Dfuzz=enabled needs -Db_sanitize=address,undefined -Db_lundef=false')
  endif
  add_project_arguments('-fsanitize=fuzzer-no-link', '-fno-sanitize-recover=all', language : 'c')
endif

# ---- dependencies ----
m_dep = cc.find_library('m', required : false)
png_dep = dependency('libpng')
drm_dep = dependency('libdrm', required : get_option('drm'))
evdev_dep = dependency('libevdev', required : get_option('evdev'))
chafa_dep = dependency('chafa', required : get_option('term'))
thread_dep = dependency('threads')

fontdir = get_option('hershey_dir')
conf = configuration_data()
conf.set_quoted('BAREBGI_HERSHEY_DIR', fontdir)
conf.set_quoted('BAREBGI_VERSION', meson.project_version())
conf.set10('BAREBGI_HAVE_DRM', drm_dep.found())
conf.set10('BAREBGI_HAVE_EVDEV', evdev_dep.found())
conf.set10('BAREBGI_HAVE_TERM', chafa_dep.found())
configure_file(output : 'config.h', configuration : conf)
config_inc = include_directories('.')
public_inc = include_directories('include', 'include/turboc')

# ---- library ----
# Each room's meson.build appends its files to these lists.
lib_sources = []
lib_deps = [m_dep, png_dep, thread_dep]
subdir('src/base')
subdir('src/canvas')
subdir('src/raster')
subdir('src/text')
subdir('src/textlayer')
subdir('src/display')
subdir('src/input')
subdir('src/console')
subdir('src/bgi')
subdir('src/imageio')
subdir('src/compat')

mapfile = files('src/barebgi.sym')
# default_library (meson's own option; 'both' when not given, as the Debian
# package ships both) says what is built and installed: 'static' builds and
# installs libbarebgi.a alone, 'shared' the .so alone. The tests, the QEMU
# guest programs and the lab's internals need the static library's hidden
# symbols, so a shared-only build makes an uninstalled static copy from the
# shared library's own objects (nothing compiled twice). A static-only build
# has no libbarebgi_shared (a disabler): the tests that need the .so (its
# exported symbols, bgicc's and bgilab check's tests) are left out; the
# others use whichever library is installed (libbarebgi).
lib_common = {
  'link_whole' : raster_cell_libs,
  'include_directories' : [config_inc, public_inc],
  'dependencies' : lib_deps,
}
lib_shared_kw = {
  # -Bsymbolic-functions: graphics.h's wrappers call their bgi_ function
  # directly, not through the PLT (putpixel is called millions of times)
  'link_args' : ['-Wl,--version-script=' + (meson.current_source_dir() / 'src/barebgi.sym'),
                 '-Wl,-Bsymbolic-functions'],
  'link_depends' : mapfile,
  'version' : '0.1.0',
}
default_library = get_option('default_library')
if default_library == 'both'
  libbarebgi = both_libraries('barebgi', lib_sources, kwargs : lib_common + lib_shared_kw,
    install : true)
  libbarebgi_shared = libbarebgi.get_shared_lib()
  libbarebgi_static = libbarebgi.get_static_lib()
elif default_library == 'shared'
  libbarebgi = shared_library('barebgi', lib_sources, kwargs : lib_common + lib_shared_kw,
    install : true)
  libbarebgi_shared = libbarebgi
  libbarebgi_static = static_library('barebgi-internal',
    objects : libbarebgi.extract_all_objects(recursive : false),
    link_whole : raster_cell_libs,
    install : false)
else
  libbarebgi = static_library('barebgi', lib_sources, kwargs : lib_common, install : true)
  libbarebgi_shared = disabler()
  libbarebgi_static = libbarebgi
endif
# What programs of the build link as users do: the .so, else the .a with its dependencies.
if default_library == 'static'
  barebgi_dep = declare_dependency(link_with : libbarebgi_static, include_directories : public_inc,
    dependencies : lib_deps)
else
  barebgi_dep = declare_dependency(link_with : libbarebgi_shared, include_directories : public_inc)
endif
barebgi_static_dep = declare_dependency(link_with : libbarebgi_static,
  include_directories : public_inc, dependencies : lib_deps)
# In-tree users that need internal headers (tests, lab) link the static library.
internal_inc = include_directories('src')

install_headers('include/graphics.h', 'include/conio.h', 'include/dos.h', 'include/barebgi.h',
  'include/turboc.h')
# Turbo C++'s and Turbo C's headers that Linux does not have (iostream.h,
# bios.h, ...): in their own directory, on pkg-config's include path; and
# bgicc's dialect directory (a <stdlib.h> with max/min), on bgicc's only.
install_headers('include/turboc/iostream.h', 'include/turboc/fstream.h',
  'include/turboc/iomanip.h', 'include/turboc/process.h', 'include/turboc/alloc.h',
  'include/turboc/bios.h', 'include/turboc/mem.h', 'include/turboc/winbgim.h',
  subdir : 'barebgi/turboc')
install_headers('include/dialect/stdlib.h', subdir : 'barebgi/dialect')

pkg = import('pkgconfig')
# From the installed library, whichever it is: its dependencies are
# Requires.private/Libs.private, which `pkg-config --static` adds.
pkg.generate(libbarebgi,
  name : 'barebgi',
  description : 'Borland BGI graphics (graphics.h, conio.h, dos.h) for the bare Linux console',
  # Lab programs use <math.h> without asking for -lm, as Turbo C needed nothing.
  libraries : ['-lm'],
  subdirs : ['.', 'barebgi/turboc'])

# ---- bgicc, the lab's compile-and-run ----
subdir('src/bgicc')

# ---- the lab and bgilab ----
subdir('src/lab')
subdir('src/app')
# the kiosk's unit, user and settings; the man pages
subdir('systemd')
subdir('docs/man')

# ---- tests and benchmarks (-Dtests=false: a package build that runs none) ----
if get_option('tests')
  subdir('tests')
endif
