#!/bin/sh
# test_package.sh SRCDIR OUTDIR - the Debian packages: built and
# lintian-clean (build-debs.sh), then in a fresh Debian 12 chroot made by
# mmdebstrap (never on this machine itself): `apt install ./*.deb`, a
# program compiled through pkg-config and run on the memory backend, bgilab
# run, the kiosk enabled and disabled with bgilab-kiosk-enable, then purged:
# the chroot's files, users and groups must be exactly as before.
# Needs root (mmdebstrap's root mode); exit 77 without root or mmdebstrap.
set -eu
here=$(dirname "$0")
src=$1 out=$2
# Debian's packages, cached between runs where the qemu tests keep their kernel
cache=${BAREBGI_QEMU_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/barebgi/qemu}
[ "$(id -u)" = 0 ] || { echo "SKIP: mmdebstrap's chroot needs root here"; exit 77; }
command -v mmdebstrap >/dev/null 2>&1 || { echo "SKIP: no mmdebstrap (apt-get install mmdebstrap)"; exit 77; }
sh "$here/build-debs.sh" "$src" "$out"
mkdir -p "$cache/apt-archives"
t0=$(date +%s)
# the packages the chroot has before ours: a compiler and what libbarebgi-dev
# depends on, so that what is left after the purge is what was there before;
# udev as on any console machine (it owns the group input, which the kiosk's
# sysusers file would otherwise create, and a purge leaves a system group)
mmdebstrap --variant=minbase --mode=root --quiet \
    --include=gcc,libc6-dev,pkg-config,libdrm-dev,libevdev-dev,libpng-dev,hershey-fonts-data,systemd,udev,passwd \
    --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-exclude=/usr/share/locale/*' \
    --skip=essential/unlink \
    --setup-hook="mkdir -p \"\$1\"/var/cache/apt/archives/" \
    --setup-hook="sync-in $cache/apt-archives /var/cache/apt/archives/" \
    --customize-hook="sync-out /var/cache/apt/archives $cache/apt-archives" \
    --customize-hook="mkdir -p \"\$1\"/tmp/debs" \
    --customize-hook="copy-in $(ls "$out"/libbarebgi0_*.deb "$out"/libbarebgi-dev_*.deb "$out"/bgilab_*.deb | grep -v dbgsym | tr '\n' ' ') /tmp/debs" \
    --customize-hook="copy-in $here/inside-chroot.sh /tmp" \
    --customize-hook='chroot "$1" sh /tmp/inside-chroot.sh' \
    bookworm /dev/null >"$out/chroot.log" 2>&1 || {
    cat "$out/chroot.log"
    echo "FAIL: the install/use/purge run in the chroot (above, and $out/chroot.log)"
    exit 1
}
grep -E '^(ok|FAIL|PASS|note)' "$out/chroot.log"
echo "test_package: the chroot's run took $(($(date +%s) - t0)) s"
grep -q '^PASS inside-chroot$' "$out/chroot.log"
