lib_sources += files('state.c', 'errors.c', 'modes.c', 'palette.c', 'init.c', 'present.c',
  'keys.c', 'draw.c', 'fill.c', 'viewport.c', 'image.c', 'imagefile_calls.c', 'snapshot.c')
lib_sources += files('environ.c', 'signals.c', 'register.c')
