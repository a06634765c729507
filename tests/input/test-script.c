/* test-script.c - BGI_INPUT syntax and the scripted source. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "input/input.h"

static bgi_keyq q;

/* Parses s and checks the queue then holds exactly want[0..n). */
static void expect(const char *s, const int *want, int n)
{
    memset(&q, 0, sizeof q);
    int r = bgi_input_parse_script(s, &q);
    if (r != 0) {
        fprintf(stderr, "parse \"%s\" gave %d\n", s, r);
        exit(1);
    }
    for (int i = 0; i < n; i++) {
        int b = bgi_keyq_get(&q);
        if (b != want[i]) {
            fprintf(stderr, "\"%s\": byte %d is %d, expected %d\n", s, i, b, want[i]);
            exit(1);
        }
    }
    CHECK(bgi_keyq_empty(&q));
}
#define EXPECT(s, ...)                                                  \
    do {                                                                \
        static const int w_[] = {__VA_ARGS__};                          \
        expect(s, w_, (int)(sizeof w_ / sizeof w_[0]));                 \
    } while (0)

int main(void)
{
    EXPECT("ab 1", 'a', 'b', ' ', '1');
    EXPECT("\\r\\n\\e\\t\\\\", 13, 10, 27, 9, '\\');
    EXPECT("{up}{down}{left}{right}", 0, 72, 0, 80, 0, 75, 0, 77);
    EXPECT("{home}{end}{pgup}{pgdn}{ins}{del}", 0, 71, 0, 79, 0, 73, 0, 81, 0, 82, 0, 83);
    EXPECT("{f1}{f2}{f9}{f10}", 0, 59, 0, 60, 0, 67, 0, 68);
    EXPECT("{UP}{F10}", 0, 72, 0, 68);
    EXPECT("x\\{up}", 'x', '{', 'u', 'p', '}');
    EXPECT("100 200\\r{f1}q", '1', '0', '0', ' ', '2', '0', '0', 13, 0, 59, 'q');
    /* the keys the kiosk and its forms use, by name (issue 10) */
    EXPECT("7{bs}8{tab}{enter}{esc}{space}", '7', 8, '8', 9, 13, 27, ' ');
    EXPECT("{BS}{Enter}{f11}{F12}", 8, 13, 0, 133, 0, 134);

    /* what is wrong, and at which character (1 for the first) */
    static const struct { const char *script, *why; } msgs[] = {
        {"{f99}", "BGI_INPUT, character 1: unknown key {f99} (keys: {up} "},
        {"ab{f01}", "BGI_INPUT, character 3: unknown key {f01} "},
        {"{", "BGI_INPUT, character 1: \"{\" has no closing } (a literal brace is \\{)"},
        {"x{up", "BGI_INPUT, character 2: \"{up\" has no closing } "},
        {"\\", "BGI_INPUT, character 1: the script ends in a lone \\ (a backslash is \\\\)"},
        {"a\\", "BGI_INPUT, character 2: the script ends in a lone \\ "},
        {"12\\q", "BGI_INPUT, character 3: unknown escape \\q (escapes: \\r \\n \\e \\t \\\\ \\{; Backspace is {bs})"},
        {"\\b", "BGI_INPUT, character 1: unknown escape \\b "},
        {"\\\x01", "BGI_INPUT, character 1: unknown escape \\\\x01 "},
        {"ok{}", "BGI_INPUT, character 3: unknown key {} "},
        /* mouse events: a wrong one is an error where it starts, like a key */
        {"ab{move}", "BGI_INPUT, character 3: {move} needs a position: {move X,Y}, e.g. {move 100,200}"},
        {"{click 10}", "BGI_INPUT, character 1: {click 10}: the position is not X,Y (two numbers 0..32767 after one space, e.g. {click 100,200})"},
        {"x{move 1,2,3}", "BGI_INPUT, character 2: {move 1,2,3}: the position is not X,Y "},
        {"{move  1,2}", "BGI_INPUT, character 1: {move  1,2}: the position is not X,Y "},
        {"{move -1,2}", "BGI_INPUT, character 1: {move -1,2}: the position is not X,Y "},
        {"{lup 32768,0}", "BGI_INPUT, character 1: {lup 32768,0}: the position is not X,Y "},
        {"{ldown 1,}", "BGI_INPUT, character 1: {ldown 1,}: the position is not X,Y "},
        {"{clik 1,2}", "BGI_INPUT, character 1: unknown key {clik 1,2} (keys: {up} "},
        {"{rclick 1,2", "BGI_INPUT, character 1: \"{rclick 1,2\" has no closing } "},
    };
    for (size_t i = 0; i < sizeof msgs / sizeof msgs[0]; i++) {
        char why[512] = "";
        setenv("BGI_INPUT", msgs[i].script, 1);
        CHECK_EQ(bgi_input_check_script_env(why, sizeof why), -EINVAL);
        if (strncmp(why, msgs[i].why, strlen(msgs[i].why)) != 0) {
            fprintf(stderr, "\"%s\": said \"%s\", expected \"%s...\"\n", msgs[i].script, why, msgs[i].why);
            exit(1);
        }
    }
    setenv("BGI_INPUT", "{up}ok", 1);
    CHECK_EQ(bgi_input_check_script_env(NULL, 0), 0);
    unsetenv("BGI_INPUT");
    CHECK_EQ(bgi_input_check_script_env(NULL, 0), 0);

    /* errors queue nothing */
    const char *bad[] = {"a{bogus}", "{f0}", "{f13}", "{f01}", "{f99}", "\\b", "\\q", "\\", "{", "{up", "\\x", "tail\\", "{}"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        memset(&q, 0, sizeof q);
        CHECK_EQ(bgi_input_parse_script(bad[i], &q), -EINVAL);
        CHECK(bgi_keyq_empty(&q));
    }

    /* too long for the queue: all or nothing */
    char *big = malloc(BGI_KEYQ_SIZE + 1);
    CHECK(big);
    memset(big, 'z', BGI_KEYQ_SIZE);
    big[BGI_KEYQ_SIZE] = 0;
    memset(&q, 0, sizeof q);
    CHECK_EQ(bgi_input_parse_script(big, &q), -ENOSPC);
    CHECK(bgi_keyq_empty(&q));

    /* the scripted source: longer than the queue, fed as the queue drains,
     * then exhausted */
    enum { LONG = 3 * BGI_KEYQ_SIZE };
    char *lng = malloc(LONG + 1);
    CHECK(lng);
    memcpy(lng, "{up}", 4);
    memset(lng + 4, 'z', LONG - 4);
    lng[LONG] = 0;
    setenv("BGI_INPUT", lng, 1);
    static bgi_input in;
    bgi_input_open(&in, false);
    bgi_input_release_stdin(&in); /* whatever meson gives us as stdin */
    CHECK(bgi_input_poll(&in, 0));
    CHECK_EQ(bgi_keyq_get(&in.q), 0);
    CHECK_EQ(bgi_keyq_get(&in.q), 72);
    int n = 0;
    while (bgi_input_poll(&in, -1)) {
        CHECK_EQ(bgi_keyq_get(&in.q), 'z');
        n++;
    }
    CHECK_EQ(n, LONG - 4);
    CHECK(!bgi_input_poll(&in, 0));
    CHECK(bgi_input_exhausted(&in));
    bgi_input_close(&in);
    free(lng);

    /* mouse events: only the scripted source paces them */
    memset(&q, 0, sizeof q);
    CHECK_EQ(bgi_input_parse_script("a{click 1,2}", &q), -ENOTSUP);
    CHECK(bgi_keyq_empty(&q));
    {
        /* keys before a step are taken first; one step per look; keys after
         * it wait; a query that already saw the state moves the script on */
        setenv("BGI_INPUT", "a{ldown 100,200}{move 300,50}{lup}b{click 9000,7}c", 1);
        bgi_input_open(&in, false);
        bgi_input_release_stdin(&in);
        unsigned b;
        int x, y;
        CHECK(bgi_input_mouse_present(&in)); /* a script that moves the mouse is one */
        CHECK(bgi_input_poll(&in, 0));
        bgi_input_mouse_state(&in, &b, &x, &y); /* the key is not taken yet */
        CHECK_EQ(b, 0u);
        CHECK_EQ(x, 320);
        CHECK_EQ(bgi_keyq_get(&in.q), 'a');
        CHECK(!bgi_input_poll(&in, 0)); /* the press at 100,200 */
        bgi_input_mouse_state(&in, &b, &x, &y);
        CHECK_EQ(b, 1u);
        CHECK_EQ(x, 100);
        CHECK_EQ(y, 200);
        CHECK(bgi_input_ismouseclick(&in, 0x201));
        CHECK_EQ(bgi_input_mousex(&in), 100);
        CHECK_EQ(bgi_input_mousey(&in), 200); /* x then y: one position */
        CHECK_EQ(bgi_input_mousex(&in), 300); /* x after x: the move */
        CHECK_EQ(bgi_input_mousey(&in), 50);
        bgi_input_mouse_state(&in, &b, &x, &y);
        CHECK_EQ(b, 1u);
        bgi_input_mouse_state(&in, &b, &x, &y); /* seen: the release */
        CHECK_EQ(b, 0u);
        CHECK(bgi_input_poll(&in, 0));
        CHECK_EQ(bgi_keyq_get(&in.q), 'b');
        CHECK(!bgi_input_poll(&in, 0)); /* the press of the click, kept inside the screen */
        bgi_input_mouse_state(&in, &b, &x, &y);
        CHECK_EQ(b, 1u);
        CHECK_EQ(x, 639);
        CHECK_EQ(y, 7);
        CHECK(!bgi_input_poll(&in, 0)); /* its release */
        bgi_input_mouse_state(&in, &b, &x, &y);
        CHECK_EQ(b, 0u);
        CHECK(bgi_input_poll(&in, 0));
        CHECK_EQ(bgi_keyq_get(&in.q), 'c');
        int cx = -1, cy = -1, clicks = 0;
        while (bgi_input_ismouseclick(&in, 0x201)) {
            bgi_input_getmouseclick(&in, 0x201, &cx, &cy);
            clicks++;
        }
        CHECK_EQ(clicks, 2);
        CHECK_EQ(cx, 639);
        CHECK(!bgi_input_ismouseclick(&in, 0x203)); /* two clicks 1 s apart: not a double click */
        CHECK(!bgi_input_poll(&in, 0));
        CHECK(bgi_input_exhausted(&in));
        bgi_input_close(&in);

        setenv("BGI_INPUT", "{dblclick 5,6}", 1);
        bgi_input_open(&in, false);
        bgi_input_release_stdin(&in);
        for (int i = 0; i < 4; i++)
            CHECK(!bgi_input_poll(&in, 0));
        CHECK(bgi_input_ismouseclick(&in, 0x203));
        bgi_input_getmouseclick(&in, 0x203, &cx, &cy);
        CHECK_EQ(cx, 5);
        CHECK_EQ(cy, 6);
        bgi_input_close(&in);

        /* a getch waiting on a script of steps does not wait for ever */
        setenv("BGI_INPUT", "{click 1,1}{rclick 2,2}z", 1);
        bgi_input_open(&in, false);
        bgi_input_release_stdin(&in);
        CHECK(bgi_input_poll(&in, -1));
        CHECK_EQ(bgi_keyq_get(&in.q), 'z');
        CHECK(bgi_input_ismouseclick(&in, 0x204));
        bgi_input_close(&in);
    }

    /* a bad script is reported and skipped */
    setenv("BGI_INPUT", "{nope}", 1);
    bgi_input_open(&in, false);
    bgi_input_release_stdin(&in);
    CHECK(bgi_input_exhausted(&in));
    bgi_input_close(&in);
    free(big);
    return 0;
}
