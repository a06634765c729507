# The DOS text layer (README.md): text output on the graphics page. It uses
# the canvas and the text room's 8x8 font; keys come through its host.
lib_sources += files('screen.c', 'textlayer.c', 'ansi.c')
