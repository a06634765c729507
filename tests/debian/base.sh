#!/bin/sh
# base.sh OUTDIR - the Debian 12 system both tests of this suite start from,
# made once by mmdebstrap (minbase, Debian's packages only) as
# OUTDIR/base.tar: what the booted kiosk needs (systemd, udev, kmod and our
# packages' dependencies) and what the package test compiles with (gcc,
# pkg-config, the -dev packages libbarebgi-dev depends on). One mmdebstrap
# instead of one per test: it is the slow part of the suite. The second
# test waits for and reuses the first's tree (OUTDIR/.stamp: the package
# list and this script). Debian's .debs are cached between runs where the
# qemu tests keep their kernel. Exit 77 without root or mmdebstrap.
set -eu
out=$1
cache=${BAREBGI_QEMU_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/barebgi/qemu}
[ "$(id -u)" = 0 ] || { echo "SKIP: mmdebstrap's root mode (device nodes, owners) needs root"; exit 77; }
command -v mmdebstrap >/dev/null 2>&1 || { echo "SKIP: no mmdebstrap (apt-get install mmdebstrap)"; exit 77; }
# the kiosk's system, then the compiler side; udev as on any console machine
# (it owns the group input, which the kiosk's sysusers file would otherwise
# create, and a purge leaves a system group behind)
packages=systemd,systemd-sysv,udev,kmod,passwd,libdrm2,libevdev2,libpng16-16,libchafa0,hershey-fonts-data
packages=$packages,gcc,libc6-dev,pkg-config,libdrm-dev,libevdev-dev,libpng-dev,libchafa-dev,libglib2.0-dev
mkdir -p "$out" "$cache/apt-archives"
exec 9>"$out/.lock"
flock 9
stamp=$( (echo "$packages"; cat "$0") | sha256sum | cut -d' ' -f1)
if [ -f "$out/base.tar" ] && [ -f "$out/.stamp" ] && [ "$(cat "$out/.stamp")" = "$stamp" ]; then
    echo "base: the system is already in $out/base.tar"
    exit 0
fi
rm -f "$out/base.tar" "$out/.stamp"
t0=$(date +%s)
# force-unsafe-io: no fsync per file (a throw-away tree; most of dpkg's time)
if ! mmdebstrap --variant=minbase --mode=root --format=tar --quiet \
    --include="$packages" \
    --dpkgopt=force-unsafe-io \
    --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-exclude=/usr/share/locale/*' \
    --skip=essential/unlink \
    --setup-hook='mkdir -p "$1"/var/cache/apt/archives/' \
    --setup-hook="sync-in $cache/apt-archives /var/cache/apt/archives/" \
    --customize-hook="sync-out /var/cache/apt/archives $cache/apt-archives" \
    bookworm "$out/base.tar.part" >"$out/mmdebstrap.log" 2>&1; then
    tail -40 "$out/mmdebstrap.log"
    echo "FAIL: mmdebstrap (all of it in $out/mmdebstrap.log)"
    exit 1
fi
mv "$out/base.tar.part" "$out/base.tar"
echo "$stamp" >"$out/.stamp"
echo "base: mmdebstrap $(($(date +%s) - t0)) s, $(($(stat -c %s "$out/base.tar") >> 20)) MiB"
