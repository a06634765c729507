/*
 * iomanip.h - Turbo C++'s pre-standard <iomanip.h> (barebgi): <iomanip>
 * with setw, setprecision, setfill, setiosflags, resetiosflags and setbase
 * unqualified, and all of iostream.h.
 */
#ifndef BAREBGI_IOMANIP_H
#define BAREBGI_IOMANIP_H

#include <iomanip>
#include <iostream.h>

using std::resetiosflags;
using std::setbase;
using std::setfill;
using std::setiosflags;
using std::setprecision;
using std::setw;

#endif
