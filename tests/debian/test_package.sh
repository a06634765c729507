#!/bin/sh
# test_package.sh SRCDIR OUTDIR BASEDIR - the Debian packages: built and
# lintian-clean (build-debs.sh), then in a fresh Debian 12 chroot (base.sh's
# mmdebstrap system, unpacked; never on this machine itself): `apt install ./*.deb`, a
# program compiled through pkg-config and run on the memory backend, bgilab
# run, the kiosk enabled and disabled with bgilab-kiosk-enable, then purged:
# the chroot's files, users and groups must be exactly as before.
# Needs root (mmdebstrap's root mode); exit 77 without root or mmdebstrap.
set -eu
here=$(dirname "$0")
src=$1 out=$2 base=$3
[ "$(id -u)" = 0 ] || { echo "SKIP: mmdebstrap's chroot needs root here"; exit 77; }
command -v mmdebstrap >/dev/null 2>&1 || { echo "SKIP: no mmdebstrap (apt-get install mmdebstrap)"; exit 77; }
sh "$here/build-debs.sh" "$src" "$out"
sh "$here/base.sh" "$base"
t0=$(date +%s)
# a fresh copy of the base system: the packages it has before ours are a
# compiler and what libbarebgi-dev depends on, so that what is left after
# the purge is what was there before
root=$out/chroot
rm -rf "$root"
mkdir "$root"
tar -xf "$base/base.tar" -C "$root"
mkdir -p "$root/tmp/debs"
cp $(ls "$out"/libbarebgi0_*.deb "$out"/libbarebgi-dev_*.deb "$out"/bgilab_*.deb "$out"/bgicc_*.deb | grep -v dbgsym) "$root/tmp/debs"
cp "$here/inside-chroot.sh" "$root/tmp"
status=0
sh "$here/in-root.sh" "$root" sh /tmp/inside-chroot.sh >"$out/chroot.log" 2>&1 || status=$?
rm -rf "$root"
if [ "$status" != 0 ]; then
    cat "$out/chroot.log"
    echo "FAIL: the install/use/purge run in the chroot (above, and $out/chroot.log)"
    exit 1
fi
grep -E '^(ok|FAIL|PASS|note)' "$out/chroot.log"
echo "test_package: unpacking the base and the chroot's run took $(($(date +%s) - t0)) s"
grep -q '^PASS inside-chroot$' "$out/chroot.log"
