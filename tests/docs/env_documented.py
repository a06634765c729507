#!/usr/bin/env python3
"""env_documented.py SRCDIR README - every environment variable of ours that
the sources read is a row of the README's environment table, and every row
names a variable that is read.

"Ours": names starting BGI_, BGILAB_ or BAREBGI_ that appear in src/ or
include/ as a whole string literal ("BGI_MODE": given to getenv, or to a
helper that calls getenv, as evdev.c's env_true) or inside getenv("...").
A row is a table line starting with "| `NAME`" under "## Environment" (up to
the next "## " heading; its "### " subsections count).

Exit 0 when both agree, 1 with the exact rows to add or remove.
"""
import os
import re
import sys

OURS = re.compile(r'^(BGI|BGILAB|BAREBGI)_[A-Z0-9_]+$')
LITERAL = re.compile(r'"([A-Z][A-Z0-9_]*)"')
GETENV = re.compile(r'\b(?:secure_)?getenv\s*\(\s*"([^"]*)"\s*\)')
ROW = re.compile(r'^\|\s*`([A-Z][A-Z0-9_]*)`')


def read_sources(root):
    """name -> first 'file:line' reading it."""
    found = {}
    for top in ("src", "include"):
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if not f.endswith((".c", ".h", ".cc", ".cpp")):
                    continue
                path = os.path.join(d, f)
                with open(path, encoding="utf-8", errors="replace") as fh:
                    for n, line in enumerate(fh, 1):
                        names = set(GETENV.findall(line))
                        names |= {m for m in LITERAL.findall(line) if OURS.match(m)}
                        for name in names:
                            if OURS.match(name):
                                found.setdefault(name, f"{os.path.relpath(path, root)}:{n}")
    return found


def read_table(readme):
    rows, inside = {}, False
    with open(readme, encoding="utf-8") as fh:
        for n, line in enumerate(fh, 1):
            if line.startswith("## "):
                inside = line.strip() == "## Environment"
                continue
            if inside:
                m = ROW.match(line)
                if m:
                    rows.setdefault(m.group(1), n)
    return rows


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    root, readme = sys.argv[1], sys.argv[2]
    read = read_sources(root)
    rows = read_table(readme)
    if not rows:
        print(f"{readme}: no '## Environment' table with rows '| `NAME` | meaning |'")
        return 1
    missing = sorted(set(read) - set(rows))
    stale = sorted(set(rows) - set(read))
    for name in missing:
        print(f"MISSING: {name} is read at {read[name]} but has no row in {readme}'s "
              f"'## Environment' table; add this line to that table:\n"
              f"| `{name}` | <what it does, its values and its default> |")
    for name in stale:
        print(f"STALE: {readme}:{rows[name]}: the row for `{name}` names a variable that "
              f"nothing in src/ or include/ reads; remove the row (or fix its spelling)")
    if missing or stale:
        return 1
    print(f"{len(read)} variables, each documented: {', '.join(sorted(read))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
