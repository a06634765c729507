/*
 * strings.c - Turbo C's <stdlib.h>/<string.h> extras (turboc.h): itoa and
 * friends, case conversion and comparison. None is a glibc name.
 */
#include <ctype.h>
#include <string.h>

#include "turboc.h"
#include "../bgi/internal.h"

/* Digits of v in radix (2..36), most significant first, after prefix. */
static char *put_unsigned(unsigned long v, char *out, int radix, bool negative)
{
    char tmp[sizeof(unsigned long) * 8 + 1];
    int n = 0;
    do {
        int d = (int)(v % (unsigned)radix);
        tmp[n++] = (char)(d < 10 ? '0' + d : 'a' + d - 10);
        v /= (unsigned)radix;
    } while (v);
    char *p = out;
    if (negative)
        *p++ = '-';
    while (n)
        *p++ = tmp[--n];
    *p = 0;
    return out;
}

static bool radix_ok(char *s, int radix)
{
    if (radix >= 2 && radix <= 36)
        return true;
    bgi_log_bug("itoa/ltoa/ultoa: radix %d is not 2..36", radix);
    if (s)
        *s = 0;
    return false;
}

BGI_EXPORT char *ltoa(long value, char *s, int radix)
{
    if (!s || !radix_ok(s, radix))
        return s;
    /* Borland: a minus sign only in decimal; other radixes show the bits. */
    if (radix == 10 && value < 0)
        return put_unsigned(0ul - (unsigned long)value, s, 10, true);
    return put_unsigned((unsigned long)value, s, radix, false);
}

BGI_EXPORT char *itoa(int value, char *s, int radix)
{
    if (!s || !radix_ok(s, radix))
        return s;
    if (radix == 10)
        return ltoa(value, s, 10);
    return put_unsigned((unsigned)value, s, radix, false);
}

BGI_EXPORT char *ultoa(unsigned long value, char *s, int radix)
{
    if (!s || !radix_ok(s, radix))
        return s;
    return put_unsigned(value, s, radix, false);
}

BGI_EXPORT char *strupr(char *s)
{
    for (char *p = s; p && *p; p++)
        *p = (char)toupper((unsigned char)*p);
    return s;
}

BGI_EXPORT char *strlwr(char *s)
{
    for (char *p = s; p && *p; p++)
        *p = (char)tolower((unsigned char)*p);
    return s;
}

BGI_EXPORT char *strrev(char *s)
{
    if (!s)
        return s;
    for (size_t i = 0, j = strlen(s); i + 1 < j; i++, j--) {
        char c = s[i];
        s[i] = s[j - 1];
        s[j - 1] = c;
    }
    return s;
}

BGI_EXPORT int strnicmp(const char *a, const char *b, size_t n)
{
    for (; n; n--, a++, b++) {
        int ca = tolower((unsigned char)*a), cb = tolower((unsigned char)*b);
        if (ca != cb || !ca)
            return ca - cb;
    }
    return 0;
}

BGI_EXPORT int strncmpi(const char *a, const char *b, size_t n) { return strnicmp(a, b, n); }
BGI_EXPORT int stricmp(const char *a, const char *b) { return strnicmp(a, b, (size_t)-1); }
BGI_EXPORT int strcmpi(const char *a, const char *b) { return strnicmp(a, b, (size_t)-1); }
