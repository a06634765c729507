#!/bin/sh
# test_pkgconfig.sh SRCDIR WORKDIR MESON MODE... - for each MODE (static,
# shared): configure the project with -Ddefault_library=MODE into
# WORKDIR/MODE, build what `meson install` installs (the library and bgilab,
# not the tests), install it into a prefix of its own, then build
# pcprog.c as a user does, through barebgi.pc alone (`pkg-config --static`
# for the static install), and run it on the memory backend.
# static: only libbarebgi.a is installed, the program does not need
# libbarebgi.so (readelf NEEDED) and runs with no library path;
# shared: only the .so is installed and the program needs libbarebgi.so.0.
set -eu
src=$1 work=$2 meson=$3
shift 3
cc=${CC:-cc}
fail=0
bad() { echo "FAIL ($mode): $*" >&2; fail=1; }

for mode in "$@"; do
    d=$work/$mode
    rm -rf "$d"
    mkdir -p "$d"
    prefix=$d/prefix
    echo "== $mode: configure, build, install into $prefix"
    # plain: no optimisation, quicker to build; the link is what is tested
    if ! "$meson" setup "$d/build" "$src" -Ddefault_library="$mode" --buildtype=plain \
        --prefix="$prefix" -Dqemu_tests=disabled >"$d/setup.log" 2>&1; then
        cat "$d/setup.log" >&2
        bad "meson setup"
        continue
    fi
    # the installed targets only (meson install --no-rebuild installs just those)
    targets=$("$meson" introspect "$d/build" --targets | python3 -c '
import json, os, sys
b = sys.argv[1]
for t in json.load(sys.stdin):
    if t.get("installed"):
        for f in t["filename"]:
            print(os.path.relpath(f, b))' "$d/build")
    # shellcheck disable=SC2086
    if ! ninja -C "$d/build" $targets >"$d/build.log" 2>&1 ||
        ! "$meson" install -C "$d/build" --no-rebuild --quiet >"$d/install.log" 2>&1; then
        tail -30 "$d/build.log" "$d/install.log" >&2
        bad "build or install"
        continue
    fi
    pc=$(find "$prefix" -name barebgi.pc)
    [ -n "$pc" ] || { bad "no barebgi.pc installed"; continue; }
    libdir=$(dirname "$(dirname "$pc")")
    a=$(find "$prefix" -name 'libbarebgi.a')
    so=$(find "$prefix" -name 'libbarebgi.so*')
    export PKG_CONFIG_PATH="$libdir/pkgconfig"
    case $mode in
    static)
        [ -n "$a" ] || bad "libbarebgi.a not installed"
        [ -z "$so" ] || bad "a static build installed $so"
        libs=$(pkg-config --static --libs barebgi) ;;
    shared)
        [ -n "$so" ] || bad "libbarebgi.so not installed"
        [ -z "$a" ] || bad "a shared build installed $a"
        libs=$(pkg-config --libs barebgi) ;;
    esac
    echo "   pkg-config: $libs"
    # shellcheck disable=SC2046,SC2086
    if ! $cc -o "$d/pcprog" "$src/tests/install/pcprog.c" $(pkg-config --cflags barebgi) $libs \
        >"$d/cc.log" 2>&1; then
        cat "$d/cc.log" >&2
        bad "pcprog does not build through barebgi.pc"
        continue
    fi
    needed=$(readelf -d "$d/pcprog" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')
    echo "   NEEDED: $needed"
    lab_needed=$(readelf -d "$prefix/bin/bgilab" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')
    case $mode in
    static)
        case " $needed" in *" libbarebgi."*) bad "the static program needs the shared library: $needed" ;; esac
        case " $lab_needed" in *" libbarebgi."*) bad "the static build's bgilab needs the shared library" ;; esac ;;
    shared)
        case " $needed" in *" libbarebgi.so.0 "*) ;; *) bad "the shared program does not need libbarebgi.so.0: $needed" ;; esac
        case " $lab_needed" in *" libbarebgi.so.0 "*) ;; *) bad "the shared build's bgilab does not use libbarebgi.so.0" ;; esac ;;
    esac
    run_env="env -u LD_LIBRARY_PATH"
    [ "$mode" = shared ] && run_env="env LD_LIBRARY_PATH=$libdir"
    if ! (cd "$d" && $run_env BGI_BACKEND=memory BGI_SNAPSHOT=pcprog.ppm ./pcprog </dev/null) >"$d/run.log" 2>&1; then
        cat "$d/run.log" >&2
        bad "pcprog did not run"
        continue
    fi
    cat "$d/run.log"
    # bgicc, the lab's compile-and-run, from the same install
    if ! (cd "$d" && "$prefix/bin/bgicc" -o pcprog-bgicc "$src/tests/install/pcprog.c" &&
        $run_env BGI_BACKEND=memory ./pcprog-bgicc </dev/null) >"$d/bgicc.log" 2>&1; then
        cat "$d/bgicc.log" >&2
        bad "the installed bgicc could not build and run pcprog.c"
    fi
    # the snapshot: 640x480 P6; (10,10) on the yellow line, (205,205) in the red bar
    snap=$d/pcprog.ppm
    [ "$(head -c 15 "$snap" | od -An -c | tr -d ' \n')" = 'P6\n640480\n255\n' ] || bad "snapshot header"
    [ "$(wc -c <"$snap")" -eq $((15 + 640 * 480 * 3)) ] || bad "snapshot size $(wc -c <"$snap")"
    px() { od -An -tx1 -j $((15 + ($2 * 640 + $1) * 3)) -N3 "$snap" | tr -d ' \n'; }
    [ "$(px 10 10)" = ffff55 ] || bad "pixel (10,10) is $(px 10 10), not yellow ffff55"
    [ "$(px 205 205)" = aa0000 ] || bad "pixel (205,205) is $(px 205 205), not red aa0000"
    [ "$(px 101 10)" = 000000 ] || bad "pixel (101,10) is $(px 101 10), not black"
    [ "$fail" = 0 ] && rm -rf "$d/build" # the prefix stays to look at; the build is large
done
[ "$fail" = 0 ] && echo "test_pkgconfig: all checks passed"
exit "$fail"
