#!/usr/bin/env python3
"""kiosk_boot.py - the lab kiosk booted end to end: a minimal Debian 12 with
systemd (mmdebstrap, Debian's packages only) with our .debs installed and
bgilab-kiosk@tty1 enabled by bgilab-kiosk-enable, booted under
qemu-system-x86_64 with Debian's kernel (the whole system is the initramfs:
no disk, no initramfs-tools). A root shell on the serial port (a test-only
unit, not on any VT) reports the services' states; the screen is checked
from screendumps against the memory backend's rendering of the same keys.

Exit 0 passed, 1 failed, 77 skipped (not root, no mmdebstrap/qemu/kernel).
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "qemu"))
import run  # noqa: E402  (the qemu suite's VM, kernel fetch and screen comparison)

SKIP = 77
# the kernel modules the image needs beyond what is built in: bochs (DRM),
# the USB keyboard that is unplugged and plugged (xhci, usbhid), evdev
MODULES = ["bochs", "xhci_pci", "usbhid", "hid_generic", "evdev"]
PACKAGES = ["systemd", "systemd-sysv", "udev", "kmod", "libdrm2", "libevdev2", "libpng16-16",
            "hershey-fonts-data"]

TEST_UNIT = """[Unit]
Description=barebgi test harness: a root shell on ttyS0 for the QEMU test (not in the package)
After=systemd-user-sessions.service bgilab-kiosk@tty1.service
[Service]
ExecStart=/bin/sh /usr/local/lib/barebgi-test-shell
StandardInput=tty
StandardOutput=tty
TTYPath=/dev/ttyS0
[Install]
WantedBy=multi-user.target
"""
# one command a line from the host; its output, then @@DONE status
TEST_SHELL = """stty -echo -icanon raw 2>/dev/null; stty -echo icanon 2>/dev/null
echo @@READY
while IFS= read -r line; do
    sh -c "$line" 2>&1
    rc=$?
    echo
    echo "@@DONE $rc"
done
"""


def log(*a):
    print(*a, flush=True)


def build_image(out, debs, kdir, kver, cache):
    """The system as a directory (mmdebstrap, root mode), then a cpio of it."""
    root = os.path.join(out, "root")
    if os.path.exists(root):
        subprocess.run(["rm", "-rf", root], check=True)
    arch = os.path.join(cache, "apt-archives")
    os.makedirs(arch, exist_ok=True)
    hooks = os.path.join(out, "hooks")
    os.makedirs(hooks, exist_ok=True)
    with open(os.path.join(hooks, "barebgi-test.service"), "w") as f:
        f.write(TEST_UNIT)
    with open(os.path.join(hooks, "barebgi-test-shell"), "w") as f:
        f.write(TEST_SHELL)
    t0 = time.monotonic()
    cmd = ["mmdebstrap", "--variant=minbase", "--mode=root", "--quiet",
           "--include=" + ",".join(PACKAGES),
           "--dpkgopt=path-exclude=/usr/share/doc/*", "--dpkgopt=path-exclude=/usr/share/man/*",
           "--dpkgopt=path-exclude=/usr/share/locale/*", "--skip=essential/unlink",
           '--setup-hook=mkdir -p "$1"/var/cache/apt/archives/',
           f"--setup-hook=sync-in {arch} /var/cache/apt/archives/",
           f"--customize-hook=sync-out /var/cache/apt/archives {arch}",
           '--customize-hook=mkdir -p "$1"/tmp/debs',
           f"--customize-hook=copy-in {' '.join(debs)} /tmp/debs",
           '--customize-hook=chroot "$1" sh -c "apt-get install -y -q /tmp/debs/*.deb && rm -rf /tmp/debs"',
           # what an admin does: one command
           '--customize-hook=chroot "$1" bgilab-kiosk-enable tty1',
           f"--customize-hook=copy-in {hooks}/barebgi-test.service /etc/systemd/system",
           f"--customize-hook=copy-in {hooks}/barebgi-test-shell /usr/local/lib",
           '--customize-hook=chroot "$1" systemctl enable barebgi-test.service',
           # the serial port is the test's (run.VM boots with console=ttyS0)
           '--customize-hook=chroot "$1" systemctl mask serial-getty@ttyS0.service',
           '--customize-hook=echo barebgi-kiosk > "$1"/etc/hostname',
           # the kernel runs /init from the initramfs: systemd itself
           '--customize-hook=ln -s /lib/systemd/systemd "$1"/init',
           "bookworm", root]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(out, "mmdebstrap.log"), "w") as f:
        f.write(p.stdout)
    if p.returncode != 0:
        log(p.stdout[-3000:])
        raise RuntimeError("mmdebstrap failed (mmdebstrap.log)")
    t1 = time.monotonic()
    # Debian's kernel modules we need, where modprobe looks, indexed by depmod
    idx = run.module_index(os.path.join(kdir, "lib", "modules", kver))
    mdir = os.path.join(root, "lib", "modules", kver)
    src_mdir = os.path.join(kdir, "lib", "modules", kver)
    for m in run.module_order(MODULES, idx):
        rel = os.path.relpath(idx[m], src_mdir)
        os.makedirs(os.path.dirname(os.path.join(mdir, rel)), exist_ok=True)
        shutil.copy(idx[m], os.path.join(mdir, rel))
    for f in ("modules.builtin", "modules.builtin.modinfo", "modules.order"):
        if os.path.exists(os.path.join(src_mdir, f)):
            shutil.copy(os.path.join(src_mdir, f), mdir)
    subprocess.run(["depmod", "-b", root, kver], check=True)
    img = os.path.join(out, "image.cpio")
    files = subprocess.run(["find", ".", "-mindepth", "1", "-xdev"], cwd=root, stdout=subprocess.PIPE,
                           check=True).stdout
    with open(img, "wb") as f:
        subprocess.run(["cpio", "-o", "-H", "newc", "--quiet"], cwd=root, input=files, stdout=f, check=True)
    subprocess.run(["rm", "-rf", root], check=True)
    log(f"image: mmdebstrap {t1 - t0:.0f} s, modules and cpio {time.monotonic() - t1:.0f} s, "
        f"{os.path.getsize(img) // (1 << 20)} MiB")
    return img


class Shell:
    """The serial root shell: one command, its output."""

    def __init__(self, vm):
        self.vm = vm

    def wait_ready(self, timeout):
        end = time.monotonic() + timeout
        for line in self.vm.lines(timeout):
            if "@@READY" in line:
                return True
            if time.monotonic() > end:
                break
        return False

    def run(self, cmd, timeout=60):
        self.vm.send(cmd + "\n")
        out = []
        for line in self.vm.lines(timeout):
            if "@@DONE" in line:
                return int(line.split("@@DONE")[1].split()[0]), "\n".join(out)
            out.append(line)
        return -1, "\n".join(out) + " (no answer)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--src", required=True)
    ap.add_argument("--debs", required=True, help="build-debs.sh's output directory")
    ap.add_argument("--build-debs", required=True)
    ap.add_argument("--bgilab", required=True, help="the build's bgilab, for the expected screens")
    ap.add_argument("--fetch", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if os.geteuid() != 0:
        run.skip("mmdebstrap's root mode (the image's device nodes and owners) needs root")
    for tool in ("mmdebstrap", "cpio", "depmod", os.environ.get("BAREBGI_QEMU", "qemu-system-x86_64")):
        if not shutil.which(tool):
            run.skip(f"{tool} not installed")
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.endswith(".ppm") or f.endswith(".png"):
            os.unlink(os.path.join(out, f))
    cache = run.cache_dir()
    kernel, moddir = run.fetch_kernel(args.fetch, cache)
    kdir = os.path.dirname(os.path.dirname(os.path.dirname(moddir)))
    kver = os.path.basename(moddir)

    t0 = time.monotonic()
    r = subprocess.run(["sh", args.build_debs, args.src, args.debs])
    if r.returncode != 0:
        return r.returncode
    debs = sorted(os.path.join(args.debs, f) for f in os.listdir(args.debs)
                  if f.endswith(".deb") and "dbgsym" not in f and not f.startswith("libbarebgi-dev"))
    t1 = time.monotonic()
    img = build_image(out, debs, kdir, kver, cache)
    t2 = time.monotonic()

    # the screens the kiosk must show, from the memory backend, same keys
    keys = [("menu", "down", "{down}"), ("menu-down", "ret", "\r"), ("form", "ret", "\r"),
            ("view", "esc", "\x1b"), ("form-back", "esc", "\x1b"), ("menu-back", None, "")]
    exp = os.path.join(out, "expect")

    def render_expected(size):
        """The kiosk fills the panel: rendered at the screendump's size."""
        shutil.rmtree(exp, ignore_errors=True)
        os.makedirs(exp)
        subprocess.run([args.bgilab, "kiosk", "--config", os.path.join(args.src, "systemd", "kiosk.conf"),
                        "--snapshot-dir", exp], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                       env=dict(os.environ, BGI_BACKEND="memory", BGI_SIZE="%dx%d" % size,
                                BGI_INPUT="".join(k[2] for k in keys) + "\x1b"), check=False)

    cfg = {"append": "systemd.show_status=0 rootfstype=tmpfs",
           "qemu": ["-m", "1024", "-device", "VGA,id=vga0", "-device", "qemu-xhci,id=xhci",
                    "-device", "usb-kbd,id=kbd1,bus=xhci.0,display=vga0"]}
    passed, failed = [], []

    def result(ok, name, msg=""):
        (passed if ok else failed).append(name)
        log(f"{'PASS' if ok else 'FAIL'}: {name}{': ' + msg if msg else ''}")
        return ok

    vm = run.VM(out, kernel, img, cfg)
    sh = Shell(vm)
    try:
        # the shell comes after the kiosk's unit started; under TCG a cold
        # boot of systemd takes a minute or two
        if not result(sh.wait_ready(600), "booted", f"{time.monotonic() - vm.t0:.0f} s to the test shell"):
            raise RuntimeError("the system never came up (serial.log, qemu.log)")
        boot_s = time.monotonic() - vm.t0

        def state(unit):
            return sh.run(f"systemctl is-active {unit}")[1].strip().splitlines()[-1:] or ["?"]

        def wait_state(unit, want, timeout):
            end = time.monotonic() + timeout
            while time.monotonic() < end:
                s = state(unit)[0]
                if s == want:
                    return True, s
                time.sleep(1)
            return False, s

        def main_pid():
            rc, o = sh.run("systemctl show -p MainPID --value bgilab-kiosk@tty1")
            return o.strip().splitlines()[-1] if o.strip() else "0"

        def screen(k, name=None, timeout=60):
            name = name or f"kiosk-{k}-{keys[k][0]}"
            path = os.path.join(out, name + ".ppm")
            ok, msg = False, "no screendump"
            end = time.monotonic() + timeout
            while time.monotonic() < end:
                if vm.screendump(path):
                    if not os.path.isdir(exp):
                        w, h, _ = run.read_ppm(path)
                        render_expected((w, h))
                    ok, msg = run.compare(os.path.join(exp, f"{k:04d}.ppm"), path, "XRGB8888")
                    if ok:
                        break
                time.sleep(1)
            subprocess.run(["convert", path, os.path.join(out, name + ".png")], check=False,
                           stderr=subprocess.DEVNULL)
            return result(ok, f"screen-{name}", msg)

        ok, s = wait_state("bgilab-kiosk@tty1", "active", 120)
        result(ok, "kiosk-active", s)
        # agetty names its tty "-" (its stdin): count those whose stdin is tty1
        getty_tty1 = ("for p in $(grep -l agetty /proc/[0-9]*/comm 2>/dev/null); do "
                      "readlink ${p%comm}fd/0; done | grep -c '^/dev/tty1$' || true")
        rc, o = sh.run("cat /sys/class/tty/tty0/active; echo gettys=$(" + getty_tty1 + ")")
        result("tty1" in o and "gettys=0" in o, "tty1-shown-no-getty-on-it", o.replace("\n", " "))
        result(state("getty@tty1")[0] != "active", "getty-tty1-stopped")
        rc, o = sh.run("ps -o user= -p $(systemctl show -p MainPID --value bgilab-kiosk@tty1) 2>/dev/null || "
                       "awk '/^Uid:/ {print $2}' /proc/$(systemctl show -p MainPID --value bgilab-kiosk@tty1)/status")
        result(o.strip().splitlines()[-1:] != ["0"], "kiosk-not-root", o.strip())
        # the menu after boot, no login; then keys navigate and run an experiment
        screen(0)
        for k, (name, key, _) in enumerate(keys[:-1]):
            vm.keys([key])
            screen(k + 1)
        # typed on the menu: the kiosk ignores these; no getty may see them
        vm.keys(["z", "z", "z", "z"])
        screen(5, "menu-after-typing")

        # killed: back within RestartSec (2 s) plus its start
        pid = main_pid()
        t = time.monotonic()
        sh.run(f"kill -KILL {pid}")
        end = time.monotonic() + 60
        new = pid
        while time.monotonic() < end:
            new = main_pid()
            if new not in ("0", pid) and state("bgilab-kiosk@tty1")[0] == "active":
                break
            time.sleep(0.5)
        back = time.monotonic() - t
        result(new not in ("0", pid), "restart-after-kill", f"pid {pid} -> {new} in {back:.1f} s")
        screen(0, "menu-after-restart")
        result(state("getty@tty1")[0] != "active", "getty-stays-off-after-restart")
        rc, o = sh.run("echo gettys=$(" + getty_tty1 + ")")
        result("gettys=0" in o, "no-getty-on-tty1-after-restart", o.strip())

        # the keyboard unplugged and plugged in again: the kiosk stays, reads the new one
        pid = main_pid()
        r = vm.monitor("device_del kbd1")
        time.sleep(3)
        rc, o = sh.run("ls /dev/input/")
        result(state("bgilab-kiosk@tty1")[0] == "active" and main_pid() == pid, "survives-unplug", o.replace("\n", " "))
        r = vm.monitor("device_add usb-kbd,id=kbd2,bus=xhci.0,display=vga0")
        result("Error" not in r, "replug", r.strip().replace("\n", " ")[-120:])
        time.sleep(5)

        def usb_keys(names):
            # QMP's device=vga0 reaches the keyboard bound to vga0 alone (run.py's
            # plug): these keys can only come through the plugged-in keyboard
            for k in names:
                vm.key_events("vga0", [(k, True)])
                time.sleep(0.05)
                vm.key_events("vga0", [(k, False)])
                time.sleep(0.2)
        usb_keys(["down", "ret"])
        screen(2, "form-after-replug")
        usb_keys(["esc"])
        screen(5, "menu-after-replug")
        result(main_pid() == pid, "same-process-after-replug")

        # the instructor's chord: the kiosk ends, the getty's login comes
        vm.keys(["ctrl-alt-shift-f12"])
        ok, s = wait_state("getty@tty1", "active", 60)
        result(ok, "chord-getty-back", s)
        ok, s = wait_state("bgilab-kiosk@tty1", "inactive", 30)
        result(ok, "chord-kiosk-stays-stopped", s)
        time.sleep(3)
        rc, o = sh.run("cat /dev/vcs1 | tr -s ' ' | fold -w 80")
        result("login:" in o, "login-prompt-on-tty1", o.strip()[-200:])
        result("zzzz" not in o, "no-kiosk-key-reached-the-getty", o.strip()[-200:])
        path = os.path.join(out, "after-chord.ppm")
        vm.screendump(path)
        subprocess.run(["convert", path, os.path.join(out, "after-chord.png")], check=False)

        # started again by hand: the getty leaves, the menu is back
        sh.run("systemctl start bgilab-kiosk@tty1")
        ok, s = wait_state("getty@tty1", "inactive", 60)
        result(ok, "start-again-stops-getty", s)
        screen(0, "menu-started-again")
        # a kiosk that cannot open the display: retried, then it gives up and
        # the login prompt comes back (the manager's environment reaches it)
        sh.run("systemctl set-environment BGI_DRM_DEVICE=/nonexistent BGI_FBDEV=/nonexistent && "
               "systemctl restart bgilab-kiosk@tty1")
        ok, s = wait_state("getty@tty1", "active", 180)
        rc, res = sh.run("systemctl show -P Result bgilab-kiosk@tty1; systemctl show -P NRestarts bgilab-kiosk@tty1")
        result(ok and "start-limit-hit" in res, "gives-up-getty-back", f"getty {s}, kiosk {res.split()}")
        rc, o = sh.run("journalctl -b -u bgilab-kiosk@tty1 --no-pager -o cat | grep -c 'no display' || true")
        result(o.strip().splitlines()[-1:] != ["0"], "journal-says-why", o.strip())
        sh.run("systemctl poweroff --no-block")
    finally:
        vm.stop()
    t3 = time.monotonic()
    log(f"timing: packages {t1 - t0:.0f} s, image {t2 - t1:.0f} s, boot to the test shell {boot_s:.0f} s, "
        f"checks and shutdown {t3 - t2 - boot_s:.0f} s; total {t3 - t0:.0f} s")
    log(f"{len(passed)} passed, {len(failed)} failed" + (f": {' '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as e:
        log(f"FAIL: {e}")
        sys.exit(1)
