#!/usr/bin/env python3
"""Sixel in a real xterm (Debian's, started as `xterm -ti vt340`) under Xvfb:
the fixed scene's screenshot (xwd, read by ImageMagick) against the memory
backend's snapshot of the same scene, placed where the layout puts it, within
the sixel palette's tolerance; keys typed with xdotool reach getch with
Borland's codes; after 'q' and after SIGTERM xterm's modes are asked (DECRQM:
cursor visible, no mouse reporting, normal screen) and a command typed
afterwards runs.

usage: xtermterm.py SCENE      exit 77 when xterm, Xvfb, xdotool, xwd or convert is missing
Every wait is on a marker (the scene's log, a file) with a generous timeout;
screenshots are retried until the picture is there.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

TOOLS = ["xterm", "Xvfb", "xdotool", "xwd"]
missing = [t for t in TOOLS if not shutil.which(t)]
CONVERT = "/usr/bin/convert" if os.path.exists("/usr/bin/convert") else shutil.which("convert")
if missing or not CONVERT:
    print("missing %s: skipped" % (missing or ["convert"]))
    sys.exit(77)
SCENE = os.path.abspath(sys.argv[1])
TMP = tempfile.mkdtemp(prefix="xtermterm")
failures = []
procs = []
KEEP = os.environ.get("TERMTEST_KEEP")  # a directory: the screenshots are kept there


def check(cond, what):
    print(("ok: " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failures.append(what)


def wait(pred, timeout=30):
    end = time.time() + timeout
    while time.time() < end:
        if pred():
            return True
        time.sleep(0.1)
    return pred()


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except FileNotFoundError:
        return ""


def ppm(data):
    """(w, h, bytes) of a binary P6 file."""
    parts = []
    i = 0
    while len(parts) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            i = data.index(b"\n", i)
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        parts.append(data[i:j])
        i = j
    assert parts[0] == b"P6" and parts[3] == b"255"
    w, h = int(parts[1]), int(parts[2])
    return w, h, data[i + 1:i + 1 + w * h * 3]


# ---- the expected picture: the memory backend's snapshot of the scene ----
ref_path = os.path.join(TMP, "ref.ppm")
env = dict(os.environ, BGI_BACKEND="memory", BGI_SNAPSHOT=ref_path, BGI_INPUT="q")
env.pop("TERMTEST_LOG", None)
# 41 animation frames first: the last ones arrive as damaged bands, which must land in place
subprocess.run([SCENE, "41"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
rw, rh, ref = ppm(open(ref_path, "rb").read())
check((rw, rh) == (640, 480), "reference snapshot 640x480")

# ---- an X server of our own ----
r, w = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                        pass_fds=[w], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
procs.append(xvfb)
os.close(w)
num = b""
end = time.time() + 30
while not num.endswith(b"\n") and time.time() < end:
    c = os.read(r, 1)
    if not c:
        break
    num += c
os.close(r)
if not num.strip():
    print("Xvfb did not start: skipped")
    xvfb.kill()
    sys.exit(77)
XENV = dict(os.environ, DISPLAY=":" + num.decode().strip())
for k in ("BGI_BACKEND", "BGI_TERM_MODE", "COLORTERM", "TMUX", "BGI_INPUT", "BGI_SNAPSHOT"):
    XENV.pop(k, None)

MODES = r'''
import os, sys, termios, time, select
fd = os.open("/dev/tty", os.O_RDWR)
old = termios.tcgetattr(fd)
new = termios.tcgetattr(fd)
new[3] &= ~(termios.ICANON | termios.ECHO)
termios.tcsetattr(fd, termios.TCSANOW, new)
os.write(fd, b"\033[?25$p\033[?1003$p\033[?1006$p\033[?1049$p\033[c")
got = b""
end = time.time() + 10
while not got.endswith(b"c") and time.time() < end:
    if select.select([fd], [], [], 0.5)[0]:
        got += os.read(fd, 256)
termios.tcsetattr(fd, termios.TCSANOW, old)
open(sys.argv[1], "w").write(got.decode("latin1").replace("\033", "ESC"))
'''
open(os.path.join(TMP, "modes.py"), "w").write(MODES)


def xterm(tag, args=""):
    log = os.path.join(TMP, tag + ".log")
    modes = os.path.join(TMP, tag + ".modes")
    cmd = ("TERMTEST_LOG=%s BGI_BACKEND=term %s %s 2>%s/%s.err; python3 %s/modes.py %s; PS1='$ ' exec sh"
           % (log, SCENE, args, TMP, tag, TMP, modes))
    p = subprocess.Popen(["xterm", "-ti", "vt340", "-geometry", "120x45+0+0", "-fn", "fixed", "+sb",
                          "-bg", "black", "-fg", "white", "-b", "0", "-xrm", "XTerm*internalBorder: 0",
                          "-e", "sh", "-c", cmd], env=XENV, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    procs.append(p)
    return p, log, modes


def window():
    out = subprocess.run(["xdotool", "search", "--class", "xterm"], env=XENV, capture_output=True,
                         text=True).stdout.split()
    return out[-1] if out else None


def shot(win, name):
    xwd = os.path.join(TMP, name + ".xwd")
    with open(xwd, "wb") as f:
        if subprocess.run(["xwd", "-silent", "-id", win], env=XENV, stdout=f).returncode != 0:
            return None
    out = subprocess.run([CONVERT, xwd, "-depth", "8", "ppm:-"], capture_output=True).stdout
    if KEEP:
        subprocess.run([CONVERT, xwd, os.path.join(KEEP, name + ".png")])
    try:
        return ppm(out)
    except Exception:
        return None


def compare(img, ox, oy, tol):
    """Pixels of the 640x480 reference that differ by more than tol in a channel at (ox, oy)."""
    w, h, px = img
    bad = 0
    for y in range(rh):
        row = (oy + y) * w * 3 + ox * 3
        a = px[row:row + rw * 3]
        b = ref[y * rw * 3:(y + 1) * rw * 3]
        if len(a) < len(b):
            return rw * rh
        for i in range(0, rw * 3, 3):
            if abs(a[i] - b[i]) > tol or abs(a[i + 1] - b[i + 1]) > tol or abs(a[i + 2] - b[i + 2]) > tol:
                bad += 1
    return bad


def lines(log):
    return read(log).split("\n")


def usable(tag, modes, win):
    check(wait(lambda: read(modes).count("$y") == 4, 30), "%s: xterm answers about its modes: %r" %
          (tag, read(modes)))
    m = read(modes)
    check("ESC[?25;1$y" in m, "%s: cursor visible" % tag)
    check("ESC[?1003;2$y" in m and "ESC[?1006;2$y" in m, "%s: no mouse reporting" % tag)
    check("ESC[?1049;2$y" in m, "%s: normal screen" % tag)
    typed = os.path.join(TMP, tag.replace(" ", "-") + ".typed")
    subprocess.run(["xdotool", "windowfocus", "--sync", win], env=XENV)
    subprocess.run(["xdotool", "type", "--delay", "20", "echo ran > %s" % typed], env=XENV)
    subprocess.run(["xdotool", "key", "Return"], env=XENV)
    check(wait(lambda: read(typed) == "ran\n", 30), "%s: a command typed afterwards runs" % tag)


try:
    p, log, modes = xterm("run1", "41")
    check(wait(lambda: "ready 640 480" in lines(log), 60), "xterm: the scene starts")
    err = read(os.path.join(TMP, "run1.err"))
    check("sixel mode" in err, "xterm: sixel mode chosen: %r" % err)
    win = window()
    check(win is not None, "xterm: its window")
    # 120x45 cells of 6x13 (font "fixed"), no border: the picture at 40,43 at scale 1
    best = None
    for attempt in range(40):
        img = shot(win, "xterm-sixel")
        if img and img[0] >= 684 and img[1] >= 530:
            for dx, dy in ((0, 0), (1, 0), (0, 1), (1, 1), (-1, 0), (0, -1)):
                bad = compare(img, 40 + dx, 43 + dy, 8)
                if best is None or bad < best[0]:
                    best = (bad, dx, dy)
            if best[0] == 0:
                break
        time.sleep(0.25)
    check(best is not None and best[0] == 0,
          "xterm: the screenshot is the memory snapshot, placed at 40,43 (+-1 for xterm's "
          "window edge), within 8/255 per channel (%s pixels differ at offset %s)" %
          (best and best[0], best and best[1:]))
    if img:
        w, h, px = img
        outside = sum(1 for y in (10, 30, 560) for x in range(0, w, 7)
                      if px[(y * w + x) * 3:(y * w + x) * 3 + 3] != b"\0\0\0")
        check(outside == 0, "xterm: black around the picture (%d pixels not)" % outside)
    subprocess.run(["xdotool", "windowfocus", "--sync", win], env=XENV)
    subprocess.run(["xdotool", "key", "--delay", "50", "Up", "F1", "Home", "x", "Escape"], env=XENV)
    check(wait(lambda: "key 27 0" in lines(log), 30), "xterm: keys arrive")
    keys = [l for l in lines(log) if l.startswith("key")]
    check(keys == ["key 0 0", "key 72 0", "key 0 0", "key 59 0", "key 0 0", "key 71 0", "key 120 0",
                   "key 27 0"], "xterm: Borland codes for Up, F1, Home, x, a lone Esc: %s" % keys)
    subprocess.run(["xdotool", "key", "q"], env=XENV)
    check(wait(lambda: "closed 0 0" in lines(log), 30), "xterm: q ends the program")
    usable("after q", modes, win)
    p.terminate()
    p.wait(10)

    p, log, modes = xterm("run2")
    check(wait(lambda: "ready 640 480" in lines(log), 60), "sigterm: the scene starts")
    pid = int([l for l in lines(log) if l.startswith("pid")][0].split()[1])
    time.sleep(0.5)
    os.kill(pid, signal.SIGTERM)
    win = window()
    usable("after SIGTERM", modes, win)
    p.terminate()
    p.wait(10)
finally:
    for q in procs[::-1]:
        if q.poll() is None:
            q.kill()
            q.wait()

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
