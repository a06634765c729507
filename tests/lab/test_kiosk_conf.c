/*
 * test_kiosk_conf.c - /etc/bgilab/kiosk.conf's parser: every setting, every
 * way of getting one wrong (reported with file and line, the default kept),
 * and what it hands to the library (BGI_QUIT_CHORD, BGI_KEYMAP, BGI_MODE).
 */
#include <stdlib.h>
#include <unistd.h>

#include "check.h"
#include "kiosk_conf.h"

static struct kiosk_conf c;

/* Parses text over the defaults; returns the number of problems. */
static int parse(const char *text)
{
    kiosk_conf_defaults(&c);
    return kiosk_conf_parse(&c, text, strlen(text), "k.conf");
}

/* One problem, at this line, whose message contains want; the rest default. */
#define CHECK_ONE(text, want)                                                         \
    do {                                                                              \
        int n_ = parse(text);                                                         \
        CHECK_MSG(n_ == 1 && strstr(c.problems, (want)) != NULL,                      \
                  "%s: %d problem(s), first '%s', want '%s'", #text, n_, c.problems, (want)); \
    } while (0)

static int is_default(void)
{
    struct kiosk_conf d;
    kiosk_conf_defaults(&d);
    return c.nmenu == 0 && c.idle_s == d.idle_s && !strcmp(c.exit_chord, d.exit_chord) &&
           !strcmp(c.keymap, d.keymap) && c.mode_w == 0 && c.mode_h == 0;
}

int main(void)
{
    /* defaults */
    kiosk_conf_defaults(&c);
    CHECK(c.idle_s == 300 && c.nmenu == 0 && !strcmp(c.exit_chord, "ctrl+alt+shift+f12") &&
          !strcmp(c.keymap, "console") && c.mode_w == 0 && c.nproblems == 0 && !c.problems[0]);

    /* the file as shipped: all comments */
    kiosk_conf_defaults(&c);
    CHECK(kiosk_conf_load(&c, SHIPPED_CONF, 1) == 0 && is_default());

    /* every setting, with spaces, tabs, comments, CRLF and no final newline */
    CHECK(parse("# the lab\n\n  experiments = bresenham-line, 1  midpoint-circle # ours\r\n"
                "idle=0\n\texit-chord = Ctrl+Alt+F5\nkeymap = us\nmode = 1024x768") == 0);
    CHECK(c.nmenu == 3 && c.menu[0] == lab_find("bresenham-line") && c.menu[1] == lab_find("line-slope") &&
          c.menu[2] == lab_find("midpoint-circle"));
    CHECK(c.idle_s == 0 && !strcmp(c.exit_chord, "Ctrl+Alt+F5") && !strcmp(c.keymap, "us"));
    CHECK(c.mode_w == 1024 && c.mode_h == 768);
    CHECK(parse("exit-chord = none\nmode = auto\nidle = 86400\n") == 0 && !strcmp(c.exit_chord, "none") &&
          c.mode_w == 0 && c.idle_s == 86400);
    CHECK(parse("exit-chord = shift+ctrl+backspace\n") == 0 && parse("exit-chord = alt+q\n") == 0 &&
          parse("exit-chord = ctrl+f12\n") == 0 && parse("exit-chord = esc\n") == 0);

    /* a later line wins; a bad later line keeps the good earlier one */
    CHECK(parse("idle = 10\nidle = 20\n") == 0 && c.idle_s == 20);
    CHECK_ONE("idle = 10\nidle = soon\n", "k.conf:2: idle: 'soon' is not a number of seconds (0..86400); using 10");

    /* each mistake: said with file and line, and the default used */
    CHECK_ONE("idle = -1\n", "k.conf:1: idle: '-1'");
    CHECK(is_default());
    CHECK_ONE("idle = 86401\n", "using 300");
    CHECK_ONE("idle = 99999999999999999999\n", "not a number");
    CHECK_ONE("idle =\n", "idle: '' is not a number");
    CHECK_ONE("idle = 5s\n", "'5s'");
    CHECK_ONE("\n\nkeymap = de\n", "k.conf:3: keymap: 'de' is neither console nor us; using console");
    CHECK(is_default());
    CHECK_ONE("mode = 1024*768\n", "mode: '1024*768' is not auto or WIDTHxHEIGHT");
    CHECK_ONE("mode = 0x768\n", "mode: '0x768'");
    CHECK_ONE("mode = 1024x\n", "mode: '1024x'");
    CHECK_ONE("mode = x768\n", "mode: 'x768'");
    CHECK_ONE("mode = 99999x99999\n", "mode: '99999x99999'");
    CHECK(is_default());
    CHECK_ONE("exit-chord = ctrl+alt\n", "exit-chord: 'ctrl+alt' is not a chord");
    CHECK_ONE("exit-chord = ctrl+a+b\n", "'ctrl+a+b'");
    CHECK_ONE("exit-chord = ctrl++a\n", "'ctrl++a'");
    CHECK_ONE("exit-chord = ctrl+f13\n", "'ctrl+f13'");
    CHECK_ONE("exit-chord = ctrl+f0\n", "'ctrl+f0'");
    CHECK_ONE("exit-chord = ctrl+alt+enter\n", "using ctrl+alt+shift+f12");
    CHECK(is_default());
    CHECK_ONE("colour = blue\n", "k.conf:1: unknown setting 'colour'");
    CHECK_ONE("just words\n", "k.conf:1: 'just words' is not 'key = value'");
    CHECK_ONE(" = 3\n", "a value without a key");
    CHECK_ONE("keymap = \x01\xff\n", "keymap: '\\x01\\xff'");
    CHECK(is_default());

    /* the menu: unknown names and repeats left out, order kept */
    CHECK_ONE("experiments = 3, nosuch, 1\n", "k.conf:1: experiments: no experiment 'nosuch' (see bgilab list); left out");
    CHECK(c.nmenu == 2 && c.menu[0] == lab_find("3") && c.menu[1] == lab_find("1"));
    CHECK_ONE("experiments = 3 3\n", "'bresenham-line' is listed twice");
    CHECK(c.nmenu == 1);
    CHECK(parse("experiments = nosuch\n") == 2 && c.nmenu == 0 && /* and "none usable; showing all" */
          strstr(c.problems, "k.conf:1: experiments: no experiment 'nosuch'"));
    CHECK_ONE("experiments =\n", "experiments: none usable; showing all of them");
    char longname[300];
    memset(longname, 'a', sizeof longname);
    memcpy(longname, "experiments = ", 14);
    longname[sizeof longname - 1] = '\0';
    CHECK(parse(longname) == 2 && strstr(c.problems, "is too long for a name") && c.nmenu == 0);

    /* several problems: all counted, the first kept for the screen */
    CHECK(parse("idle = x\nkeymap = y\nmode = z\n") == 3 && strstr(c.problems, "k.conf:1: idle"));

    /* not text: NUL bytes, an over-long line; the good lines still count */
    static const char nul[] = "idle = 7\nkey\0map = us\nkeymap = us\n";
    kiosk_conf_defaults(&c);
    CHECK(kiosk_conf_parse(&c, nul, sizeof nul - 1, "k.conf") == 1 && strstr(c.problems, "k.conf:2: a NUL byte") &&
          c.idle_s == 7 && !strcmp(c.keymap, "us"));
    size_t big = 10000;
    char *huge = malloc(big + 20);
    memset(huge, '#', big);
    strcpy(huge + big, "\nidle = 9\n");
    CHECK(parse(huge) == 1 && strstr(c.problems, "k.conf:1: line longer than 4096 bytes") && c.idle_s == 9);
    free(huge);

    /* files: missing is fine unless asked for; unreadable is said */
    CHECK(kiosk_conf_load(&c, "/nonexistent/kiosk.conf", 0) == 0 && is_default());
    CHECK(kiosk_conf_load(&c, "/nonexistent/kiosk.conf", 1) == 1 &&
          strstr(c.problems, "/nonexistent/kiosk.conf: No such file or directory; using the defaults"));
    CHECK(kiosk_conf_load(&c, "/", 1) == 1 && strstr(c.problems, "/: "));

    /* what the library gets */
    unsetenv("BGI_KEYMAP");
    unsetenv("BGI_MODE");
    CHECK(parse("exit-chord = alt+x\nkeymap = us\nmode = 800x600\n") == 0);
    kiosk_conf_apply(&c);
    CHECK(!strcmp(getenv("BGI_QUIT_CHORD"), "alt+x") && !strcmp(getenv("BGI_KEYMAP"), "us") &&
          !strcmp(getenv("BGI_MODE"), "800x600"));
    unsetenv("BGI_KEYMAP");
    unsetenv("BGI_MODE");
    kiosk_conf_defaults(&c);
    kiosk_conf_apply(&c);
    CHECK(!strcmp(getenv("BGI_QUIT_CHORD"), "ctrl+alt+shift+f12") && !getenv("BGI_KEYMAP") &&
          !getenv("BGI_MODE"));
    return check_done("test_kiosk_conf");
}
