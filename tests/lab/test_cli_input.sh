#!/bin/sh
# test_cli_input.sh BGILAB - bgilab given slightly wrong input (issue 12):
# --name=value works for every option, a file given is the file used, a
# path that is not a regular file says what it is (and never blocks), and
# --snapshot-dir "" is refused instead of writing into /.
set -u
B=$1
export BGI_BACKEND=memory
unset BGI_INPUT BGI_SIZE BGI_SNAPSHOT
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
. "$(dirname "$0")/cli_lib.sh"

# --name=value and --name value are the same, for options and parameters
check "run --out=FILE" 0 "$B" run bresenham-line --x2=3 --y2 4 --out="$T/a.png"
check "run --out FILE" 0 "$B" run bresenham-line --x2 3 --y2=4 --out "$T/b.png"
cmp -s "$T/a.png" "$T/b.png" || { echo "FAIL: --out=FILE and --out FILE differ"; fail=1; }
check "run --step=1 --trace" 0 "$B" run bresenham-line --step=1 --trace
check "run --step 1 --trace" 0 "$B" run bresenham-line --step 1 --trace
cp "$T/out" "$T/step-space"
check "run --step=1 --trace again" 0 "$B" run bresenham-line --step=1 --trace
cmp -s "$T/out" "$T/step-space" || { echo "FAIL: --step=1 and --step 1 differ"; fail=1; }
check "kiosk --idle=abc" 2 "$B" kiosk --idle=abc
has "kiosk --idle=abc" "$T/err" "--idle: 'abc' is not a number of seconds"
# an option error names the option and says what it takes (never a lone '1')
check "flag with a value" 2 "$B" run bresenham-line --trace=1
has "flag with a value" "$T/err" "bgilab: --trace takes no value (given as --trace=1)"
check "kiosk --no-quit=1" 2 "$B" kiosk --no-quit=1
has "kiosk --no-quit=1" "$T/err" "bgilab kiosk: --no-quit takes no value (given as --no-quit=1)"
hasnt "kiosk --no-quit=1" "$T/err" "unexpected argument"
check "kiosk --no-quit=" 2 "$B" kiosk --no-quit=
has "kiosk --no-quit=" "$T/err" "bgilab kiosk: --no-quit takes no value (given as --no-quit=)"
for o in idle:"a number of seconds (0..86400)" config:"a FILE" snapshot-dir:"a DIR"; do
    check "kiosk --${o%%:*} at the end" 2 "$B" kiosk --"${o%%:*}"
    has "kiosk --${o%%:*} at the end" "$T/err" "bgilab kiosk: --${o%%:*} takes ${o#*:}"
done
check "kiosk unknown option" 2 "$B" kiosk --nosuch
has "kiosk unknown option" "$T/err" \
    "bgilab kiosk: unknown option '--nosuch'; bgilab kiosk takes: --config FILE, --idle SECONDS, --no-quit, --snapshot-dir DIR"
check "kiosk argument" 2 "$B" kiosk menu
has "kiosk argument" "$T/err" "bgilab kiosk: unexpected argument 'menu'; bgilab kiosk takes: --config"
check "run --x1 at the end" 2 "$B" run bresenham-line --x1
has "run --x1 at the end" "$T/err" "bgilab bresenham-line: --x1 needs a value: integer -10000..10000"
check "run --nosuch at the end" 2 "$B" run bresenham-line --nosuch
has "run --nosuch at the end" "$T/err" "bresenham-line has no parameter --nosuch (it has: --x1 --y1 --x2 --y2)"
check "run --step at the end" 2 "$B" run bresenham-line --step
has "run --step at the end" "$T/err" "bgilab: --step needs a value: a step number 0..1000000"
check "report --out at the end" 2 "$B" report bresenham-line --out
has "report --out at the end" "$T/err" "bgilab report: --out needs a value: RECORD.html or RECORD.md"
check "list --x=1" 2 "$B" list --x=1
has "list --x=1" "$T/err" "bgilab list: unknown option '--x'; bgilab list takes: nothing (or --help)"
check "check --text=1" 2 "$B" check bresenham-line --text=1 prog.c
has "check --text=1" "$T/err" "bgilab check: --text takes no value (given as --text=1)"

# image-ops: --file alone means the file; with another --source it is a contradiction
printf 'P6\n4 2\n255\n' >"$T/red.ppm"
i=0; while [ $i -lt 8 ]; do printf '\377\000\000' >>"$T/red.ppm"; i=$((i + 1)); done
check "image-ops --file" 0 "$B" run image-ops --file "$T/red.ppm" --trace
has "image-ops --file" "$T/out" "input 4x2, result 4x2"
check "image-ops --file= --source=file" 0 "$B" run image-ops --source=file --file="$T/red.ppm" --trace
has "image-ops --source=file" "$T/out" "input 4x2"
check "image-ops --source bars --file" 2 "$B" run image-ops --source bars --file "$T/red.ppm"
has "image-ops --source bars --file" "$T/err" "is read only with --source file, not with --source bars"
check "image-ops default scene" 0 "$B" run image-ops --trace
hasnt "image-ops default scene" "$T/out" "input 4x2"

# a --file that is not a regular file: what it is, at once
mkfifo "$T/fifo.ppm"
check "--file FIFO" 2 timeout 20 "$B" run image-ops --file "$T/fifo.ppm"
has "--file FIFO" "$T/err" "is a FIFO (named pipe), not a file to read"
check "--file directory" 2 "$B" run image-ops --file "$T"
has "--file directory" "$T/err" "is a directory, not a file to read"
check "--file device" 2 "$B" run image-ops --file /dev/null
has "--file device" "$T/err" "is a character device, not a file to read"

# kiosk --snapshot-dir: never "" (that was /), an existing directory
check "kiosk --snapshot-dir ''" 2 "$B" kiosk --snapshot-dir ""
has "kiosk --snapshot-dir ''" "$T/err" "--snapshot-dir: empty"
check "kiosk --snapshot-dir=" 2 "$B" kiosk --snapshot-dir=
has "kiosk --snapshot-dir=" "$T/err" "--snapshot-dir: empty"
check "kiosk --snapshot-dir FILE" 2 "$B" kiosk --snapshot-dir "$T/red.ppm"
has "kiosk --snapshot-dir FILE" "$T/err" "is a regular file, not a directory"
check "kiosk --snapshot-dir missing" 2 "$B" kiosk --snapshot-dir "$T/none"
has "kiosk --snapshot-dir missing" "$T/err" "No such file or directory"

[ $fail -eq 0 ] && echo "ok: bgilab's answers to slightly wrong input"
exit $fail
