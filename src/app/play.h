/* play.h - the interactive views (stepping grid, module play, compare). */
#ifndef BGILAB_PLAY_H
#define BGILAB_PLAY_H

#include "lab.h"

/* Keys as getch() gives them; extended keys are 256 + scan code. */
enum {
    KEY_ESC = 27, KEY_ENTER = 13, KEY_BACKSPACE = 8, KEY_TIMEOUT = -1,
    KEY_UP = 256 + 72, KEY_DOWN = 256 + 80, KEY_LEFT = 256 + 75, KEY_RIGHT = 256 + 77,
    KEY_HOME = 256 + 71, KEY_END = 256 + 79, KEY_PGUP = 256 + 73, KEY_PGDN = 256 + 81,
    KEY_F1 = 256 + 59
};

/* read_key - the next key, or KEY_TIMEOUT after idle_ms without one (0: wait forever). */
int read_key(unsigned idle_ms);
/* The idle timeout the views use (0 = none); the kiosk sets it. */
extern unsigned play_idle_ms;
/* Set whenever read_key returns KEY_TIMEOUT (the kiosk clears it before a
 * view, so a timeout deep inside a view still takes it back to the menu). */
extern int play_timed_out;
/* Test hook (bgilab kiosk --snapshot-dir DIR): when set, every read_key first
 * writes the visible page to DIR/0000.ppm, DIR/0001.ppm, ... */
extern const char *play_snapshot_dir;
/* Sets it to dir, an existing directory (never "": that would be /).
 * Returns 0, or -1 with why. */
int play_set_snapshot_dir(const char *dir, char *err, size_t errlen);

/* The step the stepping views open at (-1: the last; bgilab run --step K). */
extern int play_first_step;
/* play_module - the interactive view of a computed module until Esc (or
 * idle timeout). standalone: opens and closes graphics itself. */
int play_module(const struct lab_args *a, const struct lab_result *r, int standalone);
int play_compare(const struct lab_args *a, const struct lab_result *ra,
                 const struct lab_args *b, const struct lab_result *rb);
/* show_help - the module's aim, method and answers on screen, until a key. */
int show_help(const struct lab_module *m);

#endif
