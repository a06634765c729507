#!/usr/bin/env python3
"""run.py - one qemu test configuration: boot Debian's kernel with a busybox
initramfs holding bgiprobe, answer its screendump requests, compare every
screendump pixel for pixel with what the memory rendering says the screen
must show (scaled and letterboxed the same way), collect @@PASS/@@FAIL.

Exit: 0 all passed, 1 a check failed, 77 qemu/busybox/kernel not available.
"""
import argparse
import fcntl
import json
import os
import select
import shutil
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import shots  # noqa: E402  (PPM files and polling a screen, shared with tests/term)
import conio_check  # noqa: E402  (the conio-* test: the console's cells, /dev/vcsa1)

SKIP = 77
STEPS = ["fill", "pageB", "damage1", "damage2", "band", "again"]

# labdemo: after each step's screendump the host presses a key (QEMU sendkey,
# through the PS/2 keyboard, atkbd and evdev) and the program reports the
# getch() bytes it got.
LAB_KEYS = {"shapes": (["up"], "0 72"), "palette": (["shift-a"], "65 -1"),
            "hidden": (["f1"], "0 59"), "flip": (["esc"], "27 -1"), "back": (["ret"], "13 -1"),
            # labdemo crtmode: its text-mode key comes from guest.sh (@@HOST sendkey x)
            "crtmode-graphics": (["spc"], "32 -1"), "crtmode-text": ([], "120 -1"),
            "crtmode-back": (["ret"], "13 -1")}
# typed while "labdemo ask" waits for Esc, in the foreground of a shell on tty1
LEAK = ["e", "c", "h", "o", "spc", "shift-l", "shift-e", "shift-a", "shift-k", "ret", "esc"]
LEAK_CODES = "101 99 104 111 32 76 69 65 75 13 27"
WANTKEYS = {"42": ["4", "2", "ret"], "ok": ["o", "k", "ret"], "conio": conio_check.KEYS}
# kiosk: (screen, key pressed on it). Screen k is the memory backend's k-th
# --snapshot-dir snapshot (the screen before the k-th key read) for the same
# keys; the last Esc quits the kiosk.
KIOSK = [("menu", "down"), ("menu-down", "ret"), ("form", "ret"), ("view", "esc"),
         ("form-back", "esc"), ("menu-back", "esc")]
KIOSK_INPUT = {"down": "{down}", "ret": "\r", "esc": "\x1b"}

# name: qemu device arguments, kernel command line extra, modules, modules a test
# loads itself (later), devices to wait for, whether DRM exists, and the tests guest.sh runs
CONFIGS = {
    "bochs": dict(
        # qemu-xhci: for the USB keyboard plugged in by hotplug-drm
        qemu=["-device", "VGA,id=vga0,xres=1280,yres=960", "-device", "qemu-xhci,id=xhci"], append="",
        # sound: QEMU's PC speaker into a wav file (out/pcspk.wav), checked after power-off
        mods=["bochs", "xhci_pci", "usbhid", "hid_generic"], later=["psmouse", "pcspkr"],
        wait=["/dev/dri/card0", "/dev/fb0"], drm=1, sound=1,
        tests="show-auto show-drm show-drm1 show-fbdev restore-drm restore-fbdev repair-drm "
              "vt-drm vt-fbdev fallback-missing fallback-refused fallback-unreadable fallback-novt video-user "
              "lab-drm lab-fbdev labrestore-drm ask-drm crtmode-drm conio-drm quit-drm kiosk labfallback mouse-drm mouse-fbdev "
              "hotplug-drm syndrop-drm sound maxsize-drm maxsize-fbdev"),
    # 16 MB of video memory (QEMU's default) and a 1280x800 panel: the
    # preferred mode shows 640x480 at 1x, and the big modes leave no room
    # for a second buffer beside the console's
    "bochs800": dict(
        qemu=["-device", "VGA,id=vga0,xres=1280,yres=800,vgamem_mb=16"], append="",
        mods=["bochs"], wait=["/dev/dri/card0", "/dev/fb0"], drm=1,
        # and the console tests of a user not in input, a second program, the exact restore
        tests="modes mode-choice mode-asked mode-big-1680x1050 mode-big-1600x1200 "
              "mode-big-1920x1080 ttyquit-drm second-drm second-fbdev exact-drm exact-fbdev"),
    # arm64 (Raspberry Pi class) on qemu-system-aarch64 -M virt: virtio-gpu and a
    # virtio keyboard; vgem loaded first is card0, a DRM device without mode
    # setting (as the Pi's V3D render node), so the display is card1. A second
    # GPU, cirrus (card2, fb1), is a driver whose fbdev is RGB565 (the vc4
    # default): fb16 draws there; cards-unconnected turns card1's output off
    # and auto must pick card2. The guest programs are the cross build's
    # (aarch64, static); TCG is slow: one boot.
    "arm64": dict(
        arch="arm64", qemu=["-device", "virtio-gpu-pci,id=vga0", "-device", "virtio-keyboard-pci",
                            "-device", "cirrus-vga,id=vga1"],
        append="", mods=["vgem", "virtio_pci", "virtio_gpu", "virtio_input", "cirrus"],
        wait=["/dev/dri/card1", "/dev/dri/card2", "/dev/fb0", "/dev/fb1", "/dev/input/event0"],
        drm=1, card="/dev/dri/card1",
        tests="cards planes show-auto show-drm show-fbdev show-fb16 show-drm565 restore-drm restore-fbdev lab-drm "
              "labrestore-drm cards-unconnected",
        # the display device a show TAG's screendumps come from (else the first)
        dumps={"fb16": "vga1", "cirrus": "vga1", "drm565": "vga1"},
        # the pixel format the backend must choose: virtio-gpu's planes take only
        # XRGB8888; cirrus' fbdev is RGB565; its planes take RGB565, RGB888 and
        # XRGB8888 (XRGB8888 preferred; drm565 asks for RGB565 there)
        formats={"auto": "XRGB8888", "drm": "XRGB8888", "fbdev": "XRGB8888", "fb16": "RGB565",
                 "cirrus": "XRGB8888", "drm565": "RGB565"}),
    "virtio": dict(
        qemu=["-device", "virtio-gpu-pci"], append="", mods=["virtio_pci", "virtio_gpu"],
        wait=["/dev/dri/card0", "/dev/fb0"], drm=1,
        tests="show-drm show-drm1 show-fbdev restore-drm vt-drm lab-drm lab-fbdev labrestore-drm "
              "labrestore-fbdev"),
    "vesa32": dict(qemu=["-device", "VGA"], append="vga=0x344", mods=[], wait=["/dev/fb0"], drm=0,
                   tests="show-auto restore-fbdev repair-fbdev vt-fbdev fallback-nodrm lab-auto "
                         "labrestore-fbdev ask-fbdev quit-fbdev"),
    "vesa24": dict(qemu=["-device", "VGA"], append="vga=0x318", mods=[], wait=["/dev/fb0"], drm=0,
                   tests="show-fbdev restore-fbdev lab-fbdev noquit-fbdev"),
    "vesa16": dict(qemu=["-device", "VGA"], append="vga=0x317", mods=[], wait=["/dev/fb0"], drm=0,
                   tests="show-fbdev restore-fbdev lab-fbdev"),
}


def log(*a):
    print(*a, flush=True)


def skip(why):
    log(f"SKIP: {why}")
    sys.exit(SKIP)


# ---------------------------------------------------------------- kernel, initramfs

def cache_dir():
    d = os.environ.get("BAREBGI_QEMU_CACHE")
    if not d:
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        d = os.path.join(base, "barebgi", "qemu")
    os.makedirs(d, exist_ok=True)
    return d


def fetch_deb(script, cache, arch, what="kernel"):
    # One download for all configurations run in parallel.
    with open(os.path.join(cache, ".lock"), "w") as lk:
        fcntl.flock(lk, fcntl.LOCK_EX)
        p = subprocess.run(["sh", script, cache, arch, what], stdout=subprocess.PIPE, text=True)
    if p.returncode == SKIP:
        skip(f"Debian's {'kernel package (linux-image-' + arch + ')' if what == 'kernel' else 'busybox-static:' + arch} cannot be had")
    if p.returncode != 0:
        log(f"fetch-kernel {arch} {what} failed")
        sys.exit(1)
    return p.stdout.strip().splitlines()[-1]


def fetch_kernel(script, cache, arch):
    kdir = fetch_deb(script, cache, arch)
    vmlinuz = [f for f in os.listdir(os.path.join(kdir, "boot")) if f.startswith("vmlinuz-")]
    kver = vmlinuz[0][len("vmlinuz-"):]
    return os.path.join(kdir, "boot", vmlinuz[0]), os.path.join(kdir, "lib", "modules", kver)


def module_index(moddir):
    idx = {}
    for root, _, files in os.walk(os.path.join(moddir, "kernel")):
        for f in files:
            if f.endswith(".ko"):
                idx[f[:-3].replace("-", "_")] = os.path.join(root, f)
    return idx


def module_depends(path):
    with open(path, "rb") as f:
        data = f.read()
    i = data.find(b"\0depends=")
    if i < 0:
        return []
    end = data.find(b"\0", i + 1)
    deps = data[i + len(b"\0depends="):end].decode()
    return [d.replace("-", "_") for d in deps.split(",") if d]


def module_order(names, idx):
    """Modules with their dependencies first (from each .ko's modinfo: dpkg -x
    leaves no modules.dep)."""
    order, seen = [], set()

    def add(m):
        if m in seen:
            return
        seen.add(m)
        if m not in idx:
            return  # built in
        for d in module_depends(idx[m]):
            add(d)
        order.append(m)

    for n in names:
        add(n.replace("-", "_"))
    return order


def build_initramfs(out, cfg, probe, lab, bgilab, guest_script, busybox, moddir):
    st = os.path.join(out, "root")
    shutil.rmtree(st, ignore_errors=True)
    for d in ["bin", "etc", "lib/modules", "dev", "proc", "sys", "tmp"]:
        os.makedirs(os.path.join(st, d), exist_ok=True)
    shutil.copy(busybox, os.path.join(st, "bin", "busybox"))
    os.symlink("busybox", os.path.join(st, "bin", "sh"))
    shutil.copy(probe, os.path.join(st, "bin", "bgiprobe"))
    shutil.copy(lab, os.path.join(st, "bin", "labdemo"))
    shutil.copy(bgilab, os.path.join(st, "bin", "bgilab"))
    shutil.copy(guest_script, os.path.join(st, "init"))
    os.chmod(os.path.join(st, "init"), 0o755)
    idx = module_index(moddir)
    mods = module_order(cfg["mods"] + ["evdev"], idx)
    for m in mods + [m for m in module_order(cfg.get("later", []), idx) if m not in mods]:
        shutil.copy(idx[m], os.path.join(st, "lib", "modules", m + ".ko"))
    with open(os.path.join(st, "etc", "probe.conf"), "w") as f:
        f.write(f"MODULES='{' '.join(mods)}'\nWAIT='{' '.join(cfg['wait'])}'\n")
        f.write(f"DRM={cfg['drm']}\nTESTS='{cfg['tests']}'\nCARD={cfg.get('card', '/dev/dri/card0')}\n")
        f.write(f"SERIAL=/dev/{'ttyAMA0' if cfg.get('arch') == 'arm64' else 'ttyS0'}\n")
    with open(os.path.join(st, "etc", "passwd"), "w") as f:
        f.write("root:x:0:0::/:/bin/sh\nlab:x:1000:1000::/tmp:/bin/sh\n"
                "bgilab:x:1001:1001::/:/bin/sh\n")
    with open(os.path.join(st, "etc", "group"), "w") as f:
        # bgilab: the kiosk's user, in the groups systemd/bgilab-kiosk@.service gives it
        f.write("root:x:0:\ntty:x:5:bgilab\nvideo:x:44:lab,bgilab\ninput:x:105:bgilab\n"
                "lab:x:1000:\nbgilab:x:1001:\n")
    img = os.path.join(out, "initrd.cpio")
    files = subprocess.run(["find", ".", "-mindepth", "1"], cwd=st, stdout=subprocess.PIPE,
                           check=True).stdout
    with open(img, "wb") as f:
        subprocess.run(["cpio", "-o", "-H", "newc", "--owner=0:0", "--quiet"], cwd=st,
                       input=files, stdout=f, check=True)
    return img


# ---------------------------------------------------------------- PPM

read_ppm = shots.read_ppm


def quantiser(fmt):
    """What a device of this format can tell apart: compare at its bit depth."""
    if fmt.endswith("565"):
        return (0xf8, 0xfc, 0xf8)
    return (0xff, 0xff, 0xff)


def compare(expected_path, shot_path, fmt):
    """Screen == expected page, integer-scaled, centred, black letterbox.
    Returns (ok, message)."""
    lw, lh, lpx = read_ppm(expected_path)
    dw, dh, dpx = read_ppm(shot_path)
    s = max(1, min(dw // lw, dh // lh))
    ox, oy = (dw - lw * s) // 2, (dh - lh * s) // 2
    q = quantiser(fmt)
    # Expected device rows, built per logical row and repeated (fast enough in Python).
    bad, first = 0, []
    black = bytes(3 * dw)
    for dy in range(dh):
        ly = (dy - oy) // s if dy >= oy else -1
        if 0 <= ly < lh:
            src = lpx[ly * lw * 3:(ly + 1) * lw * 3]
            row = bytearray(3 * dw)
            mid = bytearray()
            for lx in range(lw):
                mid += src[lx * 3:lx * 3 + 3] * s
            row[ox * 3:ox * 3 + len(mid)] = mid
        else:
            row = black
        got = dpx[dy * dw * 3:(dy + 1) * dw * 3]
        if q != (0xff, 0xff, 0xff):
            mask = bytes(q) * dw
            row = bytes(a & b for a, b in zip(row, mask))
            got = bytes(a & b for a, b in zip(got, mask))
        if row != got:
            for dx in range(dw):
                if row[dx * 3:dx * 3 + 3] != got[dx * 3:dx * 3 + 3]:
                    bad += 1
                    if len(first) < 5:
                        first.append(f"({dx},{dy}) got {got[dx*3:dx*3+3].hex()} want {row[dx*3:dx*3+3].hex()}")
    if bad:
        return False, f"{bad} pixels differ (scale {s}, at {ox},{oy}): " + "; ".join(first)
    return True, f"{dw}x{dh} scale {s} at {ox},{oy}: all pixels match"


write_ppm = shots.write_ppm


def with_cursor(page_path, shape, x, y, out_path):
    """The page with the mouse cursor over it, hot spot at logical (x, y):
    'X' black, '.' white, anything else shows the page."""
    w, h, px = read_ppm(page_path)
    px = bytearray(px)
    for j, row in enumerate(shape):
        for i, c in enumerate(row):
            if c in "X." and 0 <= x + i < w and 0 <= y + j < h:
                o = ((y + j) * w + x + i) * 3
                px[o:o + 3] = b"\0\0\0" if c == "X" else b"\xff\xff\xff"
    write_ppm(out_path, w, h, px)
    return out_path


# mouse-*: QEMU HMP mouse_move steps (PS/2, relative) from the start at the middle
MOUSE_START = (320, 240)
MOUSE_MOVES = [(40, 30), (-100, -50)]


# sound: labdemo's notes (Hz), each sounding 0.6 s, then 2 s of nosound: a
# tone longer than SOUND_MAX_SECONDS did not stop at nosound. At a load of
# 15 the wav showed 0.94-1.32 s for the first (the first delay presents the
# drawing before it sleeps, slow under TCG) and 0.59 s for the second; a
# missed nosound made the first 3.43 s.
SOUND_NOTES = [440, 880]
SOUND_MIN_SECONDS, SOUND_MAX_SECONDS = 0.3, 2.2


def wav_tones(path):
    """The tones in a wav file: [(Hz, seconds)] of each run of a square
    wave, from its rising edges (with hysteresis about the middle of the
    swing); a run ends where no edge comes for 20 ms or the period changes
    by a quarter (QEMU writes nothing while the speaker is off, so one tone
    follows the other in the file)."""
    import wave
    with open(path, "rb") as f:
        raw = f.read()
    with wave.open(path, "rb") as w:
        ch, width, rate = w.getnchannels(), w.getsampwidth(), w.getframerate()
    data = raw[raw.index(b"data") + 8:]  # also when QEMU died before the sizes were written
    step = ch * width
    n = len(data) // step
    if width == 1:
        samples = [data[i * step] - 128 for i in range(n)]
    else:
        samples = [int.from_bytes(data[i * step:i * step + 2], "little", signed=True) for i in range(n)]
    if not samples or max(samples) - min(samples) < 16:
        return rate, n, []
    mid, amp = (max(samples) + min(samples)) / 2, (max(samples) - min(samples)) / 2
    edges, high = [], samples[0] > mid
    for i, v in enumerate(samples):
        if not high and v > mid + amp / 2:
            high = True
            edges.append(i)
        elif high and v < mid - amp / 2:
            high = False
    runs, start = [], 0
    for k in range(1, len(edges) + 1):
        period = edges[k] - edges[k - 1] if k < len(edges) else 0
        last = edges[k - 1] - edges[k - 2] if k >= start + 2 else period
        if k == len(edges) or period > rate // 50 or abs(period - last) > last / 4:
            a, b = edges[start], edges[k - 1]
            if k - start >= 3:
                runs.append(((k - 1 - start) * rate / (b - a), (b - a) / rate))
            start = k
    return rate, n, runs


def check_sound(path, result):
    """sound(440)/nosound then sound(880)/nosound: two tones of about 0.6 s
    each at their frequencies (a count of rising edges), nothing after: a
    nosound that did not stop the speaker would make a tone last on through
    the 2 s of nosound that follow (the last one until power-off)."""
    try:
        rate, n, runs = wav_tones(path)
    except (OSError, ValueError, EOFError) as e:
        result(False, "sound-wav", f"{path}: {e}")
        return
    desc = ", ".join(f"{hz:.1f} Hz for {s:.2f} s" for hz, s in runs)
    result(True, "sound-wav", f"{n} frames at {rate} Hz: {desc or 'no tone'}")
    result(len(runs) == len(SOUND_NOTES), "sound-tones", f"{len(runs)} tones, want {len(SOUND_NOTES)}: {desc}")
    for (hz, secs), want in zip(runs, SOUND_NOTES):
        result(abs(hz - want) < want * 0.03, f"sound-{want}-pitch", f"{hz:.1f} Hz")
        result(SOUND_MIN_SECONDS < secs < SOUND_MAX_SECONDS, f"sound-{want}-stops",
               f"{secs:.2f} s, want {SOUND_MIN_SECONDS}..{SOUND_MAX_SECONDS}")


# ---------------------------------------------------------------- qemu

def qemu_binary(cfg):
    if cfg.get("arch") == "arm64":
        return os.environ.get("BAREBGI_QEMU_ARM64", "qemu-system-aarch64")
    return os.environ.get("BAREBGI_QEMU", "qemu-system-x86_64")


def host_runner(path):
    """How the host runs a guest program for the expected pictures: itself,
    or through qemu-aarch64 user emulation when it is an aarch64 program on
    another machine (the cross build's static guest programs)."""
    with open(path, "rb") as f:
        head = f.read(20)
    aarch64 = head[:4] == b"\x7fELF" and int.from_bytes(head[18:20], "little") == 183
    if not aarch64 or os.uname().machine == "aarch64":
        return []
    user = shutil.which("qemu-aarch64") or shutil.which("qemu-aarch64-static")
    if not user:
        skip("aarch64 guest programs need qemu-aarch64 (apt-get install qemu-user) on this host")
    return [user]


class VM:
    def __init__(self, out, kernel, initrd, cfg):
        self.out = out
        self.ser_path = os.path.join(out, "serial.sock")
        self.mon_path = os.path.join(out, "monitor.sock")
        self.qmp_path = os.path.join(out, "qmp.sock")
        self.qmp_sock = None
        self.bound = {}  # plugged keyboard id -> the display it is bound to
        for p in (self.ser_path, self.mon_path, self.qmp_path):
            if os.path.exists(p):
                os.unlink(p)
        arm = cfg.get("arch") == "arm64"
        append = (f"console={'ttyAMA0' if arm else 'ttyS0'} quiet loglevel=1 panic=-1 "
                  "vt.global_cursor_default=0 " + cfg["append"])
        machine = ["-machine", "virt", "-cpu", "cortex-a57"] if arm else ["-machine", "pc"]
        if cfg.get("sound"):
            self.wav_path = os.path.join(out, "pcspk.wav")
            if os.path.exists(self.wav_path):
                os.unlink(self.wav_path)
            machine = ["-machine", "pc,pcspk-audiodev=snd0",
                       "-audiodev", f"wav,id=snd0,path={self.wav_path}"]
        cmd = [qemu_binary(cfg)] + ["-nodefaults", "-no-user-config"] + machine + ["-accel", "tcg",
               "-m", "384", "-smp", "1", "-display", "none", "-no-reboot",
               "-kernel", kernel, "-initrd", initrd, "-append", append,
               "-chardev", f"socket,id=ser,path={self.ser_path},server=on,wait=on",
               "-serial", "chardev:ser",
               "-monitor", f"unix:{self.mon_path},server=on,wait=off",
               "-qmp", f"unix:{self.qmp_path},server=on,wait=off"] + cfg["qemu"]
        with open(os.path.join(out, "qemu.cmd"), "w") as f:
            f.write(" ".join(cmd) + "\n")
        self.qlog = open(os.path.join(out, "qemu.log"), "wb")
        self.proc = subprocess.Popen(cmd, stdout=self.qlog, stderr=subprocess.STDOUT)
        self.ser = self._connect(self.ser_path)
        self.mon = self._connect(self.mon_path)
        self.mon_buf = b""
        self._mon_until_prompt(30)
        self.ser_buf = b""
        self.serial_log = open(os.path.join(out, "serial.log"), "w")
        self.t0 = time.monotonic()

    def _connect(self, path, timeout=30):
        end = time.monotonic() + timeout
        while True:
            try:
                s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
                s.connect(path)
                return s
            except OSError:
                s.close()
                if time.monotonic() > end or self.proc.poll() is not None:
                    raise RuntimeError(f"qemu did not open {path} (see qemu.log)")
                time.sleep(0.05)

    def _mon_until_prompt(self, timeout):
        end = time.monotonic() + timeout
        while b"(qemu) " not in self.mon_buf:
            r, _, _ = select.select([self.mon], [], [], 0.5)
            if r:
                d = self.mon.recv(65536)
                if not d:
                    raise RuntimeError("monitor closed")
                self.mon_buf += d
            if time.monotonic() > end:
                raise RuntimeError("monitor timeout")
        text = self.mon_buf.decode(errors="replace")
        self.mon_buf = b""
        return text

    def monitor(self, cmd, timeout=60):
        self.mon.sendall(cmd.encode() + b"\n")
        return self._mon_until_prompt(timeout)

    def screendump(self, path, tries=12, device=None):
        """Dumps until two in a row are identical (DRM fbdev emulation and
        virtio flush asynchronously); device: of another display than the first."""
        prev = None
        for i in range(tries):
            tmp = f"{path}.{i}"
            self.monitor(f"screendump {tmp}" + (f" {device}" if device else ""))
            try:
                with open(tmp, "rb") as f:
                    data = f.read()
                read_ppm(tmp)
            except (OSError, ValueError):
                data = None
            if data is not None and data == prev:
                os.replace(tmp, path)
                for j in range(i):
                    if os.path.exists(f"{path}.{j}"):
                        os.unlink(f"{path}.{j}")
                return True
            prev = data
            time.sleep(0.15)
        return False

    def lines(self, timeout):
        """Yields serial lines until timeout seconds pass without one."""
        while True:
            while b"\n" in self.ser_buf:
                line, self.ser_buf = self.ser_buf.split(b"\n", 1)
                text = line.decode(errors="replace").rstrip("\r")
                self.serial_log.write(f"{time.monotonic() - self.t0:7.2f} {text}\n")
                self.serial_log.flush()
                yield text
            r, _, _ = select.select([self.ser], [], [], timeout)
            if not r:
                return
            d = self.ser.recv(65536)
            if not d:
                return
            self.ser_buf += d

    def keys(self, names):
        for k in names:
            self.monitor(f"sendkey {k}")
            time.sleep(0.15)  # let the release (after sendkey's 100 ms hold) go first

    def qmp(self, cmd, **arguments):
        """One QMP command (HMP has no input-send-event); returns its
        "return", raises on "error"."""
        if self.qmp_sock is None:
            self.qmp_sock = self._connect(self.qmp_path)
            self.qmp_file = self.qmp_sock.makefile("rwb")
            json.loads(self.qmp_file.readline())  # greeting
            self.qmp("qmp_capabilities")
        self.qmp_file.write(json.dumps({"execute": cmd, "arguments": arguments}).encode() + b"\n")
        self.qmp_file.flush()
        while True:
            line = self.qmp_file.readline()
            if not line:
                raise RuntimeError("QMP closed")
            r = json.loads(line)
            if "return" in r:
                return r["return"]
            if "error" in r:
                raise RuntimeError(f"QMP {cmd}: {r['error'].get('desc')}")

    def key_events(self, device, spec):
        """spec: [(qcode, down)]; device None: the active keyboard."""
        ev = [{"type": "key", "data": {"down": d, "key": {"type": "qcode", "data": k}}} for k, d in spec]
        args = {"events": ev}
        if device:
            args["device"] = device
        self.qmp("input-send-event", **args)

    def host_action(self, words):
        """@@HOST from guest.sh: plug ID | unplug ID | key DEV down|up|tap QCODE |
        flood QCODE N | sendkey KEY (DEV "-": the active keyboard)."""
        verb = words[0]
        if verb == "plug":
            # A USB keyboard on the profile's xhci controller, bound to the
            # display vga0: input-send-event device=vga0 reaches it alone
            # (QMP's device= names a console, not an input device), and
            # events for no console (sendkey) still go to the PS/2 keyboard.
            r = self.monitor(f"device_add usb-kbd,id={words[1]},bus=xhci.0,display=vga0")
            self.bound[words[1]] = "vga0"
        elif verb == "unplug":
            r = self.monitor(f"device_del {words[1]}")
        elif verb == "sendkey":
            self.keys(words[1:])
            return ""
        elif verb == "key":
            dev = self.bound[words[1]] if words[1] != "-" else None
            how, k = words[2], words[3]
            spec = [(k, True), (k, False)] if how == "tap" else [(k, how == "down")]
            for e in spec:  # one per call: USB HID takes one keycode per report
                self.key_events(dev, [e])
                time.sleep(0.05)
            return ""
        elif verb == "flood":
            for _ in range(int(words[2])):
                self.key_events(None, [(words[1], True)])
                self.key_events(None, [(words[1], False)])
                time.sleep(0.02)  # paced so that QEMU's PS/2 queue drops nothing
            return ""
        else:
            return f"unknown host action {verb}"
        # the monitor echoes the command; anything after it is an error
        return "\n".join(l for l in r.splitlines()[1:] if l.strip() and l.strip() != "(qemu)")

    def send(self, text):
        self.ser.sendall(text.encode())

    def stop(self):
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.qlog.close()
        self.serial_log.close()


# ---------------------------------------------------------------- checks

class Checks:
    """The PASS/FAIL lines of one test run (named by prefix) and their tally;
    called as check(ok, name, message), it returns ok."""

    def __init__(self, prefix):
        self.prefix, self.passed, self.failed = prefix, [], []

    def __call__(self, ok, name, msg=""):
        (self.passed if ok else self.failed).append(name)
        log(f"{'PASS' if ok else 'FAIL'} {self.prefix}: {name} {msg}".rstrip())
        return ok

    def summary(self, seconds):
        log(f"{self.prefix}: {len(self.passed)} passed, {len(self.failed)} failed in {seconds:.1f} s" +
            (f": {' '.join(self.failed)}" if self.failed else ""))
        return 1 if self.failed else 0


def screen_until(vm, path, expected, fmt, timeout, pause=0.3):
    """Screendumps into path until the screen is the memory rendering
    expected((width, height)) gives the path of (rendered at the screen's
    size when the program fills it), or timeout seconds pass: the program
    may still show the screen before (shots.poll). Returns (ok, message)."""
    def judge(_):
        try:
            w, h, _ = read_ppm(path)
            return compare(expected((w, h)), path, fmt)
        except (OSError, ValueError) as e:
            return False, f"no memory rendering: {e}"
    ok, msg, _ = shots.poll(lambda: path if vm.screendump(path) else None, judge, timeout, pause)
    return ok, msg if msg != "no picture could be taken" else "screendump never settled"


def run_main(main):
    """Exit with main()'s status; a RuntimeError (qemu gone, a timeout) is a failure."""
    try:
        sys.exit(main())
    except RuntimeError as e:
        log(f"FAIL: {e}")
        sys.exit(1)


# ---------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", required=True, choices=sorted(CONFIGS))
    ap.add_argument("--probe", required=True)
    ap.add_argument("--lab", required=True)
    ap.add_argument("--bgilab", required=True)
    ap.add_argument("--guest-script", required=True)
    ap.add_argument("--fetch", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    cfg = dict(CONFIGS[args.config])
    if os.environ.get("BAREBGI_QEMU_TESTS"):  # while working on one test: only these
        cfg["tests"] = os.environ["BAREBGI_QEMU_TESTS"]

    arch = cfg.get("arch", "amd64")
    qemu = shutil.which(qemu_binary(cfg))
    if not qemu:
        skip(f"{qemu_binary(cfg)} not installed (apt-get install "
             f"{'qemu-system-arm' if arch == 'arm64' else 'qemu-system-x86'})")
    if not shutil.which("cpio"):
        skip("cpio not installed")
    if arch == "amd64":
        busybox = shutil.which("busybox")
        if busybox:
            with open(busybox, "rb") as f:
                if b"ld-linux" in f.read(8192):  # has an ELF interpreter: not static
                    busybox = None
        if not busybox:
            skip("a static busybox is needed (apt-get install busybox-static)")
    else:  # the guest's own, unpacked from Debian's package like the kernel
        busybox = os.path.join(fetch_deb(args.fetch, cache_dir(), arch, "busybox"), "bin", "busybox")
    kernel, moddir = fetch_kernel(args.fetch, cache_dir(), arch)
    run_probe, run_lab = host_runner(args.probe) + [args.probe], host_runner(args.lab) + [args.lab]

    out = args.out
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.endswith(".ppm"):
            os.unlink(os.path.join(out, f))
    initrd = build_initramfs(out, cfg, args.probe, args.lab, args.bgilab, args.guest_script, busybox, moddir)

    expected = {}

    def expect(step):
        if step not in expected:
            p = os.path.join(out, f"expect-{step}.ppm")
            subprocess.run(run_probe + ["expect", step, p], check=True,
                           env=dict(os.environ, BGI_BACKEND="memory"))
            expected[step] = p
        return expected[step]

    def expect_lab(step):
        key = "lab-" + step
        if key not in expected:
            p = os.path.join(out, f"expect-lab-{step}.ppm")
            subprocess.run(run_lab + ["upto", step], check=False, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL,
                           env=dict(os.environ, BGI_BACKEND="memory", BGI_SNAPSHOT=p))
            expected[key] = p
        return expected[key]

    def expect_kiosk(k, size):
        """The kiosk fills the panel (its own layout, not 640x480 scaled): the
        memory backend renders it at the screendump's size."""
        d = os.path.join(out, "expect-kiosk")
        if "kiosk" not in expected:
            shutil.rmtree(d, ignore_errors=True)
            os.makedirs(d)
            keys = "".join(KIOSK_INPUT[key] for _, key in KIOSK)
            subprocess.run([args.bgilab, "kiosk", "--idle", "300", "--snapshot-dir", d], check=False,
                           stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                           env=dict(os.environ, BGI_BACKEND="memory", BGI_INPUT=keys,
                                    BGI_SIZE="%dx%d" % size))
            expected["kiosk"] = d
        return os.path.join(d, f"{k:04d}.ppm")

    def kiosk_screen(k):
        """The screen is the kiosk's k-th (within 15 s)."""
        name = f"kiosk-{k}-{KIOSK[k][0]}"
        ok, msg = screen_until(vm, os.path.join(out, name + ".ppm"), lambda size: expect_kiosk(k, size),
                               lab_fmt, 15)
        return result(ok, f"screen-{name}", msg)

    def lab_hash():
        if "hash" not in expected:
            p = subprocess.run(run_lab + ["hash"], check=True, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, text=True,
                               env=dict(os.environ, BGI_BACKEND="memory"))
            expected["hash"] = [w for w in p.stdout.split("\n") if w.startswith("@@HASH")][0]
        return expected["hash"]

    result = Checks(args.config)
    fmt_of = {}  # backend -> pixel format seen, for comparing shell-requested shots
    t0 = time.monotonic()
    vm = VM(out, kernel, initrd, cfg)
    done = False
    cur_test = "-"
    mouse_at = (-1, -1)
    lab_fmt = "RGB565" if args.config == "vesa16" else "XRGB8888"
    conio = conio_check.Conio(out, run_probe, result, vm, screen_until, lab_fmt)
    try:
        # generous: TCG on a loaded 2-core runner boots slowly
        for line in vm.lines(timeout=150):
            if not line.startswith("@@"):
                if line.strip():
                    log(f"  guest: {line}")
                continue
            words = line.split()
            tag = words[0]
            if tag == "@@PASS":
                result(True, words[1])
            elif tag == "@@FAIL":
                result(False, words[1] if len(words) > 1 else "?", " ".join(words[2:]))
            elif tag in ("@@BOOTED", "@@TEST", "@@HELD", "@@REDRAWN", "@@BACKEND", "@@CRT", "@@SOUND"):
                log(f"  {line}")
                if tag == "@@TEST":
                    cur_test = words[1]
            elif tag == "@@LAB":
                step = words[1]
                name = f"{cur_test}-{step}"
                path = os.path.join(out, name + ".ppm")
                # The program presented before saying so; a device may flush late.
                ok, msg = screen_until(vm, path, lambda size: expect_lab(step), lab_fmt, 15, pause=0.5)
                result(ok, f"screen-{name}", msg)
                if cur_test.startswith("noquit-") and step == "shapes":
                    # BGI_QUIT_CHORD=none: the chord does not end the program;
                    # getch gets it as Ctrl+Backspace (127, as on DOS)
                    vm.keys(["ctrl-alt-backspace"])
                elif step in LAB_KEYS:
                    vm.keys(LAB_KEYS[step][0])
                elif step == "ask":
                    vm.keys(LEAK)
                elif step == "loop" and cur_test.startswith("ttyquit-"):
                    vm.keys(["ctrl-backslash"])  # the terminal's quit chord
                elif step == "loop":
                    vm.keys(["ctrl-alt-backspace"])
            elif tag == "@@KEY":
                step, got = words[1], " ".join(words[2:4])
                want = LAB_KEYS.get(step, ([], "?"))[1]
                if cur_test.startswith("noquit-") and step == "shapes":
                    want = "127 -1"
                result(got == want, f"keys-{cur_test}-{step}", f"getch gave '{got}', want '{want}'")
            elif tag == "@@KEYS":
                got = " ".join(words[2:])
                result(got == LEAK_CODES, f"keys-{cur_test}", f"getch gave '{got}', want '{LEAK_CODES}'")
            elif tag == "@@HOST":
                try:
                    err = vm.host_action(words[1:])
                except RuntimeError as e:
                    err = str(e)
                vm.send("ack\n")
                if err:
                    result(False, f"host-{cur_test}-{words[1]}", err)
            elif tag == "@@KIOSK":
                # start: the menu is on the screen; keys: each screen, then its key
                if words[1] == "start":
                    kiosk_screen(0)
                else:
                    for k, (_, key) in enumerate(KIOSK):
                        if k and not kiosk_screen(k):
                            break
                        vm.keys([key])
                vm.send("ack\n")
            elif tag == "@@WANTKEYS":
                vm.keys(WANTKEYS[words[1]])
            elif tag == "@@HASH":
                want = lab_hash()
                result(line.strip() == want, f"hash-{cur_test}",
                       f"guest '{line.strip()}', memory backend on the host '{want}'")
            elif tag == "@@SHOT":
                name, backend, fmt, geo, scale, ox, oy = words[1:8]
                path = os.path.join(out, name + ".ppm")
                if backend != "-":
                    fmt_of[name.split("-")[0]] = fmt
                # The program presented before saying so, but DRM's fbdev
                # emulation flushes from a kernel worker: under TCG on a
                # loaded machine two equal dumps in a row can still be the
                # frame before. Judge again for a few seconds before failing.
                verdicts, settled = [], False
                for _ in range(8):
                    if vm.screendump(path, device=cfg.get("dumps", {}).get(name.split("-")[0])):
                        settled, verdicts = True, []
                        check_shot(name, backend, fmt, geo, scale, ox, oy, path, out, expect,
                                   lambda ok, n, m="": verdicts.append((ok, n, m)),
                                   fmt_of, args.config, cfg.get("formats", {}))
                        if all(v[0] for v in verdicts):
                            break
                    time.sleep(0.5)
                vm.send("ack\n")
                if not settled:
                    result(False, f"shot-{name}", "screendump never settled")
                for v in verdicts:
                    result(*v)
            elif tag == "@@MOUSE":
                # the cursor follows mouse_move (shown while the program waits in
                # getch), the old place shows the page again; then a click
                be = cur_test.split("-")[-1]
                got = (int(words[2]), int(words[3]))
                result(got == MOUSE_START, f"mouse-{be}-start", f"mousex/y {got}, want {MOUSE_START}")
                shape = [r.rstrip("\n")[:-1] for r in subprocess.run(
                    run_probe + ["cursorshape"], check=True, stdout=subprocess.PIPE,
                    text=True).stdout.splitlines()]
                x, y = MOUSE_START
                for n, (dx, dy) in enumerate(MOUSE_MOVES):
                    vm.monitor(f"mouse_move {dx} {dy}")
                    x, y = x + dx, y + dy
                    want = with_cursor(expect_lab("shapes"), shape, x, y,
                                       os.path.join(out, f"expect-{cur_test}-{n}.ppm"))
                    path = os.path.join(out, f"{cur_test}-{n}.ppm")
                    # the cursor is drawn once the program sees the move: until then the old place
                    ok, msg = screen_until(vm, path, lambda size: want, lab_fmt, 15, pause=0.5)
                    result(ok, f"screen-{cur_test}-{n}", f"cursor at {x},{y}: {msg}")
                mouse_at = (x, y)
                vm.monitor("mouse_button 1")
                time.sleep(0.2)
                vm.monitor("mouse_button 0")
                time.sleep(0.3)
                vm.keys(["ret"])
            elif tag == "@@CLICK":
                k, had, cx, cy, mx, my = (int(w) for w in words[1:7])
                want = f"key 13 click 1 at {mouse_at[0]},{mouse_at[1]} mouse {mouse_at[0]},{mouse_at[1]}"
                got = f"key {k} click {had} at {cx},{cy} mouse {mx},{my}"
                result(got == want, f"click-{cur_test}", f"got '{got}', want '{want}'")
            elif tag == "@@INT33":
                # function 3 after the click: released, where the click was; function 0: installed, 2 buttons
                got, want = " ".join(words[1:6]), f"0 {mouse_at[0]} {mouse_at[1]} 1 2"
                result(got == want, f"int33-{cur_test}", f"got '{got}', want '{want}'")
            elif tag in ("@@VROW", "@@VCSA", "@@CONIO"):
                conio.line(words, cur_test.split("-")[-1])
            elif tag == "@@DONE":
                done = True
                break
    finally:
        vm.stop()
    if "sound" in cfg["tests"].split():
        check_sound(vm.wav_path, result)
    if not done:
        result(False, "guest-finished", "no @@DONE (timeout or crash; see serial.log)")
    return result.summary(time.monotonic() - t0)


def check_shot(name, backend, fmt, geo, scale, ox, oy, path, out, expect, result, fmt_of, config,
               formats):
    parts = name.split("-")
    step = parts[-1]
    if step in STEPS:
        ok, msg = compare(expect(step), path, fmt)
        w, h, _ = read_ppm(path)
        if geo != f"{w}x{h}":
            ok, msg = False, f"backend says {geo}, screen is {w}x{h}; " + msg
        want_backend = {"drm": "drm", "drm1": "drm", "fbdev": "fbdev", "fb16": "fbdev",
                        "cirrus": "drm", "drm565": "drm"}.get(parts[0])
        if parts[0] == "auto":
            want_backend = "drm" if config in ("bochs", "virtio", "arm64") else "fbdev"
        if want_backend and backend != want_backend:
            ok, msg = False, f"backend {backend}, want {want_backend}; " + msg
        if parts[0] in formats and fmt != formats[parts[0]]:
            ok, msg = False, f"format {fmt}, want {formats[parts[0]]}; " + msg
        result(ok, f"screen-{name}", f"[{backend} {fmt}] {msg}")
    elif len(parts) == 3 and parts[1] == "vt" and parts[2] in ("own", "back"):
        ok, msg = compare(expect("fill"), path, fmt_of.get(parts[0], "XRGB8888"))
        result(ok, f"screen-{name}", msg)
    elif len(parts) == 3 and parts[1] == "vt" and parts[2] == "away":
        ok, _ = compare(expect("fill"), path, "XRGB8888")
        result(not ok, f"screen-{name}", "shows another console" if not ok else "still shows our page")
    elif len(parts) >= 3 and parts[1] == "after":
        before = os.path.join(out, f"{parts[0]}-before.ppm")
        same = open(before, "rb").read() == open(path, "rb").read()
        result(same, f"screen-{name}", "console as before" if same else "differs from before the program")


if __name__ == "__main__":
    run_main(main)
