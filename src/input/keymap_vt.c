/*
 * keymap_vt.c - reads the console's keymap (what loadkeys set) with
 * KDGKBENT, so that a German or French lab types its own layout.
 *
 * Kernel keymap tables are indexed by modifier bits: 0 plain, 1 Shift,
 * 2 AltGr, 3 Shift+AltGr: exactly our four layers.
 */
#include <errno.h>
#include <fcntl.h>
#include <linux/kd.h>
#include <linux/keyboard.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "../base/log.h"
#include "keymap.h"

/* A descriptor of a virtual console that answers keyboard ioctls, or -1. */
static int open_vt(void)
{
    static const char *const paths[] = {"/dev/tty", "/dev/tty0", "/dev/console"};
    for (size_t i = 0; i < sizeof paths / sizeof paths[0]; i++) {
        int fd = open(paths[i], O_RDONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0)
            continue;
        char type = 0;
        if (ioctl(fd, KDGKBTYPE, &type) == 0)
            return fd;
        close(fd);
    }
    return -1;
}

int bgi_keymap_from_fd(bgi_keymap *km, int fd)
{
    bgi_keymap k;
    memset(&k, 0, sizeof k);
    k.name = "console";
    int chars = 0;
    for (int layer = 0; layer < BGI_LAYERS; layer++) {
        for (int key = 0; key < BGI_KEYMAP_KEYS; key++) {
            struct kbentry e = {.kb_table = (unsigned char)layer, .kb_index = (unsigned char)key};
            if (ioctl(fd, KDGKBENT, &e) < 0)
                return -errno;
            if (e.kb_value == K_NOSUCHMAP)
                break; /* no such table (e.g. no AltGr layer) */
            bgi_keymap_set_kernel(&k, layer, key, e.kb_value);
            chars += k.map[layer][key] != 0;
        }
    }
    if (chars < 26) /* not a usable typing layout (empty, or holes in K_OFF mode) */
        return -ENOENT;
    *km = k;
    return 0;
}

void bgi_keymap_load(bgi_keymap *km)
{
    const char *env = getenv("BGI_KEYMAP");
    if (env && strcmp(env, "us") == 0) {
        bgi_keymap_us(km);
        return;
    }
    int fd = open_vt();
    int r = fd >= 0 ? bgi_keymap_from_fd(km, fd) : -ENOTTY;
    if (fd >= 0)
        close(fd);
    if (r < 0) {
        bgi_log_debug("input: console keymap not readable (%s), using US", strerror(-r));
        bgi_keymap_us(km);
    }
}
