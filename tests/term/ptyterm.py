#!/usr/bin/env python3
"""The terminal backend on a pseudo-terminal that plays a terminal: it answers
the backend's queries like xterm with sixel, like a plain VT220, or not at all,
types keys and mouse reports, resizes the window, and reads every byte the
program writes. Covers what a real terminal cannot be made to do on demand:
no answer, TERM=dumb, a pipe, a window too small, SIGTERM, SIGWINCH, the
frame rate; and what each protocol sends for an animation (the damaged
bands or cells only), the iTerm2 images decoded and composed where they were
placed, pixel for pixel against the memory backend, at scale 1 and 2.

usage: ptyterm.py SCENE   (the term-scene program)
Waits on the scene's log file and on output markers with generous timeouts;
never on a fixed sleep for a result.
"""
import base64
import fcntl
import os
import re
import select
import signal
import struct
import subprocess
import sys
import tempfile
import termios
import time

SCENE = sys.argv[1]
XTERM = b"\033[4;585;720t\033[6;13;6t\033[8;45;120t\033[?63;1;2;4;6;9;15;22c"
VT220 = b"\033[?62;1;2;6;9;15;22c"
ENTER = b"\033[?1049h"
LEAVE = b"\033[?25h\033[?1049l"
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)
    else:
        print("ok:", what, flush=True)


class Term:
    def __init__(self, env, args=(), answer=XTERM, size=(45, 120, 720, 585), stdout_pipe=False,
                 delay_answer=0.0):
        self.tmp = tempfile.mkdtemp(prefix="ptyterm")
        self.log = os.path.join(self.tmp, "log")
        self.errpath = os.path.join(self.tmp, "err")
        self.master, self.slave = os.openpty()
        self.resize(*size)
        self.saved = termios.tcgetattr(self.slave)
        e = dict(os.environ)
        for k in ("BGI_BACKEND", "BGI_TERM_MODE", "COLORTERM", "TMUX", "TERM_PROGRAM", "KITTY_WINDOW_ID",
                  "BGI_INPUT", "BGI_SNAPSHOT", "DISPLAY", "WAYLAND_DISPLAY", "VTE_VERSION"):
            e.pop(k, None)
        e.update(TERM="xterm", TERMTEST_LOG=self.log, BGI_CONSOLE="0")
        e.update(env)
        slave = self.slave

        def ctty():
            os.setsid()
            fcntl.ioctl(slave, termios.TIOCSCTTY, 0)
            # as a terminal's shell would start it, not with what this test
            # inherited (under nohup SIGHUP arrives ignored, and the library
            # rightly leaves an inherited SIG_IGN alone: "hangup" failed so)
            for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
                signal.signal(s, signal.SIG_DFL)

        self.err = open(self.errpath, "w")
        self.out = bytearray()  # grows by appends: MBs of kitty frames stay linear
        self.answer = answer
        self.delay_answer = delay_answer
        self.answered = False
        self.t0 = time.time()
        self.p = subprocess.Popen([SCENE] + list(args), stdin=slave,
                                  stdout=subprocess.PIPE if stdout_pipe else slave, stderr=self.err,
                                  env=e, preexec_fn=ctty, close_fds=True)

    def resize(self, rows, cols, xpix=0, ypix=0):
        fcntl.ioctl(self.master, termios.TIOCSWINSZ, struct.pack("HHHH", rows, cols, xpix, ypix))

    def pump(self, t=0.05):
        r, _, _ = select.select([self.master], [], [], t)
        if r:
            try:
                d = os.read(self.master, 1 << 16)
            except OSError:
                d = b""
            self.out += d
        if not self.answered and b"\033[c" in self.out:
            self.answered = True
            if self.answer:
                if self.delay_answer:
                    time.sleep(self.delay_answer)
                os.write(self.master, self.answer)

    def lines(self):
        try:
            with open(self.log) as f:
                return f.read().split("\n")
        except FileNotFoundError:
            return []

    def wait(self, pred, timeout=20):
        end = time.time() + timeout
        while time.time() < end:
            self.pump()
            if pred():
                return True
            if self.p.poll() is not None:
                self.pump(0.2)
                return pred()
        return False

    def wait_log(self, text, timeout=20):
        return self.wait(lambda: any(l.startswith(text) for l in self.lines()), timeout)

    def type(self, b):
        os.write(self.master, b)

    def finish(self, timeout=20):
        end = time.time() + timeout
        while self.p.poll() is None and time.time() < end:
            self.pump()
        if self.p.poll() is None:
            self.p.kill()
        self.p.wait()
        for _ in range(5):
            self.pump(0.05)
        self.err.close()
        with open(self.errpath) as f:
            self.stderr = f.read()
        return self.p.returncode

    def restored(self):
        now = termios.tcgetattr(self.slave)
        return now[3] & (termios.ICANON | termios.ECHO) == self.saved[3] & (termios.ICANON | termios.ECHO) \
            and now[0] == self.saved[0]


def after(out, marker):
    i = out.rfind(marker)
    return out[i + len(marker):] if i >= 0 else None


# 1. sixel terminal: one frame for a program that draws once, keys, mouse, restore at exit
t = Term({"BGI_BACKEND": "term"})
check(t.wait_log("ready"), "sixel: the scene starts")
check(t.answered, "sixel: the backend asked the terminal")
t.wait(lambda: t.out.count(b"\033P") >= 1, 5)
check(t.out.count(b"\033P") == 1, "sixel: a program that draws once costs one frame (%d)" % t.out.count(b"\033P"))
check(ENTER in t.out and b"\033[?1003h\033[?1006h" in t.out, "sixel: alternate screen, mouse reporting on")
t.type(b"\033[A\033OP\033[15~x")
check(t.wait_log("key 120"), "sixel: keys reach getch")
keys = [l for l in t.lines() if l.startswith("key")]
check(keys == ["key 0 0", "key 72 0", "key 0 0", "key 59 0", "key 0 0", "key 63 0", "key 120 0"],
      "sixel: Borland codes for Up, F1, F5, x: %s" % keys)
# xterm 120x45 cells of 6x13: the picture at pixel 40,43; cell 47,10 has its centre at 279,123
t.type(b"\033[<0;47;10M\033[<0;47;10m")
check(t.wait_log("click"), "sixel: a mouse click arrives")
check("click 239 80" in t.lines(), "sixel: the click at the canvas pixel under the cell: %s" %
      [l for l in t.lines() if l.startswith("click")])
t.type(b"q")
rc = t.finish()
check(rc == 0 and "closed 0 0" in t.lines(), "sixel: the program ends normally (%s)" % rc)
check(t.out.endswith(LEAVE), "sixel: the terminal's modes are undone last: %r" % t.out[-60:])
check(b"\033[?1003l" in after(t.out, b"\033\\") and b"\033[?1006l" in after(t.out, b"\033\\"),
      "sixel: mouse reporting off at exit")
check(t.restored(), "sixel: line editing and echo back at exit")
check("sixel mode" in t.stderr and "xterm" in t.stderr, "sixel: the notice says which: %r" % t.stderr)

# 2. SIGTERM: restored, then the default action
t = Term({"BGI_BACKEND": "term"})
check(t.wait_log("ready"), "sigterm: the scene starts")
t.wait(lambda: b"\033\\" in t.out, 5)
t.p.send_signal(signal.SIGTERM)
rc = t.finish()
check(rc == -signal.SIGTERM, "sigterm: ended by the signal (%s)" % rc)
check(t.out.endswith(LEAVE) and b"\033[?1006l" in t.out, "sigterm: modes undone: %r" % t.out[-60:])
check(t.restored(), "sigterm: line editing and echo back")

# a crash (SIGSEGV), SIGHUP (the SSH connection dropped) and Ctrl+C typed (the
# terminal keeps ISIG: SIGINT): restored too
for how, sig in (("crash", signal.SIGSEGV), ("hangup", signal.SIGHUP), ("interrupt", signal.SIGINT)):
    t = Term({"BGI_BACKEND": "term"})
    check(t.wait_log("ready"), "%s: the scene starts" % how)
    t.wait(lambda: b"\033\\" in t.out, 5)
    if sig == signal.SIGSEGV:
        t.type(b"c")
    elif sig == signal.SIGINT:
        t.type(b"\x03")
    else:
        t.p.send_signal(sig)
    rc = t.finish()
    # under ASan its own SEGV handler (chained after ours) reports and exits 1
    asan = sig == signal.SIGSEGV and rc == 1 and "AddressSanitizer" in t.stderr
    check(rc == -sig or asan, "%s: ended by the signal (%s)" % (how, rc))
    check(t.out.endswith(LEAVE) and b"\033[?1003l" in t.out, "%s: modes undone" % how)
    check(t.restored(), "%s: line editing and echo back" % how)

# 3. a terminal that answers nothing: symbols mode after the short timeout, no hang
t = Term({"BGI_BACKEND": "term"}, answer=None, size=(60, 160, 0, 0))
start = time.time()
check(t.wait_log("ready", 10), "silent: the scene starts")
check(time.time() - start < 8, "silent: no hang (%.1f s)" % (time.time() - start))
t.type(b"q")
t.finish()
check("no answer to the terminal queries" in t.stderr and "symbols mode" in t.stderr,
      "silent: the notice says why: %r" % t.stderr)
check(b"\033P" not in t.out and "\u2580".encode() in t.out or b"\033[48;" in t.out or b"\033[4" in t.out,
      "silent: drawn in symbols")
check(t.out.endswith(LEAVE) and t.restored(), "silent: restored")

# 4. a plain VT220: no sixel in DA1, 256 colours by TERM: symbols in 256 colours
t = Term({"BGI_BACKEND": "term", "TERM": "xterm-256color"}, answer=VT220, size=(60, 160, 0, 0))
check(t.wait_log("ready"), "vt220: the scene starts")
t.type(b"q")
t.finish()
check("symbols mode (256 colours" in t.stderr, "vt220: symbols, 256 colours: %r" % t.stderr)
check(re.search(rb"\033\[[34]8;5;\d+", t.out) is not None and b"38;2;" not in t.out,
      "vt220: 256-colour sequences only")
t = Term({"BGI_BACKEND": "term", "TERM": "xterm-256color", "COLORTERM": "truecolor"}, answer=VT220,
         size=(60, 160, 0, 0))
check(t.wait_log("ready"), "truecolour: the scene starts")
t.type(b"q")
t.finish()
check("24-bit colour" in t.stderr and b"\033[48;2;0;0;170m" in t.out, "truecolour: blue is 0,0,170")
t = Term({"BGI_BACKEND": "term", "TERM": "vt100"}, answer=VT220, size=(60, 160, 0, 0))
check(t.wait_log("ready"), "16 colours: the scene starts")
t.type(b"q")
t.finish()
check("16 colours" in t.stderr and b"38;5;" not in t.out and b"38;2;" not in t.out,
      "vt100: 16 colours: %r" % t.stderr)

# iTerm2 answers no query that names its images: chafa's database (TERM_PROGRAM=iTerm.app)
# decides, when the answers name neither sixel nor kitty
t = Term({"BGI_BACKEND": "term", "TERM_PROGRAM": "iTerm.app", "TERM": "xterm-256color"},
         answer=b"\033[4;585;720t\033[6;13;6t\033[8;45;120t\033[?62;22c")
check(t.wait_log("ready"), "iterm db: the scene starts")
t.type(b"q")
t.finish()
check("in iterm mode (chafa's terminal database: iTerm2 images)" in t.stderr and
      b"\033]1337;File=inline=1;width=108;height=38;" in t.out,
      "iterm db: iTerm2 images from chafa's database: %r" % t.stderr)

# 5. BGI_TERM_MODE overrides what the terminal said; a wrong value is refused and said
t = Term({"BGI_BACKEND": "term", "BGI_TERM_MODE": "symbols"}, size=(60, 160, 720, 585))
check(t.wait_log("ready"), "override: the scene starts")
t.type(b"q")
t.finish()
check(b"\033P" not in t.out and "symbols mode" in t.stderr and "BGI_TERM_MODE=symbols" in t.stderr,
      "override: symbols in a sixel terminal")
t = Term({"BGI_BACKEND": "term", "BGI_TERM_MODE": "sixels-please"})
t.finish()
check("initgraph-failed -2 0" in t.lines() and "BGI_TERM_MODE=sixels-please: unknown" in t.stderr,
      "override: a wrong BGI_TERM_MODE is an error: %r" % t.stderr)
check(ENTER not in t.out, "override: nothing drawn")

# 6. TERM=dumb: auto goes on to memory, saying why; explicit term fails
t = Term({"TERM": "dumb", "BGI_SIZE": "64x48"})
t.finish(60)
check("term: TERM=dumb" in t.stderr, "dumb: the notice: %r" % t.stderr)
check("ready 64 48" in t.lines(), "dumb: the program runs on the memory backend")
check(b"\033" not in t.out, "dumb: no escape sequence written: %r" % t.out[:80])
t = Term({"TERM": "dumb", "BGI_BACKEND": "term"})
t.finish()
check("initgraph-failed -2 0" in t.lines() and b"\033" not in t.out, "dumb: explicit term fails cleanly")

# 7. output to a pipe: memory backend, nothing written to the pipe
t = Term({"BGI_SIZE": "64x48"}, stdout_pipe=True)
piped = t.p.stdout.read()
t.finish(60)
check("term: standard output is not a terminal" in t.stderr, "pipe: the notice: %r" % t.stderr)
check("ready 64 48" in t.lines() and b"\033" not in piped and b"\033" not in t.out,
      "pipe: memory backend, no escapes anywhere")

# 8. the standard 80x24 (no pixel size known): the picture, reduced, and said so
t = Term({"BGI_BACKEND": "term"}, answer=VT220, size=(24, 80, 0, 0))
check(t.wait_log("ready"), "80x24: the scene starts")
t.type(b"q")
t.finish()
check("64x24 cells for 640x480: reduced, thin lines may fade; 80x30 cells show every pixel" in
      t.stderr, "80x24: the notice: %r" % t.stderr)
check(b"\033[1;9H" in t.out and b"\033[24;9H" in t.out and t.out.endswith(LEAVE),
      "80x24: the picture's 24 rows from column 9, then restored")

# 9. a window too small: said at open (auto: memory); shrinking while running shows a notice
t = Term({"BGI_BACKEND": "term"}, size=(12, 40, 240, 156))
t.finish()
check("too small for 640x480: it needs 44x15" in t.stderr, "small: the notice: %r" % t.stderr)
check(ENTER not in t.out and "initgraph-failed -2 0" in t.lines(), "small: nothing drawn")
t = Term({"BGI_BACKEND": "term"}, answer=VT220, size=(60, 160, 0, 0))
check(t.wait_log("ready"), "shrink: the scene starts")
n = len(t.out)
t.resize(12, 36)
check(t.wait(lambda: b"36x12 cells; 640x480 needs 40x15" in t.out[n:]),
      "shrink: the notice in the window (its second line)")
n = len(t.out)
t.resize(60, 200)
# bigger again: the picture, 160 cells wide from column 21
check(t.wait(lambda: b"\033[1;21H" in t.out[n:] and b"\033[60;21H" in t.out[n:]),
      "grow: the picture again, centred")
t.type(b"q")
t.finish()
check(t.out.endswith(LEAVE), "shrink: restored")

# 10. restorecrtmode: the normal screen with the program's text; setgraphmode: back
t = Term({"BGI_BACKEND": "term"}, answer=VT220, size=(60, 160, 0, 0))
check(t.wait_log("ready"), "crt: the scene starts")
n = len(t.out)
t.type(b"r")
check(t.wait(lambda: b"TEXTMODE" in t.out[n:]), "crt: printf shows in text mode")
seg = t.out[n:]
check(seg.find(b"\033[?1049l") >= 0 and seg.find(b"\033[?1049l") < seg.find(b"TEXTMODE"),
      "crt: the normal screen before the text")
n = len(t.out)
t.type(b"g")
check(t.wait(lambda: ENTER in t.out[n:] and b"\033[1;1H" in t.out[n:]), "crt: graphics again, redrawn")
n = len(t.out)
t.type(b"p")
check(t.wait_log("key 112"), "textlayer: the key")
check(t.wait(lambda: b"\033[1;1H" in t.out[n:]), "textlayer: printf drew on the picture")
check(b"hello" not in t.out[n:], "textlayer: not as terminal text")
# scanf on the graphics screen: the typed digits echoed into the picture, not as text
n = len(t.out)
t.type(b"s")
check(t.wait_log("key 115"), "textlayer scanf: the key")
t.type(b"42\r")
check(t.wait_log("scanf 42"), "textlayer scanf: 42 read: %s" % t.lines()[-3:])
check(t.wait(lambda: b"\033[1;" in t.out[n:], 10),
      "textlayer scanf: the echo drew on the picture's top row: %r" % t.out[n:][:200])
# a lone Esc (no sequence follows) is Borland's 27
t.type(b"\033")
check(t.wait_log("key 27", 10), "lone Esc: key 27: %s" % t.lines()[-2:])
t.type(b"q")
t.finish()

# 11. animation: at most ~30 frames a second, each only the damaged band
t = Term({"BGI_BACKEND": "term"}, args=["400"])
check(t.wait_log("ready", 30), "anim: the animation plays")
elapsed = time.time() - t.t0
t.type(b"q")
t.finish()
dcs = [m.start() for m in re.finditer(rb"\033P", t.out)]
# each sixel image's size from its raster attributes ("Pan;Pad;Ph;Pv: pixels)
sizes = []
for s in dcs:
    m = re.compile(rb'"\d+;\d+;(\d+);(\d+)').search(t.out, s, s + 40)
    sizes.append(int(m.group(1)) * int(m.group(2)) if m else None)
check(2 <= len(dcs) <= elapsed / 0.033 + 3, "anim: %d frames in %.2f s" % (len(dcs), elapsed))
check(len(sizes) >= 2 and None not in sizes and max(sizes[1:]) * 10 < sizes[0],
      "anim: frames after the first are bands (%s of %s pixels)" % (sizes[1:4], sizes[0] if sizes else 0))

# 12. kitty animation: the picture is a stack of images of 4 cell rows; a
# frame after the first replaces only the bands it touches (the image under
# the cursor deleted, d=C), the others stay; all go at the start and the end
# (d=A). 100 frames: the first frame alone is 1.7 MB through the pty.
t = Term({"BGI_BACKEND": "term", "BGI_TERM_MODE": "kitty"}, args=["100"])
check(t.wait_log("ready", 90), "kitty anim: the animation plays")
t.type(b"q")
t.finish(60)
imgs = [(m.start(), int(m.group(1)), int(m.group(2))) for m in
        re.finditer(rb"\033_Ga=T,f=\d+,s=(\d+),v=(\d+)", t.out)]
every = [m.start() for m in re.finditer(rb"\033_Ga=d,d=A\033", t.out)]
replaced = [m.start() for m in re.finditer(rb"\033_Ga=d,d=C\033", t.out)]
first = [i for i in imgs if not replaced or i[0] < replaced[0]]
# xterm 120x45 cells of 6x13: the 640x480 picture's box is 108x38 cells, 10 bands
check(len(imgs) > 10 and all(w == 648 for _, w, _ in imgs) and imgs[0][2] == 52,
      "kitty anim: images of the box's width, 4 rows (52 pixels) high: %s" % imgs[:3])
check(len(first) == 10 and len(replaced) >= 2 and len(replaced) == len(imgs) - len(first),
      "kitty anim: the first frame is 10 bands, each later image replaces one (%d, %d of %d)" %
      (len(first), len(replaced), len(imgs)))
check(len(every) == 2 and every[0] < imgs[0][0] and every[1] > imgs[-1][0] and t.out.endswith(LEAVE),
      "kitty anim: all images deleted before the first frame and at the end (%d)" % len(every))

# 13. iTerm2 animation: the first frame is the whole box as one image; a frame
# after it sends only the damaged cells, widened to the tiles of a grid of at
# most 16x16 over the box (term.h, BGI_TERM_ITERM_GRID), as one image placed
# at the cursor. The images pasted where they were placed, at the size they
# were given in cells, must be the memory backend's picture exactly; at scale
# 1 and 2, the picture starting inside a cell both ways (cells it covers partly).
ITERM_IMG = re.compile(rb"\033\[(\d+);(\d+)H\033\]1337;File=inline=1;width=(\d+);height=(\d+);"
                       rb"preserveAspectRatio=0:([A-Za-z0-9+/=]*)\a")


def tiff_rgba(data):
    """(w, h, RGBA bytes) of the uncompressed one-strip little-endian TIFF chafa writes."""
    if data[:4] != b"II*\0":
        return None
    ifd = struct.unpack_from("<I", data, 4)[0]
    tags = {}
    for i in range(struct.unpack_from("<H", data, ifd)[0]):
        tag, typ, _, val = struct.unpack_from("<HHII", data, ifd + 2 + 12 * i)
        tags[tag] = val & 0xffff if typ == 3 else val
    w, h, off = tags.get(256), tags.get(257), tags.get(273)
    if tags.get(277) != 4 or tags.get(259, 1) != 1 or None in (w, h, off):
        return None
    return w, h, data[off:off + w * h * 4]


snap = os.path.join(tempfile.mkdtemp(prefix="ptyterm"), "ref.ppm")
e = dict(os.environ, BGI_BACKEND="memory", BGI_SNAPSHOT=snap, BGI_INPUT="q")
e.pop("TERMTEST_LOG", None)
subprocess.run([SCENE, "100"], env=e, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
               timeout=120)
with open(snap, "rb") as f:
    ref_px = f.read()[-640 * 480 * 3:]


def iterm_geometry(cols, rows, cw, ch):
    """Where the layout rule (term-layout.c) puts the picture: integer scale,
    centred above the free bottom row and the 5 pixels kept for sixel."""
    ww, wh = cols * cw, (rows - 1) * ch - 5
    s = min(ww // 640, wh // 480)
    x, y = (ww - 640 * s) // 2, (wh - 480 * s) // 2
    g = dict(cols=cols, rows=rows, cw=cw, ch=ch, s=s, c0=x // cw, px=x % cw, r0=y // ch, py=y % ch)
    g.update(nc=-(-(g["px"] + 640 * s) // cw), nr=-(-(g["py"] + 480 * s) // ch))
    g.update(tw=-(-g["nc"] // 16), th=-(-g["nr"] // 16))
    return g


def iterm_images(out):
    return [(int(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4)), m.group(5))
            for m in ITERM_IMG.finditer(out)]


def iterm_compose(tag, imgs, g):
    """Pastes the images where they were placed; checks each is given in cells
    at exactly its pixel size, on the tile grid, above the bottom row, that
    the picture is the memory one and the box's cells beside it black."""
    cols, rows, cw, ch, s = g["cols"], g["rows"], g["cw"], g["ch"], g["s"]
    r0, c0, nr, nc, tw, th = g["r0"], g["c0"], g["nr"], g["nc"], g["tw"], g["th"]
    W, H = cols * cw, rows * ch
    screen = bytearray(W * H * 3)
    exact = True
    for row, col, w, h, b64 in imgs:
        img = tiff_rgba(base64.b64decode(b64))
        if not img or img[:2] != (w * cw, h * ch) or row + h - 1 > rows - 1 or col + w - 1 > cols:
            exact = False  # stretched by the terminal, or off the screen (or onto its last row)
            print("%s: image at %d,%d of %dx%d cells is %s" % (tag, row, col, w, h, img and img[:2]))
            continue
        br, bc = row - 1 - r0, col - 1 - c0
        if br % th or bc % tw or ((br + h) % th and br + h != nr) or ((bc + w) % tw and bc + w != nc):
            exact = False  # not on the tile grid
            print("%s: image at %d,%d of %dx%d cells is off the grid" % (tag, row, col, w, h))
        iw, ih, rgba = img
        for yy in range(ih):
            at = (((row - 1) * ch + yy) * W + (col - 1) * cw) * 3
            src = rgba[yy * iw * 4:(yy + 1) * iw * 4]
            line = bytearray(iw * 3)
            line[0::3], line[1::3], line[2::3] = src[0::4], src[1::4], src[2::4]
            screen[at:at + iw * 3] = line
    check(exact, "%s: every image is given in cells at exactly its pixel size, on the grid of %dx%d"
          "-cell tiles, above the bottom row" % (tag, tw, th))
    ox, oy, bad = c0 * cw + g["px"], r0 * ch + g["py"], 0
    for yy in range(480 * s):
        want = ref_px[(yy // s) * 640 * 3:(yy // s + 1) * 640 * 3]
        if s > 1:
            want = b"".join(want[i:i + 3] * s for i in range(0, len(want), 3))
        at = ((oy + yy) * W + ox) * 3
        bad += screen[at:at + 640 * s * 3] != want
    check(bad == 0, "%s: the images composed where they were placed are the memory picture at "
          "scale %d (%d of %d rows differ)" % (tag, s, bad, 480 * s))
    edge = [screen[((r0 * ch + yy) * W + c0 * cw) * 3:((r0 * ch + yy) * W + ox) * 3]
            for yy in range(nr * ch)]
    check(all(not any(e) for e in edge), "%s: black in the box's cells left of the picture" % tag)


def iterm_anim(cols, rows, cw, ch):
    tag = "iterm anim %dx%d" % (cols, rows)
    g = iterm_geometry(cols, rows, cw, ch)
    t = Term({"BGI_BACKEND": "term", "BGI_TERM_MODE": "iterm"}, args=["100"],
             size=(rows, cols, cols * cw, rows * ch))
    check(t.wait_log("ready", 120), "%s: the animation plays" % tag)
    t.type(b"q")
    t.finish(60)
    check("scale %d" % g["s"] in t.stderr and g["px"] and g["py"], "%s: scale %d, the picture "
          "%d,%d into its first cell: %r" % (tag, g["s"], g["px"], g["py"], t.stderr))
    imgs = iterm_images(t.out)
    check(len(imgs) >= 3 and imgs[0][:4] == (g["r0"] + 1, g["c0"] + 1, g["nc"], g["nr"]),
          "%s: the first image is the whole box at its cell (%d images; %s)" %
          (tag, len(imgs), [i[:4] for i in imgs[:3]]))
    sizes = [len(i[4]) for i in imgs]
    check(len(sizes) >= 3 and max(sizes[1:]) * 20 < sizes[0],
          "%s: a frame after the first is far smaller than the whole picture (%s of %d bytes)"
          % (tag, sizes[1:4], sizes[0] if sizes else 0))
    iterm_compose(tag, imgs, g)
    later = [(r - 1, c - 1, r - 1 + h, c - 1 + w) for r, c, w, h, _ in imgs[1:]]
    # the square (40..71, 400..431): the screen's cells it touches (0-based, last one included)
    s, px, py, r0, c0, cw, ch = g["s"], g["px"], g["py"], g["r0"], g["c0"], g["cw"], g["ch"]
    sq = (r0 + (py + 400 * s) // ch, c0 + (px + 40 * s) // cw, r0 + (py + 432 * s - 1) // ch,
          c0 + (px + 72 * s - 1) // cw)
    check(later and all(a <= sq[0] and c > sq[2] and b <= sq[1] and d > sq[3]
                        for a, b, c, d in later),
          "%s: each later image covers the square's cells %s: %s" % (tag, sq, later[:3]))
    check(t.out.endswith(LEAVE), "%s: restored" % tag)


iterm_anim(120, 45, 6, 13)  # scale 1: the picture at pixel 40,43, 4 pixels into its cells
iterm_anim(243, 92, 6, 13)  # scale 2: at 89,109, 5 pixels into its cells each way

# the window made larger (SIGWINCH): the screen cleared, the whole picture
# again at the new scale and place, exactly
t = Term({"BGI_BACKEND": "term", "BGI_TERM_MODE": "iterm"}, args=["100"])
check(t.wait_log("ready", 120), "iterm resize: the scene starts")
t.wait(lambda: len(iterm_images(t.out)) >= 1, 10)
n = len(t.out)
g = iterm_geometry(243, 92, 6, 13)
t.resize(92, 243, 243 * 6, 92 * 13)
whole = b";width=%d;height=%d;" % (g["nc"], g["nr"])
check(t.wait(lambda: t.out.find(whole, n) >= 0 and t.out.find(b"\a", t.out.find(whole, n)) >= 0, 60),
      "iterm resize: a whole picture for the new window")
t.type(b"q")
t.finish(60)
# from the clear on (a held-back animation frame may still have come before it)
clear = t.out.find(b"\033[2J", n)
imgs = iterm_images(t.out[clear:]) if clear >= 0 else []
check(imgs and imgs[0][:4] == (g["r0"] + 1, g["c0"] + 1, g["nc"], g["nr"]),
      "iterm resize: cleared, then the whole box at scale 2 (%s)" % [i[:4] for i in imgs[:2]])
iterm_compose("iterm resize", imgs, g)
check(t.out.endswith(LEAVE), "iterm resize: restored")

# 14. symbols animation: after the first frame only the cells the square
# touches are written (VT220, 160x60 cells: a cell per 4x8 pixels, the
# square's cells columns 11..18, rows 51..54, 1-based)
t = Term({"BGI_BACKEND": "term"}, answer=VT220, size=(60, 160, 0, 0), args=["100"])
check(t.wait_log("ready", 60), "symbols anim: the animation plays")
t.type(b"q")
t.finish(60)
pos = [(int(m.group(1)), int(m.group(2)), m.start()) for m in re.finditer(rb"\033\[(\d+);(\d+)H", t.out)]
first = [p for p in pos if p[0] == 60][:1]  # the first frame ends with the box's last row
after = [p for p in pos if first and p[2] > first[0][2]]
rows_ = sorted(set(p[0] for p in after))
check(first and len(after) >= 4 and rows_ == [51, 52, 53, 54] and all(p[1] == 11 for p in after),
      "symbols anim: later frames write only the square's rows 51..54 from column 11: %d positions, "
      "rows %s, columns %s" % (len(after), rows_, sorted(set(p[1] for p in after))))
tail_bytes = len(t.out) - (first[0][2] if first else 0)
check(first and tail_bytes * 5 < first[0][2],
      "symbols anim: the first frame %d bytes, all later frames %d" % (first[0][2] if first else 0,
                                                                      tail_bytes))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
