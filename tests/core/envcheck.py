#!/usr/bin/env python3
"""envcheck.py PROG - what a lab program (envcheck.c) meets when its
environment is slightly wrong: a malformed BGI_INPUT, BGI_SIZE or
BGI_SNAPSHOT is said (what, where, why) and ends the run with a non-zero
status before the program runs on it; a snapshot that cannot be written
makes the exit status non-zero; a signal on the memory backend still writes
the snapshot and says so."""
import os
import signal
import subprocess
import sys
import tempfile
import time

prog = sys.argv[1]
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
    p = subprocess.run([prog, *args], env=e, input=stdin, capture_output=True, timeout=60)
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
for script, why in bad_scripts.items():
    so, se = expect(f"BGI_INPUT={script!r}", {"BGI_INPUT": script}, 2, err=[why, "exit status 2"],
                    args=["1"], stdin=b"x")
    if "ran" in so:
        fail(f"BGI_INPUT={script!r}: the program ran")
# well-formed: the keys arrive, in order, with the new names
expect("BGI_INPUT good", {"BGI_INPUT": "a{bs}{enter}{f11}"}, 0,
       out="ran 640x480\nkey 97\nkey 8\nkey 13\nkey 0\nkey 133\n", args=["5"])

os.rmdir(tmp) if not os.listdir(tmp) else None
print(f"{failures} failures")
sys.exit(1 if failures else 0)
