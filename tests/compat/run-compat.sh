#!/bin/sh
# run-compat.sh - one program of the compatibility corpus: built with bgicc,
# unchanged, by every compiler setting of its language, each build run on
# the memory backend with its keys and input; every run must end with the
# expected status and print the expected text, and draw the same picture,
# whose checksum must be the golden one.
#
#   run-compat.sh BGICC PPMCHECK GOLDEN WORKDIR NAME SOURCE STDIN KEYS EXIT [TEXT
#                 [--file DEST=SRC]... [--env VAR=VALUE]...]
#
# STDIN is printf %b text for the program's stdin; KEYS a BGI_INPUT script;
# TEXT lines the program must print (each somewhere in its output)
# ("" for none). C builds: cc; cc -std=gnu89; cc with GCC 14's errors
# (-Werror=implicit-function-declaration -Werror=implicit-int, placed
# where the compiler's defaults are, before bgicc's options); clang. C++:
# c++, clang++. --file copies SRC to DEST in the program's directory (DEST
# may name a subdirectory: a Turbo C folder's BGI/TRIP.CHR); --env sets a
# variable for the runs. BAREBGI_UPDATE_GOLDEN=1 records the checksum.
set -eu
bgicc=$1 ppmcheck=$2 golden=$3 top=$4 name=$5 src=$6 input=$7 keys=$8 want_exit=$9
shift 9
want_text=${1:-}
[ $# -gt 0 ] && shift
files= runenv=
while [ $# -gt 1 ]; do
    case $1 in
    --file) files="$files
$2" ;;
    --env) runenv="$runenv $2" ;;
    *) echo "run-compat.sh: unknown option $1"; exit 2 ;;
    esac
    shift 2
done

fail() { echo "FAIL: $name: $*"; exit 1; }
# shellcheck source=../golden-check.sh
. "$(dirname "$0")/../golden-check.sh"
# A cross build: its compilers (BAREBGI_CC, BAREBGI_CXX, from meson) and its
# programs run through meson's exe_wrapper (tests/exewrap.sh); clang is the
# build machine's own there, so not one of the ways.
wrap=${MESON_EXE_WRAPPER:-}
case $ppmcheck in /*) ;; *) ppmcheck=$PWD/$ppmcheck ;; esac # a target, relative to the build dir
cc=${BAREBGI_CC:-cc} cxx=${BAREBGI_CXX:-c++}

work=$top/$name
rm -rf "$work"
mkdir -p "$work"
cd "$work"
printf '%s\n' "$files" | while IFS= read -r f; do
    [ -n "$f" ] || continue
    mkdir -p "$(dirname "${f%%=*}")"
    cp "${f#*=}" "${f%%=*}"
done

case $src in
*.cpp)
    set -- "c++|CXX=$cxx"
    if [ -n "${BAREBGI_CXX:-}" ]; then echo "note: a cross build, not built with clang++"
    elif command -v clang++ >/dev/null; then set -- "$@" "clang++|CXX=clang++"; else echo "note: no clang++, not built with it"; fi
    ;;
*)
    set -- "cc|CC=$cc" "gnu89|CC=$cc|-std=gnu89" \
        "gcc14|CC=$cc -Werror=implicit-function-declaration -Werror=implicit-int"
    if [ -n "${BAREBGI_CC:-}" ]; then echo "note: a cross build, not built with clang"
    elif command -v clang >/dev/null; then set -- "$@" "clang|CC=clang"; else echo "note: no clang, not built with it"; fi
    ;;
esac

# Under the sanitizers (the suite's second CI pass) one build is enough: the
# other compilers' acceptance was checked in the plain build.
if [ -n "${BAREBGI_SANITIZE_CFLAGS:-}" ]; then
    set -- "$1"
fi

# The program's stdin is a file, not a pipe: a kbhit() loop on a pipe sees
# its end only once the writer has exited, so how many frames it drew first
# (and its picture) depended on the machine's timing (tc_moving_car differed
# between two builds once under load); a file ends at the same place always.
printf '%b' "$input" >stdin.txt
# an empty BGI_INPUT is not the same as none (the text-mode getch looks)
if [ -n "$keys" ]; then keyenv="BGI_INPUT=$keys"; else keyenv="BGI_INPUT_UNSET=1"; fi
first_sum=
for v in "$@"; do
    label=${v%%|*}
    rest=${v#*|}
    envset=${rest%%|*}
    extra=
    case $rest in *"|"*) extra=${rest#*|} ;; esac
    # shellcheck disable=SC2086 # extra options split on purpose
    if ! env "$envset" "$bgicc" $extra ${BAREBGI_SANITIZE_CFLAGS:-} -o "prog-$label" "$src" \
        >"compile-$label.log" 2>&1; then
        cat "compile-$label.log"
        fail "does not build with $label ($envset $extra)"
    fi
    status=0
    # shellcheck disable=SC2086 # the --env settings split on purpose
    env -u BGI_INPUT "$keyenv" $runenv BGI_BACKEND=memory BGI_SNAPSHOT="$work/$label.ppm" \
        timeout 60 $wrap "./prog-$label" <stdin.txt >"stdout-$label.txt" 2>"stderr-$label.txt" || status=$?
    # C89 leaves main's status undefined when it falls off the end, as the
    # Turbo C 2.0 programs' main() does: the gnu89 build exits with what the
    # last call left in the result register (0 on x86-64, 152 on arm64), so
    # only a status the program returns itself is checked there
    if [ "$label" = gnu89 ] && [ "$want_exit" = 0 ]; then
        :
    elif [ "$status" != "$want_exit" ]; then
        cat "stderr-$label.txt"
        fail "$label build: exit status $status, expected $want_exit"
    fi
    # each line of TEXT must be a line's part, in any order
    printf '%s\n' "$want_text" | while IFS= read -r want; do
        [ -z "$want" ] || grep -qF -- "$want" "stdout-$label.txt" ||
            { cat "stdout-$label.txt"; fail "$label build did not print '$want'"; }
    done
    [ -s "$label.ppm" ] || fail "$label build wrote no snapshot"
    sum=$($wrap "$ppmcheck" "$label.ppm" checksum -)
    if [ -z "$first_sum" ]; then
        first_sum=$sum
        first_label=$label
        # to look at
        # shellcheck disable=SC2086
        env -u BGI_INPUT "$keyenv" $runenv BGI_BACKEND=memory BGI_SNAPSHOT="$work/$name.png" \
            timeout 60 $wrap "./prog-$label" <stdin.txt >/dev/null 2>&1 || true
    elif [ "$sum" != "$first_sum" ]; then
        fail "the $label build draws another picture than the $first_label build ($sum, $first_sum)"
    fi
    if ! cmp -s "stdout-$label.txt" "stdout-$first_label.txt"; then
        diff "stdout-$first_label.txt" "stdout-$label.txt" || true
        fail "the $label build prints other text than the $first_label build"
    fi
done

golden_check "$name" "$first_sum" "$golden" "$top" "$work/$name.png"
echo "ok: $name: built $# ways, same picture, $work/$name.png"
