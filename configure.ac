# liverheo: build configuration (autoconf). Run ./autogen.sh to make ./configure.
AC_PREREQ([2.69])
AC_INIT([liverheo], [0.1.0], [], [liverheo])
AC_CONFIG_SRCDIR([src/stats/describe.c])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror color-tests])
AM_SILENT_RULES([yes])

AC_PROG_CC
AS_IF([test "x$ac_cv_prog_cc_c11" = xno],
      [AC_MSG_ERROR([a C11 compiler is needed: apt-get install gcc])])
AM_PROG_AR
AC_PROG_RANLIB
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AC_PROG_AWK
AC_CHECK_LIB([m], [sqrt])
AC_SEARCH_LIBS([pthread_create], [pthread], [],
               [AC_MSG_ERROR([POSIX threads are needed (the run file's writer thread)])])

PKG_PROG_PKG_CONFIG
LR_REQUIRE_PKG([GSL], [gsl], [libgsl-dev])
LR_REQUIRE_PKG([NLOPT], [nlopt], [libnlopt-dev])
LR_REQUIRE_HDF5
LR_REQUIRE_PKG([QHULL], [qhull_r], [libqhull-dev])
LR_REQUIRE_PKG([INIH], [inih], [libinih-dev])

LR_OPTION_MPI
LR_ENABLE_SANITIZERS
LR_ENABLE_VALGRIND

AC_PATH_PROG([GNUPLOT], [gnuplot], [])
AC_PATH_PROG([H5DUMP], [h5dump], [])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
