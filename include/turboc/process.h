/*
 * process.h - Turbo C's <process.h> (barebgi): exit, abort, system and the
 * exec/spawn family were declared here. exit(), abort() and system() are
 * the C library's; the exec* calls are POSIX's (<unistd.h>). Borland's
 * spawn* (run a program and wait for it) have no equivalent here.
 */
#ifndef BAREBGI_PROCESS_H
#define BAREBGI_PROCESS_H

#include <stdlib.h>
#include <unistd.h>
#include <turboc.h>

#endif
