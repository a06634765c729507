/*
 * alloc.c - alloc.h's coreleft(): on DOS the bytes left in the heap; the
 * nearest meaning here is the memory the system reports available.
 */
#include <unistd.h>

#include "alloc.h"
#include "../bgi/internal.h"

BGI_EXPORT unsigned long coreleft(void)
{
    long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || size <= 0)
        return 0;
    unsigned long long n = (unsigned long long)pages * (unsigned long long)size;
    return n > (unsigned long)-1 ? (unsigned long)-1 : (unsigned long)n;
}
