/*
 * bios.h - Turbo C's <bios.h> (barebgi): bioskey on barebgi's key queue
 * (the same keys getch() reads). The disk, printer, serial and memory BIOS
 * calls have no equivalent and are not declared.
 */
#ifndef BAREBGI_BIOS_H
#define BAREBGI_BIOS_H

#include <turboc.h>

#ifdef __cplusplus
extern "C" {
#endif

/*
 * bioskey - cmd 0: waits for a key and returns it as the BIOS did, scan
 * code in the high byte and ASCII in the low byte (0x011B Esc, 0x1C0D
 * Enter, 0x4800 Up; scan codes of the US layout); cmd 1: that value if a
 * key is waiting (it stays waiting), else 0; cmd 2: the shift flags
 * (always 0: the modifier state is not followed here). Other cmd: 0, with
 * a BUG: debug message.
 */
int bioskey(int cmd);

#ifdef __cplusplus
}
#endif

#endif
