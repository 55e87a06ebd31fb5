# Switches for checked builds: sanitizers and running the tests under valgrind.

AC_DEFUN([LR_ENABLE_SANITIZERS], [
  AC_ARG_ENABLE([sanitizers],
    [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
    [], [enable_sanitizers=no])
  SANITIZER_FLAGS=
  AS_IF([test "x$enable_sanitizers" = xyes], [
    SANITIZER_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  ])
  AC_SUBST([SANITIZER_FLAGS])
])

AC_DEFUN([LR_ENABLE_VALGRIND], [
  AC_ARG_ENABLE([valgrind],
    [AS_HELP_STRING([--enable-valgrind], [run the C unit tests under valgrind memcheck])],
    [], [enable_valgrind=no])
  AS_IF([test "x$enable_valgrind" = xyes], [
    AC_PATH_PROG([VALGRIND], [valgrind], [])
    AS_IF([test "x$VALGRIND" = x], [AC_MSG_ERROR([valgrind not found: apt-get install valgrind])])
  ])
  AM_CONDITIONAL([USE_VALGRIND], [test "x$enable_valgrind" = xyes])
])
