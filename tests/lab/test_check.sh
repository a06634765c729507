#!/bin/sh
# test_check.sh BGILAB STUDENTS INCLUDE LIBDIR [CFLAGS] - `bgilab check` on programs
# written the ways students write them (tests/lab/students/): right ones
# (with prompts, extra text, no closegraph), the manual's classic mistakes
# (integer DDA increments, one-octant Bresenham, a decision parameter not
# updated, four of eight circle points), another input order, an endless
# loop and a crash. Each must get its verdict, exit status and reason.
set -u
B=$1
S=$2
# CFLAGS: a sanitizer build's library needs its programs built with the same runtime
CFLAGS=${5:-}
CC="cc -std=gnu11 $CFLAGS {src} -o {out} -I$3 -L$4 -lbarebgi -lm -Wl,-rpath,$4"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
. "$(dirname "$0")/cli_lib.sh"
run() { # run EXPERIMENT PROGRAM [ARGS...]
    e=$1; p=$2; shift 2
    "$B" check "$e" "$S/$p.c" --cc "$CC" "$@"
}

# ---- usage ----
check "no arguments" 2 "$B" check
has "no arguments" "$T/err" "usage: bgilab check"
check "--help" 0 "$B" check --help
has "--help" "$T/out" "Checkable experiments: line-slope, dda-line"
check "experiment --help" 0 "$B" check 3 --help
has "experiment --help" "$T/out" "the program reads x1 x2 y1 y2 (the manual's order)"
has "experiment --help" "$T/out" "steep          x1=200 y1=50 x2=260 y2=400"
check "unknown experiment" 2 "$B" check no-such "$S/dda_right.c"
check "not checkable" 2 "$B" check figures "$S/dda_right.c"
has "not checkable" "$T/err" "figures cannot be checked yet"
check "no program" 2 "$B" check dda-line
check "missing program" 2 "$B" check dda-line "$T/nope"
has "missing program" "$T/err" "No such file or directory"
check "bad timeout" 2 "$B" check dda-line "$S/dda_right.c" --timeout 0
check "bad parameter" 2 "$B" check dda-line "$S/dda_right.c" --x1 abc
check "literal --stdin alone" 2 "$B" check dda-line "$S/dda_right.c" --stdin "1 2 3 4"
printf 'int main(void) { return 0 }\n' >"$T/broken.c"
check "does not compile" 1 "$B" check dda-line "$T/broken.c" --cc "$CC"
has "does not compile" "$T/out" "WRONG: it does not compile:"
# No --cc, no bgicc on PATH, no barebgi.pc: the build tree's own bgicc (a
# teacher trying bgilab before installing). Not in sanitizer builds, whose
# library needs programs built with the sanitizer runtime.
if [ -z "$CFLAGS" ]; then
    check "own bgicc" 0 env PATH=/usr/bin:/bin PKG_CONFIG_PATH= PKG_CONFIG_LIBDIR=/nonexistent \
        "$B" check dda-line "$S/dda_right.c"
    has "own bgicc" "$T/out" "RIGHT"
fi

# ---- right programs ----
check "DDA right" 0 run dda-line dda_right --out "$T/right.png"
lines "DDA right" "$T/out" " right" 8
has "DDA right" "$T/out" "RIGHT: dda-line on all 8 input sets"
if [ "$(head -c 4 "$T/right.png" | od -An -c | tr -d ' ')" != "211PNG" ]; then
    echo "FAIL: --out did not write a PNG"; fail=1
fi
# ties: on "upwards" (y = 400 - 0.625k) the DDA rounds x.5 up, Bresenham down
check "DDA accepted as Bresenham" 0 run bresenham-line dda_right
has "DDA ties" "$T/out" "upwards        100 500 400 150        right: 50 pixels chosen the other way at exact ties (x.5)"
hasnt "DDA right" "$T/out" "other drawing"
# its prompt on its picture (BGI_TEXTLAYER): seen, not graded
check "DDA right --text" 0 run dda-line dda_right --text
has "DDA right --text" "$T/out" "gentle         100 500 100 260        right: "
has "DDA right --text" "$T/out" "pixels of other drawing (text, axes, ...) not graded"
check "Bresenham right, no closegraph, prints" 0 run bresenham-line bresenham_right
check "Bresenham accepted as DDA" 0 run dda-line bresenham_right
check "midpoint right" 0 run midpoint-circle midpoint_right
check "midpoint right as Bresenham circle" 0 run bresenham-circle midpoint_right
check "one input set" 0 run dda-line dda_right --x1 3 --y1 4 --x2 30 --y2 11
lines "one input set" "$T/out" "yours          3 30 4 11" 1

# ---- the classic mistakes ----
check "integer DDA" 1 run dda-line dda_integer
has "integer DDA" "$T/out" "gentle         100 500 100 260        WRONG: the line stays flat at y = 100 instead of reaching y = 260: the increment dy/steps (or dx/steps) is computed with integer division?"
has "integer DDA" "$T/out" "horizontal     50 590 240 240         right"
has "integer DDA" "$T/out" "WRONG: 5 of 8 input sets"
check "one octant" 1 run bresenham-line bresenham_octant
has "one octant" "$T/out" "gentle         100 500 100 260        right"
has "one octant" "$T/out" "the line ends after 61 pixels, at y = 110 instead of 400: it steps x once per pixel although |dy| > |dx|"
has "one octant" "$T/out" "only the start point is drawn: with x2 < x1 the loop never runs?"
has "one octant" "$T/out" "the line stays flat at y = 400 instead of reaching y = 150: the minor coordinate only ever steps by +1?"
check "decision parameter" 1 run bresenham-line bresenham_stuck_p
has "decision parameter" "$T/out" "the decision parameter is not updated after a y step"
check "four octants" 1 run midpoint-circle midpoint_half
has "four octants" "$T/out" "manual         320 240 100            WRONG: 4 of the 8 octants are not drawn (0-45 deg, 45-90 deg, 90-135 deg, 135-180 deg"
has "four octants" "$T/out" "radius-0       200 200 0              right"

# ---- another input order ----
check "other order" 1 run bresenham-line bresenham_order
has "other order" "$T/out" "it reads its inputs as x1 y1 x2 y2, the manual's program as x1 x2 y1 y2"
check "other order, --stdin" 0 run bresenham-line bresenham_order --stdin '{x1} {y1} {x2} {y2}'
has "other order, --stdin" "$T/out" "(input: x1 y1 x2 y2)"

# ---- programs that never end, crash ----
check "endless" 1 run line-slope endless --timeout 1
has "endless" "$T/out" "vertical       320 320 30 450         WRONG: it did not finish within 1 s"
# (under ASan the sanitizer must let the crash be a crash, not an exit status)
ASAN_OPTIONS="${ASAN_OPTIONS:-}:handle_segv=0" check "crash" 1 run dda-line crash
has "crash" "$T/out" "it crashed (segmentation fault"

# ---- a class ----
mkdir "$T/class"
cp "$S/dda_right.c" "$T/class/alice.c"
cp "$S/dda_integer.c" "$T/class/bob.c"
cp "$S/bresenham_right.c" "$T/class/carol.c"
cc -std=gnu11 $CFLAGS "$S/bresenham_octant.c" -o "$T/class/dave" -I"$3" -L"$4" -lbarebgi -lm -Wl,-rpath,"$4"
echo "notes" >"$T/class/README"
check "class" 1 "$B" check dda-line --class "$T/class" --cc "$CC" --report "$T/report"
lines "class" "$T/out" " RIGHT 8/8" 2
has "class" "$T/out" "bob.c                    WRONG 3/8  gentle: the line stays flat"
has "class" "$T/out" "dave                     WRONG 3/8"
has "class" "$T/out" "2 of 4 programs right"
hasnt "class" "$T/out" "README"
lines "class csv" "$T/report/class.csv" "" 5
has "class csv" "$T/report/class.csv" 'alice.c,RIGHT,8,8,""'
has "class csv" "$T/report/class.csv" 'bob.c,WRONG,3,8,"gentle: the line stays flat at y = 100'
has "class html" "$T/report/class.html" '<img src="bob.c.png" width="160"'
has "class html" "$T/report/class.html" '<img src="bob.c-diff.png"'
for f in alice.c.png bob.c.png bob.c-diff.png dave-diff.png; do
    [ -s "$T/report/$f" ] || { echo "FAIL: class report has no $f"; fail=1; }
done
check "empty class" 2 "$B" check dda-line --class "$T/report/nothing-here"
exit $fail
