/* test_dynload_blas.c: LAPACK and BLAS are loaded on first use too
 * (dynload.c); where they cannot be loaded, every solve that factors a
 * system fails with SD_ENOLIB and a one-line message naming LAPACK and
 * its soname, the Fourier method (which factors nothing) still solves,
 * and the threading layer and the prefetch thread neither fail nor
 * crash.  Like test_dynload, this program compiles dynload.c itself, here
 * with LAPACK and BLAS sonames that do not exist. */
#undef SD_LAPACK_SONAME
#undef SD_BLAS_SONAME
#define SD_LAPACK_SONAME "libsd-absent-lapack.so.3"
#define SD_BLAS_SONAME "libsd-absent-blas.so.3"
#include "dynload.c"

#include <math.h>
#include <pthread.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define THREADS 8

static void *lapack_thread(void *arg)
{
  (void)arg;
  return (void *)sd_lapack();
}

static int one_line_naming(const char *msg, const char *a, const char *b)
{
  return msg && strstr(msg, a) && strstr(msg, b) && !strchr(msg, '\n');
}

int main(void)
{
  check_true(sd_dynload_error() == NULL, "no load tried: no reason reported");
  /* BLAS on one thread asked for before any load: nothing to apply yet */
  check_true(sd_set_threads(1) == SD_SUCCESS, "sd_set_threads before the load");

  /* the prefetch thread, twice (once in a process), and the first uses
   * from several threads at once: one load, every caller told it failed */
  sd_dynload_prefetch();
  sd_dynload_prefetch();
  pthread_t t[THREADS];
  void *got[THREADS];
  int started = 0;
  for (int i = 0; i < THREADS; i++)
    started += pthread_create(&t[i], NULL, lapack_thread, NULL) == 0;
  int all_null = started == THREADS;
  for (int i = 0; i < THREADS; i++)
    if (i < started) {
      pthread_join(t[i], &got[i]);
      all_null = all_null && got[i] == NULL;
    }
  check_true(all_null, "LAPACK absent: NULL to each of %d threads at once", THREADS);
  check_true(one_line_naming(sd_dynload_error(), "LAPACK", "libsd-absent-lapack.so.3"),
             "the reason names LAPACK and its soname, on one line: %s",
             sd_dynload_error() ? sd_dynload_error() : "(none)");
  check_true(sd_set_threads(2) == SD_SUCCESS, "sd_set_threads after a failed load");

  /* the dense, the compressed, the sparse and the nonlinear solve factor
   * systems: each fails with SD_ENOLIB and says why */
  sd_scene sc = test_scene(SD_GEOMETRY_2D, 1e-3, 0.1, 1e-5, 1e-8);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOLIB, "real-space solve (compressed) without LAPACK: SD_ENOLIB (status %d)", st);
  check_true(one_line_naming(r.message, "LAPACK", "libsd-absent-lapack.so.3"),
             "its message names LAPACK: %s", r.message);
  sc.compression = SD_COMPRESSION_OFF;
  st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOLIB, "dense solve without LAPACK: SD_ENOLIB (status %d)", st);
  sc.assembly = SD_ASSEMBLY_SPARSE;
  st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOLIB, "sparse solve without LAPACK (its equilibration): SD_ENOLIB (status %d)", st);
  sc = test_scene(SD_GEOMETRY_2D, 1e-2, 0.1, 1e-5, 1e-6);
  sc.nonlinear = 1;
  st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOLIB, "nonlinear solve without LAPACK: SD_ENOLIB (status %d)", st);

  /* the Fourier method needs no LAPACK: it solves, to an apparent angle
   * within a degree of Young's 90 degrees (equal solid tensions; S = 1e-3
   * is close to the rigid limit) */
  sc = test_scene(SD_GEOMETRY_2D, 1e-3, 0.1, 1e-3, 1e-4);
  sc.method = SD_METHOD_FFT;
  st = sd_solve_scene(&sc, &r);
  check_true(st == SD_SUCCESS && fabs(r.theta - M_PI / 2) < M_PI / 180,
             "--method fft without LAPACK solves: status %d, theta %.6g deg", st,
             r.theta * 180 / M_PI);
  check_true(one_line_naming(sd_strerror(SD_ENOLIB), "LAPACK", "libsd-absent-lapack.so.3"),
             "sd_strerror(SD_ENOLIB) names LAPACK: %s", sd_strerror(SD_ENOLIB));
  return check_summary();
}
