# The input room: key queue, sources, keymaps, mouse.
lib_sources += files(
  'keyq.c',
  'script.c',
  'stdin_src.c',
  'input.c',
  'console.c',
  'keymap.c',
  'keymap_vt.c',
  'termesc.c',
  'tty_src.c',
  'quit.c',
  'kbd.c',
  'mouse.c',
  'evdev.c',
)
if evdev_dep.found()
  lib_deps += evdev_dep
endif
