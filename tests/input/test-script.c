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

    /* a bad script is reported and skipped */
    setenv("BGI_INPUT", "{nope}", 1);
    bgi_input_open(&in, false);
    bgi_input_release_stdin(&in);
    CHECK(bgi_input_exhausted(&in));
    bgi_input_close(&in);
    free(big);
    return 0;
}
