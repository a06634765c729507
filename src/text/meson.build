# The text room: DEFAULT_FONT (8x8 CP437 bitmap, generated at build time from
# Debian console fonts), Hershey stroked fonts, and the BGI text calls.

# fontgen runs on the build machine: it reads the gzipped PSF named by option
# consolefont and writes the CP437 glyph table (font8x8.c). Fonts of the same
# VGA design from console-setup fill the primary's gaps (fontgen checks the
# design): Uni2-VGA8 has the most CP437 characters but draws the double-line
# box characters with single lines; FullGreek-VGA8 has them.
text_fs = import('fs')
text_zlib_native_dep = dependency('zlib', native : true)
text_psf_src = files('psf.c')
text_fontgen = executable('fontgen', 'fontgen.c', text_psf_src,
  dependencies : text_zlib_native_dep,
  native : true,
  install : false)
text_consolefont = get_option('consolefont')
text_consolefont_supplements = []
foreach name : ['Uni2-VGA8.psf.gz', 'FullGreek-VGA8.psf.gz', 'FullCyrSlav-VGA8.psf.gz']
  path = text_fs.parent(text_consolefont) / name
  if path != text_consolefont and text_fs.exists(path)
    text_consolefont_supplements += path
  endif
endforeach
# The VGA ROM design itself, by position (fontgen --rom): console-data's
# cp865-8x8; without it about a dozen characters (Greek and maths) would be
# the VGA8 fonts' wrong glyphs.
text_romfont = get_option('romfont')
text_rom_args = []
if text_romfont != ''
  if not text_fs.exists(text_romfont)
    error('romfont ' + text_romfont + ' not found: install console-data, or set -Dromfont= to build DEFAULT_FONT from the console-setup fonts alone')
  endif
  text_rom_args = ['--rom', text_romfont]
endif
text_font8x8_c = custom_target('font8x8',
  input : [text_consolefont] + text_consolefont_supplements,
  output : 'font8x8.c',
  depend_files : text_romfont != '' ? [text_romfont] : [],
  command : [text_fontgen] + text_rom_args + ['@OUTPUT@', '@INPUT@'])

lib_sources += files('../bgi/text_calls.c', 'bitmap.c', 'chr.c', 'fonts.c', 'jhf.c', 'stroke.c')
lib_sources += [text_font8x8_c]
