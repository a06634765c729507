/*
 * fuzz_kiosk_conf.c - libFuzzer target for /etc/bgilab/kiosk.conf's parser
 * (src/app/kiosk_conf.c): any bytes, over the defaults, then once more over
 * what the first pass left (a later file over an earlier one). Whatever the
 * input, the result must be a configuration the kiosk can use: the menu's
 * entries real experiments, none twice; the values in their ranges; the
 * strings terminated; and every problem counted has its text.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "kiosk_conf.h"

static void check(const struct kiosk_conf *c, int problems)
{
    if (c->nmenu < 0 || c->nmenu > KIOSK_CONF_MAX_MENU || c->idle_s > 86400 ||
        memchr(c->exit_chord, '\0', sizeof c->exit_chord) == NULL ||
        (strcmp(c->keymap, "console") && strcmp(c->keymap, "us")) ||
        c->mode_w > 16384 || c->mode_h > 16384 || (c->mode_w == 0) != (c->mode_h == 0) ||
        memchr(c->problems, '\0', sizeof c->problems) == NULL || problems < 0 ||
        (c->nproblems > 0) != (c->problems[0] != '\0'))
        abort();
    for (int i = 0; i < c->nmenu; i++) {
        int found = 0;
        for (int j = 0; j < lab_module_count(); j++)
            found |= lab_module_at(j) == c->menu[i];
        for (int j = 0; j < i; j++)
            if (c->menu[j] == c->menu[i])
                abort();
        if (!found)
            abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static struct kiosk_conf c;
    kiosk_conf_defaults(&c);
    c.report = NULL; /* counted and kept, not printed */
    check(&c, kiosk_conf_parse(&c, (const char *)data, size, "fuzz.conf"));
    check(&c, kiosk_conf_parse(&c, (const char *)data, size, "fuzz.conf"));
    return 0;
}
