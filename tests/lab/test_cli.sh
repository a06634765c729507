#!/bin/sh
# test_cli.sh BGILAB GOLDEN [term|noterm] - the bgilab command line: exit statuses, messages,
# traces, PNG output, gallery, golden checksums of every default scene.
# Regenerate the goldens after an intended change of a scene:
#   LAB_UPDATE_GOLDEN=1 meson test -C build test_cli
# (then review `git diff tests/lab/golden.txt` and the gallery PNGs).
set -u
B=$1
GOLDEN=$2
TERM_BACKEND=${3:-term}   # noterm: a build without libchafa (the arm64 cross build)
export BGI_BACKEND=memory
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
. "$(dirname "$0")/cli_lib.sh"

check "list" 0 "$B" list
has "list" "$T/out" "dda-line"
has "list" "$T/out" "13.1"
check "--help" 0 "$B" --help
has "--help" "$T/out" "usage: bgilab"
check "run --help" 0 "$B" run dda-line --help
has "run --help" "$T/out" "Post-experiment questions"
check "gallery --help" 0 "$B" gallery --help
check "kiosk --help" 0 "$B" kiosk --help
check "unknown command" 2 "$B" frobnicate
check "unknown experiment" 2 "$B" run no-such-thing
has "unknown experiment" "$T/err" "no experiment 'no-such-thing'"
check "bad value" 2 "$B" run dda-line --x1 abc
has "bad value" "$T/err" "--x1: 'abc' is not an integer"
check "out of range" 2 "$B" run midpoint-circle --r -5 --trace
has "out of range" "$T/err" "out of range"
check "unknown parameter" 2 "$B" run dda-line --radius 3
check "missing value" 2 "$B" run dda-line --x1
check "bad choice" 2 "$B" run transform2d --op spin --trace
check "bad window" 2 "$B" run cohen-sutherland --xmin 300 --xmax 100 --trace
has "bad window" "$T/err" "xmin < xmax"

check "DDA trace" 0 "$B" run 2 --trace
has "DDA trace" "$T/out" "6 | 6.000 | 6.000 |      6 |      6"
check "Bresenham trace" 0 "$B" run bresenham-line --trace
has "Bresenham trace" "$T/out" "3 | 2 | 3 |  4 | both   |       (3,4)"
check "midpoint trace" 0 "$B" run midpoint-circle --trace --r 10
has "midpoint trace" "$T/out" "3 | 3 | 10 |  6 | y-1    |       (4,9)"
check "LB trace" 0 "$B" run liang-barsky --trace
has "LB trace" "$T/out" "entering: u1 = u"
check "DDA steep" 0 "$B" run dda-line --x1 0 --y1 0 --x2 -3 --y2 -8 --trace
has "DDA steep" "$T/out" "steps = max(|dx|,|dy|) = 8"

check "run --out" 0 "$B" run bresenham-line --out "$T/b.png"
if [ "$(head -c 4 "$T/b.png" | od -An -c | tr -d ' ')" != "211PNG" ]; then
    echo "FAIL: run --out did not write a PNG"; fail=1
fi
check "run --out --step" 0 "$B" run midpoint-circle --out "$T/s.png" --step 2
check "compare" 0 "$B" compare dda-line --x1 0 --y1 0 --x2 9 --y2 4 --out "$T/c.png"
has "compare" "$T/out" "differ"
check "compare counts pixels once" 0 "$B" compare polar-circle --r 10 --out "$T/pc.png"
has "compare counts pixels once" "$T/out" "polar-circle: 56 pixels (72 plot calls), midpoint-circle: 56 pixels (64 plot calls), 0 differ"
check "step clipping" 0 "$B" run cohen-sutherland --step 1 --out "$T/cs1.png"
check "step nothing" 2 "$B" run fill-styles --step 0 --out "$T/fs.png"
has "step nothing" "$T/err" "bgilab fill-styles: this experiment has nothing to step"
check "step past the end" 2 "$B" run bresenham-line --step 5 --out "$T/bl5.png"
has "step past the end" "$T/err" "--step 5: these parameters give steps 0..4"
check "help says steps" 0 "$B" run liang-barsky --help
has "help says steps" "$T/out" "--step K (the scene at step K"
check "help says no steps" 0 "$B" run color-models --help
has "help says no steps" "$T/out" "nothing to step"
# Every experiment either steps or says it has nothing to step.
"$B" list | while read -r num name rest; do
    "$B" run "$name" --step 0 --out "$T/step0.png" >"$T/so" 2>"$T/se"; st=$?
    if [ "$st" != 0 ] && ! grep -q "nothing to step" "$T/se"; then
        echo "FAIL: $name --step 0: exit $st"; cat "$T/se"; echo fail >"$T/stepfail"
    fi
done
[ -f "$T/stepfail" ] && fail=1
check "figures trace left-aligns calls" 0 "$B" run figures --trace
if ! grep -qx "line(150, 50, 200, 100)" "$T/out"; then # right-aligned, it had blanks before it
    echo "FAIL: figures trace: calls not left-aligned"; cat "$T/out"; fail=1
fi
check "gallery" 0 "$B" gallery "$T/gallery"
n=$(ls "$T/gallery" | wc -l)
if [ "$n" -lt 19 ]; then echo "FAIL: gallery has $n files"; fail=1; fi

# image-ops reads --file (LAB_FILE): a 4x3 white PPM and a PNG bgilab wrote.
printf 'P6\n4 3\n255\n' >"$T/white.ppm"
i=0; while [ $i -lt 36 ]; do printf '\377' >>"$T/white.ppm"; i=$((i + 1)); done
check "image file" 0 "$B" run image-ops --source file --file "$T/white.ppm" --op negative --trace
has "image file" "$T/out" "input 4x3, result 4x3"
has "image file" "$T/out" "mean grey: input 255.00, result 0.00"
check "image file --out" 0 "$B" run image-ops --source file --file "$T/white.ppm" --out "$T/io.png"
check "image png" 0 "$B" run image-ops --source file --file "$T/b.png" --op flip-h --trace
has "image png" "$T/out" "input 640x480, result 640x480"
check "image missing" 2 "$B" run image-ops --source file --file "$T/nope.png" --trace
has "image missing" "$T/err" "--file: cannot read '$T/nope.png': No such file or directory"
check "image directory" 2 "$B" run image-ops --source file --file "$T" --trace
has "image directory" "$T/err" "--file: '$T' is a directory, not a file to read"
printf 'hello' >"$T/junk.png"
check "image junk" 2 "$B" run image-ops --source file --file "$T/junk.png" --trace
has "image junk" "$T/err" "not a PNG, PPM, PGM or BMP image"
check "image no file" 2 env -u BGILAB_IMAGE "$B" run image-ops --source file --trace
has "image no file" "$T/err" "name the PNG, PPM/PGM or BMP with --file PATH"
mkfifo "$T/fifo"
check "image env fifo" 2 env BGILAB_IMAGE="$T/fifo" "$B" run image-ops --source file --trace
has "image env fifo" "$T/err" "$T/fifo is a FIFO (named pipe), not an image file"
check "image env fallback" 0 env BGILAB_IMAGE="$T/white.ppm" "$B" run image-ops --source file --trace
has "image env fallback" "$T/out" "input 4x3"
check "image help" 0 "$B" run image-ops --help
has "image help" "$T/out" "--file       file (a path), default none"
has "image help" "$T/out" "rotate270,crop,histogram, default negative"

check "checksums" 0 "$B" gallery --checksums
if [ "${LAB_UPDATE_GOLDEN:-0}" = 1 ]; then
    cp "$T/out" "$GOLDEN"; echo "updated $GOLDEN"
elif [ -f "$GOLDEN" ]; then
    if ! diff -u "$GOLDEN" "$T/out"; then
        echo "FAIL: default scenes differ from $GOLDEN (LAB_UPDATE_GOLDEN=1 to accept)"; fail=1
    fi
fi
# --trace --format: CSV and Markdown tables, whole cells.
check "trace csv" 0 "$B" run bresenham-line --trace --format csv
has "trace csv" "$T/out" "k,x,y,p,choice,\"(xk+1,yk+1)\""
has "trace csv" "$T/out" '2,2,2,-2,y only,"(2,3)"'
has "trace csv" "$T/out" "4,3,4,-,end,-"
has "trace csv" "$T/out" '"dx = 3, dy = 4: y axis is the major one, steps of +1 and +1"'
check "trace markdown" 0 "$B" run bresenham-line --trace --format markdown
has "trace markdown" "$T/out" "| ---: | ---: | ---: | ---: | ---: | ---: |"
has "trace markdown" "$T/out" "| 3 | 2 | 3 | 4 | both | (3,4) |"
has "trace markdown" "$T/out" "p0 = 2\*dx - dy = 2"
check "trace text" 0 "$B" run bresenham-line --trace --format text
has "trace text" "$T/out" "3 | 2 | 3 |  4 | both   |       (3,4)"
check "bad format" 2 "$B" run bresenham-line --trace --format xml
has "bad format" "$T/err" "--format: 'xml' is not one of text, csv, markdown"
check "format without trace" 2 "$B" run bresenham-line --format csv
has "format without trace" "$T/err" "give --trace too"

# bgilab report: the lab record with the whole table and the picture beside it.
check "report html" 0 "$B" report dda-circle --r 40 --out "$T/rec.html"
has "report html" "$T/out" "wrote $T/rec.html and $T/rec.png"
for h in "<h2>Aim</h2>" "<h2>Algorithm</h2>" "<h2>Inputs</h2>" "<h2>Step table</h2>" \
         "<h2>Output</h2>" '<img src="rec.png"' "<h2>Post-experiment questions</h2>" \
         "<tr><td>r</td><td>40</td><td>radius</td></tr>" "bgilab report dda-circle --xc 0 --yc 0 --r 40"; do
    has "report html" "$T/rec.html" "$h"
done
"$B" run dda-circle --r 40 --trace --format csv | grep -c '^[0-9]' >"$T/rows"
grep -c '^<tr><td>[0-9]' "$T/rec.html" >"$T/html-rows"
if ! cmp -s "$T/rows" "$T/html-rows" || [ "$(cat "$T/rows")" -lt 100 ]; then
    echo "FAIL: report html has $(cat "$T/html-rows") trace rows, the trace $(cat "$T/rows")"; fail=1
fi
if [ "$(head -c 4 "$T/rec.png" | od -An -c | tr -d ' ')" != "211PNG" ]; then
    echo "FAIL: report did not write its PNG"; fail=1
fi
check "report md" 0 "$B" report 3 --x2 8 --y2 5 --out "$T/rec.md"
has "report md" "$T/rec.md" "# Experiment 3: Bresenham's line algorithm"
has "report md" "$T/rec.md" "| 8 | 8 | 5 | - | end | - |"
has "report md" "$T/rec.md" "![the output on the 640x480 screen](rec.png)"
has "report md" "$T/rec.md" "**Q1. Explain Bresenham's algorithm.**"
check "report, no --out" 2 "$B" report 3
check "report, .txt" 2 "$B" report 3 --out "$T/rec.txt"
check "report, bad value" 2 "$B" report 3 --x1 abc --out "$T/rec.md"
check "report, unknown" 2 "$B" report nothing --out "$T/rec.md"

# No display (auto backend, no DRM or fbdev device): the interactive commands
# say so and what to do instead, and fail; the kiosk refuses the memory backend.
nodisplay() { env -u BGI_BACKEND BGI_DRM_DEVICE="$T/no-card" BGI_FBDEV="$T/no-fb" "$@" </dev/null; }
check "run, no display" 1 nodisplay "$B" run bresenham-line
has "run, no display" "$T/err" "bgilab run bresenham-line: no display to show it on:"
has "run, no display" "$T/err" "drm: $T/no-card: No such file or directory"
has "run, no display" "$T/err" "bgilab run bresenham-line --out FILE.png draws the scene into a picture, --trace prints"
has "run, no display" "$T/err" "sudo usermod -aG video,input"
# the terminal backend exists: the help says so (not "not over ssh"), each
# probe's reason once, without initgraph's BGI_SNAPSHOT hint (bgilab has --out)
if [ "$TERM_BACKEND" = term ]; then
    has "run, no display" "$T/err" "over ssh, in WSL or in tmux the picture is drawn in the terminal"
    has "run, no display" "$T/err" "term: standard output is not a terminal"
else
    has "run, no display" "$T/err" "this build has no terminal backend"
    hasnt "run, no display" "$T/err" "drawn in the terminal"
    hasnt "run, no display" "$T/err" "term:"
fi
hasnt "run, no display" "$T/err" "not over"
hasnt "run, no display" "$T/err" "BGI_SNAPSHOT"
lines "run, no display" "$T/err" "no-card" 1
check "kiosk, no display" 1 nodisplay "$B" kiosk
# no command, no display: the same help, then the gallery (the README's first command)
check "no command, no display" 0 nodisplay env -C "$T" "$B"
if [ "$TERM_BACKEND" = term ]; then
    has "no command, no display" "$T/err" "over ssh, in WSL or in tmux the picture is drawn in the terminal"
else
    has "no command, no display" "$T/err" "this build has no terminal backend"
fi
hasnt "no command, no display" "$T/err" "BGI_SNAPSHOT"
has "no command, no display" "$T/out" "rendering the gallery into ./bgilab-gallery/"
[ -s "$T/bgilab-gallery/bresenham-line.png" ] || { echo "FAIL: no command: no gallery"; fail=1; }
has "kiosk, no display" "$T/err" "bgilab kiosk: no display to show it on:"
# a malformed setting: said once, and no gallery claimed (it would fail on it too)
mkdir "$T/badsize"
check "no command, BGI_SIZE wrong" 2 nodisplay env -C "$T/badsize" BGI_SIZE=abc "$B"
lines "no command, BGI_SIZE wrong" "$T/err" 'BGI_SIZE="abc" refused: the width is not a decimal number' 1
has "no command, BGI_SIZE wrong" "$T/err" "bgilab: nothing is drawn: correct or unset the setting above"
hasnt "no command, BGI_SIZE wrong" "$T/out" "rendering the gallery"
[ -e "$T/badsize/bgilab-gallery" ] && { echo "FAIL: BGI_SIZE wrong: a gallery directory"; fail=1; }
check "compare, no display" 1 nodisplay "$B" compare dda-line
has "compare, no display" "$T/err" "bgilab compare dda-line bresenham-line --out FILE.png"
check "kiosk on memory" 1 "$B" kiosk
has "kiosk on memory" "$T/err" "BGI_BACKEND=memory has no screen for it"

exit $fail
