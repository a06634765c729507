# The ground floor: what every room uses (logging, the real stdin). It includes nothing of
# the rooms above it, only the public barebgi.h.
lib_sources += files('log.c', 'realstdin.c')
