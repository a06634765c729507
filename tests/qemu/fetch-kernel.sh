#!/bin/sh
# fetch-kernel.sh CACHEDIR [ARCH [busybox]] - Debian's own kernel for the qemu
# tests (linux-image-ARCH, ARCH amd64 by default), or with "busybox" the
# static busybox of ARCH (busybox-static:ARCH, for a foreign guest), unpacked
# (never installed) into CACHEDIR/<package>/. Prints that directory.
# A foreign ARCH needs `dpkg --add-architecture ARCH; apt-get update` first.
# Exit 77 when it cannot be had (no apt, no network): the tests then skip.
set -eu
cache=$1
arch=${2:-amd64}
what=${3:-kernel}
mkdir -p "$cache"
if [ "$what" = busybox ]; then
    pkg=busybox-static
    want=bin/busybox
elif [ -n "${BAREBGI_QEMU_KPKG:-}" ] && [ "$arch" = amd64 ]; then
    pkg=$BAREBGI_QEMU_KPKG
    want='boot/vmlinuz-*'
else
    command -v apt-cache >/dev/null 2>&1 || { echo "fetch-kernel: no apt-cache" >&2; exit 77; }
    # linux-image-ARCH is a metapackage; its Depends names the real image.
    pkg=$(apt-cache depends "linux-image-$arch:$arch" 2>/dev/null |
          sed -n "s/^ *Depends: \(linux-image-[0-9][^ :]*-$arch\)\(:$arch\)\? *\$/\1/p" | head -n 1)
    want='boot/vmlinuz-*'
fi
if [ -z "$pkg" ]; then
    # a cached kernel from an earlier run still serves
    last=$(ls -d "$cache"/linux-image-*-"$arch"/.done 2>/dev/null | tail -n 1)
    [ -n "$last" ] && { dirname "$last"; exit 0; }
    echo "fetch-kernel: cannot resolve linux-image-$arch (run apt-get update; for a foreign" \
         "architecture dpkg --add-architecture $arch first)" >&2
    exit 77
fi
dir=$cache/$pkg
[ "$what" = busybox ] && dir=$cache/$pkg-$arch
if [ ! -e "$dir/.done" ]; then
    tmp=$cache/.dl.$$
    rm -rf "$tmp"
    mkdir -p "$tmp"
    trap 'rm -rf "$tmp"' EXIT
    (cd "$tmp" && apt-get download -qq "$pkg:$arch" >/dev/null 2>&1) ||
        { echo "fetch-kernel: apt-get download $pkg:$arch failed" >&2; exit 77; }
    dpkg -x "$tmp"/*.deb "$tmp/root" || { echo "fetch-kernel: dpkg -x failed" >&2; exit 77; }
    # shellcheck disable=SC2086
    ls "$tmp"/root/$want >/dev/null 2>&1 || { echo "fetch-kernel: no $want in $pkg" >&2; exit 77; }
    rm -rf "$dir"
    mv "$tmp/root" "$dir"
    touch "$dir/.done"
fi
echo "$dir"
