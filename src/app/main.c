/*
 * main.c - bgilab: the computer-graphics lab on the bare console.
 *
 *   bgilab                 the kiosk if there is a display, else the gallery
 *   bgilab list            the experiments, numbered as the manual
 *   bgilab run NAME ...    one experiment (see bgilab run NAME --help)
 *   bgilab compare A B     two raster algorithms overlaid
 *   bgilab gallery DIR     every default scene as DIR/NAME.png
 *   bgilab kiosk           the full-screen menu
 *   bgilab check EXP PROG  a student's program against the reference
 *   bgilab report EXP      the lab record (HTML or Markdown)
 */
#include <graphics.h>
#include <barebgi.h>
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "check.h"

/* No subcommand: the kiosk when a real display opens, otherwise say why (as
 * the interactive commands do, with what would show it on screen) and render
 * the gallery, so that the command is useful in CI and from a pipe too. */
static int default_action(void)
{
    if (open_screen("kiosk", "every experiment's scene is rendered into ./bgilab-gallery/", 1) == 0) {
        const char *backend = bgi_backend_name();
        if (backend && strcmp(backend, "memory") != 0) {
            int rc = kiosk_run(0, 0);
            closegraph();
            return rc;
        }
        closegraph(); /* BGI_BACKEND=memory: the gallery, as asked */
    } else if (bgi_settings_refused()) {
        /* the gallery would fail on the same setting */
        fprintf(stderr, "bgilab: nothing is drawn: correct or unset the setting above\n");
        return EXIT_ENV;
    }
    printf("bgilab: no display to run the kiosk on; rendering the gallery into ./bgilab-gallery/\n");
    return gallery("bgilab-gallery");
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return default_action();
    argv = split_option_values(&argc, argv);
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help"))
        return cmd_help(argc - 1, argv + 1);
    if (!strcmp(cmd, "list"))
        return cmd_list(argc - 1, argv + 1);
    if (!strcmp(cmd, "run"))
        return cmd_run(argc - 1, argv + 1);
    if (!strcmp(cmd, "compare"))
        return cmd_compare(argc - 1, argv + 1);
    if (!strcmp(cmd, "gallery"))
        return cmd_gallery(argc - 1, argv + 1);
    if (!strcmp(cmd, "report"))
        return cmd_report(argc - 1, argv + 1);
    if (!strcmp(cmd, "check"))
        return cmd_check(argc - 1, argv + 1);
    if (!strcmp(cmd, "kiosk"))
        return cmd_kiosk(argc - 1, argv + 1);
    fprintf(stderr, "bgilab: unknown command '%s' (try: list, run, compare, check, report, gallery, kiosk, --help)\n",
            cmd);
    return EXIT_USAGE;
}
