# The lab manual's programs (examples/manual/), built against the installed
# barebgi.pc, run on the memory backend, their snapshots checked.

ppmcheck = executable('ppmcheck', 'ppmcheck.c', dependencies : m_dep)
mkppm = executable('mkppm', 'mkppm.c', dependencies : m_dep)

# ---- the checker itself: it must accept a right drawing and reject the manual's mistakes ----
selftest_images = custom_target('checker-images',
  output : ['good-line.ppm', 'good-circle.ppm', 'bad-int-slope.ppm', 'bad-octant.ppm',
            'bad-no-end.ppm', 'bad-thick.ppm', 'bad-circle-first.ppm', 'bad-circle-gaps.ppm',
            'bad-circle-radius.ppm'],
  command : [mkppm, '@OUTDIR@'])
img = {}
foreach f : selftest_images.to_list()
  img += {f.full_path().split('/')[-1].split('.')[0] : f}
endforeach
line_check = ['color', 'AA00AA', 'segment', '5', '40', '60', '10']
circle_check = ['color', 'AA00AA', 'circle-thin', '32', '24', '15']
checker_cases = [
  ['good-line', line_check, false],
  ['bad-int-slope', line_check, true],
  ['bad-octant', line_check, true],
  ['bad-no-end', line_check, true],
  ['bad-thick', line_check, true],
  ['good-circle', circle_check, false],
  ['bad-circle-first', circle_check, true],
  ['bad-circle-gaps', circle_check, true],
  ['bad-circle-radius', circle_check, true],
]
foreach c : checker_cases
  test('checker-' + c[0], ppmcheck, args : [img[c[0]]] + c[1], should_fail : c[2],
    suite : 'examples')
endforeach
test('checker-wrong-checksum', ppmcheck, args : [img['good-line'], 'checksum', '0123456789abcdef'],
  should_fail : true, suite : 'examples')
test('checker-wrong-size', ppmcheck, args : [img['good-line'], 'size', '640', '480'],
  should_fail : true, suite : 'examples')
test('checker-wrong-pixel', ppmcheck, args : [img['good-line'], 'pixel', '5', '40', 'FFFFFF'],
  should_fail : true, suite : 'examples')

# ---- the programs ----
run_example = find_program('run-example.sh')
meson_prog = find_program('meson')
cxx = find_program('g++', 'c++', required : false)
if meson.is_cross_build()
  # the cross build's C++ compiler (its programs run through meson's exe_wrapper)
  cxx = find_program(add_languages('cpp', required : false, native : false) ?
                     meson.get_compiler('cpp').cmd_array()[0] : 'no-cross-c++', required : false)
endif
cc_cmd = cc.cmd_array()[0]
manual = meson.project_source_root() / 'examples' / 'manual'
golden = meson.current_source_dir() / 'golden.txt'

# Palette colours of the default VGA palette, as the snapshots show them.
MAGENTA = 'AA00AA'
WHITE = 'FFFFFF'
YELLOW = 'FFFF55'
LIGHTGREEN = '55FF55'
CYAN = '00AAAA'

# [name, source, mode, stdin, exit status, text the program prints, [ppmcheck arguments]]
cases = [
  ['exp01-gentle', 'exp01_slope_intercept.c', 'c89', '100 500 400 100\n', 0, 'x1, x2, y1, y2',
   ['color', MAGENTA, 'segment', '100', '400', '500', '100']],
  ['exp01-steep', 'exp01_slope_intercept.c', 'c89', '300 340 50 430\n', 0, '',
   ['color', MAGENTA, 'segment', '300', '50', '340', '430']],
  ['exp01-vertical', 'exp01_slope_intercept.c', 'c89', '200 200 400 30\n', 0, '',
   ['color', MAGENTA, 'segment', '200', '400', '200', '30']],
  ['exp01-leftwards', 'exp01_slope_intercept.c', 'c89', '600 20 100 120\n', 0, '',
   ['color', MAGENTA, 'segment', '600', '100', '20', '120']],
  ['exp02-steep-up', 'exp02_dda.c', 'c89', '400 380 450 20\n', 0, 'x1, x2, y1, y2',
   ['color', MAGENTA, 'segment', '400', '450', '380', '20']],
  ['exp02-diagonal', 'exp02_dda.c', 'c89', '10 470 10 470\n', 0, '',
   ['color', MAGENTA, 'segment', '10', '10', '470', '470']],
  ['exp02-point', 'exp02_dda.c', 'c89', '320 320 240 240\n', 0, '',
   ['color', MAGENTA, 'count', '1', 'pixel', '320', '240', MAGENTA]],
  ['exp03-gentle', 'exp03_bresenham.c', 'c89', '100 500 100 250\n', 0, 'x1, x2, y1, y2',
   ['color', MAGENTA, 'segment', '100', '100', '500', '250']],
  ['exp03-steep-up-left', 'exp03_bresenham.c', 'c89', '320 300 400 20\n', 0, '',
   ['color', MAGENTA, 'segment', '320', '400', '300', '20']],
  ['exp03-down-left', 'exp03_bresenham.c', 'c89', '500 100 50 300\n', 0, '',
   ['color', MAGENTA, 'segment', '500', '50', '100', '300']],
  ['exp03-horizontal', 'exp03_bresenham.c', 'c89', '590 50 240 240\n', 0, '',
   ['color', MAGENTA, 'segment', '590', '240', '50', '240']],
  ['exp04-r100', 'exp04_polar_circle.c', 'c89', '320 240 100\n', 0, 'radius',
   ['color', MAGENTA, 'circle', '320', '240', '100']],
  ['exp04-r0', 'exp04_polar_circle.c', 'c89', '50 60 0\n', 0, '',
   ['color', MAGENTA, 'count', '1', 'pixel', '50', '60', MAGENTA]],
  ['exp05-r150', 'exp05_bresenham_circle.c', 'c89', '320 240 150\n', 0, 'radius',
   ['color', MAGENTA, 'circle-thin', '320', '240', '150']],
  ['exp05-r7', 'exp05_bresenham_circle.c', 'c89', '100 100 7\n', 0, '',
   ['color', MAGENTA, 'circle-thin', '100', '100', '7']],
  ['exp06-r100', 'exp06_midpoint_circle.c', 'c89', '320 240 100\n', 0, 'radius',
   ['color', MAGENTA, 'circle-thin', '320', '240', '100']],
  ['exp06-r3', 'exp06_midpoint_circle.c', 'c89', '20 20 3\n', 0, '',
   ['color', MAGENTA, 'circle-thin', '20', '20', '3']],
  # rotation by 180 degrees about (300,200): radians, both ends
  ['exp07-rotate-line', 'exp07_2d_transformations.c', 'c89',
   '3\n1\n200 300 400 300\n180\n300 200\n0\n', 0, 'Rotation',
   ['color', WHITE, 'segment', '200', '300', '400', '300',
    'color', YELLOW, 'segment', '400', '100', '200', '100']],
  ['exp07-rotate-circle', 'exp07_2d_transformations.c', 'c89',
   '3\n2\n200 240 50\n90\n320 240\n0\n', 0, '',
   ['color', WHITE, 'circle', '200', '240', '50', 'color', YELLOW, 'circle', '320', '360', '50']],
  ['exp07-scale-line', 'exp07_2d_transformations.c', 'c89',
   '1\n1\n100 100 200 150\n2 1.5\n0\n', 0, '',
   ['color', YELLOW, 'segment', '100', '100', '300', '175']],
  ['exp07-translate-circle', 'exp07_2d_transformations.c', 'c89',
   '2\n2\n100 100 40\n200 150\n0\n', 0, '',
   ['color', WHITE, 'circle', '100', '100', '40', 'color', YELLOW, 'circle', '300', '250', '40']],
  ['exp07-reflect-line', 'exp07_2d_transformations.c', 'c89',
   '4\n1\n100 100 250 200\n1\n0\n', 0, '',
   ['color', WHITE, 'segment', '100', '100', '250', '200',
    'color', YELLOW, 'segment', '100', '378', '250', '278']],
  ['exp07-shear-line', 'exp07_2d_transformations.c', 'c89',
   '5\n1\n100 300 100 400\n0.5 0\n0\n', 0, '',
   ['color', YELLOW, 'segment', '100', '300', '150', '400']],
  ['exp07-bad-choice', 'exp07_2d_transformations.c', 'c89', '9\n0\n', 0, 'Incorrect choice',
   ['count', '0']],
  ['exp08-both-ends-out', 'exp08_cohen_sutherland.c', 'c89', '100 100 300 250\n50 50\n350 300\n', 0,
   'Clipped line: (110.0,100.0) - (290.0,250.0)',
   ['color', LIGHTGREEN, 'segment', '110', '100', '290', '250', 'inside', '100', '100', '300', '250',
    'color', YELLOW, 'segment', '436', '319', '619', '469']],
  ['exp08-vertical', 'exp08_cohen_sutherland.c', 'c89', '100 100 300 250\n200 50\n200 400\n', 0, '',
   ['color', LIGHTGREEN, 'segment', '200', '100', '200', '250']],
  ['exp08-rejected', 'exp08_cohen_sutherland.c', 'c89', '100 100 300 250\n10 10\n90 400\n', 0,
   'rejected', ['color', LIGHTGREEN, 'count', '0', 'color', YELLOW, 'count', '0']],
  ['exp08-bad-window', 'exp08_cohen_sutherland.c', 'c89', '300 100 100 250\n', 1, 'xmin < xmax',
   ['count', '0']],
  ['exp09-clip', 'exp09_liang_barsky.c', 'c89', '100 100 300 300\n50 150 400 350\n', 0, 'Inside',
   ['color', CYAN, 'segment', '100', '300', '300', '186']],
  ['exp09-clip-cxx', 'exp09_liang_barsky.c', 'c++', '100 100 300 300\n50 150 400 350\n', 0, 'Inside',
   ['color', CYAN, 'segment', '100', '300', '300', '186']],
  ['exp09-parallel-outside', 'exp09_liang_barsky.c', 'c89', '100 100 300 300\n50 50 50 400\n', 0,
   'outside', ['color', CYAN, 'count', '0']],
  ['exp10-start', 'exp10_3d_transformations.c', 'c89', '4\n', 0, '3D-COMPOSITE',
   ['color', WHITE, 'segments', '12',
    '251', '307', '351', '307', '351', '307', '351', '207', '351', '207', '251', '207',
    '251', '207', '251', '307', '287', '271', '387', '271', '387', '271', '387', '171',
    '387', '171', '287', '171', '287', '171', '287', '271', '251', '307', '287', '271',
    '351', '307', '387', '271', '351', '207', '387', '171', '251', '207', '287', '171']],
  ['exp10-translate-rotate', 'exp10_3d_transformations.c', 'c89', '1\n100 0 0\n30\n2\n4\n', 0, '',
   ['color', WHITE, 'segments', '12',
    '344', '295', '413', '313', '413', '313', '413', '213', '413', '213', '344', '195',
    '344', '195', '344', '295', '425', '265', '494', '283', '494', '283', '494', '183',
    '494', '183', '425', '165', '425', '165', '425', '265', '344', '295', '425', '265',
    '413', '313', '494', '283', '413', '213', '494', '183', '344', '195', '425', '165']],
  ['exp10-scale-rotate', 'exp10_3d_transformations.c', 'c89', '3\n1.5 1 0.5\n45\n3\n4\n', 0, '',
   ['color', WHITE, 'segments', '12',
    '292', '336', '399', '230', '399', '230', '328', '159', '328', '159', '222', '266',
    '222', '266', '292', '336', '310', '319', '416', '212', '416', '212', '346', '142',
    '346', '142', '239', '248', '239', '248', '310', '319', '292', '336', '310', '319',
    '399', '230', '416', '212', '328', '159', '346', '142', '222', '266', '239', '248']],
  # the old-style program: void main(), "C:\\TC\\BGI", compiled with no flags at all;
  # its exit status is whatever the last call left in the result register
  # (0 on x86-64, 152 on arm64): '-', not checked
  ['exp11-figures', 'exp11_figures.c', 'plain', '', '-', '',
   ['pixel', '95', '100', 'FFFF55', 'pixel', '200', '90', 'FF5555', 'pixel', '95', '190', 'AA5500',
    'pixel', '220', '155', '55FFFF', 'pixel', '480', '60', 'FFFF55', 'pixel', '445', '80', 'FFFFFF',
    'pixel', '140', '310', 'FF5555', 'pixel', '180', '310', '55FF55', 'pixel', '140', '340', '5555FF',
    'pixel', '180', '340', 'FF55FF', 'pixel', '470', '370', '5555FF', 'pixel', '595', '360', CYAN,
    'pixel', '415', '348', '000000', 'pixel', '5', '5', '000000', 'pixel', '320', '240', '000000']],
  ['exp12-decagon', 'exp12_decagon.c', 'c89', '320 240 150\n', 0, 'decagon',
   ['color', YELLOW, 'polygon', '10', '470', '240', '441', '152', '366', '97', '274', '97', '199',
    '152', '170', '240', '199', '328', '274', '383', '366', '383', '441', '328']],
  ['exp12-small', 'exp12_decagon.c', 'c89', '100 380 60\n', 0, '',
   ['color', YELLOW, 'polygon', '10', '160', '380', '149', '345', '119', '323', '81', '323', '51',
    '345', '40', '380', '51', '415', '81', '437', '119', '437', '149', '415']],
  ['exp12-bad-radius', 'exp12_decagon.c', 'c89', '320 240 0\n', 1, 'greater than 0', ['count', '0']],
  ['exp13-fills', 'exp13_polygon_filling.c', 'c89', '', 0, '',
   ['pixel', '100', '110', LIGHTGREEN, 'pixel', '150', '50', '000000', 'pixel', '180', '100', LIGHTGREEN,
    'pixel', '310', '120', 'FF5555', 'pixel', '240', '50', '000000', 'pixel', '285', '45', 'FF5555',
    'pixel', '460', '50', YELLOW, 'pixel', '600', '180', YELLOW, 'pixel', '530', '115', '000000',
    'pixel', '500', '30', 'AA0000', 'pixel', '620', '100', '00AA00',
    'pixel', '62', '300', '000000', 'pixel', '167', '300', WHITE,
    'color', LIGHTGREEN, 'inside', '20', '30', '190', '190',
    'color', 'FF5555', 'inside', '230', '40', '390', '200',
    'color', YELLOW, 'inside', '440', '30', '620', '200']],
]

foreach c : cases
  compiler = cc_cmd
  if c[2] == 'c++'
    if not cxx.found()
      continue
    endif
    compiler = cxx.full_path()
  endif
  test(c[0], run_example,
    args : [meson.project_build_root(), meson_prog.full_path(), ppmcheck, golden,
            c[0], manual / c[1], c[2], compiler, c[3], '@0@'.format(c[4])]
           + (c[5] != '' ? [c[5]] : []) + ['--'] + c[6],
    # A sanitizer build's library needs the program built with the same runtime.
    env : get_option('b_sanitize') != 'none' ? ['BAREBGI_SANITIZE_CFLAGS=-fsanitize=' + get_option('b_sanitize')] : [],
    depends : [libbarebgi, ppmcheck],
    suite : 'examples', timeout : 120)
endforeach
