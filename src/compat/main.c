/*
 * main.c - the library's own main(), for programs whose main is void.
 *
 * g++ rejects "void main()" and in C its exit status is garbage. When
 * BAREBGI_VOID_MAIN is defined (bgicc does it for such programs, see
 * turboc.h) the program's main is called bgi_void_main; this main calls it
 * and returns 0. It is weak: a program with a main of its own (every other
 * program) uses that one, also when the library is linked statically.
 *
 * A C++ bgi_void_main has a mangled name; C++ does not mangle the return
 * type, only the parameters, so the two forms Turbo C++ programs write,
 * () and (int, char **), are found by name below, like C's.
 */

#include "../bgi/internal.h"

/* In C the parameters are not part of the name: called with all three,
 * which a (void) or (int, char **) definition ignores in the C calling
 * conventions of every target barebgi builds for. */
extern void bgi_void_main(int argc, char **argv, char **envp) __attribute__((weak));
extern void bgi_cxx_void_main0(void) __asm__("_Z13bgi_void_mainv") __attribute__((weak));
extern void bgi_cxx_void_main2(int argc, char **argv) __asm__("_Z13bgi_void_mainiPPc")
    __attribute__((weak));

__attribute__((weak)) BGI_EXPORT int main(int argc, char **argv, char **envp)
{
    if (bgi_cxx_void_main2)
        bgi_cxx_void_main2(argc, argv);
    else if (bgi_cxx_void_main0)
        bgi_cxx_void_main0();
    else if (bgi_void_main)
        bgi_void_main(argc, argv, envp);
    else {
        /* The only way here: a program with no main at all. */
        bgi_log_error("this program has no main()");
        return 1;
    }
    return 0;
}
