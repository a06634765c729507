#!/bin/sh
# in-root.sh ROOT COMMAND [ARG...] - runs COMMAND chrooted in the Debian tree
# ROOT (base.sh's system, unpacked) with /proc and /sys mounted, as
# mmdebstrap's hooks have them. The mounts live in a mount namespace of
# their own: they go away with the command however it ends, and the host's
# /dev is never shared (the tree has its own device nodes). As root.
set -eu
root=$1
shift
[ -x "$root/bin/sh" ] || { echo "in-root.sh: $root is not a system tree" >&2; exit 2; }
# shellcheck disable=SC2016
exec unshare --mount --propagation private sh -c '
    r=$1
    shift
    mount -t proc proc "$r/proc"
    mount -t sysfs sysfs "$r/sys"
    exec chroot "$r" "$@"' in-root "$root" "$@"
