/*
 * iostream.h - Turbo C++'s pre-standard <iostream.h> (barebgi): the
 * standard <iostream> with the names old programs use unqualified made
 * visible one by one (cout << x, cin >> x, endl, ios::fixed).
 *
 * One by one and not "using namespace std": lab programs have globals
 * called left, right, count, distance or swap, which would then be
 * ambiguous with std's.
 */
#ifndef BAREBGI_IOSTREAM_H
#define BAREBGI_IOSTREAM_H

#ifndef __cplusplus
#error "iostream.h is a C++ header: compile the program as C++ (a .cpp file, or bgicc)"
#endif

#include <iostream>
#include <turboc.h>

using std::cerr;
using std::cin;
using std::clog;
using std::cout;
using std::dec;
using std::endl;
using std::ends;
using std::flush;
using std::hex;
using std::ios;
using std::iostream;
using std::istream;
using std::oct;
using std::ostream;
using std::streambuf;
using std::ws;

#endif
