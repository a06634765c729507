#!/usr/bin/env python3
"""Symbols mode in a real tmux: the fixed scene's cells (block characters and
their colours, from capture-pane -e) against what the canvas holds, resizing
(resize-window) re-centres the picture, shrinking shows the notice, and after
'q' and after SIGTERM the pane is back to normal (no alternate screen, cursor
visible, no mouse reporting) and a command typed afterwards runs.

usage: tmuxterm.py SCENE     exit 77 when tmux is not installed
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import tmuxcells

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import shots  # noqa: E402

if not shutil.which("tmux"):
    print("tmux not installed: skipped")
    sys.exit(77)
SCENE = sys.argv[1]
TMP = tempfile.mkdtemp(prefix="tmuxterm")
SOCK = None
LOG = os.path.join(TMP, "log")
failures = []

EGA = [(0, 0, 0), (0, 0, 170), (0, 170, 0), (0, 170, 170), (170, 0, 0), (170, 0, 170), (170, 85, 0),
       (170, 170, 170), (85, 85, 85), (85, 85, 255), (85, 255, 85), (85, 255, 255), (255, 85, 85),
       (255, 85, 255), (255, 255, 85), (255, 255, 255)]


def check(cond, what):
    print(("ok: " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failures.append(what)


def tmux(*args, check_rc=True):
    r = subprocess.run(["tmux", "-L", SOCK, "-f", "/dev/null"] + list(args), capture_output=True,
                       text=True)
    if check_rc and r.returncode != 0:
        raise RuntimeError("tmux %s: %s" % (args, r.stderr))
    return r.stdout


def log_lines():
    try:
        with open(LOG) as f:
            return f.read().split("\n")
    except FileNotFoundError:
        return []


def wait(pred, timeout=30):
    return shots.wait(pred, timeout, interval=0.05)


def cells():
    return tmuxcells.parse(tmux("capture-pane", "-e", "-N", "-p", "-t", "s"))


shown = tmuxcells.shown


def start(cols, rows, env="", err=None):
    global SOCK
    SOCK = "barebgi-test-%d-%d" % (os.getpid(), cols * 1000 + len(failures) + int(time.time() * 1000) % 100000)
    cmd = ("env TERMTEST_LOG=%s BGI_BACKEND=term COLORTERM=truecolor %s %s %s; "
           "echo EXITED $?; exec sh" % (LOG, env, SCENE, "2>" + TMP + "/err" if err is None else err))
    if os.path.exists(LOG):
        os.unlink(LOG)
    tmux("new-session", "-d", "-s", "s", "-x", str(cols), "-y", str(rows), cmd)
    tmux("set-option", "-t", "s", "window-size", "manual")
    return wait(lambda: any(l.startswith("ready") for l in log_lines()), 30)


def picture_ok(c0, what, r0=0):
    """The scene's cells with the picture's box at column c0 (row r0) of a 4x8-pixel-per-cell layout."""
    def got():
        g = cells()[r0:]
        return g if len(g) >= 60 and all(len(r) >= c0 + 160 for r in g[:60]) else None
    g = None
    if wait(lambda: got() is not None and shown(got()[5][c0 + 155]) == EGA[15], 20):
        g = got()
    check(g is not None, "%s: the pane holds the picture" % what)
    if g is None:
        return
    bad = [(r, c, shown(g[r][c0 + c]), EGA[c // 10]) for r in range(15) for c in range(160)
           if shown(g[r][c0 + c]) != EGA[c // 10] and not (c // 10 == 0 and shown(g[r][c0 + c]) is None)]
    check(not bad, "%s: 16 colour bars, each cell its exact colour (%d wrong, e.g. %s)" %
          (what, len(bad), bad[:3]))
    inside = [shown(g[r][c0 + c]) for r in range(21, 33) for c in range(100, 140)]
    check(all(x == EGA[2] for x in inside), "%s: the green bar's cells are green" % what)
    # row 20: pixels 160..163 black, 164..167 green: a half block
    half = [g[20][c0 + c] for c in range(101, 139)]
    okhalf = all((h[0] == "\u2584" and h[1] == EGA[2] and h[2] in (EGA[0], None)) or
                 (h[0] == "\u2580" and h[2] == EGA[2] and h[1] in (EGA[0], None)) for h in half)
    check(okhalf, "%s: the bar's top edge is a half block, green below: %r" % (what, half[:2]))
    # the white frame's left side: x = 8 is the first pixel of column 2
    frame = [g[r][c0 + 2] for r in range(19, 58)]
    check(all(f[1] == EGA[15] and f[0] != " " for f in frame), "%s: the frame's left side: %r" %
          (what, frame[:2]))
    disc = [shown(g[r][c0 + c]) for r in range(33, 42) for c in range(30, 50)]
    check(all(x == EGA[4] for x in disc), "%s: inside the red disc" % what)
    if c0 > 0:
        check(all(g[r][c] == (" ", None, None) for r in range(60) for c in range(c0)),
              "%s: nothing left of the picture" % what)


def reduced_ok(what):
    """80x24: the box is 64x24 cells from column 8; a bar of 40 pixels is 4
    cells, the bars' 120 rows are 6 cell rows: each its exact colour."""
    def bars():
        g = cells()
        if len(g) < 24 or any(len(r) < 72 for r in g[:6]):
            return None
        return [(r, c, shown(g[r][8 + c]), EGA[c // 4]) for r in range(6) for c in range(64)
                if shown(g[r][8 + c]) != EGA[c // 4] and not (c < 4 and shown(g[r][8 + c]) is None)]
    wait(lambda: bars() == [], 20)
    bad = bars()
    check(bad == [], "%s: 16 colour bars of 4 cells, each its exact colour (%s wrong, e.g. %s)" %
          (what, None if bad is None else len(bad), (bad or [])[:3]))
    g = cells()
    blank = (" ", None, None)
    check(all((g[r][c] if r < len(g) and c < len(g[r]) else blank) == blank
              for r in range(24) for c in list(range(8)) + list(range(72, 80))),
          "%s: nothing beside the picture" % what)


def pane(fmt):
    return tmux("display-message", "-p", "-t", "s", fmt).strip()


def usable(what):
    check(wait(lambda: "EXITED" in tmux("capture-pane", "-p", "-t", "s")), "%s: the program ended" % what)
    check(pane("#{alternate_on}") == "0", "%s: normal screen" % what)
    check(pane("#{cursor_flag}") == "1", "%s: cursor visible" % what)
    check(pane("#{mouse_any_flag}#{mouse_button_flag}#{mouse_standard_flag}#{mouse_sgr_flag}") == "0000",
          "%s: no mouse reporting left" % what)
    tmux("send-keys", "-t", "s", "echo typed-$((6*7))", "Enter")
    check(wait(lambda: "typed-42" in tmux("capture-pane", "-p", "-t", "s")),
          "%s: a command typed afterwards runs" % what)


NOTICE = "barebgi: readimagefile: no-such-image.png:"


def notices():
    """A library notice while the picture is shown, stderr the pane itself:
    the picture's cells stay as they were, the notice is on the free bottom
    row (160x64: the picture's 60 rows from row 2), and after the program
    (q, and SIGTERM) it is on the normal screen in full."""
    for how in ("q", "SIGTERM"):
        what = "notice, then %s" % how
        check(start(160, 64, err=""), "%s: the scene starts" % what)
        picture_ok(0, what, r0=2)
        before = cells()[:63]
        tmux("send-keys", "-t", "s", "n")
        check(wait(lambda: "key 110 0" in log_lines()), "%s: the key reached the program" % what)
        bottom = lambda: "".join(ch for ch, _, _ in cells()[63]) if len(cells()) > 63 else ""
        check(wait(lambda: bottom().startswith(NOTICE)), "%s: on the bottom row: %r" % (what, bottom()))
        after = cells()[:63]
        check(after == before, "%s: the picture's rows unchanged (%d rows differ)" %
              (what, sum(1 for a, b in zip(before, after) if a != b)))
        if how == "q":
            tmux("send-keys", "-t", "s", "q")
        else:
            os.kill(int([l for l in log_lines() if l.startswith("pid")][0].split()[1]), signal.SIGTERM)
        check(wait(lambda: "EXITED" in tmux("capture-pane", "-p", "-t", "s")), "%s: ended" % what)
        screen = tmux("capture-pane", "-p", "-t", "s")
        check(pane("#{alternate_on}") == "0" and NOTICE in screen,
              "%s: the notice on the normal screen: %r" % (what, screen.strip()[-300:]))
        tmux("kill-server", check_rc=False)


try:
    check(start(160, 60), "160x60: the scene starts")
    picture_ok(0, "160x60")
    tmux("resize-window", "-t", "s", "-x", "200", "-y", "60")
    picture_ok(20, "resized to 200x60")
    # the standard 80x24: the picture reduced to 64x24 cells (10x20 pixels each), centred
    tmux("resize-window", "-t", "s", "-x", "80", "-y", "24")
    reduced_ok("resized to 80x24")
    tmux("resize-window", "-t", "s", "-x", "30", "-y", "12")
    # the notice wrapped at the window's width: its words in order
    check(wait(lambda: "barebgi: the window is too small: 30x12 cells; 640x480 needs 40x15" in
               " ".join(tmux("capture-pane", "-p", "-t", "s").split())),
          "resized to 30x12: the notice, wrapped: %r" % tmux("capture-pane", "-p", "-t", "s"))
    tmux("resize-window", "-t", "s", "-x", "160", "-y", "60")
    picture_ok(0, "back to 160x60")
    tmux("send-keys", "-t", "s", "Up", "F1", "q")
    check(wait(lambda: "closed 0 0" in log_lines()), "keys: q ends the program")
    keys = [l for l in log_lines() if l.startswith("key")]
    check(keys == ["key 0 0", "key 72 0", "key 0 0", "key 59 0", "key 113 0"], "keys: %s" % keys)
    usable("after q")
    tmux("kill-server", check_rc=False)

    notices()

    check(start(160, 60), "sigterm: the scene starts")
    pid = int([l for l in log_lines() if l.startswith("pid")][0].split()[1])
    os.kill(pid, signal.SIGTERM)
    usable("after SIGTERM")
finally:
    tmux("kill-server", check_rc=False)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
