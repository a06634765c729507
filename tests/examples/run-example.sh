#!/bin/sh
# run-example.sh - builds one example program against the *installed*
# barebgi (barebgi.pc), runs it on the memory backend with its input on
# stdin, and checks the snapshot with ppmcheck and the golden checksum.
#
#   run-example.sh BUILDDIR MESON PPMCHECK GOLDEN NAME SOURCE MODE COMPILER INPUT EXIT \
#                  [STDOUT-TEXT] -- PPMCHECK-ARGS...
#
# MODE: c89 (-std=c89 -pedantic -Wall -Wextra -Werror), plain (no flags at
# all, as a student types it) or c++ (the C++ compiler, -Wall -Wextra
# -Werror). INPUT is printf %b text. EXIT is the status the program must
# end with ('-': any, for a void main, whose status C leaves undefined).
# BAREBGI_UPDATE_GOLDEN=1 records the checksum instead of
# comparing it.
set -eu

build=$1 meson=$2 ppmcheck=$3 golden=$4 name=$5 src=$6 mode=$7 compiler=$8 input=$9
shift 9
want_exit=$1
shift
want_text=
if [ "$1" != "--" ]; then
    want_text=$1
    shift
fi
[ "$1" = "--" ] && shift

fail() { echo "FAIL: $name: $*"; exit 1; }
# shellcheck source=../golden-check.sh
. "$(dirname "$0")/../golden-check.sh"
# a cross build's programs run through meson's exe_wrapper (tests/exewrap.sh)
wrap=${MESON_EXE_WRAPPER:-}
case $ppmcheck in /*) ;; *) ppmcheck=$PWD/$ppmcheck ;; esac # a target, relative to the build dir


# Install once (the tests run in parallel): into a private prefix inside
# the build directory, again whenever the library is newer than the stamp.
top=$build/tests/examples
dest=$top/destdir
mkdir -p "$top"
(
    flock 9
    if [ ! -f "$dest.stamp" ] || [ -n "$(find "$build" -maxdepth 1 -name 'libbarebgi.so*' -newer "$dest.stamp")" ]; then
        rm -rf "$dest"
        "$meson" install -C "$build" --destdir "$dest" --no-rebuild --quiet >"$top/install.log" 2>&1 ||
            { cat "$top/install.log"; exit 1; }
        touch "$dest.stamp"
    fi
) 9>"$top/install.lock" || fail "meson install failed"

pc=$(find "$dest" -name barebgi.pc | head -n 1)
[ -n "$pc" ] || fail "no barebgi.pc under $dest"
PKG_CONFIG_PATH=$(dirname "$pc")

PKG_CONFIG_SYSROOT_DIR=$dest
export PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR
libdir=$(dirname "$(dirname "$pc")")
LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export LD_LIBRARY_PATH
flags=$(pkg-config --cflags --libs barebgi) || fail "pkg-config cannot read $pc"
case "$flags" in *"-I$dest"*) ;; *) fail "pkg-config does not point into the installed tree: $flags" ;; esac

work=$top/work/$name
rm -rf "$work"
mkdir -p "$work"
cd "$work"
case $mode in
    c89) cflags="-std=c89 -pedantic -Wall -Wextra -Werror" ;;
    c++) cflags="-Wall -Wextra -Werror" ;;
    plain) cflags= ;;
    *) fail "unknown mode $mode" ;;
esac
# shellcheck disable=SC2086 # word splitting of the flags is wanted
if ! $compiler $cflags ${BAREBGI_SANITIZE_CFLAGS:-} "$src" $flags -lm -o prog >compile.log 2>&1; then
    cat compile.log
    fail "does not compile"
fi
# A sanitizer build's library links libasan, whose own tmpnam/tempnam
# references make the linker warn: that is not the program's warning.
grep -v 'libasan\.so[.0-9]*: warning: the use of' compile.log >compile.warnings || true
[ -s compile.warnings ] && { cat compile.warnings; fail "compiler warnings"; }

# stdin from a file, not a pipe: a kbhit() loop sees a pipe's end only once
# its writer has exited, so its picture would depend on the timing
printf '%b' "$input" >stdin.txt
run() {
    status=0
    env -u BGI_INPUT BGI_BACKEND=memory BGI_SNAPSHOT="$1" \
        timeout 60 $wrap ./prog <stdin.txt >"$2" 2>stderr.txt || status=$?
    [ "$want_exit" = - ] || [ "$status" = "$want_exit" ] || { cat stderr.txt; fail "exit status $status, expected $want_exit"; }
}
run "$work/out.ppm" stdout.txt
[ -s out.ppm ] || fail "no snapshot written to out.ppm"
if [ -n "$want_text" ] && ! grep -qF "$want_text" stdout.txt; then
    fail "the program did not print '$want_text'"
fi
# the same run again as PNG, to look at
run "$work/out.png" stdout2.txt
cmp -s stdout.txt stdout2.txt || fail "two runs printed different text"

echo "snapshot: $work/out.ppm (and out.png)"
$wrap "$ppmcheck" out.ppm size 640 480 "$@" || fail "the drawing is wrong (see $work/out.png)"

sum=$($wrap "$ppmcheck" out.ppm checksum -)
golden_check "$name" "$sum" "$golden" "$top" "$work/out.png"
echo "ok: $name"
