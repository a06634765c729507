/*
 * screen.c - opening the display for bgilab's interactive commands, and
 * saying plainly when there is none.
 *
 * Left to itself initgraph() falls back to the memory backend, which is
 * right for a student's program (it still runs, and leaves its picture)
 * but not for `bgilab run`, `compare` or `kiosk`: an interactive view
 * nobody can see would wait for keys and exit 0, with only the backends'
 * probe lines on stderr (and under systemd the kiosk would restart for
 * ever). So the probe lines are collected, and when no display opened
 * bgilab says so, why, and what to do instead.
 */
#include <graphics.h>
#include <barebgi.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

static char probe_log[2048];

static void collect(enum bgi_log_priority priority, const char *format, va_list args)
{
    if (priority >= BGI_LOG_DEBUG)
        return; /* each probe's "trying the next backend": its reason comes again */
    if (!strncmp(format, "input:", 6))
        return; /* where keys come from is no reason for a missing display */
    if (!strncmp(format, "no display:", 11))
        return; /* initgraph's BGI_SNAPSHOT hint: bgilab says what to do instead */
    if (priority == BGI_LOG_INFO) {
        /* a notice is no probe's reason, and must not vanish with them when
         * a display opens (auto drew on fbdev because DRM refused BGI_MODE) */
        bgi_log_default(priority, format, args);
        return;
    }
    size_t w = strlen(probe_log);
    if (w + 4 >= sizeof probe_log)
        return;
    w += (size_t)snprintf(probe_log + w, sizeof probe_log - w, "  ");
    if (w < sizeof probe_log)
        vsnprintf(probe_log + w, sizeof probe_log - w, format, args);
    w = strlen(probe_log);
    if (w + 1 < sizeof probe_log && (w == 0 || probe_log[w - 1] != '\n'))
        strcat(probe_log, "\n");
}

void no_display_help(FILE *f, const char *what, const char *instead, const char *why)
{
    fprintf(f, "bgilab %s: no display to show it on", what);
    if (why && *why)
        fprintf(f, ":\n%s", why);
    else
        fputs(".\n", f);
    if (instead)
        fprintf(f, "Without a display: %s.\n", instead);
#if BGILAB_HAVE_TERM
    fputs("To see it on screen: run it with its output on a terminal, not a pipe or a file. In a\n"
          "desktop terminal, over ssh, in WSL or in tmux the picture is drawn in the terminal\n"
          "(sixel, the kitty protocol or text blocks; TERM must not be dumb). On a Linux text\n"
          "console (Ctrl+Alt+F3, log in) it fills the screen; if /dev/dri/card0 or /dev/fb0 is\n",
          f);
#else
    fputs("To see it on screen: this build has no terminal backend (barebgi was built without\n"
          "libchafa), so nothing is drawn in a desktop terminal or over ssh. On a Linux text\n"
          "console (Ctrl+Alt+F3, log in) it fills the screen; if /dev/dri/card0 or /dev/fb0 is\n",
          f);
#endif
    fputs("there but cannot be opened, join the groups that own the display and the keyboard,\n"
          "then log in again:\n"
          "  sudo usermod -aG video,input $USER\n",
          f);
}

int open_screen(const char *what, const char *instead, int allow_memory)
{
    const char *asked = getenv("BGI_BACKEND");
    int explicit_memory = asked && !strcmp(asked, "memory");
    probe_log[0] = '\0';
    if (!explicit_memory)
        bgi_set_log_handler(collect);
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    bgi_set_log_handler(NULL);
    int err = graphresult();
    if (err != grOk) {
        fprintf(stderr, "bgilab %s: cannot open graphics: %s\n%s", what, grapherrormsg(err), probe_log);
        return -1;
    }
    const char *backend = bgi_backend_name();
    if (backend && !strcmp(backend, "memory") && !(explicit_memory && allow_memory)) {
        closegraph();
        if (explicit_memory)
            fprintf(stderr, "bgilab %s: BGI_BACKEND=memory has no screen for it.\n", what);
        no_display_help(stderr, what, instead, probe_log);
        return -1;
    }
    return 0; /* a display opened, maybe after another failed: no news for the user */
}
