/*
 * wrap.c - where a line of text may end (lab_wrap_cut, lab.h): at a space
 * between words, never inside a formula. A space next to an operator word
 * ("<", ">=", "=", "+", "-", ...) is part of the formula around it, so
 * "p >= 0" or "p0 = 1 - r" stays on one line, while "add -4" (a number) may
 * be parted like any two words. A line ends at a clause's end (after ':',
 * ';' or ',') rather than inside the next clause when that clause then fits
 * the next line whole.
 */
#include <string.h>

#include "lab.h"

/* Is s[0..n) a word of operator characters only? */
static int operator_word(const char *s, size_t n)
{
    if (n == 0)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (!strchr("<>=!+-*/^%", s[i]))
            return 0;
    return 1;
}

/* May a line end at the space s[i] (between the words around it)? */
static int breakable(const char *s, size_t i)
{
    size_t b = i;
    while (b > 0 && s[b - 1] != ' ' && s[b - 1] != '\n')
        b--;
    size_t e = i + 1;
    while (s[e] && s[e] != ' ' && s[e] != '\n')
        e++;
    return !operator_word(s + b, i - b) && !operator_word(s + i + 1, e - i - 1);
}

/* The length of the clause s starts (after blanks): up to the next ':',
 * ';' or ',' before a blank, a newline or the end. */
static size_t clause_len(const char *s)
{
    while (*s == ' ')
        s++;
    size_t n = 0;
    while (s[n] && s[n] != '\n' && !(strchr(":;,", s[n]) && (s[n + 1] == ' ' || !s[n + 1])))
        n++;
    return s[n] && s[n] != '\n' ? n + 1 : n;
}

int lab_wrap_cut(const char *s, int cols, int *next)
{
    size_t lim = cols > 0 ? (size_t)cols : 1;
    size_t n = strcspn(s, "\n");
    if (n > lim) {
        size_t cut = 0, clause = 0, any = 0;
        for (size_t i = lim; i > 0 && !clause; i--)
            if (s[i] == ' ') {
                if (!any)
                    any = i;
                if (!breakable(s, i))
                    continue;
                if (!cut)
                    cut = i;
                if (strchr(":;,", s[i - 1]))
                    clause = i;
            }
        /* a clause's end when the clause after it then fits a line whole
         * ("Region 1:" | "p1_0 = ry^2 - rx^2 ry + rx^2/4"), else the last
         * word boundary outside a formula; with none, a space after all; a
         * word longer than the line is broken, the only way it fits */
        if (clause && clause != cut && clause_len(s + clause) > lim)
            clause = 0;
        n = clause ? clause : cut ? cut : any ? any : lim;
    }
    size_t end = n;
    while (end > 0 && s[end - 1] == ' ')
        end--;
    size_t k = n;
    while (s[k] == ' ')
        k++;
    if (s[k] == '\n' && k == n)
        k++;
    *next = (int)k;
    return (int)end;
}
