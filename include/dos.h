/*
 * dos.h - the Turbo C time, sound and random calls lab programs use (barebgi).
 *
 * On the memory backend, delay() and sleep() advance a virtual clock instead
 * of sleeping (BGI_REALTIME=1 sleeps for real); on a display they sleep and
 * present the screen first. sound()/nosound() drive the PC speaker of the
 * console (KIOCSOUND) when the program runs on one, and are silent
 * elsewhere (the frequency is still recorded).
 *
 * Borland's sleep(), random() and getdate() clash with POSIX/glibc names of
 * other meanings, so here they are macros for bgi_sleep(), bgi_random()
 * and bgi_getdate(); the glibc declarations are included first so nothing
 * is redeclared.
 */
#ifndef BAREBGI_DOS_H
#define BAREBGI_DOS_H

#include <stdlib.h>
#ifndef _WIN32
#include <unistd.h>
#endif
#include <time.h>
#include "turboc.h"

#ifdef __cplusplus
extern "C" {
#endif

/* delay - waits the given milliseconds (virtual on the memory backend). */
void delay(unsigned milliseconds);
/* bgi_sleep - Borland's sleep(seconds). */
void bgi_sleep(unsigned seconds);
void sound(unsigned frequency);
void nosound(void);

/* gettime, getdate - the local time and date. On the memory backend (and
 * in tests) a fixed clock instead: 1990-01-01 10:00:00.00 plus the virtual
 * time since initgraph, so clock programs draw the same every run. */
struct time {
    unsigned char ti_min;  /* minutes */
    unsigned char ti_hour; /* hours */
    unsigned char ti_hund; /* hundredths of seconds */
    unsigned char ti_sec;  /* seconds */
};
struct date {
    int da_year;  /* e.g. 1990 */
    char da_day;  /* 1..31 */
    char da_mon;  /* 1..12 */
};
void gettime(struct time *timep);
/* bgi_getdate - Borland's getdate (a macro below: glibc's <time.h> has a
 * getdate of its own, parsing a string). */
void bgi_getdate(struct date *datep);

/*
 * int86, int86x - software interrupts as lab programs call them by hand.
 * Served: INT 33h mouse functions 0 (reset: AX=0xFFFF and BX=buttons when
 * a pointer is open, else AX=0), 1 (show cursor), 2 (hide), 3 (BX buttons
 * bit 0 left, 1 right, 2 middle; CX,DX position), 4 (set position CX,DX),
 * 7 and 8 (horizontal CX..DX and vertical limits); INT 10h AH=0 mode set
 * (AL 2, 3, 7: text, restorecrtmode; AL 0x0E, 0x10, 0x12: VGA LO, MED,
 * HI graphics, setgraphmode or initgraph) and AH=0x0F (current mode).
 * Anything else does nothing, returns with the carry flag (x.cflag) set
 * and says "BUG: int86(...) not served" at debug level. Returns out's AX.
 * The registers are 16 bits, as on the 8086 (h.al is the low byte of x.ax).
 */
struct WORDREGS {
    unsigned short ax, bx, cx, dx, si, di, cflag, flags;
};
struct BYTEREGS {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    unsigned char ah, al, bh, bl, ch, cl, dh, dl;
#else
    unsigned char al, ah, bl, bh, cl, ch, dl, dh;
#endif
};
union REGS {
    struct WORDREGS x;
    struct BYTEREGS h;
};
struct SREGS {
    unsigned short es, cs, ss, ds;
};
int int86(int intno, union REGS *inregs, union REGS *outregs);
int int86x(int intno, union REGS *inregs, union REGS *outregs, struct SREGS *segregs);
/* bgi_random - Borland's random(num): 0..num-1 (0 when num <= 0). */
int bgi_random(int num);
/* bgi_randomize - Borland's randomize(): seeds from the time (fixed seed on the memory backend). */
void bgi_randomize(void);

#ifdef __cplusplus
}
#endif

#define sleep(seconds) bgi_sleep(seconds)
#define getdate(datep) bgi_getdate(datep)
#define random(num) bgi_random(num)
#define randomize() bgi_randomize()

#endif
