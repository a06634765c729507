#!/bin/sh
# The unattended program must end by itself with status 0 and leave its snapshot.
set -u
prog=$1
out=${TMPDIR:-/tmp}/barebgi-unattended-$$.ppm
rm -f "$out"
# a cross build runs it through meson's exe_wrapper (tests/exewrap.sh)
${MESON_EXE_WRAPPER:-} "$prog" "$out" </dev/null 2>"$out.err"
rc=$?
if [ $rc -ne 0 ]; then echo "exit status $rc, expected 0"; cat "$out.err"; exit 1; fi
grep -q "ending the program" "$out.err" || { echo "no message on stderr"; cat "$out.err"; exit 1; }
head -c 15 "$out" | grep -q "P6" || { echo "no snapshot"; exit 1; }
size=$(wc -c <"$out")
[ "$size" -eq $((15 + 640 * 480 * 3)) ] || { echo "snapshot size $size"; exit 1; }
rm -f "$out" "$out.err"
echo "ok: ended by itself with its snapshot"
