/*
 * winbgim.h - WinBGIm's header name (barebgi): everything is in graphics.h
 * (initwindow with its default arguments, COLOR/RGB, the mouse, KEY_*).
 */
#ifndef BAREBGI_WINBGIM_H
#define BAREBGI_WINBGIM_H
#include <graphics.h>
#endif
