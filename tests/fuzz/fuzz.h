/*
 * fuzz.h - what every target of tests/fuzz/ defines: libFuzzer's entry
 * point, called once per input. replay.c calls the same function for each
 * file of a corpus, so the seeds and every finding kept in the repo run in
 * the ordinary suite (and under ASan+UBSan) without clang.
 */
#ifndef BAREBGI_FUZZ_H
#define BAREBGI_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* Optional, as libFuzzer's: once before the first input (replay.c calls it
 * if the target defines it; a weak symbol otherwise). */
int LLVMFuzzerInitialize(int *argc, char ***argv);

#endif
