#!/bin/sh
# build-debs.sh SRCDIR OUTDIR - the Debian packages of this tree, built as
# a user would (dpkg-buildpackage -us -uc -b) from a copy of it in
# OUTDIR/src, into OUTDIR; then lintian, which must report no error.
# Both tests of this suite call it; the second waits for and reuses the
# first's packages (same tree: OUTDIR/.stamp holds its file list's hash).
# Exit 77 without dpkg-buildpackage.
set -eu
src=$1 out=$2
command -v dpkg-buildpackage >/dev/null 2>&1 || { echo "SKIP: no dpkg-buildpackage (apt-get install dpkg-dev debhelper)"; exit 77; }
mkdir -p "$out"
exec 9>"$out/.lock"
flock 9
# what is in the tree (git's files, tracked or not, ignored ones left out)
list() { (cd "$src" && if git rev-parse --git-dir >/dev/null 2>&1; then git ls-files -co --exclude-standard; else find . -path ./build -prune -o -type f -print; fi) | sort; }
# (this suite's scripts, the README and .ci are not in the packages: editing them rebuilds nothing)
stamp=$(list | grep -v -e '^tests/debian/' -e '^README.md$' -e '^.ci/' | (cd "$src" && xargs -d '\n' sha256sum 2>/dev/null) | sha256sum | cut -d' ' -f1)
if [ -f "$out/.stamp" ] && [ "$(cat "$out/.stamp")" = "$stamp" ] && ls "$out"/bgilab_*.deb >/dev/null 2>&1; then
    echo "build-debs: the packages of this tree are already in $out"
    exit 0
fi
rm -rf "$out/src" "$out"/*.deb "$out"/*.changes "$out"/*.buildinfo "$out/.stamp"
mkdir "$out/src"
list | (cd "$src" && tar -cf - -T -) | tar -xf - -C "$out/src"
t0=$(date +%s)
# the suite ran already in this build: nocheck (debian/rules runs the quick suites otherwise)
if ! (cd "$out/src" && DEB_BUILD_OPTIONS="nocheck noautodbgsym parallel=2" dpkg-buildpackage -us -uc -b) >"$out/dpkg-buildpackage.log" 2>&1; then
    tail -40 "$out/dpkg-buildpackage.log" >&2
    echo "FAIL: dpkg-buildpackage (all of it in $out/dpkg-buildpackage.log)" >&2
    exit 1
fi
t1=$(date +%s)
echo "build-debs: dpkg-buildpackage -us -uc -b: $((t1 - t0)) s"
ls "$out"/*.deb
if command -v lintian >/dev/null 2>&1; then
    # errors fail; warnings are shown
    lintian --fail-on error --tag-display-limit 0 "$out"/barebgi_*_*.changes >"$out/lintian.log" 2>&1 || {
        cat "$out/lintian.log" >&2
        echo "FAIL: lintian reports errors" >&2
        exit 1
    }
    grep -v '^running with root privileges' "$out/lintian.log" || true
    echo "build-debs: lintian: no errors ($(($(date +%s) - t1)) s)"
else
    echo "FAIL: lintian not installed" >&2
    exit 1
fi
echo "$stamp" >"$out/.stamp"
