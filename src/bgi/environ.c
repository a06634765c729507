/*
 * environ.c - the BGI_ variables that configure a run, checked before it
 * starts.
 *
 * An unattended run (CI, a teacher's checker) is configured only by its
 * environment, and nobody watches it: a key script, screen size or snapshot
 * name it cannot use would make it run on other keys, at another size, or
 * write bytes of another format, and its result would look right. So a
 * malformed value is reported with what is wrong, and initgraph fails the
 * way Borland's did for what it could not use: graphresult() is
 * grInvalidMode for BGI_SIZE, grIOerror for BGI_INPUT (where the keys come
 * from) and BGI_SNAPSHOT (where the picture goes), so a lab program that
 * checks graphresult says its usual "Graphics error". The library never
 * ends the program for it (a library that exit()s takes the program's own
 * error handling away); instead the exit status the program ends with
 * becomes 2, as lost snapshots make it 3, so a run whose program ignores
 * graphresult does not pass unnoticed.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "internal.h"

/* ---- the exit status of a run that was refused or lost its snapshot ---- */

static volatile int final_code; /* the first reason's, 0: the program's own */

/* Registered before main runs, so it is the last exit handler (they run in
 * reverse order): every other one, the program's and ours (closegraph at
 * exit, the console's restore), has run when it replaces the status. */
static void final_status(void)
{
    if (!final_code)
        return;
    fflush(NULL); /* _exit skips stdio's own flush */
    _exit(final_code);
}

__attribute__((constructor)) static void register_final_status(void) { atexit(final_status); }

static void set_final_status(int code)
{
    if (!final_code)
        final_code = code;
}

BGI_EXPORT int bgi_settings_refused(void) { return final_code == BGI_EXIT_ENV_REFUSED; }

void bgi_snapshot_lost(const char *path, int err)
{
    bgi_log_error("snapshot %s could not be written: %s; the program's exit status will be %d",
                  path, strerror(-err), BGI_EXIT_SNAPSHOT_LOST);
    set_final_status(BGI_EXIT_SNAPSHOT_LOST);
}

/* ---- the checks ---- */

static int bad;  /* problems found by this check */
static int code; /* graphresult() for the first of them */

/* what: the message, or NULL when it was said already */
static void refuse(const char *what, int err)
{
    if (what)
        bgi_log_error("%s", what);
    if (!bad++)
        code = err;
}

/* said once a run: text mode's getch after a failed initgraph finds the
 * same script wrong again, and only what that means for it is new */
static bool script_said;

static void check_script(void)
{
    char why[512];
    if (bgi_input_check_script_env(why, sizeof why) == 0)
        return;
    refuse(script_said ? NULL : why, grIOerror);
    script_said = true;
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
    refuse(msg, grInvalidMode);
}

static void check_snapshot(void)
{
    const char *e = getenv("BGI_SNAPSHOT");
    if (!e || !*e || bgi_snapshot_format(e) >= 0)
        return;
    char msg[384];
    snprintf(msg, sizeof msg, "BGI_SNAPSHOT=\"%.200s\" refused: the name must end in .png or .ppm, the "
             "formats snapshots are written in", e);
    refuse(msg, grIOerror);
}

static const char *code_name(int err)
{
    return err == grInvalidMode ? "grInvalidMode" : "grIOerror";
}

int bgi_check_environment(void)
{
    bad = 0;
    code = grOk;
    check_size();
    check_script();
    check_snapshot();
    if (!bad)
        return grOk;
    bgi_log_error("initgraph fails because of %s: graphresult() is %s (%d), and the program's exit "
                  "status will be %d", bad > 1 ? "these settings" : "this setting", code_name(code), code,
                  BGI_EXIT_ENV_REFUSED);
    set_final_status(BGI_EXIT_ENV_REFUSED);
    return code;
}

int bgi_require_good_script(void)
{
    bad = 0;
    check_script();
    if (!bad)
        return 0;
    bgi_log_error("no keys are read: getch() gives Esc and kbhit() sees one every other call, as when the "
                  "input has ended; the program's exit status will be %d", BGI_EXIT_ENV_REFUSED);
    set_final_status(BGI_EXIT_ENV_REFUSED);
    return -1;
}
