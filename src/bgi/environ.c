/*
 * environ.c - the BGI_ variables that configure a run, checked before it
 * starts.
 *
 * An unattended run (CI, a teacher's checker) is configured only by its
 * environment, and nobody watches it: a key script, screen size or snapshot
 * name it cannot use would make it run on other keys, at another size, or
 * write bytes of another format, and its result would look right. So a
 * malformed value is reported with what is wrong and ends the program
 * (exit status 2, the usual "usage" status) before the display opens: the
 * library's one other ending of a program besides the unattended limit of
 * present.c, and nothing is open yet that would need restoring.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "internal.h"

static int bad; /* problems found by this check */

static void refuse(const char *what)
{
    bgi_log_error("%s", what);
    bad++;
}

static void check_script(void)
{
    char why[512];
    if (bgi_input_check_script_env(why, sizeof why) != 0)
        refuse(why);
}

static void check_size(void)
{
    const char *e = getenv("BGI_SIZE");
    if (!e || !*e)
        return;
    char why[128], msg[384];
    int w, h;
    if (bgi_parse_size(e, &w, &h, why, sizeof why) == 0)
        return;
    snprintf(msg, sizeof msg, "BGI_SIZE=\"%.40s\" refused: %s (WxH in pixels, each 16..8192: at least "
             "two 8x8 characters, at most initwindow's 8192)", e, why);
    refuse(msg);
}

static void check_snapshot(void)
{
    const char *e = getenv("BGI_SNAPSHOT");
    if (!e || !*e || bgi_snapshot_format(e) >= 0)
        return;
    char msg[384];
    snprintf(msg, sizeof msg, "BGI_SNAPSHOT=\"%.200s\" refused: the name must end in .png or .ppm, the "
             "formats snapshots are written in", e);
    refuse(msg);
}

static void end_if_bad(void)
{
    if (!bad)
        return;
    bgi_log_error("not running the program with %s (exit status 2)",
                  bad > 1 ? "these settings" : "this setting");
    exit(2);
}

void bgi_check_environment(void)
{
    check_script();
    check_size();
    check_snapshot();
    end_if_bad();
}

void bgi_require_good_script(void)
{
    check_script();
    end_if_bad();
}

/* ---- the exit status of a run that lost its snapshot ---- */

static volatile int lost_snapshot;

/* Registered before main runs, so it is the last exit handler (they run in
 * reverse order): every other one, the program's and ours (closegraph at
 * exit, the console's restore), has run when it replaces the status. */
static void final_status(void)
{
    if (!lost_snapshot)
        return;
    fflush(NULL); /* _exit skips stdio's own flush */
    _exit(BGI_EXIT_SNAPSHOT_LOST);
}

__attribute__((constructor)) static void register_final_status(void) { atexit(final_status); }

void bgi_snapshot_lost(const char *path, int err)
{
    bgi_log_error("snapshot %s could not be written: %s; the program's exit status will be %d",
                  path, strerror(-err), BGI_EXIT_SNAPSHOT_LOST);
    lost_snapshot = 1;
}
