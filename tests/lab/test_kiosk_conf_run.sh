#!/bin/sh
# test_kiosk_conf_run.sh BGILAB - `bgilab kiosk --config FILE` on the memory
# backend: the menu is the file's experiments in the file's order (opening
# entry k shows the same form, pixel for pixel, as opening that experiment
# from the full menu), and a bad file is said on stderr and on the screen
# while the kiosk runs with the defaults.
set -eu
bgilab=$1
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
. "$(dirname "$0")/../exewrap.sh"
bgilab=$(exe_wrapped "$bgilab" "$t")
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }
export BGI_BACKEND=memory
# kiosk NAME CONF KEYS: snapshots in $t/NAME/, stderr in $t/NAME.err
kiosk() {
    mkdir -p "$t/$1"
    BGI_INPUT=$3 "$bgilab" kiosk --config "$2" --snapshot-dir "$t/$1" 2>"$t/$1.err" ||
        bad "$1: bgilab kiosk exited with $?"
}
# default order: line-slope (1), dda-line (2), bresenham-line (3), ...
printf '' >"$t/empty.conf"
printf 'experiments = bresenham-line, 1\n' >"$t/two.conf"
kiosk all-3 "$t/empty.conf" '{down}{down}\r\e\e'
kiosk all-1 "$t/empty.conf" '\r\e\e'
kiosk two-1 "$t/two.conf" '\r\e\e'
kiosk two-2 "$t/two.conf" '{down}\r\e\e'
kiosk two-wrap "$t/two.conf" '{down}{down}\r\e\e'
cmp -s "$t/all-3/0003.ppm" "$t/two-1/0001.ppm" || bad "entry 1 of the file's menu is not bresenham-line's form"
cmp -s "$t/all-1/0001.ppm" "$t/two-2/0002.ppm" || bad "entry 2 of the file's menu is not line-slope's form"
# two entries: Down twice comes back to the first
cmp -s "$t/two-1/0001.ppm" "$t/two-wrap/0003.ppm" || bad "the file's menu has more than two entries"
cmp -s "$t/all-1/0000.ppm" "$t/two-1/0000.ppm" && bad "the file's menu looks like the full one"
[ -s "$t/two-1.err" ] && bad "a good file was reported: $(cat "$t/two-1.err")"

# a bad file: reported on stderr (the journal) with its line, and on screen
printf '# lab 3\nidle = soon\nexperiments = 3\n' >"$t/bad.conf"
kiosk bad "$t/bad.conf" '\r\e\e'
grep -q "bgilab kiosk: $t/bad.conf:2: idle: 'soon' is not a number of seconds (0..86400); using 300" "$t/bad.err" ||
    bad "the bad line was not reported on stderr: $(cat "$t/bad.err")"
cmp -s "$t/all-3/0003.ppm" "$t/bad/0001.ppm" || bad "the good line of a bad file was not used"
# the menu differs from the good file's only in the report's row (LIGHTRED 0xFF5555)
if ! python3 - "$t/bad/0000.ppm" "$t/two-1/0000.ppm" <<'PY'; then bad "no report on the screen"; fi
import sys
def ppm(p):
    d = open(p, "rb").read()
    parts = d.split(b"\n", 3)
    w, h = map(int, parts[1].split())
    return w, h, parts[3]
w, h, a = ppm(sys.argv[1])
_, _, b = ppm(sys.argv[2])
red = sum(1 for i in range(0, len(a), 3) if a[i:i + 3] == b"\xff\x55\x55")
rows = {i // 3 // w for i in range(0, len(a), 3) if a[i:i + 3] != b[i:i + 3]}
# the menu's rows differ too (one entry there, two here): only look at the bottom
low = {y for y in rows if y >= h - 36}
sys.exit(0 if red > 50 and low and min(low) >= h - 36 and max(low) < h - 12 else 1)
PY
# no file where one was asked for: said, defaults used, the kiosk still runs
kiosk missing "$t/nosuch.conf" '\e'
grep -q "$t/nosuch.conf: No such file or directory; using the defaults" "$t/missing.err" ||
    bad "a missing --config file was not reported"
cmp -s "$t/all-1/0000.ppm" "$t/missing/0000.ppm" && bad "a missing file's report is not on the screen"
# no display: the kiosk fails (its service retries), it never runs unseen in memory
if env -u BGI_BACKEND BGI_DRM_DEVICE=/nonexistent BGI_FBDEV=/nonexistent BGI_INPUT='\e' \
    "$bgilab" kiosk --config "$t/empty.conf" 2>"$t/nodisplay.err"; then
    bad "the kiosk ran without a display"
fi
grep -q 'bgilab kiosk: no display' "$t/nodisplay.err" || bad "no display was not said: $(cat "$t/nodisplay.err")"
[ "$fail" = 0 ] && echo "test_kiosk_conf_run: all checks passed"
exit "$fail"
