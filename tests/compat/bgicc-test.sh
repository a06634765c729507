#!/bin/sh
# bgicc-test.sh - bgicc as a student meets it: messages for what barebgi
# lacks (one line each, the compiler's own file:line kept), -r with
# stdin and the exit status, -o and -W passed through, void main, the
# installed copy (meson install into a staging directory) finding its
# headers and library, and the plain g++ route of the README.
#
#   bgicc-test.sh BGICC MESON BUILDDIR WORKDIR
set -u
bgicc=$1 meson=$2 build=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
export BGI_BACKEND=memory
unset BGI_INPUT
# A sanitizer build's library needs its programs built with the same runtime.
san=${BAREBGI_SANITIZE_CFLAGS:-}
if [ -n "$san" ]; then
    CC="cc $san"
    CXX="c++ $san"
    export CC CXX
fi

# -- a header barebgi does not have: the compiler's line, then one of ours
cat >dirprog.c <<'P'
#include <graphics.h>
#include <dir.h>
int main(void) { return 0; }
P
if "$bgicc" dirprog.c 2>err.txt; then fail "a program with <dir.h> built"; fi
grep -q '^dirprog.c:2:10: fatal error: dir.h' err.txt || { cat err.txt; fail "the compiler's dirprog.c:2 line is not there"; }
[ "$(grep -c '^bgicc:' err.txt)" = 1 ] || { cat err.txt; fail "not exactly one bgicc line for <dir.h>"; }
grep -q '^bgicc: <dir.h> is a DOS or Windows header' err.txt || { cat err.txt; fail "no <dir.h> message"; }

# -- calls barebgi cannot have, each named once, however often called
cat >ports.c <<'P'
#include <dos.h>
int main(void)
{
    outportb(0x61, 3);
    outportb(0x61, 0);
    my_typo(1);
    return 0;
}
P
if "$bgicc" ports.c 2>err.txt; then fail "a program calling outportb linked"; fi
grep -q "^ports.c:4:5: warning: implicit declaration of function .outportb" err.txt ||
    { cat err.txt; fail "the compiler's warning at ports.c:4 is not there"; }
[ "$(grep -c '^bgicc: outportb() is a Turbo C call for the hardware' err.txt)" = 1 ] ||
    { cat err.txt; fail "not one line for outportb"; }
[ "$(grep -c '^bgicc: my_typo() is defined nowhere' err.txt)" = 1 ] ||
    { cat err.txt; fail "not one line for my_typo"; }

# -- a syntax error: the compiler's message, at the student's line, exit status 1
printf '#include <graphics.h>\nint main()\n{\n    int x = 1\n    return x;\n}\n' >syntax.c
"$bgicc" syntax.c 2>err.txt && fail "a syntax error built"
grep -q '^syntax.c:5:5: error: expected' err.txt || { cat err.txt; fail "no error at syntax.c:5:5"; }
grep -q '^bgicc:' err.txt && { cat err.txt; fail "bgicc added a line to a plain syntax error"; }

# -- -r: built and run, stdin and arguments are the program's, its status is bgicc's
cat >sum.c <<'P'
#include <stdio.h>
#include <graphics.h>
main(int argc, char **argv)
{
    int a, b;
    scanf("%d %d", &a, &b);
    printf("%d %s\n", a + b, argc > 1 ? argv[1] : "-");
    return a;
}
P
out=$(printf '4 5\n' | "$bgicc" -r sum.c -- hello 2>err.txt)
st=$?
[ "$out" = "9 hello" ] || { cat err.txt; fail "-r printed '$out'"; }
[ "$st" = 4 ] || fail "-r gave status $st, not the program's 4"
[ -x sum ] || fail "-r did not leave ./sum"

# -- -o and -W go to the compiler; the user's -Werror wins over bgicc's dialect
"$bgicc" -o other -Wall sum.c 2>/dev/null && [ -x other ] || fail "-o other did not build ./other"
"$bgicc" -o strict -Werror=implicit-int sum.c 2>err.txt && fail "-Werror=implicit-int did not make main() an error"
grep -q 'implicit-int' err.txt || { cat err.txt; fail "no implicit-int error"; }

# -- void main: status 0 in C (garbage without bgicc) and in C++, also with arguments
printf '#include <stdio.h>\nvoid main()\n{\n    printf("hi");\n}\n' >vm.c
"$bgicc" -r vm.c >/dev/null 2>err.txt || { cat err.txt; fail "void main in C: status $?"; }
printf '#include <iostream.h>\nvoid main(int argc, char *argv[])\n{\n    cout << argc << argv[1];\n}\n' >vm.cpp
out=$("$bgicc" -r vm.cpp -- x 2>err.txt) || { cat err.txt; fail "void main(int, char**) in C++: status $?"; }
[ "$out" = 2x ] || fail "void main(int, char**) printed '$out'"
# "void main" in a comment is not a void main
printf '/* void main() was here */\n#include <graphics.h>\nint main() { return 5; }\n' >notvoid.cpp
"$bgicc" -r notvoid.cpp 2>err.txt
st=$?
[ "$st" = 5 ] || { cat err.txt; fail "int main after a comment: status $st, not 5"; }

# (not in a sanitizer build: clang's ASan runtime cannot join the library's,
# which gcc built with its own)
if command -v clang++ >/dev/null && [ -z "$san" ]; then # clang has no -fpreprocessed: bgicc strips comments itself
    CXX="clang++" "$bgicc" -r notvoid.cpp 2>err.txt
    st=$?
    [ "$st" = 5 ] || { cat err.txt; fail "clang++: int main after a comment: status $st, not 5"; }
fi

# -- a program without a main at all
printf 'int f(void) { return 1; }\n' >nomain.c
"$bgicc" nomain.c 2>err.txt && ./nomain 2>>err.txt && fail "a program without main ran"
grep -q 'no main' err.txt || { cat err.txt; fail "no word about the missing main"; }

# -- the installed copy: headers and library found relative to itself
dest=$work/destdir
"$meson" install -C "$build" --destdir "$dest" --no-rebuild --quiet >install.log 2>&1 ||
    { cat install.log; fail "meson install"; }
ibgicc=$(find "$dest" -path '*/bin/bgicc' | head -n 1)
[ -n "$ibgicc" ] || fail "no bin/bgicc installed"
[ -n "$(find "$dest" -name bgicc.1)" ] || fail "no bgicc.1 installed"
[ -n "$(find "$dest" -path '*barebgi/turboc/iostream.h')" ] || fail "iostream.h not installed"
if [ -n "$ibgicc" ]; then
    cat >inst.cpp <<'P'
#include <iostream.h>
#include <graphics.h>
#include <stdlib.h>
void main()
{
    int gd = DETECT, gm;
    char b[8];
    initgraph(&gd, &gm, "");
    cout << itoa(max(7, 3), b, 10) << endl;
    closegraph();
}
P
    out=$(BGI_SNAPSHOT= "$ibgicc" -v -r inst.cpp 2>err.txt) || { cat err.txt; fail "the installed bgicc: status $?"; }
    [ "$out" = 7 ] || { cat err.txt; fail "the installed bgicc's program printed '$out'"; }
    grep -q "$dest" err.txt || { cat err.txt; fail "the installed bgicc does not use the installed tree"; }
    grep -q "$(dirname "$build")/include" err.txt && { cat err.txt; fail "the installed bgicc uses the source tree"; }
fi

# -- plain g++ with pkg-config's flags: int main as is; void main with one define
pc=$(find "$dest" -name barebgi.pc | head -n 1)
if [ -n "$pc" ] && command -v pkg-config >/dev/null && command -v c++ >/dev/null; then
    flags=$(PKG_CONFIG_PATH=$(dirname "$pc") PKG_CONFIG_SYSROOT_DIR=$dest pkg-config --cflags --libs barebgi)
    libdir=$(dirname "$(dirname "$pc")")
    printf '#include <iostream.h>\n#include <graphics.h>\nint main() { cout << "plain" << endl; }\n' >plain.cpp
    # shellcheck disable=SC2086
    c++ $san plain.cpp $flags -o plain 2>err.txt || { cat err.txt; fail "g++ with pkg-config: iostream.h"; }
    [ "$(LD_LIBRARY_PATH=$libdir ./plain)" = plain ] || fail "g++ with pkg-config: wrong output"
    # shellcheck disable=SC2086
    c++ $san -DBAREBGI_VOID_MAIN vm.cpp $flags -o vmplain 2>err.txt || { cat err.txt; fail "g++ -DBAREBGI_VOID_MAIN"; }
    out=$(LD_LIBRARY_PATH=$libdir ./vmplain y) || fail "g++ -DBAREBGI_VOID_MAIN: status $?"
    [ "$out" = 2y ] || fail "g++ -DBAREBGI_VOID_MAIN printed '$out'"
    # shellcheck disable=SC2086
    c++ $san vm.cpp $flags -o vmplain2 2>/dev/null && fail "g++ accepted void main without the define (README says it does not)"
fi

[ "$failures" = 0 ] && echo "ok: bgicc"
exit "$failures"
