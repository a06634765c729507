# The compatibility corpus (corpus/): lab programs in the idioms of Turbo C
# 2.0/3.0, Turbo C++ and Code::Blocks/WinBGIm, each built unchanged with
# bgicc in every way run-compat.sh lists and run on the memory backend to
# its golden picture (golden.txt). See README "Old programs".

fs = import('fs')
run_compat = find_program('run-compat.sh')
bgicc_tree = meson.project_build_root() / 'src' / 'bgicc' / 'bgicc'
compat_golden = meson.current_source_dir() / 'golden.txt'
compat_work = meson.current_build_dir() / 'work'
corpus = meson.current_source_dir() / 'corpus'

# Borland .CHR fonts for the font programs, made from Hershey faces unlike
# the stand-ins (so the pictures show which was read): a Turbo C folder's
# files, under the names Borland's have.
compat_chr = {}
foreach f : [['trip.chr', 'TRIP', 'gothiceng.jhf', '24', '-6'], ['MYFONT.CHR', 'MYFT', 'scriptc.jhf', '25', '-6'],
             ['SANS.CHR', 'SANS', 'timesi.jhf', '25', '-6'], ['TRIP.CHR', 'TRIP', 'cursive.jhf', '24', '-6'],
             ['LITT.CHR', 'LITT', 'futuram.jhf', '7', '-1']]
  dir = f[1] == 'TRIP' and f[0] == 'TRIP.CHR' ? 'fontdir' : 'beside'
  compat_chr += {dir + '/' + f[0] : custom_target('compat-' + dir + '-' + f[0],
    input : get_option('hershey_dir') / f[2], output : dir + '-' + f[0],
    command : [text_mkchr, '--name', f[1], '--cap', f[3], '--dec', f[4], '@INPUT@', '@OUTPUT@'])}
endforeach
# a truncated one: grInvalidFont
compat_chr += {'beside/BROKEN.CHR' : custom_target('compat-broken-chr', input : compat_chr['beside/MYFONT.CHR'],
  output : 'BROKEN.CHR', command : [find_program('head'), '-c', '300', '@INPUT@'], capture : true)}
chr_file = {}
chr_targets = []
foreach k, t : compat_chr
  chr_file += {k : t.full_path()}
  chr_targets += t
endforeach

# [name, stdin, BGI_INPUT keys and mouse, exit status, text it must print,
#  optionally the program (corpus/PROGRAM.c or .cpp; default: corpus/NAME.c or .cpp),
#  optionally run-compat.sh's --file/--env arguments]
compat_cases = [
  ['tc_dda_line', '100 100 500 300\n', '', 0, 'Enter x1 y1 x2 y2'],
  ['tc_bresenham', '50 60\n400 200\n', '', 0, 'Enter end point'],
  ['tc_knr_circle', '', '', 0, ''],
  ['tc_ellipse', '320 240 200 100\n', '', 0, ''],
  ['tc_fill_styles', '', '', 0, ''],
  ['tc_floodfill', '', '', 0, ''],
  ['tc_bar_chart', '5\n80\n65\n90\n45\n70\n', '', 0, 'Marks 5'],
  ['tc_pie_chart', '', '', 0, ''],
  ['tc_translate', '200 150\n', '', 0, ''],
  ['tc_rotate', '30\n', '', 0, ''],
  ['tc_scale_reflect', '1\n2 1.5\n', '', 0, ''],
  ['tc_cohen_sutherland', '50 50 600 420\n', '', 0, ''],
  ['tc_liang_barsky', '', '', 0, ''],
  ['tc_bezier', '', '', 0, ''],
  ['tc_koch', '', '', 0, ''],
  ['tc_sierpinski', '', '', 0, ''],
  ['tc_moving_car', '', '', 0, ''],
  ['tc_bouncing_ball', '', '', 0, ''],
  ['tc_analog_clock', '', '', 0, ''],
  ['tc_digital_clock', '', '', 0, '10:00:04.00 1990-1-1'],
  ['tc_siren', '', '', 0, ''],
  ['tc_mouse_int86', '', '', 0, 'no mouse'],
  ['tc_mouse_paint', '', '', 0, ''],
  ['tc_int10_mode', '', '', 0, 'mode 12\nint 21h carry 1\nmode 03'],
  ['tc_bioskey_box', '', '{up}{up}{right}{right}{right}{down}\\e', 0, ''],
  ['tc_getch_arrows', '', '{right}{right}{up}{up}{left}{down}q', 0, ''],
  ['tc_conio_menu', '2\n', '', 0, 'GRAPHICS MENU'],
  ['tc_conio_window', '', '', 0, 'wide. [3,3]\n[3,2]\n[3,2]'],
  ['tc_cgets', 'Alice\n', '', 0, 'read 5: Alice'],
  ['tc_cscanf', '320 240 100\ny', '', 0, '3 values, answer y'],
  ['tc_strings', '', '', 0, '0 1 0\n1010'],
  ['tc_values_alloc', '', '', 0, 'MAXSHORT 32767, coreleft > 0: 1'],
  ['tc_graphresult', '', '', 0, 'EGAVGA'],
  ['tc_text_styles', '', '', 0, ''],
  ['tc_line_styles', '', '', 0, ''],
  ['tc_palette', '', '', 0, ''],
  ['tc_viewport', '', '', 0, ''],
  ['tc_getimage', '', '', 0, ''],
  ['tc_pages', '', '', 0, ''],
  ['tc_cube3d', '', '', 0, ''],
  ['tc_snowman', '', '', 0, ''],
  ['tc_far_pointers', '', '', 0, '81'],
  ['tc_implicit_decl', '', '', 0, 'star drawn'],
  ['tc_textmode', '', '', 0, '80x25 window 1..80'],
  ['tc_restorecrt', '', '', 0, 'text mode, press a key'],
  ['tc_sleep_frames', '', '', 0, ''],
  ['tc_smiley', '', '', 0, ''],
  ['tc_polygon_fill', '5\n320 50 420 400 100 180 540 180 220 400\n', '', 0, ''],
  ['tc_window_viewport', '', '', 0, ''],
  ['tcpp_dda', '100 400 500 100\n', '', 0, 'steps = 400'],
  ['tcpp_circle_class', '', '', 0, ''],
  ['tcpp_matrix_iomanip', '', '', 0, '   0.866  -0.500 100.000'],
  ['tcpp_fstream_points', '', '', 0, '6 points'],
  ['tcpp_menu', '1\n2\n3\n9\n0\n', '', 0, 'wrong choice'],
  ['tcpp_bouncing', '', '', 0, ''],
  ['tcpp_shapes_virtual', '', '', 0, ''],
  ['tcpp_int_main_args', '', '', 3, 'argc 1 with a name'],
  ['tcpp_clock', '', '', 0, '10:0:2'],
  ['tcpp_strings', '', '', 0, 'BRESENHAM 2026 6202'],
  ['tcpp_bioskey', '', 'a{f1}', 0, '1e61 1e61 0 3b 0'],
  ['wb_initwindow', '', '', 0, '640 x 480'],
  ['wb_initwindow_title', '', '', 0, 'window 0 799x599'],
  ['wb_fullscreen', '', '', 0, '640 480 0\nafter closewindow: -1'],
  ['wb_mouse_click', '', '', 0, '0 clicks, mouse at 320,240'],
  ['wb_keys', '', '{right}{right}{down}{down}{left}{home}\\e', 0, ''],
  ['wb_swapbuffers', '', '', 0, ''],
  ['wb_rgb_values', '', '', 0, 'LIGHTRED = 255 85 85\nCOLOR = 10 20 30, same: 1'],
  ['wb_winbgim_h', '', '', 0, 'current window 0, result 0\nwindow 3: Graphics error'],
  ['wb_hilbert', '', '', 0, ''],
  # the mouse programs again, with a hand on the mouse (BGI_INPUT mouse events)
  ['tc_mouse_int86_moved', '', '{move 450,50}', 0, '', 'tc_mouse_int86'],
  ['tc_mouse_paint_drag', '',
   '{ldown 100,100}{move 200,120}{move 250,300}{move 100,300}{lup}{move 400,400}{ldown}{move 500,450}{lup}\\e',
   0, '', 'tc_mouse_paint'],
  ['tc_mouse_boxes', '', '{click 100,150}{click 380,150}{move 700,10}{click}{rclick 300,300}', 0,
   'mouse with 2 buttons\nset to 333,222\npress at 100,150\npress at 380,150\npress at 600,90\n2 boxes picked, right button at 300,220'],
  ['wb_mouse_clicks', '', '{click 100,100}{click 200,150}{rclick 50,50}{click 300,400}\\e', 0,
   '3 clicks, mouse at 300,400', 'wb_mouse_click'],
  ['wb_mouse_handlers', '', '{move 100,100}{move 110,105}{click 120,110}{rclick 300,200}{move 400,300}x', 0,
   '2 presses, 5 moves, last at 400,300'],
  ['wb_mouse_sketch', '', '{click 100,100}{click 300,80}{click 350,300}{dblclick 120,320}{click 500,100}{click 600,200}\\e',
   0, '6 points, pointer at 600,200'],
  # Borland .CHR fonts and image files
  ['tc_chr_fonts', '', '', 0,
   'Triplex: font 1, ok, textheight 30\nSans serif: font 3, ok, textheight 31\nSmall font: font 2, ok, textheight 13\n' +
   'My own font: font 11, ok, textheight 23\nBroken font: font 12, Invalid font file, textheight 24\ninstalluserfont: 11 12',
   '', ['--file', 'trip.chr=' + chr_file['beside/trip.chr'], '--file', 'MYFONT.CHR=' + chr_file['beside/MYFONT.CHR'],
        '--file', 'BROKEN.CHR=' + chr_file['beside/BROKEN.CHR']]],
  ['tc_chr_bgidir', '', '', 0, 'Triplex: ok, textheight 30\nSans serif: ok, textheight 31\nSmall: ok\nGothic: Font file not found',
   '', ['--file', 'BGI/SANS.CHR=' + chr_file['beside/SANS.CHR'], '--file', 'fonts/TRIP.CHR=' + chr_file['fontdir/TRIP.CHR'],
        '--file', 'fonts/LITT.CHR=' + chr_file['beside/LITT.CHR'], '--env', 'BGI_FONTDIR=fonts']],
  ['tc_usercharsize', '', '', 0, 'widths'],
  ['tc_registerfont_mem', '', '', 0, 'registered as font 4 (GOTHIC_FONT is 4)\ntextheight at 4: 38\ndamaged copy: -13'],
  ['wb_imagefiles', '', '', 0, 'bmp: 0\npng: 0\nppm: 0\nbmp at 560,300: 0\ninside the box: 0'],
]

compat_env = []
if get_option('b_sanitize') != 'none'
  compat_env += ['BAREBGI_SANITIZE_CFLAGS=-fsanitize=' + get_option('b_sanitize')]
endif
# A cross build (.ci/cross/aarch64.txt): the corpus is built by its compilers
# and run through meson's exe_wrapper (run-compat.sh).
if meson.is_cross_build()
  compat_env += ['BAREBGI_CC=' + ' '.join(cc.cmd_array())]
  if add_languages('cpp', required : false, native : false)
    compat_env += ['BAREBGI_CXX=' + ' '.join(meson.get_compiler('cpp').cmd_array())]
  endif
endif
foreach c : compat_cases
  prog = c.length() > 5 and c[5] != '' ? c[5] : c[0]
  src = corpus / prog + (fs.exists(corpus / prog + '.c') ? '.c' : '.cpp')
  test('compat-' + c[0], run_compat,
    args : [bgicc_tree, ppmcheck, compat_golden, compat_work, c[0], src,
            c[1], c[2], c[3].to_string(), c[4]] + (c.length() > 6 ? c[6] : []),
    env : compat_env,
    depends : [libbarebgi, ppmcheck] + chr_targets,
    suite : 'compat', timeout : 180)
endforeach

# The calls one by one (internal state: the static library).
compat_unit = executable('test-compat', 'test_compat.c',
  include_directories : [internal_inc, public_inc, config_inc],
  link_with : libbarebgi_static, dependencies : lib_deps)
test('compat-calls', compat_unit, env : {'BGI_BACKEND' : 'memory'}, suite : 'compat')

# bgicc itself, from the build tree and installed. Suite native-only: bgicc -r
# starts the program it built itself, which qemu-aarch64 user emulation cannot
# do without binfmt_misc (the cross build's run in .ci/run leaves it out; the
# corpus above is built with bgicc there too).
test('compat-bgicc', find_program('bgicc-test.sh'),
  args : [bgicc_tree, find_program('meson').full_path(), meson.project_build_root(),
          meson.current_build_dir() / 'bgicc-work'],
  env : compat_env,
  depends : [libbarebgi_shared, libbarebgi_static],
  suite : ['compat', 'native-only'], timeout : 300)
