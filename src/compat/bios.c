/*
 * bios.c - bios.h: bioskey on the context's key queue. The BIOS gave a key
 * as one word, scan code high and ASCII low; getch gives the ASCII only
 * (or 0 and the scan code for an extended key), so the scan code of an
 * ASCII key comes from the US layout's table below (facts of the PC/AT
 * keyboard, scan code set 1).
 */
#include "bios.h"
#include "../bgi/internal.h"

/* Scan code of each ASCII character on a US keyboard (0: none). */
static int scan_of_ascii(int c)
{
    static const struct { const char *plain, *shift; int first; } rows[] = {
        { "1234567890-=", "!@#$%^&*()_+", 0x02 },
        { "qwertyuiop[]", "QWERTYUIOP{}", 0x10 },
        { "asdfghjkl;'`", "ASDFGHJKL:\"~", 0x1E },
        { "\\zxcvbnm,./", "|ZXCVBNM<>?", 0x2B },
    };
    switch (c) {
    case 27: return 0x01;
    case 8: return 0x0E;
    case 9: return 0x0F;
    case 13: case 10: return 0x1C; /* Enter, Ctrl+Enter */
    case ' ': return 0x39;
    }
    if (c >= 1 && c <= 26) /* Ctrl+letter: the letter's key */
        c += 'a' - 1;
    for (unsigned r = 0; r < sizeof rows / sizeof rows[0]; r++)
        for (int i = 0; rows[r].plain[i]; i++)
            if (rows[r].plain[i] == c || rows[r].shift[i] == c)
                return rows[r].first + i;
    return 0;
}

/* The BIOS word of one key as getch gives it (1 or 2 bytes). */
static int word_of(const int *b, int n)
{
    if (b[0] == 0)
        return n > 1 ? (b[1] & 0xff) << 8 : 0;
    return scan_of_ascii(b[0]) << 8 | (b[0] & 0xff);
}

static int read_key(struct bgi *g, int b[2])
{
    b[0] = bgi_getch(g);
    if (b[0] != 0)
        return 1;
    b[1] = bgi_getch(g);
    return 2;
}

BGI_EXPORT int bioskey(int cmd)
{
    struct bgi *g = bgi_current();
    int b[2];
    int n;
    switch (cmd) {
    case 0:
    case 0x10: /* the AT's extended-keyboard read: the same here */
        n = read_key(g, b);
        return word_of(b, n);
    case 1:
    case 0x11:
        /* The key stays waiting: read it and push it back for whoever
         * reads next (bioskey(0) or getch). */
        n = bgi_getch_pushed(g, b);
        if (n == 0) {
            if (!bgi_kbhit(g))
                return 0;
            n = read_key(g, b);
            bgi_getch_push(g, b, n);
        }
        return word_of(b, n);
    case 2:
    case 0x12:
        return 0;
    default:
        bgi_log_bug("bioskey(%d): only 0, 1 and 2 (and 0x10..0x12) exist", cmd);
        return 0;
    }
}
