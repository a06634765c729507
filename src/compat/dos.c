/*
 * dos.c - dos.h: time, sound and Borland's random numbers.
 */
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <linux/kd.h>
#endif

#include "dos.h"
#include "../console/console.h"
#include "../display/display.h"
#include "../bgi/internal.h"
#include "../bgi/present.h"

BGI_EXPORT void bgi_sleep(unsigned seconds)
{
    /* Through delay(), so the memory backend's clock stays virtual. */
    while (seconds--)
        bgi_delay(bgi_current(), 1000);
}

/* The memory backend, open or about to be (BGI_BACKEND=memory): no
 * speaker, and the fixed clock of gettime/getdate. */
static bool virtual_machine(void)
{
    struct bgi *g = bgi_current();
    if (g->opened)
        return g->display.ops == &bgi_backend_memory && !g->realtime;
    const char *b = getenv("BGI_BACKEND");
    return b && strcmp(b, "memory") == 0;
}

/* The PC speaker is the console's: KIOCSOUND on the VT barebgi owns in
 * graphics, or on the terminal the program runs on when that is a VT.
 * Anywhere else (a pseudo-terminal, a pipe, no permission) the ioctl
 * fails and the program stays silent, as the issue asks. */
static unsigned speaker_hz;
static bool speaker_used;

static void speaker(unsigned hz)
{
#ifdef KIOCSOUND
    if (virtual_machine())
        return;
    int fd = bgi_console_fd();
    if (fd < 0 && isatty(0))
        fd = 0;
    if (fd < 0)
        return;
    /* the PIT's 1193182 Hz divided by the frequency; 0 stops it */
    unsigned long div = hz ? 1193182ul / hz : 0;
    if (div > 0xffff)
        div = 0xffff; /* below 19 Hz: the lowest tone the timer makes */
    ioctl(fd, KIOCSOUND, div);
#else
    (void)hz;
#endif
}

/* A program ending (or killed by Ctrl+C through the console's handler,
 * which exits) with the speaker on would leave it sounding. */
static void speaker_off_at_exit(void) { speaker(0); }

BGI_EXPORT void sound(unsigned frequency)
{
    speaker_hz = frequency;
    if (!speaker_used) {
        speaker_used = true;
        atexit(speaker_off_at_exit);
    }
    speaker(frequency);
}
BGI_EXPORT void nosound(void)
{
    speaker_hz = 0;
    if (speaker_used)
        speaker(0);
}
BGI_EXPORT unsigned bgi_sound_frequency(void) { return speaker_hz; }

/* Turbo C's rand(): a 32-bit LCG (22695477, 1) giving 15 bits. Own state, so
 * glibc's rand() and the program's are left alone. */
static unsigned long rand_state = 1;

static int borland_rand(void)
{
    rand_state = (rand_state * 22695477ul + 1ul) & 0xfffffffful;
    return (int)((rand_state >> 16) & 0x7fff);
}

BGI_EXPORT int bgi_random(int num)
{
    if (num <= 0)
        return 0;
    return (int)(((long long)borland_rand() * num) / 0x8000);
}

BGI_EXPORT void bgi_randomize(void)
{
    /* Deterministic on the memory backend (tests), time-seeded otherwise. */
    struct bgi *g = bgi_current();
    bool virt = g->opened && !g->realtime;
    rand_state = virt ? 1u : (unsigned long)time(NULL);
}

/* The fixed clock of the memory backend: 1990-01-01 10:00:00.00 plus the
 * virtual milliseconds since initgraph (0 before it). */
static void virtual_now(struct tm *tm, int *hund)
{
    struct bgi *g = bgi_current();
    uint64_t ms = g->opened ? bgi_now_ms(g) : 0;
    uint64_t s = ms / 1000 + 10 * 3600;
    memset(tm, 0, sizeof *tm);
    tm->tm_year = 90;
    tm->tm_mon = 0;
    tm->tm_mday = 1 + (int)(s / 86400);
    s %= 86400;
    tm->tm_hour = (int)(s / 3600);
    tm->tm_min = (int)(s / 60 % 60);
    tm->tm_sec = (int)(s % 60);
    *hund = (int)(ms % 1000 / 10);
    /* normalises the day past the end of January */
    time_t t = timegm(tm);
    gmtime_r(&t, tm);
}

static void now(struct tm *tm, int *hund)
{
    if (virtual_machine()) {
        virtual_now(tm, hund);
        return;
    }
    struct timeval tv;
    gettimeofday(&tv, NULL);
    time_t t = tv.tv_sec;
    localtime_r(&t, tm);
    *hund = (int)(tv.tv_usec / 10000);
}

BGI_EXPORT void gettime(struct time *tp)
{
    if (!tp)
        return;
    struct tm tm;
    int hund;
    now(&tm, &hund);
    tp->ti_hour = (unsigned char)tm.tm_hour;
    tp->ti_min = (unsigned char)tm.tm_min;
    tp->ti_sec = (unsigned char)tm.tm_sec;
    tp->ti_hund = (unsigned char)hund;
}

BGI_EXPORT void bgi_getdate(struct date *dp)
{
    if (!dp)
        return;
    struct tm tm;
    int hund;
    now(&tm, &hund);
    dp->da_year = tm.tm_year + 1900;
    dp->da_mon = (char)(tm.tm_mon + 1);
    dp->da_day = (char)tm.tm_mday;
}
