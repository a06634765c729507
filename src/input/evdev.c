/*
 * evdev.c - keyboards and pointers from /dev/input/event*, read by a thread.
 *
 * Why a thread: the quit chord must work even when the program loops
 * without calling us, and typing must not be lost while it computes. The
 * thread owns the devices; it turns key events into getch() bytes (kbd.c)
 * and writes them into a pipe whose read end is the "evdev" source of the
 * context, read by the program's thread in bgi_input_poll. Pointer events go
 * to the mouse state (mutex) and wake the poll through an eventfd, so that
 * handlers run on the program's thread (bgi_input_service).
 *
 * Devices: every event node with KEY_A..KEY_Z is a keyboard; one with
 * REL_X/REL_Y and BTN_LEFT, or ABS_X/ABS_Y, a pointer. BGI_INPUT_DEVICE
 * names one device instead. Nodes appearing later are picked up (inotify
 * on /dev/input: IN_CREATE, and IN_ATTRIB for when udev grants access).
 * While in graphics, keys must not reach the console: the console room
 * switches the VT keyboard off (K_OFF, bgi_console_keyboard_off()); when it
 * could not (no VT, BGI_CONSOLE=0), the devices are grabbed (EVIOCGRAB)
 * instead. BGI_INPUT_GRAB=0/1 overrides. A grab ends with our descriptor:
 * at close, or when the process dies however it dies. With the VT keyboard
 * off the kernel does not switch VTs either: Ctrl+Alt+Fn is done here.
 *
 * The quit chord (kbd.c) runs on this thread even when the program never
 * calls us: it restores the input state, sends SIGTERM to the process (the
 * console room's handler restores the VT and re-raises it), and if the
 * process still lives 2 s later restores the console itself and _exit()s.
 */
#include "config.h"

#if BAREBGI_HAVE_EVDEV

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <time.h>
#include <unistd.h>

#include "../base/log.h"
#include "../console/console.h"
#include "evdev.h"
#include "input_int.h"
#include "kbd.h"
#include "../console/restore.h"

#define MAX_DEVS 32

typedef struct evdev_dev {
    int fd;
    struct libevdev *dev;
    char path[64];
    bool kbd, pointer, absolute, grabbed;
    int abs_min[2], abs_max[2];
} evdev_dev;

struct bgi_evdev {
    pthread_t thread;
    bool running;
    int stop[2];  /* program -> thread: end */
    int keys[2];  /* thread -> program: getch bytes */
    int wake;     /* eventfd: mouse activity */
    int ino;      /* inotify on /dev/input, -1 */
    bool forced;  /* BGI_INPUT_DEVICE: no scanning, no hotplug */
    bool grab;
    bool told_eacces;
    evdev_dev devs[MAX_DEVS];
    int ndev;
    bgi_kbd kbd;
    bgi_mouse *mouse;
};

static uint64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u;
}

static bool is_keyboard(struct libevdev *d)
{
    for (unsigned c = KEY_Q; c <= KEY_M; c++) {
        bool letter = (c >= KEY_Q && c <= KEY_P) || (c >= KEY_A && c <= KEY_L) ||
                      (c >= KEY_Z && c <= KEY_M);
        if (letter && !libevdev_has_event_code(d, EV_KEY, c))
            return false;
    }
    return true;
}

static bool is_pointer(struct libevdev *d, bool *absolute)
{
    if (libevdev_has_event_code(d, EV_REL, REL_X) && libevdev_has_event_code(d, EV_REL, REL_Y) &&
        libevdev_has_event_code(d, EV_KEY, BTN_LEFT)) {
        *absolute = false;
        return true;
    }
    if (libevdev_has_event_code(d, EV_ABS, ABS_X) && libevdev_has_event_code(d, EV_ABS, ABS_Y) &&
        (libevdev_has_event_code(d, EV_KEY, BTN_TOUCH) || libevdev_has_event_code(d, EV_KEY, BTN_LEFT))) {
        *absolute = true;
        return true;
    }
    return false;
}

static void set_leds(bgi_evdev *e)
{
    for (int i = 0; i < e->ndev; i++)
        if (e->devs[i].kbd && libevdev_has_event_code(e->devs[i].dev, EV_LED, LED_CAPSL))
            libevdev_kernel_set_led_values(e->devs[i].dev, LED_CAPSL,
                                           e->kbd.caps ? LIBEVDEV_LED_ON : LIBEVDEV_LED_OFF, LED_NUML,
                                           e->kbd.num ? LIBEVDEV_LED_ON : LIBEVDEV_LED_OFF, -1);
}

/* Opens path if it is a keyboard or pointer. Returns 0, -ENOTSUP (neither),
 * or a negative errno. `loud`: say why in one line. */
static int add_device(bgi_evdev *e, const char *path, bool loud)
{
    for (int i = 0; i < e->ndev; i++)
        if (strcmp(e->devs[i].path, path) == 0)
            return 0;
    if (e->ndev >= MAX_DEVS)
        return -ENOSPC;
    int fd = open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0 && (errno == EACCES || errno == EROFS))
        fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC); /* LEDs are a nicety */
    if (fd < 0) {
        int err = errno;
        if (err == EACCES && !e->told_eacces) {
            bgi_log_error("input: %s: %s (add the user to the input group)", path, strerror(err));
            e->told_eacces = true;
        } else if (loud) {
            bgi_log_error("input: %s: %s", path, strerror(err));
        }
        return -err;
    }
    struct libevdev *d = NULL;
    int r = libevdev_new_from_fd(fd, &d);
    if (r < 0) {
        if (loud)
            bgi_log_error("input: %s: %s", path, strerror(-r));
        close(fd);
        return r;
    }
    evdev_dev *v = &e->devs[e->ndev];
    memset(v, 0, sizeof *v);
    v->kbd = is_keyboard(d);
    v->pointer = is_pointer(d, &v->absolute);
    if (!v->kbd && !v->pointer) {
        if (loud)
            bgi_log_error("input: %s (%s) is neither a keyboard nor a pointer", path,
                          libevdev_get_name(d));
        libevdev_free(d);
        close(fd);
        return -ENOTSUP;
    }
    v->fd = fd;
    v->dev = d;
    snprintf(v->path, sizeof v->path, "%s", path);
    if (v->absolute)
        for (int a = 0; a < 2; a++) {
            const struct input_absinfo *ai = libevdev_get_abs_info(d, a ? ABS_Y : ABS_X);
            v->abs_min[a] = ai ? ai->minimum : 0;
            v->abs_max[a] = ai ? ai->maximum : 0;
        }
    if (e->grab) {
        if (libevdev_grab(d, LIBEVDEV_GRAB) == 0) {
            v->grabbed = true;
            bgi_restore_grab(fd);
        } else if (loud) {
            bgi_log_error("input: %s: cannot grab: another program holds it", path);
        }
    }
    if (v->kbd && e->ndev == 0 && libevdev_has_event_code(d, EV_LED, LED_CAPSL)) {
        e->kbd.caps = libevdev_get_event_value(d, EV_LED, LED_CAPSL);
        e->kbd.num = libevdev_get_event_value(d, EV_LED, LED_NUML);
    }
    if (v->pointer && e->mouse) {
        pthread_mutex_lock(&e->mouse->lock);
        e->mouse->present = true;
        e->mouse->serial++;
        pthread_mutex_unlock(&e->mouse->lock);
    }
    bgi_log_debug("input: %s: %s (%s%s%s)", path, libevdev_get_name(d), v->kbd ? "keyboard" : "",
                  v->kbd && v->pointer ? ", " : "", v->pointer ? (v->absolute ? "touch" : "mouse") : "");
    e->ndev++;
    return 0;
}

static void remove_device(bgi_evdev *e, int i)
{
    evdev_dev *v = &e->devs[i];
    if (v->grabbed) {
        libevdev_grab(v->dev, LIBEVDEV_UNGRAB);
        bgi_restore_grab_done(v->fd);
    }
    libevdev_free(v->dev);
    close(v->fd);
    memmove(v, v + 1, (size_t)(e->ndev - i - 1) * sizeof *v);
    e->ndev--;
}

static int count(const bgi_evdev *e, bool kbd)
{
    int n = 0;
    for (int i = 0; i < e->ndev; i++)
        n += kbd ? e->devs[i].kbd : e->devs[i].pointer;
    return n;
}

static void scan(bgi_evdev *e)
{
    DIR *d = opendir("/dev/input");
    if (!d)
        return;
    struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        if (strncmp(de->d_name, "event", 5) != 0)
            continue;
        char path[64];
        snprintf(path, sizeof path, "/dev/input/%.40s", de->d_name);
        add_device(e, path, false);
    }
    closedir(d);
}

static void key_event(bgi_evdev *e, const struct input_event *ev)
{
    unsigned char out[2];
    bool quit, leds;
    int n = bgi_kbd_event(&e->kbd, ev->code, ev->value, out, &quit, &leds);
    if (quit)
        bgi_input_quit_now("evdev");
    if (leds)
        set_leds(e);
    if (e->kbd.switch_vt) {
        bgi_console_switch_vt(e->kbd.switch_vt);
        e->kbd.switch_vt = 0;
    }
    if (n > 0 && write(e->keys[1], out, (size_t)n) < 0) {
        /* pipe full (64 KiB of untaken keys): drop, as a full BIOS buffer beeped */
    }
}

static void pointer_event(bgi_evdev *e, evdev_dev *v, const struct input_event *ev)
{
    bgi_mouse *m = e->mouse;
    if (!m)
        return;
    bool woke = true;
    if (ev->type == EV_REL && (ev->code == REL_X || ev->code == REL_Y))
        bgi_mouse_motion_rel(m, ev->code == REL_X ? ev->value : 0, ev->code == REL_Y ? ev->value : 0);
    else if (ev->type == EV_ABS && (ev->code == ABS_X || ev->code == ABS_Y))
        bgi_mouse_motion_abs(m, ev->code == ABS_Y, ev->value, v->abs_min[ev->code == ABS_Y],
                             v->abs_max[ev->code == ABS_Y]);
    else if (ev->type == EV_KEY && ev->value != 2 &&
             (ev->code == BTN_LEFT || ev->code == BTN_TOUCH || ev->code == BTN_RIGHT ||
              ev->code == BTN_MIDDLE))
        bgi_mouse_button(m, ev->code == BTN_RIGHT ? 1 : ev->code == BTN_MIDDLE ? 2 : 0, ev->value,
                         now_ms());
    else
        woke = false;
    if (woke) {
        uint64_t one = 1;
        if (write(e->wake, &one, sizeof one) < 0) {
            /* counter saturated: the program is woken anyway */
        }
    }
}

static void read_device(bgi_evdev *e, int i)
{
    evdev_dev *v = &e->devs[i];
    struct input_event ev;
    int flag = LIBEVDEV_READ_FLAG_NORMAL;
    for (;;) {
        int r = libevdev_next_event(v->dev, flag, &ev);
        if (r == LIBEVDEV_READ_STATUS_SYNC) {
            /* SYN_DROPPED: take the state libevdev resynced, type nothing */
            if (flag == LIBEVDEV_READ_FLAG_NORMAL) /* said once: the qemu tests wait for it */
                bgi_log_debug("input: %s: SYN_DROPPED, resyncing", v->path);
            flag = LIBEVDEV_READ_FLAG_SYNC;
            if (ev.type == EV_KEY && v->kbd)
                bgi_kbd_sync(&e->kbd, ev.code, ev.value);
            continue;
        }
        if (r == -EAGAIN && flag == LIBEVDEV_READ_FLAG_SYNC) {
            flag = LIBEVDEV_READ_FLAG_NORMAL;
            continue;
        }
        if (r == -EAGAIN)
            return;
        if (r < 0) { /* -ENODEV: unplugged */
            bgi_log_debug("input: %s gone", v->path);
            remove_device(e, i);
            return;
        }
        if (ev.type == EV_KEY && v->kbd && ev.code < BTN_MISC)
            key_event(e, &ev);
        else if (v->pointer)
            pointer_event(e, v, &ev);
    }
}

static void hotplug(bgi_evdev *e)
{
    char buf[4096] __attribute__((aligned(__alignof__(struct inotify_event))));
    ssize_t n = read(e->ino, buf, sizeof buf);
    for (char *p = buf; n > 0 && p < buf + n;) {
        struct inotify_event *ie = (struct inotify_event *)p;
        if (ie->len && strncmp(ie->name, "event", 5) == 0) {
            char path[64];
            snprintf(path, sizeof path, "/dev/input/%.40s", ie->name);
            add_device(e, path, false);
        }
        p += sizeof *ie + ie->len;
    }
}

static void *reader(void *arg)
{
    bgi_evdev *e = arg;
    for (;;) {
        struct pollfd fds[MAX_DEVS + 2];
        int n = 0;
        fds[n++] = (struct pollfd){.fd = e->stop[0], .events = POLLIN};
        if (e->ino >= 0)
            fds[n++] = (struct pollfd){.fd = e->ino, .events = POLLIN};
        int first = n;
        for (int i = 0; i < e->ndev; i++)
            fds[n++] = (struct pollfd){.fd = e->devs[i].fd, .events = POLLIN};
        if (poll(fds, (nfds_t)n, -1) < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        if (fds[0].revents)
            break;
        /* devices first (indices stay valid), from the last: removal shifts */
        for (int i = n - 1; i >= first; i--)
            if (fds[i].revents)
                read_device(e, i - first);
        if (e->ino >= 0 && fds[1].revents)
            hotplug(e);
    }
    return NULL;
}

/* ---- the source the program's thread reads ---- */

static int keys_open(bgi_input_source *s, char *why, size_t whylen) { return 0; }
static void keys_close(bgi_input_source *s) {}
static int keys_fd(bgi_input_source *s) { return ((bgi_evdev *)s->priv)->keys[0]; }

static int keys_read(bgi_input_source *s, bgi_keyq *q)
{
    bgi_evdev *e = s->priv;
    unsigned room = bgi_keyq_room(q);
    unsigned char buf[512];
    int added = 0;
    while (room >= 2) {
        ssize_t n = read(e->keys[0], buf, room < sizeof buf ? room : sizeof buf);
        if (n <= 0)
            break;
        for (ssize_t i = 0; i < n; i++)
            bgi_keyq_put(q, buf[i]);
        added += (int)n;
        room -= (unsigned)n;
    }
    return added;
}

static const bgi_input_source_ops keys_ops = {
    .name = "evdev", .open = keys_open, .close = keys_close, .fd = keys_fd, .read = keys_read,
};

static int wake_fd(bgi_input_source *s) { return ((bgi_evdev *)s->priv)->wake; }
static int wake_read(bgi_input_source *s, bgi_keyq *q)
{
    uint64_t v;
    if (read(((bgi_evdev *)s->priv)->wake, &v, sizeof v) < 0) {
        /* nothing new */
    }
    return 0;
}

static const bgi_input_source_ops wake_ops = {
    .name = "mouse", .open = keys_open, .close = keys_close, .fd = wake_fd, .read = wake_read,
};

static bool env_true(const char *name, bool dflt)
{
    const char *v = getenv(name);
    if (!v || !*v)
        return dflt;
    return strcmp(v, "0") != 0 && strcasecmp(v, "no") != 0 && strcasecmp(v, "off") != 0;
}

static void attach(bgi_input *in, const bgi_input_source_ops *ops, bgi_evdev *e)
{
    if (in->nsrc >= (int)(sizeof in->src / sizeof in->src[0]))
        return;
    in->src[in->nsrc].ops = ops;
    in->src[in->nsrc].priv = e;
    in->nsrc++;
}

bgi_evdev *bgi_evdev_open(bgi_input *in, const bgi_keymap *km, bgi_mouse *mouse)
{
    bgi_evdev *e = calloc(1, sizeof *e);
    if (!e)
        return NULL;
    e->stop[0] = e->stop[1] = e->keys[0] = e->keys[1] = e->wake = e->ino = -1;
    e->mouse = mouse;
    bgi_kbd_init(&e->kbd, km);
    const char *chord = getenv("BGI_QUIT_CHORD");
    if (chord && bgi_kbd_set_quit_chord(&e->kbd, chord) < 0)
        bgi_log_error("input: BGI_QUIT_CHORD=%s: not a chord (e.g. ctrl+alt+backspace, none); "
                      "using ctrl+alt+backspace", chord);
    e->grab = env_true("BGI_INPUT_GRAB", !bgi_console_keyboard_off());

    const char *forced = getenv("BGI_INPUT_DEVICE");
    if (forced && *forced) {
        e->forced = true;
        add_device(e, forced, true);
    } else {
        scan(e);
    }
    if (count(e, true) == 0) {
        if (!e->forced)
            bgi_log_debug("input: no evdev keyboard");
        bgi_evdev_close(e);
        return NULL;
    }
    if (pipe2(e->stop, O_CLOEXEC) < 0 || pipe2(e->keys, O_CLOEXEC | O_NONBLOCK) < 0 ||
        (e->wake = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) < 0) {
        bgi_log_error("input: evdev: %s", strerror(errno));
        bgi_evdev_close(e);
        return NULL;
    }
    if (!e->forced) {
        e->ino = inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
        if (e->ino >= 0 && inotify_add_watch(e->ino, "/dev/input", IN_CREATE | IN_ATTRIB) < 0) {
            close(e->ino);
            e->ino = -1;
        }
    }
    /* the thread takes no signals: they go to the program's thread */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    int r = pthread_create(&e->thread, NULL, reader, e);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (r != 0) {
        bgi_log_error("input: evdev thread: %s", strerror(r));
        bgi_evdev_close(e);
        return NULL;
    }
    e->running = true;
    attach(in, &keys_ops, e);
    attach(in, &wake_ops, e);
    return e;
}

void bgi_evdev_detach(bgi_input *in, bgi_evdev *e)
{
    for (int i = 0; i < in->nsrc; i++)
        if (in->src[i].priv == e && (in->src[i].ops == &keys_ops || in->src[i].ops == &wake_ops)) {
            memmove(&in->src[i], &in->src[i + 1], (size_t)(in->nsrc - i - 1) * sizeof in->src[0]);
            in->nsrc--;
            i--;
        }
}

void bgi_evdev_close(bgi_evdev *e)
{
    if (!e)
        return;
    if (e->running) {
        if (write(e->stop[1], "x", 1) < 0) {
            /* cannot fail on a fresh pipe */
        }
        pthread_join(e->thread, NULL);
    }
    while (e->ndev > 0)
        remove_device(e, e->ndev - 1);
    int fds[] = {e->stop[0], e->stop[1], e->keys[0], e->keys[1], e->wake, e->ino};
    for (size_t i = 0; i < sizeof fds / sizeof fds[0]; i++)
        if (fds[i] >= 0)
            close(fds[i]);
    free(e);
}

#else /* no libevdev */

#include "evdev.h"

bgi_evdev *bgi_evdev_open(bgi_input *in, const bgi_keymap *km, bgi_mouse *mouse) { return NULL; }
void bgi_evdev_detach(bgi_input *in, bgi_evdev *e) {}
void bgi_evdev_close(bgi_evdev *e) {}

#endif
