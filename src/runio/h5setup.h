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

/* Reads attribute name of object obj (a path, "/" the root) as type into out; -1 when it is
   missing or of another kind. */
static inline int lr_h5_attr(hid_t loc, const char *obj, const char *name, hid_t type, void *out)
{
  hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  int st = a < 0 || H5Aread(a, type, out) < 0 ? -1 : 0;
  if (a >= 0)
    H5Aclose(a);
  return st;
}

/* Reads a string attribute into out (len bytes, NUL-terminated); -1 when it is missing, not a
   string or too long. */
static inline int lr_h5_attr_string(hid_t loc, const char *obj, const char *name, char *out, size_t len)
{
  hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT), t = a < 0 ? -1 : H5Aget_type(a);
  hid_t mem = t < 0 || H5Tget_class(t) != H5T_STRING ? -1 : H5Tcopy(H5T_C_S1);
  int st = mem < 0 || H5Tget_size(t) >= len || H5Tset_size(mem, len) < 0 || H5Aread(a, mem, out) < 0 ? -1 : 0;
  if (mem >= 0)
    H5Tclose(mem);
  if (t >= 0)
    H5Tclose(t);
  if (a >= 0)
    H5Aclose(a);
  out[len - 1] = '\0';
  return st;
}

#endif
