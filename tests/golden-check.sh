# golden-check.sh - sourced by the scripts that check a picture's checksum
# against a golden list (tests/compat/run-compat.sh, tests/examples/run-example.sh).
#
#   golden_check NAME SUM GOLDEN LOCKDIR PICTURE
#
# GOLDEN holds "NAME CHECKSUM" lines, sorted. With BAREBGI_UPDATE_GOLDEN=1
# SUM is recorded for NAME first (under a lock in LOCKDIR: the tests run in
# parallel). Then SUM must be NAME's golden checksum; a new NAME has none
# until someone has looked at PICTURE and recorded it. Calls the caller's
# fail() with the reason.
golden_check() {
    g_name=$1 g_sum=$2 g_golden=$3 g_lockdir=$4 g_picture=$5
    (
        flock 9
        if [ "${BAREBGI_UPDATE_GOLDEN:-0}" = 1 ]; then
            grep -v "^$g_name " "$g_golden" >"$g_golden.tmp" 2>/dev/null || true
            echo "$g_name $g_sum" >>"$g_golden.tmp"
            sort "$g_golden.tmp" >"$g_golden"
            rm -f "$g_golden.tmp"
            echo "golden checksum of $g_name recorded: $g_sum"
        fi
    ) 9>"$g_lockdir/golden.lock"
    g_expect=$(awk -v n="$g_name" '$1 == n { print $2 }' "$g_golden")
    [ -n "$g_expect" ] ||
        fail "no golden checksum for $g_name in $g_golden (got $g_sum; look at $g_picture, then BAREBGI_UPDATE_GOLDEN=1 records it)"
    [ "$g_sum" = "$g_expect" ] || fail "checksum $g_sum, golden $g_expect (see $g_picture)"
}
