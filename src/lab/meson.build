# The lab: one module per experiment (see lab.h), the teaching views, and
# the registry. A static library that bgilab (shared libbarebgi) and the
# tests (static libbarebgi) both link.
lab_sources = files(
  'params.c', 'trace.c', 'result.c', 'registry.c', 'draw_util.c', 'views.c',
  'symmetry.c',
  'line_slope.c', 'dda_line.c', 'bresenham_line.c',
  'polar_circle.c', 'bresenham_circle.c', 'midpoint_circle.c',
  'geom.c', 'transform2d.c',
  'cohen_sutherland.c', 'window_viewport.c', 'sutherland_hodgman.c', 'liang_barsky.c',
  'transform3d.c', 'figures.c', 'decagon.c',
  'scanline_fill.c', 'seed_fill.c', 'fill_styles.c',
  'dda_circle.c', 'bresenham_ellipse.c', 'midpoint_ellipse.c',
  'grade.c', 'grade_why.c', 'trace_format.c', 'wrap.c',
)
subdir('extras')

liblab = static_library('lab', lab_sources,
  include_directories : [public_inc, include_directories('.')],
  dependencies : [m_dep, png_dep],
  install : false)
lab_inc = include_directories('.')
