lib_sources += files('graphics.c', 'conio.c', 'textmode.c', 'dos.c', 'strings.c', 'bios.c', 'int86.c',
  'winbgim.c', 'main.c', 'alloc.c')
