# files of src/display are appended to lib_sources here
lib_sources += files('display.c', 'memory.c', 'convert.c', 'cursor.c', 'fbdev.c')
if drm_dep.found()
  lib_sources += files('drm.c', 'drm-setup.c')
  lib_deps += drm_dep
endif
if chafa_dep.found()
  lib_sources += files('term.c', 'term-reply.c', 'term-layout.c')
  lib_deps += chafa_dep
endif
