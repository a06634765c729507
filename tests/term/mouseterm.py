#!/usr/bin/env python3
"""The mouse in real terminals under Xvfb: xdotool moves the pointer to a
canvas pixel and clicks; the scene's WinBGIm calls (ismouseclick,
getmouseclick, then mousex/mousey) must give that pixel's coordinates.
  xterm   reports pixels (SGR 1016, which xterm 379 knows): the exact pixel
  mlterm  does not know 1016 (it answers DECRQM with 0): SGR 1006 cells,
          mapped to the canvas pixel under the cell's centre
each at scale 1 and scale 2 (two window sizes).

usage: mouseterm.py SCENE   exit 77 when xterm, mlterm, Xvfb, xdotool, xwd or convert is missing
"""
import os
import re
import sys

import xterminal as xt

SCENE = os.path.abspath(sys.argv[1])
xt.need("xterm", "mlterm", "Xvfb", "xdotool", "xwd")
check = xt.Checks()
x = xt.X(check, size="1500x1150", tag="mouseterm")


def xterm_argv(geo):
    return lambda cmd: ["xterm", "-ti", "vt340", "-geometry", geo + "+0+0", "-fn", "fixed", "+sb",
                        "-bg", "black", "-fg", "white", "-b", "0", "-xrm", "XTerm*internalBorder: 0",
                        "-e", "sh", "-c", cmd]


def mlterm_argv(geo):
    return lambda cmd: ["mlterm", "--geometry=%s+0+0" % geo, "--sbmod=none", "--border=0",
                        "--bg=black", "--fg=white", "--fontsize=14", "-e", "sh", "-c", cmd]


# name, argv, window class, reports in pixels, the scale the window gives
RUNS = [
    ("xterm 120x45", xterm_argv("120x45"), "xterm", True, 1),
    ("xterm 220x80", xterm_argv("220x80"), "xterm", True, 2),
    ("mlterm 120x40", mlterm_argv("120x40"), "mlterm", False, 1),
    ("mlterm 162x64", mlterm_argv("162x64"), "mlterm", False, 2),
]
# canvas pixels clicked: corners, the centre, odd ones
POINTS = [(0, 0), (639, 479), (320, 240), (101, 37), (555, 401)]

try:
    for name, argv_of, cls, pixels, want_scale in RUNS:
        tag = name.replace(" ", "-")
        log = os.path.join(x.tmp, tag + ".log")
        cmd, err, modes = x.shell_cmd(tag, SCENE, env="TERMTEST_LOG=" + log)
        p = x.start(argv_of(cmd))
        if not check(xt.wait(lambda: "ready 640 480" in xt.lines(log), 60), "%s: the scene starts" % name):
            x.stop(p)
            continue
        e = xt.read(err)
        m = re.search(r"(\d+)x(\d+) cells of (\d+)x(\d+) pixels, scale (\d+)", e)
        check(m is not None and int(m.group(5)) == want_scale, "%s: scale %d: %r" % (name, want_scale, e))
        win = x.window(cls)
        if not m or not win:
            x.stop(p)
            continue
        cols, rows, cw, ch, s = map(int, m.groups())
        ox, oy = (cols * cw - 640 * s) // 2, ((rows - 1) * ch - 5 - 480 * s) // 2
        want, got = [], []
        for lx, ly in POINTS:
            px, py = ox + lx * s + s // 2, oy + ly * s + s // 2
            if pixels:
                exp = (lx, ly)
            else:
                # the cell under the pointer, then the canvas pixel under its centre
                cx, cy = px // cw * cw + cw // 2, py // ch * ch + ch // 2
                exp = (min(639, max(0, (cx - ox) // s)), min(479, max(0, (cy - oy) // s)))
            n = len([l for l in xt.lines(log) if l.startswith("click")])
            x.click(win, px, py)
            xt.wait(lambda: len([l for l in xt.lines(log) if l.startswith("at")]) > n, 20)
            want += ["click %d %d" % exp, "at %d %d" % exp]
        got = [l for l in xt.lines(log) if l.startswith("click") or l.startswith("at")]
        check(got == want, "%s: %s reports, getmouseclick and mousex/mousey give %s (got %s)" %
              (name, "pixel (1016)" if pixels else "cell (1006)", want, got))
        x.keys(win, "q")
        check(xt.wait(lambda: "closed 0 0" in xt.lines(log), 30), "%s: q ends the program" % name)
        x.stop(p)
finally:
    x.close()
check.exit()
