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

# LR_OPTION_MPI: --with-mpi builds rheo-sweep over MPI (pkg-config ompi-c or mpi, else mpicc's
# own flags); without it nothing of MPI is needed.
AC_DEFUN([LR_OPTION_MPI], [
  AC_ARG_WITH([mpi],
    [AS_HELP_STRING([--with-mpi], [build rheo-sweep so that mpirun spreads its runs over the ranks])],
    [], [with_mpi=no])
  AS_IF([test "x$with_mpi" != xno], [
    PKG_CHECK_MODULES([MPI], [ompi-c], [], [
      PKG_CHECK_MODULES([MPI], [mpi], [], [
        AC_PATH_PROG([MPICC], [mpicc], [])
        AS_IF([test "x$MPICC" = x],
              [AC_MSG_ERROR([MPI not found: install it with 'apt-get install openmpi-bin libopenmpi-dev'])])
        MPI_CFLAGS=`$MPICC --showme:compile`
        MPI_LIBS=`$MPICC --showme:link`
      ])])
    AC_PATH_PROG([MPIRUN], [mpirun], [])
    AC_DEFINE([LR_WITH_MPI], [1], [rheo-sweep runs over MPI])
  ])
  AC_SUBST([MPI_CFLAGS])
  AC_SUBST([MPI_LIBS])
  AC_SUBST([MPIRUN])
  AM_CONDITIONAL([WITH_MPI], [test "x$with_mpi" != xno])
])
