# configure.ac: softdrop, drops on soft solids (boundary-integral solver)
AC_PREREQ([2.69])
AC_INIT([softdrop], [0.1.0], [], [softdrop])
AC_CONFIG_SRCDIR([src/softdrop.h])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_AUX_DIR([build-aux])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])
AC_PROG_CC
AM_PROG_AR
LT_PREREQ([2.4])
LT_INIT
dnl the shared library's interface version (libtool's current:revision:age;
dnl change it by libtool's rules on every release that changes the API)
dnl (2:0:0: sd_scene grew by thickness, a struct the caller allocates, so
dnl old binaries are not compatible: current + 1, age 0; 3:0:1: the
dnl workspace a series of solves shares, sd_workspace_alloc, _free and
dnl sd_solve_scene_ws, added: current + 1, age + 1, the soname stays .so.2;
dnl 4:0:2: the status SD_ENOLIB added, current + 1, age + 1)
AC_SUBST([SD_LT_VERSION], [4:0:2])
PKG_PROG_PKG_CONFIG

PKG_CHECK_MODULES([GSL], [gsl >= 2.5], [],
  [AC_MSG_ERROR([GSL not found: install the Debian package libgsl-dev])])
dnl LAPACK and BLAS: OpenBLAS itself where it is installed (Debian's
dnl libopenblas-dev: libopenblas.so, openblas.pc), one shared object
dnl instead of the liblapack.so.3 and libblas.so.3 that Debian's
dnl alternatives point at the same OpenBLAS (fewer objects for the
dnl dynamic loader at every start); otherwise the generic lapack and blas
AS_IF([test -n "$LAPACK_LIBS"], [SD_BLAS_REQUIRES=; SD_BLAS_PRIVATE=$LAPACK_LIBS],
  [PKG_CHECK_MODULES([OPENBLAS], [openblas],
    [sd_save_LIBS=$LIBS; LIBS="$OPENBLAS_LIBS $LIBS"
     AC_MSG_CHECKING([whether OpenBLAS provides LAPACK (dgetrf_)])
     AC_LINK_IFELSE([AC_LANG_CALL([], [dgetrf_])],
       [AC_MSG_RESULT([yes]); LAPACK_LIBS=$OPENBLAS_LIBS; SD_BLAS_REQUIRES=openblas; SD_BLAS_PRIVATE=],
       [AC_MSG_RESULT([no])])
     LIBS=$sd_save_LIBS], [:])
   AS_IF([test -z "$LAPACK_LIBS"],
     [PKG_CHECK_MODULES([LAPACK], [lapack], [],
        [AC_MSG_ERROR([LAPACK not found: install the Debian packages liblapack-dev libblas-dev (or libopenblas-dev)])])
      PKG_CHECK_MODULES([BLAS], [blas], [],
        [AC_MSG_ERROR([BLAS not found: install the Debian package libblas-dev (or libopenblas-dev)])])
      SD_BLAS_REQUIRES="lapack blas"; SD_BLAS_PRIVATE=])])
AC_SUBST([SD_BLAS_REQUIRES])
AC_SUBST([SD_BLAS_PRIVATE])
PKG_CHECK_MODULES([FFTW], [fftw3 >= 3.3], [],
  [AC_MSG_ERROR([FFTW3 not found: install the Debian package libfftw3-dev])])

dnl Debian 12 ships SuiteSparse 5.12 without .pc files; headers under suitesparse/.
AC_ARG_VAR([SUITESPARSE_CFLAGS], [C compiler flags for SuiteSparse])
AC_ARG_VAR([SUITESPARSE_LIBS], [linker flags for SuiteSparse (UMFPACK)])
AS_IF([test -z "$SUITESPARSE_CFLAGS"], [SUITESPARSE_CFLAGS="-I/usr/include/suitesparse"])
save_CPPFLAGS=$CPPFLAGS; CPPFLAGS="$CPPFLAGS $SUITESPARSE_CFLAGS"
AC_CHECK_HEADER([umfpack.h], [],
  [AC_MSG_ERROR([SuiteSparse (umfpack.h) not found: install the Debian package libsuitesparse-dev])])
CPPFLAGS=$save_CPPFLAGS
AS_IF([test -z "$SUITESPARSE_LIBS"], [SUITESPARSE_LIBS="-lumfpack -lamd -lsuitesparseconfig"])
save_LIBS=$LIBS; LIBS="$SUITESPARSE_LIBS $LAPACK_LIBS $BLAS_LIBS $LIBS"
AC_LINK_IFELSE([AC_LANG_CALL([], [umfpack_di_symbolic])], [],
  [AC_MSG_ERROR([SuiteSparse UMFPACK cannot be linked: install the Debian package libsuitesparse-dev])])
LIBS=$save_LIBS

AC_SEARCH_LIBS([cos], [m])
AC_OPENMP

dnl no fused multiply-adds where the source has a multiply and an add: the
dnl numbers do not depend on the target's FMA (GCC fuses by default in GNU
dnl C mode on targets that have it, e.g. -march=haswell, aarch64), and a
dnl sweep's shared rows give the same bits as the rows of a scene alone
AC_MSG_CHECKING([whether $CC accepts -ffp-contract=off])
sd_save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -ffp-contract=off"
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
  [SD_FP_CFLAGS=-ffp-contract=off; AC_MSG_RESULT([yes])],
  [SD_FP_CFLAGS=; AC_MSG_RESULT([no])])
CFLAGS=$sd_save_CFLAGS
AC_SUBST([SD_FP_CFLAGS])
dnl FFTW's OpenMP threads for the Fourier reference (libfftw3_omp, in
dnl Debian's libfftw3-dev); without it the transforms run on one thread
AC_CHECK_LIB([fftw3_omp], [fftw_init_threads],
  [FFTW_LIBS="-lfftw3_omp $FFTW_LIBS"; FFTW_OMP_LIBS=-lfftw3_omp
   AC_DEFINE([HAVE_FFTW3_OMP], [1], [FFTW's OpenMP threads])],
  [], [$FFTW_LIBS $OPENMP_CFLAGS])
AC_SUBST([FFTW_OMP_LIBS])

dnl FFTW and UMFPACK are loaded on first use (src/dynload.c), not linked:
dnl only the Fourier method and the sparse path call them (and LAPACK and
dnl BLAS, below).  Their sonames
dnl are those of the files the linker resolves: read from the NEEDED
dnl entries of a program linked against them, then checked to load.
AC_SEARCH_LIBS([dlopen], [dl], [],
  [AC_MSG_ERROR([dlopen not found (the C library or libdl provides it)])])
AC_SEARCH_LIBS([pthread_once], [pthread], [],
  [AC_MSG_ERROR([pthread_once not found (the C library or libpthread provides it)])])
dnl what a static link of libsoftdrop.a needs for the two (softdrop.pc)
SD_DL_LIBS=
AS_CASE([$ac_cv_search_dlopen], [-l*], [SD_DL_LIBS=$ac_cv_search_dlopen])
AS_CASE([$ac_cv_search_pthread_once], [-l*], [SD_DL_LIBS="$SD_DL_LIBS $ac_cv_search_pthread_once"])
AC_SUBST([SD_DL_LIBS])
AC_CHECK_TOOL([OBJDUMP], [objdump], [false])
dnl SD_SONAME(VAR, NAME, LIBS, FUNCTION, REQUIRED): VAR to the soname of
dnl libNAME that a program calling FUNCTION, linked with LIBS, needs
AC_DEFUN([SD_SONAME], [
  AC_MSG_CHECKING([the soname of lib$2])
  sd_save_LIBS=$LIBS; LIBS="-Wl,--no-as-needed $3 $LIBS"
  sd_soname=
  AC_LINK_IFELSE([AC_LANG_CALL([], [$4])],
    [sd_soname=`$OBJDUMP -p conftest$EXEEXT 2>/dev/null | sed -n 's/^ *NEEDED *\(lib$2\.so[[.0-9]]*\) *$/\1/p' | sed 1q`])
  LIBS=$sd_save_LIBS
  AS_IF([test -z "$sd_soname"],
    [AC_MSG_RESULT([not found])
     AS_IF([test "$5" = yes],
       [AC_MSG_ERROR([no soname of lib$2 found in the NEEDED entries of a program linked with $3 ($OBJDUMP -p)])])],
    [AC_MSG_RESULT([$sd_soname])
     AC_MSG_CHECKING([whether dlopen loads $sd_soname])
     AC_RUN_IFELSE([AC_LANG_PROGRAM([[#include <dlfcn.h>
#include <stddef.h>]], [[return dlopen("$sd_soname", RTLD_NOW | RTLD_LOCAL) == NULL;]])],
       [AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no])
        AC_MSG_ERROR([dlopen cannot load $sd_soname, the library -l$2 links])],
       [AC_MSG_RESULT([cross-compiling: assumed])])
     AC_DEFINE_UNQUOTED([$1], ["$sd_soname"], [the soname of lib$2, loaded on first use])])
])
SD_SONAME([SD_FFTW_SONAME], [fftw3], [$FFTW_LIBS], [fftw_execute], [yes])
AS_IF([test -n "$FFTW_OMP_LIBS"],
  [SD_SONAME([SD_FFTW_OMP_SONAME], [fftw3_omp], [$FFTW_LIBS $OPENMP_CFLAGS], [fftw_init_threads], [no])])
SD_SONAME([SD_UMFPACK_SONAME], [umfpack], [$SUITESPARSE_LIBS $LAPACK_LIBS $BLAS_LIBS], [umfpack_di_symbolic], [yes])
dnl LAPACK and BLAS are loaded on first use as well (dynload.c: the dense
dnl path and the compression call them; the command line starts their load
dnl on a thread of its own): OpenBLAS, one soname for both, or the
dnl reference LAPACK over a BLAS, two
SD_SONAME([SD_LAPACK_SONAME], [openblas], [$LAPACK_LIBS $BLAS_LIBS], [dgetrf_], [no])
AS_IF([test -n "$sd_soname"],
  [AC_DEFINE_UNQUOTED([SD_BLAS_SONAME], ["$sd_soname"], [the soname of the BLAS, loaded on first use])],
  [SD_SONAME([SD_LAPACK_SONAME], [lapack], [$LAPACK_LIBS $BLAS_LIBS], [dgetrf_], [yes])
   SD_SONAME([SD_BLAS_SONAME], [openblas], [$BLAS_LIBS $LAPACK_LIBS], [dgemm_], [no])
   AS_IF([test -z "$sd_soname"],
     [SD_SONAME([SD_BLAS_SONAME], [blas], [$BLAS_LIBS $LAPACK_LIBS], [dgemm_], [yes])])])
dnl neither is linked now: a static link of libsoftdrop.a needs them no more
SD_BLAS_REQUIRES=
SD_BLAS_PRIVATE=
AC_CHECK_PROGS([GNUPLOT], [gnuplot], [])
AM_CONDITIONAL([HAVE_GNUPLOT], [test -n "$GNUPLOT"])

dnl the Python module (optional): Debian's python3 first, where numpy is
dnl the python3-numpy package; PYTHON=... chooses another
AS_IF([test -z "$PYTHON" && test -x /usr/bin/python3], [PYTHON=/usr/bin/python3])
AM_PATH_PYTHON([3.5], [], [:])
AM_CONDITIONAL([HAVE_PYTHON], [test "$PYTHON" != :])

AC_CONFIG_FILES([Makefile softdrop.pc softdrop-uninstalled.pc])
AC_OUTPUT
