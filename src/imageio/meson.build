# The image-file room: PNG (libpng), PPM/PGM and BMP, read and written, for
# the library's readimagefile/writeimagefile and the lab's image-ops.
lib_sources += files('imagefile.c', 'png.c', 'pnm.c', 'bmp.c')
