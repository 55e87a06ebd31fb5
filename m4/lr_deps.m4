# Dependency checks that name the Debian package to install when one is missing.

# LR_REQUIRE_PKG(VAR, PKGCONFIG-NAME, DEBIAN-PACKAGE)
AC_DEFUN([LR_REQUIRE_PKG], [
  PKG_CHECK_MODULES([$1], [$2], [],
    [AC_MSG_ERROR([$2 not found by pkg-config: install it with 'apt-get install $3'])])
])

# LR_REQUIRE_HDF5: pkg-config first (hdf5 or hdf5-serial), then Debian's serial layout.
AC_DEFUN([LR_REQUIRE_HDF5], [
  PKG_CHECK_MODULES([HDF5], [hdf5], [],
    [PKG_CHECK_MODULES([HDF5], [hdf5-serial], [], [
      HDF5_CFLAGS="-I/usr/include/hdf5/serial"
      HDF5_LIBS="-lhdf5_serial"
      lr_save_CPPFLAGS=$CPPFLAGS; lr_save_LIBS=$LIBS
      CPPFLAGS="$CPPFLAGS $HDF5_CFLAGS"
      AC_CHECK_HEADER([hdf5.h], [],
        [AC_MSG_ERROR([HDF5 headers not found: install them with 'apt-get install libhdf5-dev'])])
      AC_CHECK_LIB([hdf5_serial], [H5Fcreate], [],
        [AC_MSG_ERROR([HDF5 library not found: install it with 'apt-get install libhdf5-dev'])])
      CPPFLAGS=$lr_save_CPPFLAGS; LIBS=$lr_save_LIBS
    ])])
  AC_SUBST([HDF5_CFLAGS])
  AC_SUBST([HDF5_LIBS])
])
