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
import hashlib
import inspect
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
# base.sh's packages for the package test's compiling, taken away here
DEV_PACKAGES = ["gcc", "libc6-dev", "pkg-config", "libdrm-dev", "libevdev-dev", "libpng-dev", "libchafa-dev",
                "libglib2.0-dev"]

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


def cpu():
    """CPU seconds used so far by this test and what it waited for (qemu,
    mmdebstrap, dpkg): on a shared machine a better measure of what a phase
    costs than the wall clock, which counts the others' load."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def image_stamp(base, debs, kver):
    """What the image is made of: the base system, our packages, the test's
    units, the kernel, and this function and build_image themselves."""
    h = hashlib.sha256()
    with open(os.path.join(base, ".stamp"), "rb") as f:
        h.update(f.read())
    for d in debs:
        with open(d, "rb") as f:
            h.update(hashlib.sha256(f.read()).digest())
    for part in (TEST_UNIT, TEST_SHELL, " ".join(MODULES), " ".join(DEV_PACKAGES), kver,
                 inspect.getsource(image_stamp), inspect.getsource(build_image)):
        h.update(part.encode())
    return h.hexdigest()


def build_image(out, base, debs, kdir, kver, in_root):
    """base.sh's system with our packages installed and the kiosk enabled
    (as an admin does it), the compiler side taken away, the kernel's
    modules; a cpio of it. Made again only when what it is made of changed
    (image_stamp), so that one run makes it once."""
    img = os.path.join(out, "image.cpio")
    stamp = image_stamp(base, debs, kver)
    stamp_file = os.path.join(out, "image.stamp")
    if os.path.exists(img) and os.path.exists(stamp_file) and open(stamp_file).read() == stamp:
        log(f"image: {img} is made of the same things already")
        return img
    for f in (img, stamp_file):
        if os.path.exists(f):
            os.unlink(f)
    root = os.path.join(out, "root")
    if os.path.exists(root):
        subprocess.run(["rm", "-rf", root], check=True)
    os.makedirs(root)
    t0 = time.monotonic()
    subprocess.run(["tar", "-xf", os.path.join(base, "base.tar"), "-C", root], check=True)
    os.makedirs(os.path.join(root, "tmp", "debs"))
    for d in debs:
        shutil.copy(d, os.path.join(root, "tmp", "debs"))
    with open(os.path.join(root, "etc", "systemd", "system", "barebgi-test.service"), "w") as f:
        f.write(TEST_UNIT)
    os.makedirs(os.path.join(root, "usr", "local", "lib"), exist_ok=True)
    with open(os.path.join(root, "usr", "local", "lib", "barebgi-test-shell"), "w") as f:
        f.write(TEST_SHELL)
    steps = [
        "apt-get install -y -q /tmp/debs/*.deb && rm -rf /tmp/debs",
        # the package test's compiler side: not on a kiosk
        "apt-get purge -y -q --autoremove " + " ".join(DEV_PACKAGES),
        # what an admin does: one command
        "bgilab-kiosk-enable tty1",
        "systemctl enable barebgi-test.service",
        # the serial port is the test's (run.VM boots with console=ttyS0)
        "systemctl mask serial-getty@ttyS0.service",
        "echo barebgi-kiosk > /etc/hostname",
        # the kernel runs /init from the initramfs: systemd itself
        "ln -s /lib/systemd/systemd /init",
    ]
    with open(os.path.join(out, "image.log"), "w") as lf:
        for step in steps:
            lf.write(f"# {step}\n")
            lf.flush()
            p = subprocess.run(["sh", in_root, root, "sh", "-c", step], stdout=lf, stderr=subprocess.STDOUT,
                               env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))
            if p.returncode != 0:
                raise RuntimeError(f"image: '{step}' failed (image.log)")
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
    files = subprocess.run(["find", ".", "-mindepth", "1", "-xdev"], cwd=root, stdout=subprocess.PIPE,
                           check=True).stdout
    with open(img + ".part", "wb") as f:
        subprocess.run(["cpio", "-o", "-H", "newc", "--quiet"], cwd=root, input=files, stdout=f, check=True)
    os.replace(img + ".part", img)
    subprocess.run(["rm", "-rf", root], check=True)
    with open(stamp_file, "w") as f:
        f.write(stamp)
    log(f"image: unpacking the base, installing and enabling {t1 - t0:.0f} s, modules and cpio "
        f"{time.monotonic() - t1:.0f} s, {os.path.getsize(img) // (1 << 20)} MiB")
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
    ap.add_argument("--base", required=True, help="base.sh's output directory")
    ap.add_argument("--base-sh", required=True)
    ap.add_argument("--in-root", required=True)
    ap.add_argument("--bgilab", required=True, help="the build's bgilab, for the expected screens")
    ap.add_argument("--fetch", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if os.geteuid() != 0:
        run.skip("mmdebstrap's root mode (the image's device nodes and owners) needs root")
    for tool in ("mmdebstrap", "cpio", "depmod", "unshare", os.environ.get("BAREBGI_QEMU", "qemu-system-x86_64")):
        if not shutil.which(tool):
            run.skip(f"{tool} not installed")
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.endswith(".ppm") or f.endswith(".png"):
            os.unlink(os.path.join(out, f))
    cache = run.cache_dir()
    kernel, moddir = run.fetch_kernel(args.fetch, cache, "amd64")
    kdir = os.path.dirname(os.path.dirname(os.path.dirname(moddir)))
    kver = os.path.basename(moddir)

    t0, c0 = time.monotonic(), cpu()
    r = subprocess.run(["sh", args.build_debs, args.src, args.debs])
    if r.returncode != 0:
        return r.returncode
    # a kiosk has the library and bgilab, not the development packages
    debs = sorted(os.path.join(args.debs, f) for f in os.listdir(args.debs)
                  if f.endswith(".deb") and f.split("_")[0] in ("libbarebgi0", "bgilab"))
    r = subprocess.run(["sh", args.base_sh, args.base])
    if r.returncode != 0:
        return r.returncode
    t1, c1 = time.monotonic(), cpu()
    img = build_image(out, args.base, debs, kdir, kver, args.in_root)
    t2, c2 = time.monotonic(), cpu()

    # the screens the kiosk must show, from the memory backend, same keys
    keys = [("menu", "down", "{down}"), ("menu-down", "ret", "\r"), ("form", "ret", "\r"),
            ("view", "esc", "\x1b"), ("form-back", "esc", "\x1b"), ("menu-back", None, "")]
    exp = os.path.join(out, "expect")

    def expected(k, size):
        """The kiosk fills the panel: rendered at the screendump's size (the
        mode a start of the kiosk chooses: each size once)."""
        d = os.path.join(exp, "%dx%d" % size)
        if not os.path.isdir(d):
            os.makedirs(d)
            # as the service runs it (ExecStart: --no-quit)
            subprocess.run([args.bgilab, "kiosk", "--no-quit", "--config",
                            os.path.join(args.src, "systemd", "kiosk.conf"), "--snapshot-dir", d],
                           stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                           env=dict(os.environ, BGI_BACKEND="memory", BGI_SIZE="%dx%d" % size,
                                    BGI_INPUT="".join(k[2] for k in keys) + "\x1b"), check=False)
        return os.path.join(d, f"{k:04d}.ppm")
    shutil.rmtree(exp, ignore_errors=True)

    cfg = {"append": "systemd.show_status=0 rootfstype=tmpfs",
           "qemu": ["-m", "1024", "-device", "VGA,id=vga0", "-device", "qemu-xhci,id=xhci",
                    "-device", "usb-kbd,id=kbd1,bus=xhci.0,display=vga0"]}
    check = run.Checks("kiosk-boot")
    vm = run.VM(out, kernel, img, cfg)
    sh = Shell(vm)
    boot_s = boot_cpu = 0
    try:
        # the shell comes after the kiosk's unit started; under TCG a cold
        # boot of systemd takes a minute or two
        if not check(sh.wait_ready(600), "booted", f"{time.monotonic() - vm.t0:.0f} s to the test shell"):
            raise RuntimeError("the system never came up (serial.log, qemu.log)")
        boot_s = time.monotonic() - vm.t0
        with open(f"/proc/{vm.proc.pid}/stat") as f:
            st = f.read().rsplit(")", 1)[1].split()
        boot_cpu = (int(st[11]) + int(st[12])) / os.sysconf("SC_CLK_TCK")
        log(f"booted: {boot_s:.0f} s, qemu's CPU {boot_cpu:.0f} s")
        unit = "bgilab-kiosk@tty1"

        def last(cmd, timeout=60):
            o = sh.run(cmd, timeout)[1].strip().splitlines()
            return o[-1].strip() if o else ""

        def prop(name, u=unit):
            return last(f"systemctl show -P {name} {u}")

        def wait_for(pred, timeout, pause=1.0):
            """pred() -> (done, value); polled until done or timeout."""
            end = time.monotonic() + timeout
            while True:
                done, v = pred()
                if done or time.monotonic() > end:
                    return done, v
                time.sleep(pause)

        def wait_state(u, want, timeout, pause=1.0):
            return wait_for(lambda: (lambda s: (s == want, s))(last(f"systemctl is-active {u}")), timeout, pause)

        def gettys_on_tty1():
            # agetty's command line names its tty "-" (its stdin), so look at
            # the stdin of every agetty; and the units that would run one there
            o = sh.run("for p in $(grep -lx agetty /proc/[0-9]*/comm 2>/dev/null); do "
                       "readlink ${p%comm}fd/0; done | grep -c '^/dev/tty1$'; "
                       "systemctl is-active getty@tty1 autovt@tty1 | tr '\\n' ' '")[1].split()
            return o

        def no_getty(name):
            o = gettys_on_tty1()
            check(o[:1] == ["0"] and "active" not in o[1:], name,
                  f"agettys on tty1: {o[:1]}, getty@tty1 and autovt@tty1: {o[1:]}")

        def screen(k, name=None, timeout=60):
            name = name or f"kiosk-{k}-{keys[k][0]}"
            path = os.path.join(out, name + ".ppm")
            ok, msg = run.screen_until(vm, path, lambda size: expected(k, size), "XRGB8888", timeout, 1.0)
            subprocess.run(["convert", path, os.path.join(out, name + ".png")], check=False,
                           stderr=subprocess.DEVNULL)
            return check(ok, f"screen-{name}", msg)

        def restarted(old_pid, name, timeout=90):
            """A new main process, started RestartSec (2 s) after the old one
            ended by the guest's own clock (systemd's timestamps)."""
            ok, pid = wait_for(lambda: (lambda p: (p not in ("", "0", old_pid) and
                                                  last(f"systemctl is-active {unit}") == "active", p))(
                prop("MainPID")), timeout, 0.5)
            # left active when the old process ended, active again when the new one started
            ended = prop("ActiveExitTimestampMonotonic")
            began = prop("ActiveEnterTimestampMonotonic")
            try:
                gap = (int(began) - int(ended)) / 1e6
            except ValueError:
                gap = -1.0
            # RestartSec, plus the guest's time to set the unit up again
            # (namespaces, the exec) under TCG: 3.3-5.8 s at a load of 10-13
            check(ok and 2.0 <= gap < 12.0, name,
                  f"pid {old_pid} -> {pid}, started {gap:.2f} s after the old one ended (RestartSec=2)")
            return pid

        ok, s = wait_state(unit, "active", 120)
        check(ok, "kiosk-active", s)
        rc, o = sh.run("cat /sys/class/tty/tty0/active")
        check(o.strip().endswith("tty1"), "tty1-shown", o.strip())
        no_getty("no-getty-on-tty1")
        uid = last(f"awk '/^Uid:/ {{print $2}}' /proc/$(systemctl show -P MainPID {unit})/status")
        check(uid not in ("", "0"), "kiosk-not-root", f"uid {uid}")

        # the menu after boot, no login; then keys navigate and run an experiment
        screen(0)
        for k, (name, key, _) in enumerate(keys[:-1]):
            vm.keys([key])
            screen(k + 1)
        # typed on the menu: the kiosk ignores these; no getty may see them
        vm.keys(["z", "z", "z", "z"])
        screen(5, "menu-after-typing")

        # a student's Esc or q on the menu: nothing (the service runs it
        # --no-quit; each exit would count toward the start limit): the same
        # process, no restart, and Up still moves the bar (row 1 to row 0)
        pid, n_restarts = prop("MainPID"), prop("NRestarts")
        vm.keys(["esc", "q", "esc", "up"])
        screen(0, "menu-after-esc")
        check(prop("MainPID") == pid and prop("NRestarts") == n_restarts and
              last(f"systemctl is-active {unit}") == "active", "esc-on-menu-ignored",
              f"pid {pid} -> {prop('MainPID')}, restarts {n_restarts} -> {prop('NRestarts')}")
        no_getty("no-getty-after-esc")

        # killed: back within RestartSec (2 s)
        pid = prop("MainPID")
        sh.run(f"kill -KILL {pid}")
        restarted(pid, "restart-after-kill")
        screen(0, "menu-after-restart")
        no_getty("no-getty-after-kill")

        # the keyboard unplugged and plugged in again: the kiosk stays, and
        # opens the new one (its open event devices, counted in /proc: udev
        # grants the input group access some time after the node appears)
        pid = prop("MainPID")

        def kiosk_inputs():
            return last(f"ls -l /proc/{pid}/fd 2>/dev/null | grep -c /dev/input/event || true")
        before = kiosk_inputs()
        vm.monitor("device_del kbd1")
        ok, n = wait_for(lambda: (lambda c: (c.isdigit() and before.isdigit() and int(c) < int(before), c))(
            kiosk_inputs()), 60)
        check(ok and last(f"systemctl is-active {unit}") == "active" and prop("MainPID") == pid, "survives-unplug",
              f"the kiosk's event devices {before} -> {n}, kiosk {prop('MainPID')} (was {pid})")
        r = vm.monitor("device_add usb-kbd,id=kbd2,bus=xhci.0,display=vga0")
        ok, n2 = wait_for(lambda: (lambda c: (c == before, c))(kiosk_inputs()), 120)
        check(ok and "Error" not in r, "replug-opened",
              f"the kiosk's event devices {n} -> {n2}")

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
        check(prop("MainPID") == pid, "same-process-after-replug", f"pid {prop('MainPID')} (was {pid})")

        # the instructor's chord: the kiosk ends, the getty's login comes
        vm.keys(["ctrl-alt-shift-f12"])
        ok, s = wait_state("getty@tty1", "active", 60)
        check(ok, "chord-getty-back", s)
        ok, s = wait_state(unit, "inactive", 30)
        check(ok, "chord-kiosk-stays-stopped", s)
        ok, o = wait_for(lambda: (lambda t: ("login:" in t, t))(
            sh.run("cat /dev/vcs1 | tr -s ' ' | fold -w 80")[1]), 60)
        check(ok, "login-prompt-on-tty1", o.strip()[-200:])
        check("zzzz" not in o, "no-kiosk-key-reached-the-getty", o.strip()[-200:])
        path = os.path.join(out, "after-chord.ppm")
        vm.screendump(path)
        subprocess.run(["convert", path, os.path.join(out, "after-chord.png")], check=False)

        # started again by hand: the getty leaves, the menu is back
        sh.run(f"systemctl start {unit}")
        ok, s = wait_state("getty@tty1", "inactive", 60)
        check(ok, "start-again-stops-getty", s)
        screen(0, "menu-started-again")
        no_getty("no-getty-after-start-again")

        # a kiosk that cannot open the display: retried, then it gives up and
        # the login prompt comes back (the manager's environment reaches it).
        # The shipped limit is 5 starts in 120 s. Under TCG a failing start
        # takes 13 s (load 10) to 45 s (load 20), so whether 5 fall within
        # 120 s depends on the machine: a drop-in for this test only keeps
        # the burst and widens the interval (the same mechanism: the limit
        # refusing the 6th start, OnFailure=, the give-up unit), and
        # reset-failed starts the count from nothing
        shipped = (prop("StartLimitBurst"), prop("StartLimitIntervalUSec"))
        check(shipped == ("5", "2min"), "shipped-start-limit", f"burst {shipped[0]} within {shipped[1]}")
        sh.run(f"mkdir -p /run/systemd/system/{unit}.service.d && "
               f"printf '[Unit]\\nStartLimitIntervalSec=1h\\n' >/run/systemd/system/{unit}.service.d/test.conf && "
               f"systemctl daemon-reload && systemctl reset-failed {unit}")
        widened = prop("StartLimitIntervalUSec")
        starts0 = last(f"journalctl -b -u {unit} --no-pager -o cat | grep -c '^Started ' || true")
        sh.run("systemctl set-environment BGI_DRM_DEVICE=/nonexistent BGI_FBDEV=/nonexistent && "
               f"systemctl restart {unit}")
        t = time.monotonic()
        ok, s = wait_state("getty@tty1", "active", 600, 2.0)
        took = time.monotonic() - t
        starts = last(f"journalctl -b -u {unit} --no-pager -o cat | grep -c '^Started ' || true")
        try:
            nstarts = int(starts) - int(starts0)
        except ValueError:
            nstarts = -1
        # systemd 252 keeps the last failure's Result (exit-code) when the
        # start limit refuses the next start: its journal line says it
        limit = last(f"journalctl -b -u {unit} --no-pager -o cat | grep -c 'Start request repeated too quickly' "
                     "|| true")
        state = last(f"systemctl is-active {unit}")
        check(ok and nstarts == 5 and limit == "1" and state == "failed", "gives-up-getty-back",
              f"getty {s} {took:.0f} s later; the kiosk {state} after {nstarts} starts within "
              f"StartLimitIntervalUSec={widened} ({limit} 'Start request repeated too quickly')")
        n = last(f"journalctl -b -u {unit} --no-pager -o cat | grep -c 'no display' || true")
        check(n.isdigit() and int(n) >= 5, "journal-says-why", f"{n} lines say 'no display'")
        ok, o = wait_for(lambda: (lambda t: ("login:" in t, t))(
            sh.run("cat /dev/vcs1 | tr -s ' ' | fold -w 80")[1]), 60)
        check(ok, "login-prompt-after-giving-up", o.strip()[-200:])
        if check.failed:
            rc, o = sh.run("journalctl -b --no-pager -o short-monotonic | tail -n 400", 120)
            with open(os.path.join(out, "journal.txt"), "w") as f:
                f.write(o)
        sh.run("systemctl poweroff --no-block")
    finally:
        vm.stop()
    t3, c3 = time.monotonic(), cpu()
    log(f"timing: packages and base {t1 - t0:.0f} s (CPU {c1 - c0:.0f} s), image {t2 - t1:.0f} s "
        f"(CPU {c2 - c1:.0f} s), boot to the test shell {boot_s:.0f} s "
        f"(qemu's CPU {boot_cpu:.0f} s), checks and shutdown "
        f"{t3 - t2 - boot_s:.0f} s (qemu's and this script's CPU for both: {c3 - c2:.0f} s); "
        f"total {t3 - t0:.0f} s")
    return check.summary(t3 - t0)


if __name__ == "__main__":
    run.run_main(main)
