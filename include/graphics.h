/*
 * graphics.h - Borland BGI graphics for the bare Linux console (barebgi).
 *
 * A thin compatibility layer: every call here acts on the one current context
 * of the native API declared in <barebgi.h>. Behaviour follows Turbo C 2.0 /
 * Borland C++ 3.1 unless a comment says otherwise. Coordinates are relative to
 * the current viewport; angles are degrees counter-clockwise from 3 o'clock;
 * colours are indices 0..getmaxcolor() or WinBGIm's COLOR(r,g,b).
 *
 * Errors never end the program: a failing call sets the code that
 * graphresult() returns (and resets). Any drawing call made before
 * initgraph() does nothing and sets grNoInitGraph.
 *
 * The header compiles as C89, C99, C11 and C++.
 */
#ifndef BAREBGI_GRAPHICS_H
#define BAREBGI_GRAPHICS_H

#include "turboc.h" /* far/near/huge, itoa & co, void main (see there) */

#ifdef __cplusplus
extern "C" {
#endif

/* ---- drivers and modes (graphics_drivers, graphics_modes) ---- */
enum graphics_drivers {
    DETECT = 0, CGA, MCGA, EGA, EGA64, EGAMONO, IBM8514, HERCMONO,
    ATT400, VGA, PC3270, CURRENT_DRIVER = -1
};

enum graphics_modes {
    CGAC0 = 0, CGAC1 = 1, CGAC2 = 2, CGAC3 = 3, CGAHI = 4,
    MCGAC0 = 0, MCGAC1 = 1, MCGAC2 = 2, MCGAC3 = 3, MCGAMED = 4, MCGAHI = 5,
    EGALO = 0, EGAHI = 1,
    EGA64LO = 0, EGA64HI = 1,
    EGAMONOHI = 3,
    HERCMONOHI = 0,
    ATT400C0 = 0, ATT400C1 = 1, ATT400C2 = 2, ATT400C3 = 3, ATT400MED = 4, ATT400HI = 5,
    VGALO = 0, VGAMED = 1, VGAHI = 2,
    PC3270HI = 0,
    IBM8514LO = 0, IBM8514HI = 1
};

/* ---- graphresult() codes (graphics_errors) ---- */
enum graphics_errors {
    grOk = 0,
    grNoInitGraph = -1,
    grNotDetected = -2,
    grFileNotFound = -3,
    grInvalidDriver = -4,
    grNoLoadMem = -5,
    grNoScanMem = -6,
    grNoFloodMem = -7,
    grFontNotFound = -8,
    grNoFontMem = -9,
    grInvalidMode = -10,
    grError = -11,
    grIOerror = -12,
    grInvalidFont = -13,
    grInvalidFontNum = -14,
    grInvalidDeviceNum = -15,
    grInvalidVersion = -18
};

/* ---- colours ---- */
#ifndef __COLORS
#define __COLORS
enum COLORS {
    BLACK, BLUE, GREEN, CYAN, RED, MAGENTA, BROWN, LIGHTGRAY,
    DARKGRAY, LIGHTBLUE, LIGHTGREEN, LIGHTCYAN, LIGHTRED, LIGHTMAGENTA, YELLOW, WHITE
};
#endif

/* EGA/VGA palette register values of the default palette (for setpalette). */
enum EGA_colors {
    EGA_BLACK = 0, EGA_BLUE = 1, EGA_GREEN = 2, EGA_CYAN = 3, EGA_RED = 4,
    EGA_MAGENTA = 5, EGA_LIGHTGRAY = 7, EGA_BROWN = 20, EGA_DARKGRAY = 56,
    EGA_LIGHTBLUE = 57, EGA_LIGHTGREEN = 58, EGA_LIGHTCYAN = 59, EGA_LIGHTRED = 60,
    EGA_LIGHTMAGENTA = 61, EGA_YELLOW = 62, EGA_WHITE = 63
};

#define MAXCOLORS 15

/*
 * True colour, as WinBGIm: COLOR(r,g,b) is a colour value usable wherever a
 * colour index is. Such pixels are not affected by the palette.
 */
#define BAREBGI_RGB_FLAG 0x04000000
#define COLOR(r, g, b) \
    (BAREBGI_RGB_FLAG | (((r) & 0xff) << 16) | (((g) & 0xff) << 8) | ((b) & 0xff))
#define IS_BGI_COLOR(v) (((v) >= 0) && ((v) < 16))
/* True colour: the top byte is exactly the flag (a negative int is an index,
 * masked to the mode's colours as Borland does: -1 is getmaxcolor()). */
#define IS_RGB_COLOR(v) ((((unsigned)(v)) >> 24) == (BAREBGI_RGB_FLAG >> 24))
#ifndef RGB
#define RGB(r, g, b) COLOR(r, g, b) /* WinBGIm's RGB is also a colour value */
#endif
#define RED_VALUE(v) (((v) >> 16) & 0xff)
#define GREEN_VALUE(v) (((v) >> 8) & 0xff)
#define BLUE_VALUE(v) ((v) & 0xff)

/* ---- lines ---- */
enum line_styles { SOLID_LINE = 0, DOTTED_LINE = 1, CENTER_LINE = 2, DASHED_LINE = 3, USERBIT_LINE = 4 };
enum line_widths { NORM_WIDTH = 1, THICK_WIDTH = 3 };
/* Write modes: COPY_PUT and XOR_PUT for setwritemode; all five for putimage. */
enum putimage_ops { COPY_PUT, XOR_PUT, OR_PUT, AND_PUT, NOT_PUT };

/* ---- fills ---- */
enum fill_patterns {
    EMPTY_FILL, SOLID_FILL, LINE_FILL, LTSLASH_FILL, SLASH_FILL, BKSLASH_FILL,
    LTBKSLASH_FILL, HATCH_FILL, XHATCH_FILL, INTERLEAVE_FILL, WIDE_DOT_FILL,
    CLOSE_DOT_FILL, USER_FILL
};

/* ---- text ---- */
enum font_names {
    DEFAULT_FONT = 0, TRIPLEX_FONT = 1, SMALL_FONT = 2, SANS_SERIF_FONT = 3, GOTHIC_FONT = 4,
    SCRIPT_FONT = 5, SIMPLEX_FONT = 6, TRIPLEX_SCR_FONT = 7, COMPLEX_FONT = 8,
    EUROPEAN_FONT = 9, BOLD_FONT = 10
};
#define HORIZ_DIR 0
#define VERT_DIR 1
#define USER_CHAR_SIZE 0
enum text_just { LEFT_TEXT = 0, CENTER_TEXT = 1, RIGHT_TEXT = 2,
                 BOTTOM_TEXT = 0, VCENTER_TEXT = 1, TOP_TEXT = 2 };

/* ---- settings structures (as Borland declares them) ---- */
struct palettetype {
    unsigned char size;
    signed char colors[MAXCOLORS + 1];
};
struct linesettingstype {
    int linestyle;
    unsigned upattern;
    int thickness;
};
struct textsettingstype {
    int font;
    int direction;
    int charsize;
    int horiz;
    int vert;
};
struct fillsettingstype {
    int pattern;
    int color;
};
struct pointtype {
    int x, y;
};
struct viewporttype {
    int left, top, right, bottom;
    int clip;
};
struct arccoordstype {
    int x, y;
    int xstart, ystart, xend, yend;
};

/* ==== initialisation and errors ==== */

/*
 * initgraph - enter graphics mode.
 * @graphdriver: DETECT (gives VGA), VGA or EGA/EGA64/EGAMONO/CGA/MCGA/HERCMONO/
 *   ATT400/IBM8514/PC3270 (each emulated at its own resolution); on return the
 *   driver actually used, or the (negative) error code on failure.
 * @graphmode: the mode for that driver (ignored with DETECT, which picks the
 *   highest: VGAHI, 640x480, 16 colours); on return the mode used.
 * @pathtodriver: ignored (DOS path of the .BGI files); NULL and "" are fine.
 * Errors (graphresult and *graphdriver): grInvalidDriver, grInvalidMode,
 *   grNotDetected (no backend could be opened), grNoLoadMem. A malformed
 *   BGI_SIZE gives grInvalidMode, a malformed BGI_INPUT or BGI_SNAPSHOT
 *   grIOerror (initwindow too); the reason is said on stderr and the
 *   program's exit status becomes 2 whatever main returns.
 * The display is chosen by BGI_BACKEND (auto, drm, fbdev, memory).
 */
void initgraph(int *graphdriver, int *graphmode, const char *pathtodriver);
/* closegraph - leave graphics mode, restore the console, free all pages. */
void closegraph(void);
/* graphresult - the code of the last failed call (grOk if none), then resets it to grOk.
 * grNoLoadMem also when a drawing in a COLOR() found no memory for the page's
 * 32-bit cells (it drew nothing; fillpoly and floodfill give grNoScanMem and
 * grNoFloodMem then, as for their own memory). */
int graphresult(void);
/* grapherrormsg - Borland's message for an error code (static string, never NULL). */
char *grapherrormsg(int errorcode);
/* detectgraph - what DETECT would give: VGA, VGAHI; grNotDetected if no display at all. */
void detectgraph(int *graphdriver, int *graphmode);
/* graphdefaults - reset viewport, CP, colours, palette, styles, text and write mode. */
void graphdefaults(void);
/* setgraphmode - switch to another mode of the current driver: clears the screen, resets state. */
void setgraphmode(int mode);
int getgraphmode(void);
/* restorecrtmode - back to text mode; setgraphmode() returns to graphics. */
void restorecrtmode(void);
int getmaxmode(void);
char *getmodename(int mode_number);
char *getdrivername(void);
void getmoderange(int graphdriver, int *lomode, int *himode);
/* Driver and font registration. Drivers and the four fonts are built in;
 * the objects Turbo C's BGIOBJ linked in are these functions (they do
 * nothing) and, for BGIOBJ /F, the *_far arrays: registerbgidriver
 * returns the driver's number (EGAVGA_driver VGA, CGA_driver CGA,
 * Herc_driver HERCMONO, ATT_driver ATT400, PC3270_driver PC3270,
 * IBM8514_driver IBM8514; the screen is VGA's whatever was registered) and
 * registerbgifont the font's (TRIPLEX_FONT, SMALL_FONT, SANS_SERIF_FONT,
 * GOTHIC_FONT), as Borland's. Any other pointer is read as Borland's are:
 * registerbgidriver takes a .BGI file's bytes ("pk\b\bBGI") as VGA,
 * registerbgifont parses a .CHR file's bytes (the length is its header's;
 * they must stay valid while the call runs) and from then on uses it for
 * the font its header names (TRIP ... BOLD: fonts 1..10), before any file.
 * NULL, anything else or a malformed font gives grInvalidDriver /
 * grInvalidFont (grInvalidFontNum: a font name that is none of the ten). */
int installuserdriver(const char *name, int (*detect)(void));
int registerbgidriver(void (*driver)(void));
int registerbgifont(void (*font)(void));
int registerfarbgidriver(void *driver);
int registerfarbgifont(void *font);
void EGAVGA_driver(void);
void CGA_driver(void);
void Herc_driver(void);
void ATT_driver(void);
void PC3270_driver(void);
void IBM8514_driver(void);
void triplex_font(void);
void small_font(void);
void sansserif_font(void);
void gothic_font(void);
extern int EGAVGA_driver_far[];
extern int CGA_driver_far[];
extern int Herc_driver_far[];
extern int ATT_driver_far[];
extern int PC3270_driver_far[];
extern int IBM8514_driver_far[];
extern int triplex_font_far[];
extern int small_font_far[];
extern int sansserif_font_far[];
extern int gothic_font_far[];
/* setgraphbufsize - returns the previous size (4096 at first); fills need no fixed buffer here. */
unsigned setgraphbufsize(unsigned bufsize);
void *_graphgetmem(unsigned size);
void _graphfreemem(void *ptr, unsigned size);

/*
 * initwindow - WinBGIm: graphics of width x height pixels, 16 colours (plus
 * COLOR()). title, left, top, dbflag and closeflag are accepted and ignored
 * (one full-screen "window"); as in WinBGIm they may be left out:
 * initwindow(640, 480) is the usual call, in C (a macro counts the
 * arguments; C99 or GNU C, strict C89 must give all 7) and in C++ (default
 * arguments). Returns the window number (0), or -1 with graphresult set.
 */
#ifdef __cplusplus
int initwindow(int width, int height, const char *title = "Windows BGI", int left = 0,
               int top = 0, int dbflag = 0, int closeflag = 1);
#else
int initwindow(int width, int height, const char *title, int left, int top, int dbflag,
               int closeflag);
#if (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L) || \
    (defined(__GNUC__) && !defined(__STRICT_ANSI__))
#define BAREBGI_IW_PICK(a1, a2, a3, a4, a5, a6, a7, name, ...) name
#define initwindow(...) \
    BAREBGI_IW_PICK(__VA_ARGS__, BAREBGI_IW7, BAREBGI_IW6, BAREBGI_IW5, BAREBGI_IW4, \
                    BAREBGI_IW3, BAREBGI_IW2, BAREBGI_IW1, BAREBGI_IW0)(__VA_ARGS__)
/* one argument is not WinBGIm's either: the height is missing */
#define BAREBGI_IW1(w) (initwindow)(w, -1, "Windows BGI", 0, 0, 0, 1)
#define BAREBGI_IW2(w, h) (initwindow)(w, h, "Windows BGI", 0, 0, 0, 1)
#define BAREBGI_IW3(w, h, t) (initwindow)(w, h, t, 0, 0, 0, 1)
#define BAREBGI_IW4(w, h, t, l) (initwindow)(w, h, t, l, 0, 0, 1)
#define BAREBGI_IW5(w, h, t, l, u) (initwindow)(w, h, t, l, u, 0, 1)
#define BAREBGI_IW6(w, h, t, l, u, d) (initwindow)(w, h, t, l, u, d, 1)
#define BAREBGI_IW7(w, h, t, l, u, d, c) (initwindow)(w, h, t, l, u, d, c)
#endif
#endif
/* closewindow - closes the window (closegraph); another id than 0: nothing, grError. */
void closewindow(int id);
int getwindowwidth(void);
int getwindowheight(void);
/* getmaxwidth, getmaxheight - the largest window: the display's size
 * (BGI_SIZE or 640x480 on the memory backend). Opens nothing. */
int getmaxwidth(void);
int getmaxheight(void);
/* getcurrentwindow - 0 while the window is open, -1 otherwise. */
int getcurrentwindow(void);
/* setcurrentwindow - only window 0 exists: another id sets grError. */
void setcurrentwindow(int window);

/* ==== screen geometry ==== */
int getmaxx(void);
int getmaxy(void);
int getmaxcolor(void);
/* getaspectratio - Borland's x and y aspect factors (10000 = square pixels for VGAHI). */
void getaspectratio(int *xasp, int *yasp);
/* setaspectratio - changes how circle and arc correct for aspect; 0 or negative: grError. */
void setaspectratio(int xasp, int yasp);

/* ==== pixels, lines, current position ==== */
void putpixel(int x, int y, int color);
/* getpixel - the colour stored at (x,y) of the active page; 0 outside the screen. */
unsigned getpixel(int x, int y);
/* line - from (x1,y1) to (x2,y2), both ends drawn, in colour, style, width and write mode. */
void line(int x1, int y1, int x2, int y2);
/* lineto / linerel - line from the CP, then the CP moves to the end point. */
void lineto(int x, int y);
void linerel(int dx, int dy);
void moveto(int x, int y);
void moverel(int dx, int dy);
int getx(void);
int gety(void);
void rectangle(int left, int top, int right, int bottom);
/* drawpoly - numpoints points as 2*numpoints ints (x,y,...); closed when last == first. */
void drawpoly(int numpoints, const int *polypoints);
/*
 * setlinestyle - SOLID_LINE, DOTTED_LINE (0xCCCC), CENTER_LINE (0xFC78),
 * DASHED_LINE (0xF8F8) or USERBIT_LINE (upattern, MSB first); thickness
 * NORM_WIDTH or THICK_WIDTH. Anything else: grError, nothing changes.
 */
void setlinestyle(int linestyle, unsigned upattern, int thickness);
void getlinesettings(struct linesettingstype *lineinfo);
/* setwritemode - COPY_PUT or XOR_PUT for line, lineto, linerel, rectangle, drawpoly. */
void setwritemode(int mode);

/* ==== curves (solid, in the line thickness; ignore the line style) ==== */
void circle(int x, int y, int radius);
void arc(int x, int y, int stangle, int endangle, int radius);
void ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius);
/* getarccoords - centre and end points of the last arc, ellipse, pieslice or sector. */
void getarccoords(struct arccoordstype *arccoords);

/* ==== fills (in the fill style; outlines in the drawing colour) ==== */
/* bar - filled rectangle, no outline. */
void bar(int left, int top, int right, int bottom);
/* bar3d - bar with outline and a depth; top nonzero draws the top face. */
void bar3d(int left, int top, int right, int bottom, int depth, int topflag);
/* fillpoly - polygon filled by the even-odd rule at pixel centres, then outlined. */
void fillpoly(int numpoints, const int *polypoints);
void fillellipse(int x, int y, int xradius, int yradius);
void pieslice(int x, int y, int stangle, int endangle, int radius);
void sector(int x, int y, int stangle, int endangle, int xradius, int yradius);
/*
 * floodfill - fills the 4-connected region around (x,y) up to pixels of
 * colour border, with the fill pattern. Seeded on the border: nothing. Out of
 * memory: grNoFloodMem.
 */
void floodfill(int x, int y, int border);
/* setfillstyle - pattern EMPTY_FILL..CLOSE_DOT_FILL; USER_FILL or other values: grError. */
void setfillstyle(int pattern, int color);
/* setfillpattern - 8 rows of 8 bits, MSB leftmost; sets USER_FILL. */
void setfillpattern(const char *upattern, int color);
void getfillpattern(char *pattern);
void getfillsettings(struct fillsettingstype *fillinfo);

/* ==== text ==== */
void outtext(const char *textstring);
void outtextxy(int x, int y, const char *textstring);
/*
 * settextstyle - font DEFAULT_FONT (8x8 bitmap, code page 437) or one of the
 * stroked fonts TRIPLEX_FONT..BOLD_FONT (Hershey fonts, loaded at run time);
 * direction HORIZ_DIR or VERT_DIR; charsize 1..10, or 0 for setusercharsize.
 * A missing font file: grFontNotFound and DEFAULT_FONT is used.
 */
void settextstyle(int font, int direction, int charsize);
void settextjustify(int horiz, int vert);
void setusercharsize(int multx, int divx, int multy, int divy);
void gettextsettings(struct textsettingstype *texttypeinfo);
int textheight(const char *textstring);
int textwidth(const char *textstring);
/* installuserfont - a Borland .CHR or Hershey .jhf file; returns the new font number or an error code. */
int installuserfont(const char *name);

/* ==== viewport and pages ==== */
/* setviewport - invalid rectangle: grError, nothing changes. The CP moves to (0,0). */
void setviewport(int left, int top, int right, int bottom, int clip);
void getviewsettings(struct viewporttype *viewport);
void clearviewport(void);
void cleardevice(void);
/* Pages 0..3 (VGAHI has 1 on real VGA; barebgi gives every mode 4). Out of range: grError. */
void setactivepage(int page);
void setvisualpage(int page);
int getactivepage(void);
int getvisualpage(void);
/* swapbuffers - WinBGIm: exchange active and visual page. */
void swapbuffers(void);

/* ==== colour and palette ==== */
void setcolor(int color);
int getcolor(void);
/* setbkcolor - palette entry 0 takes the value of entry color: already drawn pixels change. */
void setbkcolor(int color);
int getbkcolor(void);
/* setpalette - entry colornum (0..15) takes VGA palette value color (0..63). */
void setpalette(int colornum, int color);
void setallpalette(const struct palettetype *palette);
/* setrgbpalette - VGA DAC register colornum (0..255) takes 6-bit (0..63) red, green, blue. */
void setrgbpalette(int colornum, int red, int green, int blue);
void getpalette(struct palettetype *palette);
struct palettetype *getdefaultpalette(void);
int getpalettesize(void);

/* ==== images ==== */
/* imagesize - bytes getimage needs for the rectangle; 0xFFFF (Borland) never: any size works. */
unsigned imagesize(int left, int top, int right, int bottom);
/* getimage - the rectangle into bitmap; as in Borland's, its first two 16-bit
 * words are the width - 1 and the height - 1 (the rest is barebgi's own). */
void getimage(int left, int top, int right, int bottom, void *bitmap);
/* putimage - op COPY_PUT, XOR_PUT, OR_PUT, AND_PUT, NOT_PUT on colour values; clipped. */
void putimage(int left, int top, const void *bitmap, int op);

/* ==== WinBGIm image files: PNG, PPM/PGM and BMP (details at bgi_readimagefile in barebgi.h) ====
 * readimagefile - the image scaled to the rectangle (right/bottom INT_MAX:
 * its own size); a missing or bad file sets graphresult and draws nothing.
 * writeimagefile - the rectangle of the active (or visual) page to .png,
 * .ppm, else BMP. hwnd is accepted and ignored (one window). */
#ifdef __cplusplus
void readimagefile(const char *filename = 0, int left = 0, int top = 0, int right = 0x7fffffff,
                   int bottom = 0x7fffffff);
void writeimagefile(const char *filename = 0, int left = 0, int top = 0, int right = 0x7fffffff,
                    int bottom = 0x7fffffff, int active = 1, void *hwnd = 0);
#else
void readimagefile(const char *filename, int left, int top, int right, int bottom);
void writeimagefile(const char *filename, int left, int top, int right, int bottom, int active, void *hwnd);
#endif

/* converttorgb - WinBGIm: the COLOR(r,g,b) a colour value shows: a palette
 * index through the current palette, a COLOR() as it is. */
int converttorgb(int color);

/* ==== WinBGIm keys: getch() gives 0 and then one of these ====
 * Enumerators, so that a program's own later #define KEY_UP still works.
 * Not with <linux/input.h> included first (its KEY_* are evdev's codes);
 * define BAREBGI_NO_WINBGIM_KEYS to leave them out (a program with an
 * enum of its own of these names, e.g. bgilab). */
#if !defined(_INPUT_EVENT_CODES_H) && !defined(BAREBGI_NO_WINBGIM_KEYS)
enum winbgim_keys {
    KEY_HOME = 71, KEY_UP = 72, KEY_PGUP = 73, KEY_LEFT = 75, KEY_CENTER = 76, KEY_RIGHT = 77,
    KEY_END = 79, KEY_DOWN = 80, KEY_PGDN = 81, KEY_INSERT = 82, KEY_DELETE = 83, KEY_F1 = 59,
    KEY_F2 = 60, KEY_F3 = 61, KEY_F4 = 62, KEY_F5 = 63, KEY_F6 = 64, KEY_F7 = 65, KEY_F8 = 66,
    KEY_F9 = 67, KEY_F10 = 68, KEY_F11 = 133, KEY_F12 = 134
};
#endif

/* ==== WinBGIm mouse (evdev pointers; without one nothing is ever clicked) ==== */
#define WM_MOUSEMOVE 0x0200
#define WM_LBUTTONDOWN 0x0201
#define WM_LBUTTONUP 0x0202
#define WM_LBUTTONDBLCLK 0x0203
#define WM_RBUTTONDOWN 0x0204
#define WM_RBUTTONUP 0x0205
#define WM_RBUTTONDBLCLK 0x0206
#define WM_MBUTTONDOWN 0x0207
#define WM_MBUTTONUP 0x0208
#define WM_MBUTTONDBLCLK 0x0209
int mousex(void);
int mousey(void);
int ismouseclick(int kind);
/* getmouseclick - position of the oldest click of that kind, and clears it; -1,-1 if none. */
void getmouseclick(int kind, int *x, int *y);
void clearmouseclick(int kind);
void registermousehandler(int kind, void (*handler)(int x, int y));

/* Keyboard and timing, as WinBGIm's graphics.h also declares them (see conio.h, dos.h). */
int getch(void);
int kbhit(void);
void delay(unsigned milliseconds);
int bgi_random(int num);
void bgi_randomize(void);

#ifdef __cplusplus
}
/* WinBGIm's C++ form: the position by reference. */
inline void getmouseclick(int kind, int &x, int &y) { getmouseclick(kind, &x, &y); }
#endif

/*
 * Turbo C's <stdlib.h> had random(num) (0..num-1) and randomize(); glibc's
 * random() takes no argument, so a lab program calling random(100) would not
 * compile. As in dos.h they are macros for bgi_random()/bgi_randomize(),
 * defined after <stdlib.h> so that its declarations stay glibc's, whichever
 * header the program includes first. Define BAREBGI_NO_TURBOC_RANDOM before
 * including graphics.h to keep POSIX's random().
 */
#ifndef BAREBGI_NO_TURBOC_RANDOM
#include <stdlib.h>
#define random(num) bgi_random(num)
#define randomize() bgi_randomize()
#endif

#endif /* BAREBGI_GRAPHICS_H */
