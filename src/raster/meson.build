# files of src/raster are appended to lib_sources here; the ones that write
# cells are built once per cell width (rast_int.h) into two helper libraries
raster_cell_sources = files('span.c', 'line.c', 'ellipse.c', 'poly.c', 'flood.c')
lib_sources += files('pattern.c', 'isqrt.c', 'ellgeom.c', 'arcrange.c', 'dispatch.c')
raster_cell_libs = []
foreach bits : ['8', '32']
  raster_cell_libs += static_library('raster_c' + bits, raster_cell_sources,
    c_args : ['-DBGI_CELL_BITS=' + bits],
    include_directories : [config_inc, public_inc],
    pic : true)
endforeach
