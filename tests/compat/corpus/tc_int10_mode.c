/* Video mode by hand: INT 10h AX=0x0012 for 640x480 graphics, then back to text (AX=0x0003). */
#include <dos.h>
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void setmode(int m)
{
    union REGS r;
    r.h.ah = 0;
    r.h.al = m;
    int86(0x10, &r, &r);
}

int getmode(void)
{
    union REGS r;
    r.h.ah = 0x0F;
    int86(0x10, &r, &r);
    return r.h.al;
}

void main()
{
    union REGS r;
    setmode(0x12);
    printf("mode %02X\n", getmode());
    setcolor(LIGHTGREEN);
    rectangle(50, 50, 590, 430);
    circle(320, 240, 150);
    getch();
    /* a DOS call: not served, carry set */
    r.h.ah = 0x4C;
    int86(0x21, &r, &r);
    printf("int 21h carry %d\n", r.x.cflag);
    setmode(0x03);
    printf("mode %02X\n", getmode());
}
