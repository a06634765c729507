/*
 * filekind.h - what a path the user named is, for messages.
 *
 * Every room that opens a file a user names (fonts, the lab's --file, image
 * files) refuses anything but a regular file, and says what it got instead:
 * "Is a directory" for a FIFO sends a student looking in the wrong place.
 * Such files are opened with O_NONBLOCK and checked with fstat before any
 * read, so a FIFO nobody writes to never blocks the program.
 */
#ifndef BAREBGI_FILEKIND_H
#define BAREBGI_FILEKIND_H

#include <sys/stat.h>

static inline const char *bgi_file_kind(mode_t mode)
{
    return S_ISREG(mode)    ? "a regular file"
           : S_ISDIR(mode)  ? "a directory"
           : S_ISFIFO(mode) ? "a FIFO (named pipe)"
           : S_ISCHR(mode)  ? "a character device"
           : S_ISBLK(mode)  ? "a block device"
           : S_ISSOCK(mode) ? "a socket"
                            : "not a regular file";
}

#endif
