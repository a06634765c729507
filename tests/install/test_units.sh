#!/bin/sh
# test_units.sh UNIT BGILAB BINDIR SYSUSERS GIVEUP - the kiosk's unit as meson
# configured it: ExecStart is the installed bgilab, every hardening setting
# the issue names is there, `systemd-analyze verify` finds nothing, and
# `systemd-analyze security` (offline) rates it 2.0 or better. The sysusers
# file makes an unprivileged user in video and input (dry run on a fake /etc).
# Exit 77 when systemd-analyze is not installed.
set -eu
unit=$1 bgilab=$2 bindir=$3 sysusers=$4 giveup=$5
command -v systemd-analyze >/dev/null 2>&1 || { echo "SKIP: no systemd-analyze"; exit 77; }
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }

grep -qx "ExecStart=$bindir/bgilab kiosk --no-quit" "$unit" || bad "ExecStart is not $bindir/bgilab kiosk --no-quit: $(grep ExecStart "$unit")"
for want in 'Conflicts=getty@%i.service' 'OnSuccess=bgilab-kiosk-giveup@%i.service' 'OnFailure=bgilab-kiosk-giveup@%i.service' \
    'User=bgilab' 'Restart=always' 'StartLimitBurst=5' 'StartLimitIntervalSec=120' \
    'NoNewPrivileges=yes' 'ProtectSystem=strict' 'ProtectHome=yes' 'PrivateTmp=yes' \
    'DevicePolicy=closed' 'DeviceAllow=char-drm rw' 'DeviceAllow=char-fb rw' 'DeviceAllow=char-input rw' \
    'DeviceAllow=/dev/%I rw' 'RestrictAddressFamilies=AF_UNIX' 'CapabilityBoundingSet=' \
    'SystemCallFilter=@system-service' 'MemoryDenyWriteExecute=yes'; do
    grep -qxF "$want" "$unit" || bad "the unit has no '$want'"
done
# no other devices than those
others=$(grep '^DeviceAllow=' "$unit" | grep -vE '^DeviceAllow=(char-(drm|fb|input)|/dev/(%I|tty0|tty)) rw$' || true)
[ -z "$others" ] || bad "devices beyond DRM, fb, input and tty: $others"

# verify needs the command to exist: the same unit on the build's bgilab
mkdir "$t/units"
sed "s|^ExecStart=$bindir/bgilab|ExecStart=$bgilab|" "$unit" >"$t/units/bgilab-kiosk@.service"
ln -s bgilab-kiosk@.service "$t/units/bgilab-kiosk@tty1.service"
if ! systemd-analyze verify --man=no "$t/units/bgilab-kiosk@tty1.service" >"$t/verify" 2>&1 || [ -s "$t/verify" ]; then
    bad "systemd-analyze verify: $(cat "$t/verify")"
fi
# the give-up unit too
cp "$giveup" "$t/units/bgilab-kiosk-giveup@.service"
ln -s bgilab-kiosk-giveup@.service "$t/units/bgilab-kiosk-giveup@tty1.service"
if ! systemd-analyze verify --man=no "$t/units/bgilab-kiosk-giveup@tty1.service" >"$t/verify" 2>&1 || [ -s "$t/verify" ]; then
    bad "systemd-analyze verify (give-up unit): $(cat "$t/verify")"
fi
# and it would have failed on a unit with a fault in it (the check can fail)
sed 's/^Restart=always/Restart=sometimes/' "$t/units/bgilab-kiosk@.service" >"$t/units/broken@.service"
ln -s broken@.service "$t/units/broken@tty1.service"
systemd-analyze verify --man=no "$t/units/broken@tty1.service" >"$t/verify2" 2>&1 || true
grep -qi 'restart' "$t/verify2" || bad "verify did not notice Restart=sometimes: $(cat "$t/verify2")"

systemd-analyze security --offline=true --no-pager "$t/units/bgilab-kiosk@tty1.service" >"$t/sec" 2>&1 || true
score=$(sed -n 's/.*Overall exposure level for bgilab-kiosk@tty1.service: \([0-9.]*\).*/\1/p' "$t/sec")
if [ -z "$score" ]; then
    bad "no exposure score: $(tail -5 "$t/sec")"
else
    echo "exposure: $score"
    awk -v s="$score" 'BEGIN { exit !(s <= 2.0) }' || { bad "exposure $score > 2.0"; grep '✗' "$t/sec" >&2; }
fi

# the user: system uid, no login, in video and input
mkdir -p "$t/root/etc"
printf 'root:x:0:0::/root:/bin/sh\n' >"$t/root/etc/passwd"
printf 'root:x:0:\nvideo:x:44:\ninput:x:105:\n' >"$t/root/etc/group"
if systemd-sysusers --root="$t/root" "$sysusers" >"$t/su" 2>&1; then
    line=$(grep '^bgilab:' "$t/root/etc/passwd" || true)
    uid=$(echo "$line" | cut -d: -f3)
    [ -n "$uid" ] && [ "$uid" -gt 0 ] && [ "$uid" -lt 1000 ] || bad "bgilab is not a system user: '$line'"
    echo "$line" | grep -q ':/usr/sbin/nologin$' || bad "bgilab can log in: '$line'"
    grep -q '^video:x:44:bgilab$' "$t/root/etc/group" || bad "bgilab not in video: $(cat "$t/root/etc/group")"
    grep -q '^input:x:105:bgilab$' "$t/root/etc/group" || bad "bgilab not in input"
else
    bad "systemd-sysusers: $(cat "$t/su")"
fi
[ "$fail" = 0 ] && echo "test_units: all checks passed"
exit "$fail"
