#!/usr/bin/env python3
"""rooms_flow.py - the include flow of src/ is downward: every
#include "../DIR/..." of a file in src/ROOM/ names a room on a lower floor
than ROOM's (or ROOM itself), in the order of docs/HACKING.md's "floors:"
line. A new room, or a directory that is in no room, fails too.

Usage: rooms_flow.py SOURCE_ROOT
"""
import os
import re
import sys

root = sys.argv[1]
# directories that belong to another room's floor (docs/HACKING.md's rooms table)
ALIAS = {"compat": "bgi", "bgicc": "bgi", "app": "lab", "filekind.h": "base"}

with open(os.path.join(root, "docs", "HACKING.md"), encoding="utf-8") as f:
    m = re.search(r"^floors: (.*)$", f.read(), re.M)
if not m:
    print("FAIL: no 'floors:' line in docs/HACKING.md")
    sys.exit(1)
floor = {name.strip(): i for i, name in enumerate(m.group(1).split("<"))}


def room(d):
    return ALIAS.get(d, d)


bad = []
n = 0
src = os.path.join(root, "src")
for d in sorted(os.listdir(src)):
    if not os.path.isdir(os.path.join(src, d)):
        continue
    if room(d) not in floor:
        bad.append(f"src/{d}/: in no floor of docs/HACKING.md")
        continue
    for dirpath, _, files in os.walk(os.path.join(src, d)):
        for name in sorted(files):
            if not name.endswith((".c", ".h")):
                continue
            path = os.path.join(dirpath, name)
            with open(path, encoding="utf-8", errors="replace") as f:
                for lineno, line in enumerate(f, 1):
                    inc = re.match(r'\s*#\s*include\s+"\.\./([^/"]+)', line)
                    if not inc:
                        continue
                    n += 1
                    to = room(inc.group(1))
                    rel = os.path.relpath(path, root)
                    if to not in floor:
                        bad.append(f"{rel}:{lineno}: includes {inc.group(1)}, in no floor")
                    elif floor[to] > floor[room(d)]:
                        bad.append(f"{rel}:{lineno}: {room(d)} includes {to}, a floor above it")
for b in bad:
    print("FAIL:", b)
print(f"{n} includes across rooms checked, {len(bad)} upward")
sys.exit(1 if bad or n == 0 else 0)
