"""xterminal.py - a real X terminal (xterm, kitty, mlterm) under an Xvfb of
our own, for the terminal backend's tests: start it running a command,
screenshot its window (xwd, read by ImageMagick), compare the screenshot with
the memory backend's snapshot placed and scaled as the layout puts it, type
and click with xdotool, and check afterwards that the terminal is usable
(its modes asked with DECRQM, a command typed runs).

Every wait is on a marker (a log line, a file) or a screen polled until it
shows what is expected, with generous timeouts: CI never flakes on load.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import shots  # noqa: E402

SKIP = 77
CONVERT = "/usr/bin/convert" if os.path.exists("/usr/bin/convert") else shutil.which("convert")


def need(*tools):
    """Exits 77 (skipped) when a tool is missing."""
    missing = [t for t in tools if not shutil.which(t)] + ([] if CONVERT else ["convert"])
    if missing:
        print("missing %s: skipped" % missing)
        sys.exit(SKIP)


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        print(("ok: " if cond else "FAIL: ") + what, flush=True)
        if not cond:
            self.failures.append(what)
        return cond

    def exit(self):
        print("%d failure(s)" % len(self.failures))
        sys.exit(1 if self.failures else 0)


wait = shots.wait  # the scripts that import this module call xterminal.wait


def read(path):
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except FileNotFoundError:
        return ""


def lines(path):
    return read(path).split("\n")


def scaled(ref, s):
    """The picture (w, h, px) with every pixel repeated s x s."""
    w, h, px = ref
    if s == 1:
        return ref
    out = bytearray()
    for y in range(h):
        row = bytearray()
        src = px[y * w * 3:(y + 1) * w * 3]
        for x in range(w):
            row += src[x * 3:x * 3 + 3] * s
        out += bytes(row) * s
    return w * s, h * s, bytes(out)


def differ(img, ref, ox, oy, tol):
    """Pixels of ref that differ from img at (ox, oy) by more than tol in a channel."""
    w, h, px = img
    rw, rh, rp = ref
    if ox < 0 or oy < 0 or ox + rw > w or oy + rh > h:
        return rw * rh
    bad = 0
    for y in range(rh):
        a = px[((oy + y) * w + ox) * 3:((oy + y) * w + ox + rw) * 3]
        b = rp[y * rw * 3:(y + 1) * rw * 3]
        if a == b:
            continue
        if tol == 0:
            bad += sum(1 for i in range(0, rw * 3, 3) if a[i:i + 3] != b[i:i + 3])
            continue
        for i in range(0, rw * 3, 3):
            if abs(a[i] - b[i]) > tol or abs(a[i + 1] - b[i + 1]) > tol or abs(a[i + 2] - b[i + 2]) > tol:
                bad += 1
    return bad


def black_outside(img, box, step=7):
    """Pixels not black on a sparse grid outside box = (x, y, w, h)."""
    w, h, px = img
    bx, by, bw, bh = box
    n = 0
    for y in range(0, h, step):
        for x in range(0, w, step):
            if bx <= x < bx + bw and by <= y < by + bh:
                continue
            if px[(y * w + x) * 3:(y * w + x) * 3 + 3] != b"\0\0\0":
                n += 1
    return n


# Asks the terminal (the query given in hex, then DA1, which every terminal
# answers last) and writes the answer to a file. Run in the terminal before
# the program with no query, it waits for the terminal to be ready (kitty,
# compiling its shaders on llvmpipe under load, may take seconds: a user runs
# a program in a terminal already open); after the program, it asks about
# the modes a program may leave behind (DECRQM).
ASK = r'''
import os, sys, termios, time, select
query = bytes.fromhex(sys.argv[1]) + b"\033[c"
fd = os.open("/dev/tty", os.O_RDWR)
old = termios.tcgetattr(fd)
new = termios.tcgetattr(fd)
new[3] &= ~(termios.ICANON | termios.ECHO)
termios.tcsetattr(fd, termios.TCSANOW, new)
os.write(fd, query)
got = b""
end = time.time() + 60
while not got.endswith(b"c") and time.time() < end:
    if select.select([fd], [], [], 0.5)[0]:
        got += os.read(fd, 256)
time.sleep(0.3)
termios.tcsetattr(fd, termios.TCSAFLUSH, old)
if len(sys.argv) > 2:
    open(sys.argv[2], "w").write(got.decode("latin1").replace("\033", "ESC"))
'''
MODES_QUERY = b"\033[?25$p\033[?1003$p\033[?1006$p\033[?1049$p".hex()


class X:
    """An Xvfb of our own and the terminals started on it."""

    def __init__(self, check, size="1024x768", tag="xterminal"):
        self.check = check
        self.tmp = tempfile.mkdtemp(prefix=tag)
        self.keep = os.environ.get("TERMTEST_KEEP")  # a directory: screenshots are kept there
        self.procs = []
        r, w = os.pipe()
        # -noreset: by default the server resets whenever its last client leaves, and a
        # connection arriving during that reset is dropped ("Can't open display"). The
        # xdotool polls connect and leave all the time, so under load a terminal started
        # beside one failed now and then (7 of 200 xdpyinfo runs on a loaded 2-core
        # machine; 0 of 200 with -noreset; a CI run's term-lab-xterm failed on it).
        xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", size + "x24",
                                 "-nolisten", "tcp", "-noreset"], pass_fds=[w],
                                stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        self.procs.append(xvfb)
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
            self.close()
            sys.exit(SKIP)
        self.env = dict(os.environ, DISPLAY=":" + num.decode().strip())
        for k in ("BGI_BACKEND", "BGI_TERM_MODE", "COLORTERM", "TMUX", "BGI_INPUT", "BGI_SNAPSHOT",
                  "BGI_SIZE", "KITTY_WINDOW_ID", "TERM_PROGRAM", "VTE_VERSION", "WT_SESSION"):
            self.env.pop(k, None)
        with open(os.path.join(self.tmp, "ask.py"), "w") as f:
            f.write(ASK)

    def close(self):
        for q in self.procs[::-1]:
            if q.poll() is None:
                q.kill()
                q.wait()
        self.procs = []

    def start(self, argv, env=None):
        """Starts a terminal (argv runs the command itself); returns its Popen."""
        p = subprocess.Popen(argv, env=dict(self.env, **(env or {})), stdout=subprocess.DEVNULL,
                             stderr=open(os.path.join(self.tmp, "terminal.err"), "a"))
        self.procs.append(p)
        return p

    def stop(self, p):
        if p.poll() is None:
            p.terminate()
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def shell_cmd(self, tag, program, env=""):
        """A sh -c command: once the terminal answers, program with
        BGI_BACKEND=term (stderr kept), then
        the modes asked, then a shell for commands typed afterwards.
        Returns (cmd, err path, modes path)."""
        err = os.path.join(self.tmp, tag + ".err")
        modes = os.path.join(self.tmp, tag + ".modes")
        cmd = ("python3 %s/ask.py ''; BGI_BACKEND=term %s %s 2>%s; python3 %s/ask.py %s %s; "
               "PS1='$ ' exec sh" % (self.tmp, env, program, err, self.tmp, MODES_QUERY, modes))
        return cmd, err, modes

    def start_window(self, argv, cls, tries=3, timeout=30):
        """Starts a terminal and waits for its window: (Popen, window id).
        A terminal whose window never appears (seen once in CI, beside a
        suite's compiles) is said with its stderr and started again; one
        that exits first is not waited for."""
        for attempt in range(tries):
            p = self.start(argv)
            win = self.window(cls, timeout, p)
            if win is not None:
                return p, win
            err = read(os.path.join(self.tmp, "terminal.err"))
            print("note: %s's window did not appear in %d s (attempt %d; exit %s; stderr %r)"
                  % (argv[0], timeout, attempt + 1, p.poll(), err[-2000:]), flush=True)
            self.stop(p)
        return p, None

    def window(self, cls, timeout=30, proc=None):
        """The newest window of class cls (None once proc, its terminal, has exited)."""
        found = []

        def look():
            out = subprocess.run(["xdotool", "search", "--class", cls], env=self.env,
                                 capture_output=True, text=True).stdout.split()
            found[:] = out
            return bool(out) or (proc is not None and proc.poll() is not None)
        wait(look, timeout)
        return found[-1] if found else None

    def shot(self, win, name):
        """The window's picture (w, h, px), or None."""
        xwd = os.path.join(self.tmp, name + ".xwd")
        with open(xwd, "wb") as f:
            if subprocess.run(["xwd", "-silent", "-id", win], env=self.env, stdout=f,
                              stderr=subprocess.DEVNULL).returncode != 0:
                return None
        out = subprocess.run([CONVERT, xwd, "-depth", "8", "ppm:-"], capture_output=True).stdout
        if self.keep:
            subprocess.run([CONVERT, xwd, os.path.join(self.keep, name + ".png")])
        try:
            return shots.parse_ppm(out, name)
        except ValueError:
            return None

    def match(self, win, name, ref, ox, oy, tol, slack=1, timeout=20):
        """Polls the window until ref shows at (ox, oy) (+-slack pixels) within
        tol per channel. Returns (bad pixels at the best offset, offset, last shot)."""
        best = [None]

        def judge(img):
            for dx in range(-slack, slack + 1):
                for dy in range(-slack, slack + 1):
                    bad = differ(img, ref, ox + dx, oy + dy, tol)
                    if best[0] is None or bad < best[0][0]:
                        best[0] = (bad, (dx, dy))
                    if bad == 0:
                        return True, ""
            return False, ""
        best[0] = None
        _, _, img = shots.poll(lambda: self.shot(win, name), judge, timeout)
        b = best[0] or (ref[0] * ref[1], None)
        return b[0], b[1], img

    def focus(self, win):
        subprocess.run(["xdotool", "windowfocus", "--sync", win], env=self.env)

    def keys(self, win, *names, delay=50):
        self.focus(win)
        subprocess.run(["xdotool", "key", "--delay", str(delay)] + list(names), env=self.env)

    def type(self, win, text):
        self.focus(win)
        subprocess.run(["xdotool", "type", "--delay", "20", text], env=self.env)

    def click(self, win, x, y, button=1):
        """Moves the pointer to (x, y) of the window and clicks."""
        subprocess.run(["xdotool", "mousemove", "--window", win, "--sync", str(x), str(y)],
                       env=self.env)
        time.sleep(0.1)  # motion first, then the press (the program's mousex follows motion)
        subprocess.run(["xdotool", "click", str(button)], env=self.env)

    def usable(self, tag, modes, win):
        """After the program: the terminal's modes are back and a typed command runs."""
        check = self.check
        check(wait(lambda: read(modes).count("$y") == 4, 30), "%s: the terminal answers about its "
              "modes: %r" % (tag, read(modes)))
        m = read(modes)
        check("ESC[?25;1$y" in m, "%s: cursor visible" % tag)
        check("ESC[?1003;2$y" in m and "ESC[?1006;2$y" in m, "%s: no mouse reporting" % tag)
        check("ESC[?1049;2$y" in m, "%s: normal screen" % tag)
        typed = os.path.join(self.tmp, tag.replace(" ", "-") + ".typed")
        self.type(win, "echo ran > %s" % typed)
        self.keys(win, "Return")
        check(wait(lambda: read(typed) == "ran\n", 30), "%s: a command typed afterwards runs" % tag)


def memory_snapshot(program, args, path, env=None, keys="q"):
    """The memory backend's picture of program (w, h, px) for the keys given."""
    e = dict(os.environ, BGI_BACKEND="memory", BGI_SNAPSHOT=path, BGI_INPUT=keys)
    e.update(env or {})
    e.pop("TERMTEST_LOG", None)
    subprocess.run([program] + list(args), env=e, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, timeout=120)
    return shots.read_ppm(path)
