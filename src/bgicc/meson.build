# bgicc: the lab's "compile and run" (see bgicc.1). Two copies of one
# script: the installed one finds headers and library relative to itself;
# the build tree's (build/src/bgicc/bgicc) uses the source headers and the
# library just built, so the tests and a developer need no install.
fs = import('fs')
bgicc_bindir = get_option('bindir')
bin_to_prefix = '.'
if not fs.is_absolute(bgicc_bindir)
  parts = []
  foreach p : bgicc_bindir.split('/')
    if p != '' and p != '.'
      parts += '..'
    endif
  endforeach
  bin_to_prefix = '/'.join(parts)
endif
# A static-only libbarebgi (default_library=static) needs its own
# dependencies on the link line, as barebgi.pc's Requires give them.
bgicc_static_libs = ''
if get_option('default_library') == 'static'
  bgicc_pc_mods = ['libpng']
  foreach d : [[drm_dep, 'libdrm'], [chafa_dep, 'chafa'], [evdev_dep, 'libevdev']]
    if d[0].found()
      bgicc_pc_mods += d[1]
    endif
  endforeach
  bgicc_static_libs = run_command(find_program('pkg-config'), '--libs', bgicc_pc_mods,
    check : true).stdout().strip() + ' -pthread'
endif
bgicc_common = {
  'STATIC_LIBS' : bgicc_static_libs,
  'VERSION' : meson.project_version(),
  'INCLUDEDIR' : get_option('includedir'),
  'LIBDIR' : get_option('libdir'),
  'BIN_TO_PREFIX' : fs.is_absolute(bgicc_bindir) ? get_option('prefix') : bin_to_prefix,
  'SRCDIR' : meson.project_source_root(),
  'LIBBUILDDIR' : meson.project_build_root(),
}
bgicc_installed = configure_file(input : 'bgicc.in', output : 'bgicc-installed',
  configuration : bgicc_common + {'WHERE' : 'installed'})
install_data(bgicc_installed, rename : 'bgicc', install_dir : get_option('bindir'),
  install_mode : 'rwxr-xr-x')
bgicc = configure_file(input : 'bgicc.in', output : 'bgicc',
  configuration : bgicc_common + {'WHERE' : 'build-tree'})
install_man('bgicc.1')
