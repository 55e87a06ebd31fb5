/* HDF5 as the project uses it. */
#ifndef LR_H5SETUP_H
#define LR_H5SETUP_H

#include <hdf5.h>

/* Call before a thread's first HDF5 call: errors are reported by the caller, not printed by
   the library (the setting is per thread in a thread-safe HDF5), and the library does no
   cleanup at exit: after a failed close (a full disk) HDF5 1.10's own crashes the process in
   H5F__close_cb, and every file is closed explicitly anyway. */
static inline void lr_h5_setup(void)
{
  H5dont_atexit(); /* fails, harmlessly, once the library is running */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

#endif
