#!/usr/bin/env python3
"""envcheck.py PROG - what a lab program (envcheck.c) meets when its
environment is slightly wrong: a malformed BGI_INPUT, BGI_SIZE or
BGI_SNAPSHOT is said (what, where, why), initgraph fails with Borland's
code (the program's own "initgraph: <grapherrormsg>" and exit(1)), and the
exit status becomes 2 even when the program ignores graphresult; in text
mode a malformed BGI_INPUT reads no keys (Esc, kbhit loops end), and a
text-mode program waiting on after its input ran out ends; a snapshot
that cannot be written makes the exit status 3; a signal on the memory
backend still writes the snapshot and says so."""
import os
import shlex
import signal
import subprocess
import sys
import tempfile
import time

# a cross build runs it through meson's exe_wrapper (tests/exewrap.sh)
prog = [*shlex.split(os.environ.get("MESON_EXE_WRAPPER", "")), sys.argv[1]]
failures = 0
tmp = tempfile.mkdtemp(prefix="barebgi-envcheck-")


def fail(msg):
    global failures
    failures += 1
    print("FAIL: " + msg)


def run(env, args=(), stdin=b""):
    e = {k: v for k, v in os.environ.items() if not k.startswith("BGI_")}
    e["BGI_BACKEND"] = "memory"
    e.update(env)
    p = subprocess.run([*prog, *args], env=e, input=stdin, capture_output=True, timeout=60)
    return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")


def expect(name, env, status, out=None, err=(), args=(), stdin=b""):
    rc, so, se = run(env, args, stdin)
    ok = rc == status and (out is None or out in so) and all(e in se for e in err)
    if not ok:
        fail(f"{name}: status {rc} (expected {status})\n  stdout: {so!r}\n  stderr: {se!r}\n"
             f"  expected stdout with {out!r}, stderr with {list(err)!r}")
    else:
        print(f"ok: {name}")
    return so, se


# ---- BGI_INPUT: malformed scripts end the run before the program starts ----
bad_scripts = {
    "{f99}": "character 1: unknown key {f99}",
    "{": "character 1: \"{\" has no closing }",
    "\\": "character 1: the script ends in a lone \\",
    "a\\": "character 2: the script ends in a lone \\",
    "\\q": "character 1: unknown escape \\q",
    "{up": "character 1: \"{up\" has no closing }",
    "{f01}": "character 1: unknown key {f01}",
    "12\\b": "character 3: unknown escape \\b",
}
IOERR = "initgraph: Graphics I/O error\n"
INVMODE = "initgraph: Invalid graphics mode for selected driver\n"
for script, why in bad_scripts.items():
    so, se = expect(f"BGI_INPUT={script!r}", {"BGI_INPUT": script}, 2, out=IOERR,
                    err=[why, "graphresult() is grIOerror (-12)", "exit status will be 2"],
                    args=["1"], stdin=b"x")
    if "ran" in so:
        fail(f"BGI_INPUT={script!r}: the program ran")
    # text mode, no initgraph: no key read (not stdin's x instead), the kbhit loops end
    expect(f"BGI_INPUT={script!r} text mode", {"BGI_INPUT": script}, 2, out="key 27\nflushed\n",
           err=[why, "no keys are read", "exit status will be 2"], args=["text"], stdin=b"x")
expect("BGI_INPUT good, text mode", {"BGI_INPUT": "ab"}, 0, out="key 97\nflushed\n", args=["text"])
# text mode after its input ran out (the script, and stdin that is not a
# terminal): a kbhit wait gets Esc, and a loop that waits for a key that
# never comes ends as in graphics mode (exit 0, said), not for ever
for name, env, stdin in (("script", {"BGI_INPUT": "a"}, b""), ("stdin", {}, b"a")):
    expect(f"text mode, {name} ran out, waits on", env, 0, out="key 97\nthen 27\n",
           err=["text mode, the input has ended: no input came, waiting for it 300 s (virtual)"],
           args=["textwait"], stdin=stdin)
# well-formed: the keys arrive, in order, with the new names
expect("BGI_INPUT good", {"BGI_INPUT": "a{bs}{enter}{f11}"}, 0,
       out="ran 640x480\nkey 97\nkey 8\nkey 13\nkey 0\nkey 133\n", args=["5"])

# ---- BGI_SIZE: strict WxH, each 16..8192, refused with the reason ----
bad_sizes = {
    "0x0": "the width 0 is below 16",
    "100000x100000": "the width 100000 is above 8192",
    "-5x3": "the width is not a decimal number",
    "1x1": "the width 1 is below 16",
    "abc": "the width is not a decimal number",
    "15x16": "the width 15 is below 16",
    "16x15": "the height 15 is below 16",
    "800x600junk": "there is more after the height",
    "99999999999x5": "the width 99999999999 is above 8192",
    "800": "no x and height after the width",
    "800*600": "expected x after the width, found '*'",
    " 800x600": "the width is not a decimal number",
}
for v, why in bad_sizes.items():
    so, _ = expect(f"BGI_SIZE={v!r}", {"BGI_SIZE": v}, 2, out=INVMODE,
                   err=[f'BGI_SIZE="{v}" refused: {why}', "16..8192", "graphresult() is grInvalidMode (-10)",
                        "exit status will be 2"])
    if "ran" in so:
        fail(f"BGI_SIZE={v!r}: the program ran")
for v, size in {"800x600": "800x600", "800X600": "800x600", "16x16": "16x16", "8192x16": "8192x16"}.items():
    expect(f"BGI_SIZE={v!r}", {"BGI_SIZE": v}, 0, out=f"ran {size}\n")
# two wrong settings: both said, BGI_SIZE's code
expect("BGI_SIZE and BGI_INPUT wrong", {"BGI_SIZE": "1x1", "BGI_INPUT": "{x}"}, 2, out=INVMODE,
       err=["BGI_SIZE=\"1x1\" refused", "unknown key {x}", "these settings", "grInvalidMode"])
# a program that ignores graphresult: nothing drawn, getch gives Esc (stdin ended), still status 2
so, _ = expect("BGI_SIZE wrong, graphresult ignored", {"BGI_SIZE": "1x1"}, 2, out="getch 27\n",
               err=["refused", "exit status will be 2"], args=["ignore"])
# initgraph and then text mode's getch both find a malformed script: said once,
# then what it means for getch
_, se = expect("BGI_INPUT wrong, graphresult ignored", {"BGI_INPUT": "{up"}, 2, out="getch 27\n",
               err=["grIOerror (-12)", "no keys are read"], args=["ignore"])
if se.count("has no closing }") != 1:
    fail(f"BGI_INPUT wrong, graphresult ignored: the script's fault said {se.count('has no closing }')} "
         f"times, not once: {se!r}")

# ---- BGI_SNAPSHOT: .png or .ppm, and a lost snapshot is a failed run ----
for v in ("x.jpg", "noext", "shot.png.bak", tmp):
    so, _ = expect(f"BGI_SNAPSHOT={v!r}", {"BGI_SNAPSHOT": v}, 2, out=IOERR,
                   err=["refused: the name must end in .png or .ppm", "graphresult() is grIOerror (-12)",
                        "exit status will be 2"])
    if "ran" in so:
        fail(f"BGI_SNAPSHOT={v!r}: the program ran")
for ext, magic in ((".png", b"\x89PNG"), (".PPM", b"P6\n640 480\n255\n")):
    path = os.path.join(tmp, "shot" + ext)
    expect(f"BGI_SNAPSHOT=*{ext}", {"BGI_SNAPSHOT": path}, 0, out="ran 640x480")
    with open(path, "rb") as f:
        if not f.read().startswith(magic):
            fail(f"{path}: not {magic!r}")
    os.unlink(path)
os.mkdir(os.path.join(tmp, "dir.png"))
os.symlink("/dev/full", os.path.join(tmp, "full.png"))
lost = {os.path.join(tmp, "dir.png"): "Is a directory",
        os.path.join(tmp, "full.png"): "could not be written",
        os.path.join(tmp, "no", "such.png"): "No such file or directory"}
for path, why in lost.items():
    expect(f"lost snapshot {os.path.basename(path)}", {"BGI_SNAPSHOT": path}, 3, out="ran 640x480",
           err=[f"snapshot {path} could not be written", why, "exit status will be 3"])
os.rmdir(os.path.join(tmp, "dir.png"))
os.unlink(os.path.join(tmp, "full.png"))

# ---- signals on the memory backend: the snapshot is written and said ----
# The library leaves alone a signal the program inherited as ignored (nohup's
# SIGHUP), so the children get these three at their default whatever this
# test inherited: a run under nohup hung in sighup-delay before.
def defaults(ignored=()):
    def set_up():
        for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, signal.SIG_IGN if s in ignored else signal.SIG_DFL)
    return set_up


def signalled(name, sig, mode, env, expect_err, ignored=(), then=None):
    path = os.path.join(tmp, name + ".png")
    e = {k: v for k, v in os.environ.items() if not k.startswith("BGI_")}
    e.update({"BGI_BACKEND": "memory", "BGI_SNAPSHOT": path}, **env)
    p = subprocess.Popen([*prog, mode], env=e, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, preexec_fn=defaults(ignored))
    line = p.stdout.readline()  # "ran ..."
    if mode in ("wait", "spin"):
        line = p.stdout.readline()
    if not line:
        fail(f"{name}: the program did not start")
        p.kill()
        return
    p.send_signal(sig)
    if then:  # the signal that should end it after one it ignores
        sig = then
        p.send_signal(sig)
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        fail(f"{name}: still running 30 s after the signal")
        return
    err = err.decode(errors="replace")
    ok = p.returncode == -sig and expect_err in err and os.path.exists(path)
    if ok:
        with open(path, "rb") as f:
            ok = f.read(4) == b"\x89PNG"
    if not ok:
        fail(f"{name}: status {p.returncode}, snapshot {'there' if os.path.exists(path) else 'missing'}, "
             f"stderr {err!r}")
    else:
        print(f"ok: {name}")
    if os.path.exists(path):
        os.unlink(path)


realtime = {"BGI_REALTIME": "1"}
signalled("sigterm-delay", signal.SIGTERM, "wait", realtime, "SIGTERM: writing the snapshot")
signalled("sigint-delay", signal.SIGINT, "wait", realtime, "SIGINT: writing the snapshot")
signalled("sighup-delay", signal.SIGHUP, "wait", realtime, "SIGHUP: writing the snapshot")
# under nohup SIGHUP stays the program's (ignored): it is SIGTERM that ends it
signalled("sighup-nohup", signal.SIGHUP, "wait", realtime, "SIGTERM: writing the snapshot",
          ignored=(signal.SIGHUP,), then=signal.SIGTERM)
# waiting in getch on a pipe that stays open
signalled("sigterm-getch", signal.SIGTERM, "1", {}, "SIGTERM: writing the snapshot")
# no library call at all: the watchdog writes it
signalled("sigterm-spin", signal.SIGTERM, "spin", {}, "(the program made no library call for 1 s)")

os.rmdir(tmp) if not os.listdir(tmp) else None
print(f"{failures} failures")
sys.exit(1 if failures else 0)
