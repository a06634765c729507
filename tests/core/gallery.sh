#!/bin/sh
# The README's gallery (docs/gallery) must be what `bgilab gallery` renders now.
# After a deliberate change, look at the new pictures, then:
#   build/src/app/bgilab gallery docs/gallery
set -u
bgilab=$1
gallery=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# a cross build runs it through meson's exe_wrapper (tests/exewrap.sh)
BGI_BACKEND=memory ${MESON_EXE_WRAPPER:-} "$bgilab" gallery "$out" >/dev/null 2>&1 || { echo "bgilab gallery failed"; exit 1; }
bad=0
n=0
for f in "$out"/*.png; do
    name=$(basename "$f")
    n=$((n + 1))
    if [ ! -f "$gallery/$name" ]; then
        echo "docs/gallery/$name is missing"
        bad=1
    elif ! cmp -s "$f" "$gallery/$name"; then
        echo "docs/gallery/$name differs from what bgilab renders now"
        bad=1
    fi
done
for f in "$gallery"/*.png; do
    [ -f "$out/$(basename "$f")" ] || { echo "docs/gallery/$(basename "$f") is no experiment any more"; bad=1; }
done
[ "$n" -ge 20 ] || { echo "only $n pictures rendered"; bad=1; }
[ $bad -eq 0 ] && echo "ok: $n gallery pictures are current"
exit $bad
