/* test_dynload.c: a library loaded on first use that cannot be loaded
 * fails the solves that need it with SD_ENOLIB and a message naming it,
 * and leaves the rest alone.  This program compiles dynload.c itself with
 * sonames that do not exist (its three functions then take the place of
 * the library's copy, which the linker leaves out of libsdcore), so the
 * loads fail as on a system without FFTW or UMFPACK installed.  LAPACK
 * and BLAS keep their real sonames here (test_dynload_blas takes them
 * away): they load, on one OpenBLAS thread when sd_set_threads asked for
 * it before the load. */
#undef SD_FFTW_SONAME
#undef SD_FFTW_OMP_SONAME
#undef SD_UMFPACK_SONAME
#define SD_FFTW_SONAME "libsd-absent-fftw3.so.3"
#define SD_FFTW_OMP_SONAME "libsd-absent-fftw3_omp.so.3"
#define SD_UMFPACK_SONAME "libsd-absent-umfpack.so.5"
#include "dynload.c"

#include <math.h>
#include <pthread.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define THREADS 8

static void *umfpack_thread(void *arg)
{
  (void)arg;
  return (void *)sd_umfpack();
}

static int names(const char *msg, const char *a, const char *b)
{
  return msg && strstr(msg, a) && strstr(msg, b);
}

static const char *text(const char *s)
{
  return s ? s : "(none)";
}

/* OpenBLAS's own count, read from the library loaded (-1: not OpenBLAS) */
static int openblas_threads(void)
{
  void *h = dlopen(SD_BLAS_SONAME, RTLD_NOW | RTLD_NOLOAD);
  int (*get)(void) = NULL;
  void *p = h ? dlsym(h, "openblas_get_num_threads") : NULL;
  memcpy(&get, &p, sizeof p);
  return get ? get() : -1;
}

int main(void)
{
  check_true(sd_dynload_error() == NULL, "no load tried: no reason reported");
  /* the threading layer before LAPACK and BLAS are loaded: the count of
   * one is applied when they are (OpenBLAS starts on two threads here
   * unless OPENBLAS_NUM_THREADS says otherwise) */
  check_true(sd_set_threads(0) == SD_SUCCESS, "sd_set_threads before the load");
  sd_dynload_prefetch();
  check_true(sd_lapack() != NULL, "LAPACK and BLAS load (%s, %s)", SD_LAPACK_SONAME,
             SD_BLAS_SONAME);
  int nt = openblas_threads();
  if (nt < 0)
    check_skip("the BLAS is not OpenBLAS: its thread count not checked");
  else
    check_true(nt == 1, "OpenBLAS on one thread after sd_set_threads before its load (%d)", nt);

  /* the first use from several threads at once: one load, every caller
   * told it failed (pthread_once) */
  pthread_t t[THREADS];
  void *got[THREADS];
  int started = 0;
  for (int i = 0; i < THREADS; i++)
    started += pthread_create(&t[i], NULL, umfpack_thread, NULL) == 0;
  int all_null = started == THREADS;
  for (int i = 0; i < THREADS; i++)
    if (i < started) {
      pthread_join(t[i], &got[i]);
      all_null = all_null && got[i] == NULL;
    }
  check_true(all_null, "UMFPACK absent: NULL to each of %d threads at once", THREADS);
  check_true(names(sd_dynload_error(), "UMFPACK", "libsd-absent-umfpack.so.5"),
             "the reason names UMFPACK and its soname: %s", text(sd_dynload_error()));

  /* a dense solve needs neither library: it succeeds */
  sd_scene sc = test_scene(SD_GEOMETRY_2D, 1e-3, 0.1, 1e-5, 1e-8);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  check_true(st == SD_SUCCESS && isfinite(r.theta),
             "dense solve without UMFPACK and FFTW: status %d (%s)", st, sd_strerror(st));

  sc.assembly = SD_ASSEMBLY_SPARSE;
  st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOLIB, "--assembly sparse without UMFPACK: SD_ENOLIB (status %d)", st);
  check_true(names(r.message, "UMFPACK", "libsd-absent-umfpack.so.5"),
             "its message names UMFPACK: %s", r.message);

  sc.assembly = SD_ASSEMBLY_AUTO;
  sc.method = SD_METHOD_FFT;
  st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOLIB, "--method fft without FFTW: SD_ENOLIB (status %d)", st);
  check_true(names(r.message, "FFTW", "libsd-absent-fftw3.so.3"),
             "its message names FFTW: %s", r.message);
  /* both failed: each reason is in the message */
  check_true(names(sd_strerror(SD_ENOLIB), "FFTW", "UMFPACK"),
             "sd_strerror(SD_ENOLIB) after both failed names both: %s",
             sd_strerror(SD_ENOLIB));
  return check_summary();
}
