# exewrap.sh - sourced by the test scripts that run built programs directly.
#
# In a cross build (the arm64 one of .ci/cross/aarch64.txt) the programs
# cannot run on the build machine by themselves: meson test sets
# MESON_EXE_WRAPPER (qemu-aarch64) for a test whose program or arguments
# are built targets (so meson.build passes targets, not their paths), and a
# script must run them through it, since binfmt_misc may not send them to
# qemu on its own (a CI container has none). Natively MESON_EXE_WRAPPER is
# unset and nothing changes.

# exe_wrapped PROG DIR: prints an absolute path that runs PROG with its
# arguments: PROG itself, or a two-line script in DIR that execs it
# through the wrapper (a path, so that it can be passed on to other
# programs and to env).
exe_wrapped() {
    case $1 in /*) _p=$1 ;; *) _p=$PWD/$1 ;; esac # meson passes targets relative to the build dir
    if [ -z "${MESON_EXE_WRAPPER:-}" ]; then
        printf '%s\n' "$_p"
        return
    fi
    _w="$2/$(basename "$1").wrapped"
    # shellcheck disable=SC2016 # "$@" is for the wrapper script
    printf '#!/bin/sh\nexec %s "%s" "$@"\n' "$MESON_EXE_WRAPPER" "$_p" >"$_w" && chmod +x "$_w" &&
        printf '%s\n' "$_w"
}
