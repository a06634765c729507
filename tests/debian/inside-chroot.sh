#!/bin/sh
# inside-chroot.sh - run by test_package.sh inside a fresh Debian 12 chroot
# with our packages in /tmp/debs: install, use, purge, compare.
set -u
fail=0
ok() { echo "ok $*"; }
bad() { echo "FAIL $*"; fail=1; }
export DEBIAN_FRONTEND=noninteractive
# what the system holds: every file outside the volatile places, with its
# content's hash for /etc, and the users and groups
state() {
    find / -xdev \( -path /proc -o -path /sys -o -path /dev -o -path /tmp -o -path /run \
        -o -path /var/cache -o -path /var/lib/apt -o -path /var/lib/dpkg -o -path /var/log \
        -o -path /var/lib/systemd/deb-systemd-helper-masked \) -prune -o -print | sort
    find /etc -xdev -type f -exec sha256sum {} + | grep -v ' /etc/\(passwd\|group\|shadow\|gshadow\)-$' | sort -k2
}
state >/tmp/before
cp /etc/group /tmp/group.before
cp /etc/gshadow /tmp/gshadow.before

# as the README says (everything they depend on is in the chroot already)
(cd /tmp/debs && apt-get install -y -q ./libbarebgi0_*.deb ./libbarebgi-dev_*.deb ./bgilab_*.deb ./bgicc_*.deb) \
    >/tmp/apt.log 2>&1 || { cat /tmp/apt.log; bad "apt install ./*.deb"; }
dpkg-query -W -f='${Status}\n' libbarebgi0 libbarebgi-dev bgilab bgicc | grep -c '^install ok installed$' | grep -qx 4 &&
    ok "apt install ./libbarebgi0_*.deb ./libbarebgi-dev_*.deb ./bgilab_*.deb ./bgicc_*.deb" || bad "not all four installed"

# the user, from the sysusers file, at install
line=$(getent passwd bgilab || true)
uid=$(echo "$line" | cut -d: -f3)
[ -n "$uid" ] && [ "$uid" -lt 1000 ] && echo "$line" | grep -q ':/usr/sbin/nologin$' && ok "system user: $line" ||
    bad "no unprivileged system user bgilab: '$line'"
id -nG bgilab | tr ' ' '\n' | grep -qx video && id -nG bgilab | tr ' ' '\n' | grep -qx input &&
    ok "bgilab in video and input" || bad "bgilab's groups: $(id -nG bgilab)"

# a lab program through pkg-config, on the memory backend
cat >/tmp/prog.c <<'C'
#include <graphics.h>
#include <conio.h>
int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk)
        return 2;
    setcolor(YELLOW);
    circle(320, 240, 100);
    int ok = getpixel(420, 240) == YELLOW && getpixel(320, 240) == BLACK;
    getch();
    closegraph();
    return ok ? 0 : 1;
}
C
if cc /tmp/prog.c $(pkg-config --cflags --libs barebgi) -o /tmp/prog 2>/tmp/cc.log; then
    ok "cc prog.c \$(pkg-config --cflags --libs barebgi) -> $(pkg-config --cflags --libs barebgi)"
    BGI_BACKEND=memory BGI_SNAPSHOT=/tmp/prog.png BGI_INPUT='x' /tmp/prog </dev/null
    rc=$?
    [ $rc = 0 ] && head -c 8 /tmp/prog.png | od -An -c | grep -q 'P   N   G' && ok "the program drew its circle (memory backend, PNG written)" ||
        bad "the program: status $rc"
else
    cat /tmp/cc.log
    bad "compiling through pkg-config"
fi
# static too: libbarebgi-dev's .a and Requires.private
cc -static /tmp/prog.c $(pkg-config --static --cflags --libs barebgi) -o /tmp/prog-static 2>/tmp/cc.log &&
    BGI_BACKEND=memory BGI_INPUT='x' /tmp/prog-static </dev/null && ok "static link through pkg-config --static" ||
    { head -5 /tmp/cc.log; echo "note: static link failed (see above)"; }

# a Turbo C program, unchanged (void main, the DOS drive path), through bgicc -r
cat >/tmp/tc.c <<'C'
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
void main()
{
    int gd = DETECT, gm, c;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    line(0, 0, 100, 100);
    c = getpixel(50, 50);
    getch();
    closegraph();
    printf("pixel %d\n", c);
}
C
out=$(cd /tmp && BGI_BACKEND=memory BGI_INPUT=x bgicc -r tc.c </dev/null 2>/tmp/bgicc.log)
[ "$out" = "pixel 15" ] && [ -x /tmp/tc ] && ok "bgicc -r tc.c (a Turbo C program: void main, C:\\TC\\BGI): '$out'" ||
    { cat /tmp/bgicc.log; bad "bgicc -r tc.c said '$out'"; }
[ -f /usr/share/man/man1/bgicc.1.gz ] && ok "bgicc(1)" || bad "bgicc(1) missing"
rm -f /tmp/tc /tmp/tc.c

# bgilab
bgilab list | grep -q 'bresenham-line' && ok "bgilab list" || bad "bgilab list"
BGI_BACKEND=memory bgilab run midpoint-circle --out /tmp/c.png && [ -s /tmp/c.png ] && ok "bgilab run midpoint-circle --out" ||
    bad "bgilab run --out"
mkdir -p /tmp/kiosk-shots
BGI_BACKEND=memory BGI_INPUT='{down}\r\r\e\e\e' bgilab kiosk --snapshot-dir /tmp/kiosk-shots </dev/null &&
    [ -s /tmp/kiosk-shots/0000.ppm ] && ok "bgilab kiosk on the memory backend (its test hook)" || bad "bgilab kiosk"
[ -f /usr/share/man/man1/bgilab.1.gz ] && [ -f /usr/share/man/man3/barebgi.3.gz ] && ok "man pages" || bad "man pages missing"
dpkg-query -W -f='${Conffiles}\n' bgilab | grep -q '/etc/bgilab/kiosk.conf' && ok "kiosk.conf is a conffile" || bad "kiosk.conf is not a conffile"
systemd-analyze verify --man=no bgilab-kiosk@tty1.service >/tmp/verify 2>&1 && [ ! -s /tmp/verify ] &&
    ok "systemd-analyze verify bgilab-kiosk@tty1.service (installed)" || bad "verify: $(cat /tmp/verify)"

# one command enables the kiosk on a tty, and disables it
bgilab-kiosk-enable tty1 >/tmp/en.log 2>&1 && [ -L /etc/systemd/system/multi-user.target.wants/bgilab-kiosk@tty1.service ] &&
    ok "bgilab-kiosk-enable tty1" || bad "bgilab-kiosk-enable tty1: $(cat /tmp/en.log)"
bgilab-kiosk-enable tty99 >/dev/null 2>&1 && bad "bgilab-kiosk-enable took tty99" || ok "bgilab-kiosk-enable refuses tty99"
bgilab-kiosk-enable --disable tty1 >/tmp/en.log 2>&1 && [ ! -e /etc/systemd/system/multi-user.target.wants/bgilab-kiosk@tty1.service ] &&
    ok "bgilab-kiosk-enable --disable tty1" || bad "--disable: $(cat /tmp/en.log)"
# enabled at purge time: the purge must take that away too
bgilab-kiosk-enable tty2 >/dev/null 2>&1

apt-get purge -y -q bgicc bgilab libbarebgi-dev libbarebgi0 >/tmp/apt.log 2>&1 || { cat /tmp/apt.log; bad "apt purge"; }
rm -f /tmp/prog /tmp/prog-static
state >/tmp/after
if diff /tmp/before /tmp/after >/tmp/diff; then
    ok "purged: nothing left behind (files, /etc contents, users, groups)"
else
    bad "left behind after the purge:"
    cat /tmp/diff
    diff /tmp/group.before /etc/group
    diff /tmp/gshadow.before /etc/gshadow
fi
[ "$fail" = 0 ] && echo "PASS inside-chroot"
exit 0
