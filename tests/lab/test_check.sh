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

# ---- fills: a list of points on stdin ("n x1 y1 ... xn yn"), the interior graded ----
check "fill --help" 0 "$B" check scanline-fill --help
has "fill --help" "$T/out" "the program reads n x1 y1 ... xn yn (the manual's listing reads no polygon"
has "fill --help" "$T/out" "graded: exactly the interior: every pixel centre inside the polygon filled"
has "fill --help" "$T/out" "arrow          points=20,110 110,30 110,80 190,80 190,140 110,140 110,190"
check "scan-line right" 0 run scanline-fill scanline_right
has "scan-line right" "$T/out" "arrow          7 20 110 110 30 110 80 190 80 190 140 110 140 110 190  right: an outline drawn over the fill covers 80 interior pixels; 99 centres exactly on an edge (either way is right)"
check "scan-line right, its own polygon" 0 run scanline-fill scanline_right --points "10,10 50,12 30,40"
lines "scan-line right, its own polygon" "$T/out" "yours          3 10 10 50 12 30 40" 1
check "scan-line truncated" 1 run scanline-fill scanline_trunc
has "scan-line truncated" "$T/out" "triangle       3 30 30 187 61 61 193  WRONG: 81 pixels just beyond the left ends of the spans are filled: a span runs from ceil(x left) up to the last pixel centre before x right (is a crossing truncated with (int)?); the first at (30,33)"
check "scan-line vertex twice" 1 run scanline-fill scanline_vertex
has "scan-line vertex twice" "$T/out" "WRONG: every wrong pixel is on the row of a vertex: a vertex is counted twice?"
has "scan-line vertex twice" "$T/out" "WRONG: 1 of 5 input sets"
check "seed fill right" 0 run seed-fill seed_right
has "seed fill right" "$T/out" "(input: n x1 y1 ... xn yn seedx seedy, the manual's listing reads no polygon: the boundary polygon"
check "seed fill 8-connected" 1 run seed-fill seed_eight --out "$T/leak.png"
has "seed fill 8-connected" "$T/out" "pentagon       5 2 2 17 2 17 7 10 13 2 10 6 6  WRONG: the fill leaks out of the polygon: 293308 pixels outside it are filled, the first at (15,0): an 8-connected fill passes between the diagonal steps of a boundary drawn with line(): fill only the 4 neighbours"
has "seed fill 8-connected" "$T/out" "thin           4 2 20 60 20 60 23 2 23 30 21  right"
[ -s "$T/leak.png" ] || { echo "FAIL: seed fill --out wrote nothing"; fail=1; }

# ---- rotation (transform2d): the manual's own rotateline and its mistakes ----
E=$(dirname "$0")/../../examples/manual
check "rotation right (examples/manual/exp07)" 0 "$B" check transform2d "$E/exp07_2d_transformations.c" --cc "$CC"
lines "rotation right" "$T/out" " right" 5
check "rotation about the origin" 1 run transform2d rotate_origin
has "rotation about the origin" "$T/out" "manual         3 1 300 200 450 260 30 300 200 0  WRONG: it rotates about the origin (0,0), the screen's top left corner, not about the pivot"
check "rotation in degrees" 1 run transform2d rotate_degrees
lines "rotation in degrees" "$T/out" "WRONG: the angle is passed to sin() and cos() in degrees, and they take radians" 5
check "the manual's rotateline" 1 run transform2d rotate_manual
has "the manual's rotateline" "$T/out" "manual         3 1 300 200 450 260 30 300 200 0  WRONG: the line is not where it belongs, from (300,200) to (460,177): 157 of its 161 pixels have nothing drawn within a pixel: rotate each end point from the original x and y (not from an x just changed), the angle in radians"
has "the manual's rotateline" "$T/out" "WRONG: 5 of 5 input sets"

# ---- circles whose pixels depend on the student's step: graded by properties ----
check "polar --help" 0 "$B" check polar-circle --help
has "polar --help" "$T/out" "graded: by properties (the pixels depend on the angle step): every pixel within 0.75 px"
check "polar right (examples/manual/exp04)" 0 "$B" check polar-circle "$E/exp04_polar_circle.c" --cc "$CC"
check "polar in degrees" 1 run polar-circle polar_degrees
has "polar in degrees" "$T/out" "manual         320 240 100            WRONG: the circle has gaps: consecutive points are more than one pixel apart: the angle step is too large for this radius (at most 1/r radian), or the angle is in degrees where sin() and cos() take radians"
check "polar truncated" 1 run polar-circle polar_trunc
has "polar truncated" "$T/out" "manual         320 240 100            WRONG: pixels are up to 1.2 px inside the ideal circle (at most 0.75 is right): round x = r cos(theta) and y = r sin(theta) to the nearest pixel"
has "polar truncated" "$T/out" "at-the-edge    600 40 60              WRONG: pixels are up to 1.3 px inside"
check "the manual's polar listing" 1 run polar-circle polar_manual --timeout 1
lines "the manual's polar listing" "$T/out" "WRONG: it did not finish within 1 s: an endless loop (one that never reaches its end value, or waits for input that is not there)? is the angle an int? then ang = ang + 0.1 stays 0 for ever" 5
check "DDA circle right" 0 run dda-circle dda_circle_right
check "DDA circle right as polar" 1 run polar-circle dda_circle_right
check "DDA circle, old x" 1 run dda-circle dda_circle_naive
has "DDA circle, old x" "$T/out" "manual         320 240 100            WRONG: pixels are up to 3.0 px outside the ideal circle (at most 1 is right): compute y from the new x (y = y + e*x'): with the old x the curve spirals outwards"
check "midpoint as DDA circle" 0 run dda-circle midpoint_right
check "four octants as DDA circle" 1 run dda-circle midpoint_half
has "four octants as DDA circle" "$T/out" "manual         320 240 100            WRONG: 4 of the 8 octants are not drawn"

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
