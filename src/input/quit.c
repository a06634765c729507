/*
 * quit.c - what the quit chord does, for the evdev reader (Ctrl+Alt+Backspace)
 * and the terminal reader (Ctrl+\): both run on their own thread, so the chord
 * works while the program loops without ever calling us.
 */
#include <errno.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include "../base/log.h"
#include "../console/console.h"
#include "input_int.h"
#include "../console/restore.h"

static void (*quit_hook)(void);

void bgi_input_set_quit_hook(void (*hook)(void)) { quit_hook = hook; }

void bgi_input_quit_now(const char *chord)
{
    bgi_log_info("input: quit chord (%s): ending the program", chord);
    bgi_restore_emergency();
    if (quit_hook) {
        quit_hook(); /* the display room restores the VT and ends the process */
        return;
    }
    /* SIGTERM's handlers (the console's restore) run on the program's
     * thread; if nothing has ended us after 2 s, end it here */
    kill(getpid(), SIGTERM);
    struct timespec ts = {2, 0};
    while (nanosleep(&ts, &ts) < 0 && errno == EINTR) {
    }
    bgi_console_close();
    _exit(128 + SIGTERM);
}
