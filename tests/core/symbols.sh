#!/bin/sh
# Fails when the shared library exports a symbol that is neither a BGI /
# conio.h / dos.h name declared in the public headers nor prefixed bgi_.
set -eu
lib=$1
incdir=$2
# functions "... name(", and data "extern ... name[];" (BGIOBJ's far objects)
allowed=$(sed -n -e 's/^extern .*[ *]\([A-Za-z_][A-Za-z0-9_]*\)\[\];.*/\1/p' \
    -e 's/^[A-Za-z_].*[ *]\([A-Za-z_][A-Za-z0-9_]*\)(.*/\1/p' "$incdir/graphics.h" "$incdir/conio.h" "$incdir/dos.h" \
    "$incdir/turboc.h" "$incdir"/turboc/*.h | sort -u)
# main: the weak one for programs whose main is void (src/compat/main.c)
allowed="$allowed
main"
exported=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sed 's/@.*//' | sort -u)
bad=0
n=0
for s in $exported; do
    n=$((n + 1))
    case $s in
    bgi_*) continue ;;
    esac
    if ! printf '%s\n' "$allowed" | grep -qx "$s"; then
        echo "leaked symbol: $s"
        bad=1
    fi
done
# The wrappers must all be there too.
for s in initgraph closegraph line circle floodfill outtextxy getch kbhit delay putimage; do
    printf '%s\n' "$exported" | grep -qx "$s" || { echo "missing export: $s"; bad=1; }
done
[ $bad -eq 0 ] && echo "ok: $n exported symbols, all BGI names or bgi_-prefixed"
exit $bad
