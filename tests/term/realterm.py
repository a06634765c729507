#!/usr/bin/env python3
"""The terminal backend in a real X terminal under Xvfb, one of:
  xterm         Debian's xterm started as `xterm -ti vt340`: sixel
  kitty         Debian's kitty (OpenGL through Mesa's llvmpipe): the kitty graphics protocol
  mlterm        Debian's mlterm: sixel, a second implementation
  mlterm-iterm  mlterm again, which also shows iTerm2 inline images (OSC 1337): BGI_TERM_MODE=iterm
The fixed scene's screenshot against the memory backend's snapshot of the
same scene, placed where the layout rule puts it (centred in the text area
above the free bottom row, integer-scaled), within the protocol's colour
tolerance; black around it; keys typed with xdotool reach getch with
Borland's codes; after a small change ('m': only its damaged cells are sent)
the screenshot is the memory snapshot again; after 'q' and after SIGTERM the terminal's modes are asked
(DECRQM: cursor visible, no mouse reporting, normal screen) and a command
typed afterwards runs.

usage: realterm.py TERMINAL SCENE   exit 77 when the terminal, Xvfb, xdotool, xwd or convert is missing
"""
import os
import re
import signal
import sys
import time

import xterminal as xt

NAME, SCENE = sys.argv[1], os.path.abspath(sys.argv[2])


def xterm_argv(cmd):
    return ["xterm", "-ti", "vt340", "-geometry", "120x45+0+0", "-fn", "fixed", "+sb", "-bg", "black",
            "-fg", "white", "-b", "0", "-xrm", "XTerm*internalBorder: 0", "-e", "sh", "-c", cmd]


def kitty_argv(cmd):
    return ["kitty", "--config", "NONE", "-o", "font_size=10", "-o", "placement_strategy=top-left",
            "-o", "remember_window_size=no", "-o", "initial_window_width=800", "-o",
            "initial_window_height=600", "-o", "background=#000000", "-o", "foreground=#ffffff",
            "-o", "window_padding_width=0", "sh", "-c", cmd]


# 119 columns of 8 pixels: the picture starts 4 pixels into a cell (xterm's 120 of 6 too),
# so the cells at its left and right edges are covered only partly
def mlterm_argv(cmd):
    return ["mlterm", "--geometry=119x40+0+0", "--sbmod=none", "--border=0", "--bg=black",
            "--fg=white", "--fontsize=14", "-e", "sh", "-c", cmd]


# argv, window class, the mode the backend must choose, BGI_TERM_MODE, colour tolerance, env
TERMINALS = {
    # sixel in xterm's fixed 240 colours: the EGA colours within 10/255 (85 shows as 95)
    "xterm": (xterm_argv, "xterm", "sixel", None, 10, {}),
    # kitty gets the RGB exactly, but draws it as an OpenGL texture (here on
    # llvmpipe, Mesa's software renderer: Xvfb has no GPU), which leaves one
    # pixel column in about 120 at 95% of its colour (a texel edge): 12/255
    "kitty": (kitty_argv, "kitty", "kitty", None, 12, {"LIBGL_ALWAYS_SOFTWARE": "1"}),
    "mlterm": (mlterm_argv, "mlterm", "sixel", None, 10, {}),
    "mlterm-iterm": (mlterm_argv, "mlterm", "iterm", "iterm", 0, {}),
}
argv_of, CLASS, MODE, FORCE, TOL, TENV = TERMINALS[NAME]
xt.need(argv_of("")[0], "Xvfb", "xdotool", "xwd")
check = xt.Checks()
x = xt.X(check, tag="realterm-" + NAME)
# kitty keeps a cache and reads a config: ours, not the user's
TENV = dict(TENV, XDG_CACHE_HOME=os.path.join(x.tmp, "cache"),
            XDG_CONFIG_HOME=os.path.join(x.tmp, "config"))

# 41 animation frames first: the last ones arrive as damaged bands, which must land in place
ref = xt.memory_snapshot(SCENE, ["41"], os.path.join(x.tmp, "ref.ppm"))
check(ref[:2] == (640, 480), "reference snapshot 640x480")
# then 'm': a small change on the picture already shown, in its bottom right corner (the
# box's last cells, which the picture covers only partly, on the row above the free one)
ref_m = xt.memory_snapshot(SCENE, ["41"], os.path.join(x.tmp, "ref-m.ppm"), keys="mq")
check(ref_m[:2] == (640, 480) and ref_m != ref, "reference snapshot after 'm' differs")


def start(tag, args=""):
    log = os.path.join(x.tmp, tag + ".log")
    env = "TERMTEST_LOG=" + log + (" BGI_TERM_MODE=" + FORCE if FORCE else "")
    cmd, err, modes = x.shell_cmd(tag, "%s %s" % (SCENE, args), env=env)
    return x.start(argv_of(cmd), env=TENV), log, err, modes


def placement(err):
    """Where the layout rule puts the picture, from the cells the backend measured."""
    m = re.search(r"(\d+)x(\d+) cells of (\d+)x(\d+) pixels, scale (\d+)", err)
    if not m:
        return None
    cols, rows, cw, ch, s = map(int, m.groups())
    return (cols * cw - 640 * s) // 2, ((rows - 1) * ch - 5 - 480 * s) // 2, s


try:
    p, log, err, modes = start("run1", "41")
    check(xt.wait(lambda: "ready 640 480" in xt.lines(log), 60), "%s: the scene starts" % NAME)
    e = xt.read(err)
    check("in %s mode" % MODE in e, "%s: %s mode chosen: %r" % (NAME, MODE, e))
    win = x.window(CLASS)
    check(win is not None, "%s: its window" % NAME)
    at = placement(e)
    check(at is not None, "%s: the backend says its cells and scale" % NAME)
    if at and win:
        ox, oy, s = at
        want = xt.scaled(ref, s)
        bad, off, img = x.match(win, NAME + "-" + MODE, want, ox, oy, TOL)
        check(bad == 0, "%s: the screenshot is the memory snapshot at scale %d, placed at %d,%d "
              "(+-1), within %d/255 per channel (%s pixels differ at offset %s)" %
              (NAME, s, ox, oy, TOL, bad, off))
        if img:
            n = xt.black_outside(img, (ox - 1, oy - 1, want[0] + 2, want[1] + 2))
            check(n == 0, "%s: black around the picture (%d pixels not)" % (NAME, n))
    x.keys(win, "Up", "F1", "Home", "x", "Escape")
    check(xt.wait(lambda: "key 27 0" in xt.lines(log), 30), "%s: keys arrive" % NAME)
    keys = [l for l in xt.lines(log) if l.startswith("key")]
    check(keys == ["key 0 0", "key 72 0", "key 0 0", "key 59 0", "key 0 0", "key 71 0", "key 120 0",
                   "key 27 0"], "%s: Borland codes for Up, F1, Home, x, a lone Esc: %s" % (NAME, keys))
    x.keys(win, "m")
    check(xt.wait(lambda: "key 109 0" in xt.lines(log), 30), "%s: m arrives" % NAME)
    if at and win:
        bad, off, img = x.match(win, NAME + "-" + MODE + "-m", xt.scaled(ref_m, s), ox, oy, TOL)
        check(bad == 0, "%s: after a small change in the corner the screenshot is again the "
              "memory snapshot (%s pixels differ at offset %s)" % (NAME, bad, off))
        if img:
            n = xt.black_outside(img, (ox - 1, oy - 1, want[0] + 2, want[1] + 2))
            check(n == 0, "%s: still black around the picture (%d pixels not)" % (NAME, n))
    x.keys(win, "q")
    check(xt.wait(lambda: "closed 0 0" in xt.lines(log), 30), "%s: q ends the program" % NAME)
    x.usable(NAME + " after q", modes, win)
    x.stop(p)

    p, log, err, modes = start("run2")
    check(xt.wait(lambda: "ready 640 480" in xt.lines(log), 60), "%s sigterm: the scene starts" % NAME)
    pid = int([l for l in xt.lines(log) if l.startswith("pid")][0].split()[1])
    time.sleep(0.5)
    os.kill(pid, signal.SIGTERM)
    win = x.window(CLASS)
    x.usable(NAME + " after SIGTERM", modes, win)
    x.stop(p)
finally:
    x.close()
check.exit()
