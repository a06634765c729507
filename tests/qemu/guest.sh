#!/bin/sh
# guest.sh - /init of the test initramfs (busybox sh, PID 1).
#
# Loads the modules of /etc/probe.conf, waits for the devices, runs the
# checks for the configuration and powers off. Talks to run.py on the serial
# line: "@@SHOT ..." (from bgiprobe) asks for a screendump and waits for an
# ack line on fd 3; "@@PASS name" / "@@FAIL name why" report checks;
# "@@DONE" ends the run.
/bin/busybox mkdir -p /proc /sys /dev /tmp /bin
/bin/busybox mount -t devtmpfs dev /dev
/bin/busybox mount -t proc proc /proc
/bin/busybox mount -t sysfs sys /sys
/bin/busybox --install -s /bin
export PATH=/bin
. /etc/probe.conf
echo 1 >/proc/sys/kernel/printk
exec </dev/null >$SERIAL 2>&1 3<$SERIAL
stty -echo -icrnl <&3 2>/dev/null

echo "@@BOOTED $(cut -d' ' -f1 /proc/uptime)"
# A PC's VGA BIOS sets a VGA's Miscellaneous Output register to colour I/O
# addresses (CRTC at 0x3d4). arm64 virt has no BIOS: QEMU's cirrus-vga then
# drops the driver's CRTC writes and shows an 8x1 screen. Set it as the BIOS
# does, before the driver claims the device, through the memory BAR that
# mirrors the VGA ports (BAR1 + 0x02 = port 0x3c2).
for d in /sys/bus/pci/devices/*; do
    [ "$(cat "$d/vendor")" = 0x1013 ] && [ "$(cat "$d/class")" = 0x030000 ] || continue
    echo 1 >"$d/enable"
    devmem $(($(sed -n 2p "$d/resource" | cut -d' ' -f1) + 2)) 8 0x67 || echo "@@FAIL vga-msr $d"
done
for m in $MODULES; do
    insmod /lib/modules/$m.ko || echo "@@FAIL insmod-$m"
done
for p in $WAIT; do
    n=0
    while [ ! -e "$p" ] && [ $n -lt 300 ]; do sleep 0.05; n=$((n + 1)); done
    [ -e "$p" ] || echo "@@FAIL device $p did not appear"
done
# fbcon takes over the new framebuffer asynchronously: let it settle
sleep 0.5

pass() { echo "@@PASS $1"; }
fail() { echo "@@FAIL $1 $2"; }
check() { # NAME WANT GOT
    if [ "$2" = "$3" ]; then pass "$1"; else fail "$1" "want '$2' got '$3'"; fi
}
wait_file() { # FILE PATTERN: up to 20 s
    n=0
    while ! grep -q "$2" "$1" 2>/dev/null && [ $n -lt 400 ]; do sleep 0.05; n=$((n + 1)); done
    grep -q "$2" "$1" 2>/dev/null
}
# The buffer scanned out now: crtcwatch's file taken away twice and waited
# for, so that the second sample was read wholly after this call began. A
# sample read as it was could be a poll older than the last program's
# exit (ttyquit once took the buffer of the test before it as the one to
# come back to).
crtc() {
    [ "$DRM" = 1 ] || { echo -; return; } # no watcher: the checks are DRM's only
    for k in 1 2; do
        rm -f /tmp/crtc
        wait_file /tmp/crtc . || { echo -; return; }
    done
    cat /tmp/crtc
}
shot() { echo "@@SHOT $1 - - 0x0 0 0 0"; read -r ack <&3; }

if [ "$DRM" = 1 ]; then
    bgiprobe crtcwatch /tmp/crtc "$CARD" &
    wait_file /tmp/crtc . || fail crtcwatch "no /tmp/crtc"
fi
TEXT_STATE=$(bgiprobe state)
check text-state "kd=0 kb=3 vt=0 fg=1" "$TEXT_STATE"

# show BACKEND TAG [ENV...]: every step on screen, compared by the host
show() {
    be=$1 tag=$2
    shift 2
    env BGI_BACKEND=$be BGIPROBE_TAG=$tag "$@" bgiprobe show 2>&1
    st=$?
    check "show-$tag-exit" 0 "$st"
    check "show-$tag-state" "$TEXT_STATE" "$(bgiprobe state)"
}

# restore BACKEND [PROG TAG HOWS]: after closegraph, SIGTERM, SIGINT, SIGSEGV,
# abort, the VT is back in text mode with the keyboard on and (DRM) the CRTC
# restored. PROG: bgiprobe (the display alone) or labdemo (through graphics.h).
restore() {
    be=$1 prog=${2:-bgiprobe} tag=${3:-$1} hows=${4:-close term int hup segv abort}
    c0=$(crtc)
    shot "$tag-before"
    for how in $hows; do
        case $how in term | int | hup) mode=wait ;; *) mode=$how ;; esac
        rm -f /tmp/hold.out
        BGI_BACKEND=$be $prog hold $mode >/tmp/hold.out 2>&1 &
        pid=$!
        if wait_file /tmp/hold.out '^@@HELD'; then
            check "$tag-$how-graphics" "kd=1 kb=4 vt=1 fg=1" "$(bgiprobe state)"
            [ "$DRM" = 1 ] && [ "$be" = drm ] && sleep 0.2 &&
                { [ "$(crtc)" != "$c0" ] && pass "$tag-$how-crtc-ours" || fail "$tag-$how-crtc-ours" "crtc $(crtc)"; }
        else
            fail "$tag-$how-held" "$(cat /tmp/hold.out)"
        fi
        case $how in
        close | segv | abort) kill -CONT $pid ;;
        term) kill -TERM $pid ;;
        int) kill -INT $pid ;;
        hup) kill -HUP $pid ;;
        esac
        wait $pid
        st=$?
        case $how in
        close) want=0 ;; term) want=143 ;; int) want=130 ;; hup) want=129 ;;
        segv) want=139 ;; abort) want=134 ;;
        esac
        check "$tag-$how-status" $want $st
        check "$tag-$how-text" "$TEXT_STATE" "$(bgiprobe state)"
        if [ "$DRM" = 1 ]; then
            sleep 0.2
            check "$tag-$how-crtc-restored" "$c0" "$(crtc)"
        fi
        shot "$tag-after-$how"
    done
}

hold_close() { # BACKEND [bgiprobe options]: open, present, close; returns its status
    be=$1
    shift
    rm -f /tmp/hold.out
    BGI_BACKEND=$be bgiprobe "$@" hold close >/tmp/hold.out 2>&1 &
    hpid=$!
    wait_file /tmp/hold.out '^@@HELD'
    kill -CONT $hpid
    wait $hpid
}

# A predecessor killed with SIGKILL leaves graphics and K_OFF behind: the next
# program repairs both at exit (keyboard to K_UNICODE, not the K_OFF it found).
repair() {
    be=$1
    rm -f /tmp/hold.out
    BGI_BACKEND=$be bgiprobe hold wait >/tmp/hold.out 2>&1 &
    pid=$!
    wait_file /tmp/hold.out '^@@HELD' || fail "$be-repair-held" "$(cat /tmp/hold.out)"
    kill -KILL $pid
    wait $pid
    check "$be-killed-leaves-graphics" "kd=1 kb=4 vt=1 fg=1" "$(bgiprobe state)"
    hold_close $be
    check "$be-repair-status" 0 $?
    check "$be-repair-text" "$TEXT_STATE" "$(bgiprobe state)"
    bgiprobe kboff
    check "$be-kboff-set" "kd=0 kb=4 vt=0 fg=1" "$(bgiprobe state)"
    hold_close $be
    check "$be-kboff-repaired" "$TEXT_STATE" "$(bgiprobe state)"
}

# Switching VTs away and back: released, then redrawn.
vtswitch() {
    be=$1
    rm -f /tmp/hold.out
    BGIPROBE_TAG=$be-vt BGI_BACKEND=$be bgiprobe hold wait >/tmp/hold.out 2>&1 &
    pid=$!
    wait_file /tmp/hold.out '^@@HELD' || fail "$be-vt-held" "$(cat /tmp/hold.out)"
    shot "$be-vt-own"
    chvt 2
    check "$be-vt-away" "kd=1 kb=4 vt=1 fg=2" "$(bgiprobe state)"
    sleep 0.3
    shot "$be-vt-away"
    chvt 1
    wait_file /tmp/hold.out '^@@REDRAWN' && pass "$be-vt-redrawn" || fail "$be-vt-redrawn" "$(cat /tmp/hold.out)"
    check "$be-vt-back" "kd=1 kb=4 vt=1 fg=1" "$(bgiprobe state)"
    shot "$be-vt-back"
    kill -TERM $pid
    wait $pid
    check "$be-vt-text" "$TEXT_STATE" "$(bgiprobe state)"
}

# which NAME WANT-BACKEND WANT-LINE [bgiprobe options and env via env]
which_test() {
    name=$1 want=$2 line=$3
    shift 3
    out=$("$@" 2>&1)
    echo "$out" | sed 's/^/  | /'
    echo "$out" | grep -q "^@@BACKEND $want\$" && pass "$name-backend" || fail "$name-backend" "not $want"
    [ -z "$line" ] || { echo "$out" | grep -qF "$line" && pass "$name-reason" || fail "$name-reason" "no '$line'"; }
}

# lab BACKEND: labdemo's steps on the screen, each compared by the host with
# the memory backend's rendering; the host answers each getch with a key.
lab() {
    be=$1
    if [ "$be" = auto ]; then env -u BGI_BACKEND labdemo show; else BGI_BACKEND=$be labdemo show; fi
    check "lab-$be-exit" 0 $?
    check "lab-$be-state" "$TEXT_STATE" "$(bgiprobe state)"
}

# ask BACKEND: in the foreground of a shell on tty1 (its controlling tty, stdout
# there: the DOS text layer), scanf reads "42" typed on the keyboard; the
# host then types "echo LEAK" Return Esc, which the program must get and the
# shell behind it must not: the shell's next line read is what the host
# types after the program ended ("ok").
ask() {
    be=$1
    rm -f /tmp/ask.out
    setsid -c sh -c "BGI_BACKEND=$be labdemo ask 2>$SERIAL; echo \$? >/tmp/ask.st; \
        echo @@WANTKEYS ok >$SERIAL; read -r line; echo \"\$line\" >/tmp/ask.out" \
        </dev/tty1 >/dev/tty1 2>&1 &
    apid=$!
    wait_file /tmp/ask.out . || fail "ask-$be-line" "no line read"
    wait $apid
    check "ask-$be-status" 0 "$(cat /tmp/ask.st)"
    check "ask-$be-no-leak" ok "$(cat /tmp/ask.out)"
    check "ask-$be-state" "$TEXT_STATE" "$(bgiprobe state)"
}

# crtmode BACKEND: labdemo crtmode as ask runs it (stdout on tty1, the DOS
# text layer); its stderr goes to the host and to /tmp/crt.out. The host
# compares the graphics screens (printf on them) and presses their keys;
# between them, after restorecrtmode, the console must be in text mode
# (a shot kept to look at) and the key pressed there ends the wait. The
# shell behind must then read only what the host types after ("ok").
crtmode() {
    be=$1
    rm -f /tmp/crt.out /tmp/crt.st /tmp/crt.line
    setsid -c sh -c "{ BGI_BACKEND=$be labdemo crtmode; echo \$? >/tmp/crt.st; } 2>&1 >/dev/tty1 | \
        tee /tmp/crt.out >$SERIAL; echo @@WANTKEYS ok >$SERIAL; read -r line; \
        echo \"\$line\" >/tmp/crt.line" </dev/tty1 >/dev/tty1 2>&1 &
    cpid=$!
    if wait_file /tmp/crt.out '^@@CRT text'; then
        check "crtmode-$be-text" "$TEXT_STATE" "$(bgiprobe state)"
        # getgraphmode() works in text mode (VGAHI = 2) and records no error
        check "crtmode-$be-getgraphmode" "@@CRT text 2 0" "$(grep '^@@CRT text' /tmp/crt.out)"
        shot "crtmode-$be-text"
        host sendkey x
    else
        fail "crtmode-$be-text" "no @@CRT text: $(cat /tmp/crt.out)"
    fi
    wait_file /tmp/crt.line . || fail "crtmode-$be-line" "no line read"
    wait $cpid
    check "crtmode-$be-status" 0 "$(cat /tmp/crt.st)"
    check "crtmode-$be-no-leak" ok "$(cat /tmp/crt.line)"
    check "crtmode-$be-state" "$TEXT_STATE" "$(bgiprobe state)"
}

# conio BACKEND: conio.h on tty1 (bgiprobe conio, conioscene.c), stdout
# there: one scene in text mode, on the graphics screen's text layer, after
# restorecrtmode and after closegraph. After each phase's marker the console's
# cells (/dev/vcsa1, characters, attributes, cursor) go to the host, which
# compares them with Turbo C's and the memory backend's (conio_check.py) and
# looks at the cursor shape in a screendump (fbcon's blink off, so that it
# stays drawn); the key x then ends the phase. The host types the scene's
# keys ahead of each read: echo is off on tty1 meanwhile (a cooked tty
# echoes keys typed between two reads, where DOS kept them unseen).
conio() {
    be=$1
    rm -f /tmp/conio.out /tmp/conio.st
    blink=/sys/class/graphics/fbcon/cursor_blink
    [ -w $blink ] && echo 0 >$blink
    # (stty in the shell that holds tty1 open: a VT's termios are reset
    # when its last file is closed)
    setsid -c sh -c "stty -echo; { BGI_BACKEND=$be bgiprobe conio; echo \$? >/tmp/conio.st; } 2>&1 >/dev/tty1 | \
        tee /tmp/conio.out >$SERIAL" </dev/tty1 >/dev/tty1 2>&1 &
    cpid=$!
    for ph in text graphics crt closed; do
        n=0 # up to 60 s a phase: the keys, initgraph under TCG
        while ! grep -q "^@@CONIO $ph " /tmp/conio.out 2>/dev/null && [ $n -lt 1200 ]; do sleep 0.05; n=$((n + 1)); done
        if grep -q "^@@CONIO $ph " /tmp/conio.out; then
            bgiprobe vcsa $ph 1
            host sendkey x
        else
            fail "conio-$be-$ph" "no @@CONIO $ph: $(tail -n 3 /tmp/conio.out)"
            kill $cpid 2>/dev/null
            break
        fi
    done
    wait $cpid
    check "conio-$be-status" 0 "$(cat /tmp/conio.st)"
    check "conio-$be-state" "$TEXT_STATE" "$(bgiprobe state)"
    [ -w $blink ] && echo 1 >$blink
}

# quit BACKEND: Ctrl+Alt+Backspace ends a program looping without kbhit.
quit() {
    be=$1
    c0=$(crtc)
    shot "quit$be-before"
    BGI_BACKEND=$be labdemo loop &
    qpid=$!
    wait $qpid
    check "quit-$be-status" 143 $?
    check "quit-$be-text" "$TEXT_STATE" "$(bgiprobe state)"
    if [ "$DRM" = 1 ]; then
        sleep 0.2
        check "quit-$be-crtc-restored" "$c0" "$(crtc)"
    fi
    shot "quit$be-after-loop"
}

# ttyquit BACKEND: the lab user (in video, not in input: no evdev keyboard,
# keys come through the terminal) runs a program looping without kbhit on
# tty1, its controlling terminal; the host presses the terminal's quit chord
# (run.py), which must end it and give the console back.
ttyquit() {
    be=$1
    c0=$(crtc)
    chgrp 44 /dev/dri/card0 /dev/fb0 2>/dev/null
    chmod 660 /dev/dri/card0 /dev/fb0 2>/dev/null
    chown 1000 /dev/tty1
    rm -f /tmp/tq.st
    setsid -c sh -c "BGI_DEBUG=1 BGI_BACKEND=$be labdemo --uid 1000 --gid 44 loop 2>$SERIAL; echo \$? >/tmp/tq.st" \
        </dev/tty1 >/dev/tty1 2>&1 &
    tpid=$!
    wait_file /tmp/tq.st . || { fail "ttyquit-$be-ended" "still running"; pkill -TERM labdemo; wait_file /tmp/tq.st .; }
    wait $tpid
    check "ttyquit-$be-status" 143 "$(cat /tmp/tq.st)"
    check "ttyquit-$be-text" "$TEXT_STATE" "$(bgiprobe state)"
    if [ "$DRM" = 1 ]; then
        sleep 0.2
        check "ttyquit-$be-crtc-restored" "$c0" "$(crtc)"
    fi
    chown 0 /dev/tty1
}

# second FIRST: a barebgi program (backend FIRST) holds tty1; a second one
# started on tty1 (auto, then each backend by name) must refuse with a clear
# message and touch nothing: the VT stays in graphics with the keyboard
# off, the first one's picture stays on the screen; the first then ends as
# usual and the console is text again.
second() {
    be=$1
    rm -f /tmp/hold.out
    BGIPROBE_TAG=$be-second BGI_BACKEND=$be bgiprobe hold wait >/tmp/hold.out 2>&1 &
    pid=$!
    wait_file /tmp/hold.out '^@@HELD' || fail "second-$be-held" "$(cat /tmp/hold.out)"
    held=$(bgiprobe state)
    for how in auto drm fbdev; do
        rm -f /tmp/second.out
        if [ $how = auto ]; then envs="-u BGI_BACKEND"; else envs="BGI_BACKEND=$how"; fi
        # fd 0 on tty1 (not setsid -c: its session leader's exit would hang
        # up tty1 for the first program too, and its restore would fail)
        env $envs bgiprobe which </dev/tty1 >/tmp/second.out 2>&1
        st=$?
        sed 's/^/  | /' /tmp/second.out
        check "second-$be-$how-refused" 1 $st
        grep -qE "another graphics program is running on this console|another program is the DRM master" /tmp/second.out &&
            pass "second-$be-$how-message" || fail "second-$be-$how-message" "$(cat /tmp/second.out)"
        check "second-$be-$how-untouched" "$held" "$(bgiprobe state)"
    done
    shot "$be-vt-own"
    kill -TERM $pid
    wait $pid
    check "second-$be-first-ended" 143 $?
    check "second-$be-text" "$TEXT_STATE" "$(bgiprobe state)"
}

# exact BACKEND: the console put back exactly as found, here with the
# keyboard in K_XLATE (1), not the K_UNICODE (3) the others start from.
exact() {
    be=$1
    bgiprobe kbmode 1
    check "exact-$be-before" "kd=0 kb=1 vt=0 fg=1" "$(bgiprobe state)"
    hold_close $be
    check "exact-$be-status" 0 $?
    check "exact-$be-after" "kd=0 kb=1 vt=0 fg=1" "$(bgiprobe state)"
    bgiprobe kbmode 3
}

# showmode TAG WANT ENV...: bgiprobe show (drm) with ENV; every step equal to the
# memory rendering (run.py), the device mode and scale WANT ("1280x960 2"),
# and with BGI_DEBUG the log lines that say why (kept for the host's log).
showmode() {
    tag=$1 want=$2
    shift 2
    rm -f /tmp/show.out
    env BGI_DEBUG=1 BGI_BACKEND=drm BGIPROBE_TAG=$tag "$@" bgiprobe show 2>&1 | tee /tmp/show.out
    check "showmode-$tag-mode" "$want" "$(sed -n 's/^@@SHOT [^ ]*-fill drm [^ ]* \([0-9x]*\) \([0-9]*\) .*/\1 \2/p' /tmp/show.out)"
    ! grep -q '^@@FAIL' /tmp/show.out && pass "showmode-$tag-presents" || fail "showmode-$tag-presents" "$(grep '^@@FAIL' /tmp/show.out)"
    check "showmode-$tag-state" "$TEXT_STATE" "$(bgiprobe state)"
}

# mouse BACKEND: the PS/2 mouse (psmouse, a module in Debian's kernel, loaded
# only here so the other tests see no pointer); the host moves it with
# mouse_move, compares the screendumps with the cursor drawn where it must
# be, clicks and presses Return; the program reports getmouseclick.
mouse() {
    be=$1
    grep -q '^psmouse ' /proc/modules || insmod /lib/modules/psmouse.ko || fail "mouse-$be-insmod" psmouse
    wait_file /proc/bus/input/devices 'PS/2' || fail "mouse-$be-device" "no PS/2 mouse in /proc/bus/input/devices"
    BGI_BACKEND=$be labdemo mouse
    check "mouse-$be-exit" 0 $?
    check "mouse-$be-state" "$TEXT_STATE" "$(bgiprobe state)"
}

# kiosk: bgilab kiosk started as systemd/bgilab-kiosk@.service does (its
# tty as stdin and stdout and controlling tty, auto backend, as the user
# bgilab in the groups video, input and tty); the host compares
# every screen with the memory backend's and presses the keys: Down, Enter
# (the form), Enter (the view), Esc, Esc (the menu), Esc (quits).
kiosk() {
    c0=$(crtc)
    shot kiosk-before
    chgrp 44 /dev/dri/card0 /dev/fb0
    chmod 660 /dev/dri/card0 /dev/fb0
    chgrp 105 /dev/input/event*
    chmod 660 /dev/input/event*
    chgrp 5 /dev/tty1
    chmod 620 /dev/tty1
    setsid -c su -s /bin/sh bgilab -c 'exec env -u BGI_BACKEND bgilab kiosk --idle 300' \
        </dev/tty1 >/dev/tty1 2>/tmp/kiosk.err &
    kpid=$!
    echo "@@KIOSK start"
    read -r ack <&3
    check kiosk-graphics "kd=1 kb=4 vt=1 fg=1" "$(bgiprobe state)"
    kp=$(pidof bgilab)
    check kiosk-uid 1001 "$(awk '/^Uid:/ { print $2 }' /proc/$kp/status)"
    check kiosk-groups "5 44 105 1001" "$(awk '/^Groups:/ { $1 = ""; print }' /proc/$kp/status | tr ' ' '\n' | sort -n | xargs)"
    if [ "$DRM" = 1 ]; then
        sleep 0.2
        [ "$(crtc)" != "$c0" ] && pass kiosk-crtc-ours || fail kiosk-crtc-ours "crtc $(crtc)"
    fi
    echo "@@KIOSK keys"
    read -r ack <&3
    wait $kpid
    check kiosk-status 0 $?
    sed 's/^/  | /' /tmp/kiosk.err
    check kiosk-text "$TEXT_STATE" "$(bgiprobe state)"
    if [ "$DRM" = 1 ]; then
        sleep 0.2
        check kiosk-crtc-restored "$c0" "$(crtc)"
    fi
    shot kiosk-after-quit
}

# host WORDS: the host acts on QEMU (monitor/QMP, see run.py's @@HOST), then acks
host() { echo "@@HOST $*"; read -r ack <&3; }
got() { sed -n 's/^@@GOT //p' /tmp/echo.out | tr '\n' ' ' | sed 's/ $//'; }
wait_count() { # FILE PATTERN N: up to 20 s for N matching lines
    n=0
    while [ "$(grep -c "$2" "$1" 2>/dev/null)" -lt "$3" ] && [ $n -lt 400 ]; do sleep 0.05; n=$((n + 1)); done
    [ "$(grep -c "$2" "$1" 2>/dev/null)" -ge "$3" ]
}
echo_start() { # BACKEND: labdemo echo in the background, debug log on, pid in $epid
    rm -f /tmp/echo.out
    BGI_DEBUG=1 BGI_BACKEND=$1 labdemo echo 2>/tmp/echo.out &
    epid=$!
    wait_file /tmp/echo.out '^@@ECHO' || fail "echo-$1-ready" "$(cat /tmp/echo.out)"
}
echo_end() { # TAG WANT: Esc ends it; every getch value as wanted
    host sendkey esc
    wait $epid
    check "$1-status" 0 $?
    check "$1-keys" "$2" "$(got)"
    check "$1-state" "$TEXT_STATE" "$(bgiprobe state)"
    grep '^barebgi: input' /tmp/echo.out | sed 's/^/  | /'
}

# hotplug BACKEND: a USB keyboard plugged in (QEMU device_add on the xhci
# controller) while the program waits in getch is opened (inotify on
# /dev/input), its keys arrive; unplugged, the program lives on and reads
# the PS/2 keyboard.
hotplug() {
    be=$1
    echo_start $be
    host plug kbd2
    wait_file /tmp/echo.out 'USB Keyboard (keyboard)' && pass hotplug-opened ||
        fail hotplug-opened "$(ls /dev/input; tail -n 3 /tmp/echo.out)"
    node=$(sed -n 's/^barebgi: input: \(\/dev\/input\/event[0-9]*\): .*USB Keyboard.*/\1/p' /tmp/echo.out)
    # only the USB keyboard gets these (run.py: input-send-event to its display)
    host key kbd2 down shift
    host key kbd2 tap h
    host key kbd2 up shift
    host key kbd2 tap i
    wait_count /tmp/echo.out '^@@GOT' 2
    check hotplug-usb-keys "72 105" "$(got)"
    host sendkey z # the PS/2 keyboard, both plugged
    wait_count /tmp/echo.out '^@@GOT' 3
    check hotplug-both-keys "72 105 122" "$(got)"
    host unplug kbd2
    wait_file /tmp/echo.out "input: $node gone" && pass hotplug-gone || fail hotplug-gone "$(tail -n 3 /tmp/echo.out)"
    kill -0 $epid 2>/dev/null && pass hotplug-alive || fail hotplug-alive "program ended"
    host sendkey o
    host sendkey shift-k
    echo_end hotplug "72 105 122 111 75 27"
}

# syndrop BACKEND: a real SYN_DROPPED. The program is stopped (SIGSTOP: its
# reader thread too) while 40 key taps (240 events with MSC_SCAN and
# SYN_REPORT) overflow its evdev buffer (64 events for a keyboard); after
# SIGCONT libevdev resyncs. A: Shift pressed during the flood and still
# held must count as down (65); B: Shift seen down (66), released during the
# flood, must not stick (97). The flood's own keys are dropped.
syndrop() {
    be=$1
    echo_start $be
    kill -STOP $epid
    host key - down shift
    host flood x 40
    sleep 0.5
    kill -CONT $epid
    wait_count /tmp/echo.out 'SYN_DROPPED' 1 && pass syndrop-held-dropped || fail syndrop-held-dropped "no SYN_DROPPED"
    host key - tap a
    host key - up shift
    host key - tap a
    wait_count /tmp/echo.out '^@@GOT' 2
    host key - down shift
    host key - tap b
    wait_count /tmp/echo.out '^@@GOT' 3
    kill -STOP $epid
    host flood x 20
    host key - up shift
    host flood x 20
    sleep 0.5
    kill -CONT $epid
    wait_count /tmp/echo.out 'SYN_DROPPED' 2 && pass syndrop-released-dropped || fail syndrop-released-dropped "one SYN_DROPPED"
    host key - tap a
    wait_count /tmp/echo.out '^@@GOT' 4
    echo_end syndrop "65 97 66 97 27"
}

for t in $TESTS; do
    echo "@@TEST $t"
    case $t in
    show-drm) show drm drm ;;
    show-drm1) show drm drm1 BGI_DRM_BUFFERS=1 ;;
    show-fbdev) show fbdev fbdev ;;
    show-auto) show auto auto ;;
    show-fb16) show fbdev fb16 BGI_FBDEV=/dev/fb1 ;;
    show-drm565)
        # DRM dumb buffers at 16 bpp (BGI_DRM_FORMAT=RGB565) on cirrus, card2:
        # what a driver whose planes take RGB565 but not XRGB8888 gets (no
        # QEMU device is one; test-drmformat checks that choice). virtio-gpu
        # (card1) takes only XRGB8888: refused with what it takes.
        show drm drm565 BGI_DRM_DEVICE=/dev/dri/card2 BGI_DRM_FORMAT=RGB565
        which_test drm565-refused memory \
            "drm: /dev/dri/card1: BGI_DRM_FORMAT=RGB565: the display's primary plane does not take it (it takes: XR24)" \
            env BGI_DRM_DEVICE=/dev/dri/card1 BGI_DRM_FORMAT=RGB565 BGI_FBDEV=/dev/null bgiprobe which ;;
    restore-*) restore ${t#restore-} ;;
    repair-*) repair ${t#repair-} ;;
    vt-*) vtswitch ${t#vt-} ;;
    fallback-missing)
        # fbdev opens: drm's reason is a debug message
        which_test missing fbdev "drm: /dev/dri/card7: No such file or directory" \
            env BGI_DEBUG=1 BGI_DRM_DEVICE=/dev/dri/card7 bgiprobe which ;;
    fallback-refused)
        # a BGI_MODE or BGI_DRM_FORMAT that DRM refuses: fbdev draws, and a
        # notice (no BGI_DEBUG) names the refused value and what drew instead
        which_test refused-mode fbdev \
            "drm: /dev/dri/card0: BGI_MODE=1234x567: the display has no such mode (it has: 1280x960" \
            env BGI_MODE=1234x567 bgiprobe which
        which_test refused-mode-instead fbdev "; drawing with fbdev instead (1280x960, XRGB8888)" \
            env BGI_MODE=1234x567 bgiprobe which
        which_test refused-format fbdev \
            "drm: /dev/dri/card0: BGI_DRM_FORMAT=RGB332: expected XRGB8888, RGB565 or XBGR8888; drawing with fbdev instead (" \
            env BGI_DRM_FORMAT=RGB332 bgiprobe which
        # bgilab keeps the probes' reasons for its no-display help: the notice still shows
        out=$(env BGI_MODE=1234x567 BGI_INPUT='\e' bgilab run bresenham-line 2>&1 >/dev/null)
        st=$?
        echo "$out" | sed 's/^/  | /'
        check refused-bgilab-exit 0 $st
        echo "$out" | grep -qF "BGI_MODE=1234x567: the display has no such mode" &&
            echo "$out" | grep -qF "; drawing with fbdev instead (" &&
            pass refused-bgilab || fail refused-bgilab "no notice" ;;
    fallback-nodrm)
        # fbdev opens: the failed drm probe is said only with BGI_DEBUG
        out=$(bgiprobe which 2>&1)
        echo "$out" | sed 's/^/  | /'
        check nodrm-backend "@@BACKEND fbdev" "$(echo "$out" | grep '^@@BACKEND')"
        check nodrm-quiet "" "$(echo "$out" | grep -v '^@@BACKEND')"
        which_test nodrm-debug fbdev "drm: /dev/dri/card*: no DRM device" env BGI_DEBUG=1 bgiprobe which ;;
    fallback-unreadable)
        chmod 600 /dev/dri/card0 /dev/fb0
        which_test unreadable memory "drm: /dev/dri/card0: Permission denied (add the user to the video group)" \
            bgiprobe --uid 1000 --gid 1000 which
        which_test unreadable-fb memory "fbdev: /dev/fb0: Permission denied (add the user to the video group)" \
            bgiprobe --uid 1000 --gid 1000 which
        # standard output a Linux console that neither drm nor fbdev may open:
        # the terminal backend leaves it to them (saying so), memory takes over;
        # the @@BACKEND line is then on tty1's screen (/dev/vcs1)
        printf '\033[2J\033[H' >/dev/tty1
        err=$(bgiprobe --uid 1000 --gid 1000 which 2>&1 >/dev/tty1)
        echo "$err" | sed 's/^/  | /'
        echo "$err" | grep -qF "term: standard output is a Linux console, left to drm and fbdev" &&
            pass unreadable-vt-reason || fail unreadable-vt-reason "no term reason"
        grep -qF "@@BACKEND memory" /dev/vcs1 && pass unreadable-vt-backend ||
            fail unreadable-vt-backend "$(tr -s ' ' </dev/vcs1 | head -c 300)"
        printf '\033[2J\033[H' >/dev/tty1 ;;
    fallback-novt)
        # a user in the video group but not on a console: auto refuses to draw
        chgrp 44 /dev/dri/card0 /dev/fb0
        chmod 660 /dev/dri/card0 /dev/fb0
        which_test novt memory "(set BGI_BACKEND=drm to draw anyway)" bgiprobe --uid 1000 --gid 44 which ;;
    video-user)
        # the lab user: in the video group, logged in on tty1 (its controlling tty)
        chgrp 44 /dev/dri/card0 /dev/fb0
        chmod 660 /dev/dri/card0 /dev/fb0
        chown 1000 /dev/tty1
        rm -f /tmp/user.out
        setsid -c sh -c 'exec bgiprobe --uid 1000 --gid 44 hold close >/tmp/user.out 2>&1' </dev/tty1 &
        upid=$!
        wait_file /tmp/user.out '^@@HELD'
        check video-user-graphics "kd=1 kb=4 vt=1 fg=1" "$(bgiprobe state)"
        kill -CONT "$(sed -n 's/^@@HELD \([0-9]*\).*/\1/p' /tmp/user.out)"
        wait $upid
        check video-user-status 0 $?
        grep -q '^@@HELD .* drm$' /tmp/user.out && pass video-user-drm || fail video-user-drm "$(cat /tmp/user.out)"
        check video-user-text "$TEXT_STATE" "$(bgiprobe state)"
        chown 0 /dev/tty1 ;;
    lab-*) lab ${t#lab-} ;;
    noquit-*)
        BGI_QUIT_CHORD=none BGI_BACKEND=${t#noquit-} labdemo show
        check "$t-exit" 0 $? ;;
    labrestore-*) restore ${t#labrestore-} labdemo lab${t#labrestore-} "close term segv" ;;
    ask-*) ask ${t#ask-} ;;
    crtmode-*) crtmode ${t#crtmode-} ;;
    conio-*) conio ${t#conio-} ;;
    quit-*) quit ${t#quit-} ;;
    ttyquit-*) ttyquit ${t#ttyquit-} ;;
    second-*) second ${t#second-} ;;
    exact-*) exact ${t#exact-} ;;
    modes) for f in /sys/class/drm/card0-*/modes; do echo "  $f: $(tr '\n' ' ' <"$f")"; done ;;
    mode-choice) showmode choice "1280x960 2" ;;
    mode-asked) showmode asked "1280x800 1" BGI_MODE=1280x800 ;;
    mode-big-*) showmode big${t#mode-big-} "${t#mode-big-} ${BIGSCALE:-2}" BGI_MODE=${t#mode-big-} ;;
    kiosk) kiosk ;;
    mouse-*) mouse ${t#mouse-} ;;
    hotplug-*) hotplug ${t#hotplug-} ;;
    syndrop-*) syndrop ${t#syndrop-} ;;
    sound)
        # dos.h's sound/nosound through the VT's KIOCSOUND to the PC speaker
        # (pcspkr, a module); QEMU writes what it plays to a wav file that
        # run.py checks after power-off
        grep -q '^pcspkr ' /proc/modules || insmod /lib/modules/pcspkr.ko || fail sound-insmod pcspkr
        wait_file /proc/bus/input/devices 'PC Speaker' || fail sound-device "no PC Speaker in /proc/bus/input/devices"
        BGI_BACKEND=drm labdemo sound
        check sound-exit 0 $? ;;
    maxsize-*)
        # WinBGIm's getmaxwidth/getmaxheight: the display's real size (run.py
        # gives this VGA 1280x960), read from sysfs before initgraph and from
        # the open display after
        out=$(BGI_BACKEND=${t#maxsize-} labdemo maxsize 2>&1)
        echo "$out" | sed 's/^/  | /'
        check "$t-before" "@@MAXSIZE before 1280 960" "$(echo "$out" | grep '^@@MAXSIZE before')"
        check "$t-open" "@@MAXSIZE open 1280 960" "$(echo "$out" | grep '^@@MAXSIZE open')" ;;
    labfallback)
        # a graphics.h program as a user without access: the reasons reach
        # stderr through the BGI layer, and it still draws (on memory)
        chmod 600 /dev/dri/card0 /dev/fb0
        out=$(labdemo --uid 1000 --gid 1000 hash 2>&1)
        echo "$out" | sed 's/^/  | /'
        echo "$out" | grep '^@@HASH'
        echo "$out" | grep -q '^@@BACKEND memory$' && pass labfallback-backend || fail labfallback-backend "not memory"
        for why in "drm: /dev/dri/card0: Permission denied (add the user to the video group)" \
                   "fbdev: /dev/fb0: Permission denied (add the user to the video group)"; do
            echo "$out" | grep -qF "$why" && pass labfallback-reason || fail labfallback-reason "no '$why'"
        done ;;
    cards)
        # card0 is vgem (no mode setting, as a Raspberry Pi's V3D): auto takes
        # the card with a connected display, and says why it skipped card0
        for c in /sys/class/drm/card?; do echo "  $c: $(cat $c/device/uevent 2>/dev/null | grep DRIVER)"; done
        which_test cards drm "drm: /dev/dri/card1" env BGI_DEBUG=1 bgiprobe which
        which_test cards-skip drm "drm: /dev/dri/card0: no " env BGI_DEBUG=1 bgiprobe which
        which_test cards-named memory "drm: /dev/dri/card0: no " \
            env BGI_DRM_DEVICE=/dev/dri/card0 BGI_FBDEV=/dev/null bgiprobe which ;;
    planes)
        # what each card's primary planes take (the backend's choice is
        # checked on the host against the config's formats)
        check planes-card1 "@@PLANES XR24" "$(bgiprobe planes /dev/dri/card1)"
        check planes-card2 "@@PLANES RG16 RG24 XR24" "$(bgiprobe planes /dev/dri/card2)" ;;
    cards-unconnected)
        # two GPUs, the first without a connected output (its connector
        # forced off, as an unplugged monitor: QEMU's display devices always
        # report one connected): auto skips card0 (no KMS) and card1, and
        # draws on card2 (cirrus), screens compared on its display
        for s in /sys/class/drm/card1-*/status; do echo off >"$s"; done
        sleep 0.5
        echo "  card1: $(cat /sys/class/drm/card1-*/status | tr '\n' ' ')"
        which_test unconnected drm "drm: /dev/dri/card1: no connected display" env BGI_DEBUG=1 bgiprobe which
        which_test unconnected-card2 drm "drm: /dev/dri/card2" env BGI_DEBUG=1 bgiprobe which
        show auto cirrus
        for s in /sys/class/drm/card1-*/status; do echo detect >"$s"; done ;;
    *) fail "$t" "unknown test" ;;
    esac
done
echo "@@DONE"
sync
poweroff -f
