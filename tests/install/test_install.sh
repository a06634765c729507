#!/bin/sh
# test_install.sh BUILDDIR PREFIX SYSCONFDIR DEFAULT_LIBRARY - `meson install`
# into a DESTDIR: the library (the .a, the .so and its links, or both, as
# default_library says), the headers, barebgi.pc, bgilab,
# the kiosk's unit, user, settings and enable command, the man pages; and
# the man pages format without a warning.
set -eu
build=$1 prefix=$2 sysconfdir=$3 default_library=${4:-both}
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }
meson install -C "$build" --destdir "$t/d" --no-rebuild --quiet >"$t/log" 2>&1 || {
    cat "$t/log" >&2
    exit 1
}
r=$t/d$prefix
case $sysconfdir in /*) etc=$t/d$sysconfdir ;; *) etc=$r/$sysconfdir ;; esac
libdir=$(dirname "$(find "$r" -name barebgi.pc)")/..
for f in bin/bgilab sbin/bgilab-kiosk-enable include/graphics.h include/conio.h include/dos.h \
    include/barebgi.h share/man/man1/bgilab.1 share/man/man3/barebgi.3; do
    [ -f "$r/$f" ] || bad "$prefix/$f not installed"
done
[ -x "$r/bin/bgilab" ] && [ -x "$r/sbin/bgilab-kiosk-enable" ] || bad "bgilab or bgilab-kiosk-enable not executable"
[ -f "$etc/bgilab/kiosk.conf" ] || bad "kiosk.conf not in $sysconfdir/bgilab"
unit=$(find "$t/d" -name 'bgilab-kiosk@.service')
users=$(find "$t/d" -path '*/sysusers.d/bgilab.conf')
[ -n "$unit" ] && [ -n "$users" ] || bad "the unit or the sysusers file is missing"
grep -q "^ExecStart=$prefix/bin/bgilab kiosk --no-quit$" "$unit" || bad "ExecStart is not under $prefix: $(grep ExecStart "$unit")"
if [ "$default_library" != static ]; then
    [ -L "$libdir/libbarebgi.so" ] && [ -f "$libdir/libbarebgi.so.0.1.0" ] || bad "no libbarebgi.so link and library in $libdir"
    [ -L "$libdir/libbarebgi.so.0" ] || bad "no libbarebgi.so.0 (the soname)"
else
    [ ! -e "$libdir/libbarebgi.so" ] || bad "default_library=static installed libbarebgi.so"
fi
if [ "$default_library" != shared ]; then
    [ -f "$libdir/libbarebgi.a" ] || bad "no libbarebgi.a in $libdir (default_library=$default_library)"
else
    [ ! -e "$libdir/libbarebgi.a" ] || bad "default_library=shared installed libbarebgi.a"
fi
grep -q "^prefix=$prefix$" "$libdir/pkgconfig/barebgi.pc" || bad "barebgi.pc's prefix is not $prefix"
# everything under the prefix (or the sysconfdir): nothing strewn elsewhere
outside=$(cd "$t/d" && find . -type f | grep -v "^\.$prefix/" | grep -v "^\.$sysconfdir/" || true)
[ -z "$outside" ] || bad "installed outside $prefix: $outside"
if command -v man >/dev/null 2>&1; then
    for m in "$r/share/man/man1/bgilab.1" "$r/share/man/man3/barebgi.3"; do
        w=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -E UTF-8 -l "$m" 2>&1 >/dev/null || echo "man failed")
        [ -z "$w" ] || bad "$(basename "$m"): $w"
        LC_ALL=C.UTF-8 MANWIDTH=80 man -l "$m" 2>/dev/null | grep -q 'ENVIRONMENT' || bad "$(basename "$m") has no ENVIRONMENT"
    done
    LC_ALL=C.UTF-8 MANWIDTH=200 man -l "$r/share/man/man1/bgilab.1" 2>/dev/null | grep -q 'exit-chord = CHORD' ||
        bad "bgilab(1) does not document kiosk.conf's exit-chord"
fi
[ "$fail" = 0 ] && echo "test_install: all checks passed"
exit "$fail"
