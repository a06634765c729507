#!/usr/bin/env python3
"""conio_memory.py - the conio scene of conioscene.c on the memory backend's
text layer (bgiprobe conio-memory) against Turbo C's cells (conio-expect.txt):
the fast half of the qemu conio-* test, on every build that has bgiprobe.

Usage: conio_memory.py BGIPROBE
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import conio_check  # noqa: E402

p = subprocess.run([sys.argv[1], "conio-memory"], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                   text=True, env=dict(os.environ, BGI_BACKEND="memory", BGI_TEXTLAYER="1",
                                       BGI_INPUT=conio_check.INPUT))
cells, cursor = [], None
for line in p.stdout.splitlines():
    w = line.split()
    if w and w[0] == "@@CELLS":
        cells.append(conio_check.parse_row(w[2]))
    elif w and w[0] == "@@CURSOR":
        cursor = (int(w[1]), int(w[2]))
want, want_cursor = conio_check.load_expect()
fails = 0
if p.returncode != 0 or len(cells) != 25:
    print(f"FAIL: bgiprobe conio-memory: status {p.returncode}, {len(cells)} rows")
    sys.exit(1)
why = conio_check.diff(cells, want, "Turbo C's")
print(f"{'FAIL' if why else 'PASS'}: cells {why or 'as Turbo C shows them'}")
print(f"{'PASS' if cursor == want_cursor else 'FAIL'}: cursor {cursor}, Turbo C's {want_cursor}")
sys.exit(1 if why or cursor != want_cursor else 0)
