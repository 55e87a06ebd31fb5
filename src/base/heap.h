/* Keeping freed heap memory for reuse. Writing a frame, HDF5 and zlib allocate and free a few
   hundred KiB; glibc gave that back to the system every time and took it again (650 brk calls
   and their page faults in a 48 h run: 5% of its wall time, in the kernel). */
#ifndef LR_HEAP_H
#define LR_HEAP_H

#include <stdlib.h> /* defines __GLIBC__ on glibc */
#ifdef __GLIBC__
#include <malloc.h>
#endif

static inline void lr_heap_keep(void)
{
#ifdef __GLIBC__
  mallopt(M_TRIM_THRESHOLD, 64 << 20); /* return free memory only above 64 MiB */
  mallopt(M_TOP_PAD, 16 << 20);        /* and grow the heap 16 MiB at a time */
#endif
}

#endif
