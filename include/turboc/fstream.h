/*
 * fstream.h - Turbo C++'s pre-standard <fstream.h> (barebgi): <fstream>
 * with ifstream, ofstream, fstream and filebuf unqualified, and all of
 * iostream.h.
 */
#ifndef BAREBGI_FSTREAM_H
#define BAREBGI_FSTREAM_H

#include <fstream>
#include <iostream.h>

using std::filebuf;
using std::fstream;
using std::ifstream;
using std::ofstream;

#endif
