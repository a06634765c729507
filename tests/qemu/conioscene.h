/* conioscene.h - bgiprobe's conio commands (see conioscene.c). */
#ifndef BAREBGI_CONIOSCENE_H
#define BAREBGI_CONIOSCENE_H

int conio_run(void);
int conio_memory(void);
int conio_vcsa(const char *tag, const char *n);

#endif
