lib_sources += files('graphics.c', 'conio.c', 'textscreen.c', 'dos.c', 'strings.c', 'bios.c', 'int86.c',
  'winbgim.c', 'main.c', 'alloc.c')
