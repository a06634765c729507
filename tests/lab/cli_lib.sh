# cli_lib.sh - what the bgilab command-line tests share (sourced; $T is their
# temporary directory, $fail their result).
check() { # check DESCRIPTION WANTED_STATUS COMMAND...
    desc=$1; want=$2; shift 2
    "$@" >"$T/out" 2>"$T/err"; got=$?
    if [ "$got" != "$want" ]; then
        echo "FAIL: $desc: exit $got, want $want"; cat "$T/out" "$T/err"; fail=1
    fi
}
has() { # has DESCRIPTION FILE PATTERN
    if ! grep -qF -- "$3" "$2"; then echo "FAIL: $1: no '$3' in:"; cat "$2"; fail=1; fi
}
hasnt() { # hasnt DESCRIPTION FILE PATTERN
    if grep -qF -- "$3" "$2"; then echo "FAIL: $1: unexpected '$3' in:"; cat "$2"; fail=1; fi
}
lines() { # lines DESCRIPTION FILE PATTERN COUNT
    n=$(grep -cF -- "$3" "$2")
    if [ "$n" != "$4" ]; then echo "FAIL: $1: $n lines with '$3', want $4:"; cat "$2"; fail=1; fi
}
# the bgilab under test, through meson's exe_wrapper in a cross build
. "$(dirname "$0")/../exewrap.sh"
B=$(exe_wrapped "$B" "$T")
