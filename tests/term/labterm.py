#!/usr/bin/env python3
"""bgilab in real terminals: `bgilab kiosk` and `bgilab run NAME`, driven
with keys, against the memory backend's pictures of the same screens.
  xterm -ti vt340 (sixel) under Xvfb, two window sizes: the kiosk lays its
      screens out for the window (720x567 and 960x762 pixels), each screen's
      screenshot is the memory backend's --snapshot-dir picture at that size
      within the sixel palette's tolerance; then `bgilab run dda-line`
      stepped with Home, Right, Right; the terminal is usable afterwards
  tmux (symbols), two pane sizes: the kiosk fills the pane (800x480 and
      1280x800: a cell per 8x16 pixels), and every cell whose 8x16 pixels are
      of one colour in the memory backend's picture shows that colour; the
      pane is back to normal afterwards

usage: labterm.py BGILAB xterm|tmux   exit 77 when a tool is missing
"""
import os
import subprocess
import sys
import tempfile

import tmuxcells
import xterminal as xt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import shots  # noqa: E402

BGILAB, WHERE = os.path.abspath(sys.argv[1]), sys.argv[2]
check = xt.Checks()
# the kiosk's screens: (name, key pressed on it); the last Esc quits
KIOSK = [("menu", "Down"), ("menu-down", "Return"), ("form", "Return"), ("view", "Escape"),
         ("form-back", "Escape"), ("menu-back", "Escape")]
SCRIPT = {"Down": "{down}", "Return": "\r", "Escape": "\x1b", "Right": "{right}"}
# sixel in xterm's fixed 240 colours: the EGA colours within 10/255 (85 shows as 95)
SIXEL_TOL = 10
TMUXKEY = {"Down": "Down", "Return": "Enter", "Escape": "Escape", "Right": "Right"}


def memory_kiosk(size, tmp):
    """The memory backend's kiosk screens at size (w, h): one picture per key."""
    d = tempfile.mkdtemp(prefix="kiosk-%dx%d-" % size, dir=tmp)
    env = dict(os.environ, BGI_BACKEND="memory", BGI_SIZE="%dx%d" % size,
               BGI_INPUT="".join(SCRIPT[k] for _, k in KIOSK))
    subprocess.run([BGILAB, "kiosk", "--snapshot-dir", d], env=env, stdin=subprocess.DEVNULL,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
    return [shots.read_ppm(os.path.join(d, "%04d.ppm" % k)) for k in range(len(KIOSK))]


# ---------------------------------------------------------------- xterm

def xterm_argv(geo, cmd):
    """xterm in sixel mode (vt340), geo cells at 0,0, no border or scroll bar, running cmd."""
    return ["xterm", "-ti", "vt340", "-geometry", geo + "+0+0", "-fn", "fixed", "+sb", "-bg",
            "black", "-fg", "white", "-b", "0", "-xrm", "XTerm*internalBorder: 0", "-e", "sh",
            "-c", cmd]


def on_xterm():
    xt.need("xterm", "Xvfb", "xdotool", "xwd")
    x = xt.X(check, size="1100x900", tag="labterm-xterm")
    try:
        for geo, size in (("120x45", (720, 567)), ("160x60", (960, 762))):
            screens = memory_kiosk(size, x.tmp)
            check(all(s[:2] == size for s in screens), "memory kiosk at %dx%d: %d screens" %
                  (size + (len(screens),)))
            tag = "kiosk-" + geo
            cmd, err, modes = x.shell_cmd(tag, BGILAB + " kiosk")
            p, win = x.start_window(xterm_argv(geo, cmd), "xterm")
            if not check(win is not None, "%s: the window" % tag):
                continue
            check(xt.wait(lambda: "sixel mode" in xt.read(err), 60), "%s: sixel mode: %r" %
                  (tag, xt.read(err)))
            for k, (name, key) in enumerate(KIOSK):
                # the kiosk fills the window: its picture at 0,0
                bad, off, img = x.match(win, "%s-%d-%s" % (tag, k, name), screens[k], 0, 0, SIXEL_TOL,
                                        timeout=40)
                check(bad == 0, "%s: screen %d (%s) is the memory kiosk's at %dx%d (%s pixels "
                      "differ, offset %s)" % (tag, k, name, size[0], size[1], bad, off))
                x.keys(win, key)
            x.usable(tag + " after Esc", modes, win)
            x.stop(p)

        # bgilab run: the stepping view at 640x480, at first (the last step) and at step 2
        first = xt.memory_snapshot(BGILAB, ["run", "dda-line"], os.path.join(x.tmp, "run0.ppm"))
        ref = xt.memory_snapshot(BGILAB, ["run", "dda-line"], os.path.join(x.tmp, "run.ppm"),
                                 keys="{home}{right}{right}q")
        check(first != ref, "run dda-line: Home Right Right changes the memory backend's picture")
        cmd, err, modes = x.shell_cmd("run", BGILAB + " run dda-line")
        p, win = x.start_window(xterm_argv("120x45", cmd), "xterm")
        if not check(win is not None, "run dda-line: the window"):
            return
        # bgilab keeps the display's notice to itself unless opening fails: the picture says it
        bad, off, img = x.match(win, "run-dda-line-0", first, 40, 43, SIXEL_TOL, timeout=60)
        check(bad == 0, "run dda-line: the first screen is the memory backend's (%s pixels differ, "
              "offset %s)" % (bad, off))
        x.keys(win, "Home", "Right", "Right", delay=300)
        bad, off, img = x.match(win, "run-dda-line", ref, 40, 43, SIXEL_TOL, timeout=40)
        check(bad == 0, "run dda-line: after Home Right Right (step 2 of 6) the screenshot is the memory backend's "
              "(%s pixels differ, offset %s)" % (bad, off))
        x.keys(win, "q")
        x.usable("run after q", modes, win)
        x.stop(p)
    finally:
        x.close()


# ---------------------------------------------------------------- tmux


def on_tmux():
    if not xt.shutil.which("tmux"):
        print("tmux not installed: skipped")
        sys.exit(77)
    tmp = tempfile.mkdtemp(prefix="labterm-tmux")
    sock = "barebgi-lab-%d" % os.getpid()

    def tmux(*args):
        return subprocess.run(["tmux", "-L", sock, "-f", "/dev/null"] + list(args),
                              capture_output=True, text=True).stdout

    def tmux_status(*args):
        return subprocess.run(["tmux", "-L", sock, "-f", "/dev/null"] + list(args),
                              capture_output=True).returncode

    def cells():
        return tmuxcells.parse(tmux("capture-pane", "-e", "-N", "-p", "-t", "s"))

    def shown(cell):
        """A uniform cell's colour; the default colours are black (the backend's own)."""
        c = tmuxcells.shown(cell)
        return (0, 0, 0) if c is None else None if isinstance(c[0], str) else c

    def compare(pic, cols, rows):
        """(uniform cells, of which wrong, first wrong) of pic against the pane."""
        w, h, px = pic
        g = cells()
        n = bad = 0
        first = None
        for r in range(rows):
            for c in range(cols):
                colours = set()
                for yy in range(r * 16, r * 16 + 16):
                    o = (yy * w + c * 8) * 3
                    for xx in range(8):
                        colours.add(px[o + xx * 3:o + xx * 3 + 3])
                    if len(colours) > 1:
                        break
                if len(colours) != 1:
                    continue
                n += 1
                want = tuple(colours.pop())
                got = shown(g[r][c]) if r < len(g) and c < len(g[r]) else ("missing",)
                if got != want:
                    bad += 1
                    if first is None:
                        first = (c, r, g[r][c] if got != ("missing",) else None, want)
        return n, bad, first

    try:
        for cols, rows in ((100, 30), (160, 50)):
            size = (cols * 8, rows * 16)
            screens = memory_kiosk(size, tmp)
            tag = "tmux %dx%d" % (cols, rows)
            err = os.path.join(tmp, "err-%d" % cols)
            # kill-server returns before the old server is gone: a new-session
            # sent at once can reach the dying server and make no session
            # (the second size failed so in a loaded CI run); wait, check, retry.
            tmux("kill-server")
            xt.wait(lambda: tmux_status("has-session") != 0, 10)
            for attempt in range(3):
                tmux("new-session", "-d", "-s", "s", "-x", str(cols), "-y", str(rows),
                     "env BGI_BACKEND=term COLORTERM=truecolor %s kiosk 2>%s; echo EXITED $?; "
                     "exec sh" % (BGILAB, err))
                if xt.wait(lambda: tmux_status("has-session", "-t", "s") == 0, 10):
                    break
                print("note: tmux made no session (attempt %d)" % (attempt + 1), flush=True)
            tmux("set-option", "-t", "s", "window-size", "manual")
            for k, (name, key) in enumerate(KIOSK):
                res = [None]

                def ok():
                    res[0] = compare(screens[k], cols, rows)
                    return res[0][0] > 0 and res[0][1] == 0
                xt.wait(ok, 40)
                n, bad, first = res[0]
                check(n > cols * rows // 2 and bad == 0,
                      "%s: kiosk screen %d (%s) at %dx%d: %d of %d one-colour cells wrong (first %s)"
                      % (tag, k, name, size[0], size[1], bad, n, first))
                tmux("send-keys", "-t", "s", TMUXKEY[key])
            check(xt.wait(lambda: "EXITED 0" in tmux("capture-pane", "-p", "-t", "s"), 30),
                  "%s: Esc on the menu ends the kiosk (%r)" % (tag, xt.read(err)))
            check("symbols mode" in xt.read(err) and
                  "%dx%d cells for %dx%d" % ((cols, rows) + size) in xt.read(err),
                  "%s: symbols mode, the kiosk at %dx%d: %r" % ((tag,) + size + (xt.read(err),)))
            flags = tmux("display-message", "-p", "-t", "s",
                         "#{alternate_on}#{cursor_flag}#{mouse_any_flag}#{mouse_sgr_flag}").strip()
            check(flags == "0100", "%s: the pane is back: normal screen, cursor, no mouse (%s)" %
                  (tag, flags))
    finally:
        tmux("kill-server")


if WHERE == "xterm":
    on_xterm()
else:
    on_tmux()
check.exit()
