/* dynload.h: the optional libraries of the library, FFTW (the Fourier
 * method, spectral.c) and UMFPACK (the sparse path, sparse.c), loaded on
 * their first use (dynload.c), so that a process that solves in real space
 * with dense LU never maps them.  Not installed. */
#ifndef SD_DYNLOAD_H
#define SD_DYNLOAD_H
#include <fftw3.h>

/* the FFTW functions spectral.c calls; init_threads and plan_with_nthreads
 * are NULL without libfftw3_omp (configure: HAVE_FFTW3_OMP) */
typedef struct {
  int (*init_threads)(void);
  void (*plan_with_nthreads)(int nthreads);
  fftw_plan (*plan_guru64_dft_c2r)(int rank, const fftw_iodim64 *dims,
                                   int howmany_rank, const fftw_iodim64 *howmany_dims,
                                   fftw_complex *in, double *out, unsigned flags);
  void (*execute)(const fftw_plan plan);
  void (*destroy_plan)(fftw_plan plan);
} sd_fftw_api;

/* the UMFPACK functions sparse.c calls (double, int indices) */
typedef struct {
  void (*defaults)(double *Control);
  int (*symbolic)(int n_row, int n_col, const int *Ap, const int *Ai,
                  const double *Ax, void **Symbolic, const double *Control,
                  double *Info);
  int (*numeric)(const int *Ap, const int *Ai, const double *Ax, void *Symbolic,
                 void **Numeric, const double *Control, double *Info);
  int (*solve)(int sys, const int *Ap, const int *Ai, const double *Ax,
               double *X, const double *B, void *Numeric, const double *Control,
               double *Info);
  void (*free_symbolic)(void **Symbolic);
  void (*free_numeric)(void **Numeric);
} sd_umfpack_api;

/* The table of each library, resolved once in the process (dlopen of the
 * soname configure found, dlsym of every entry, under pthread_once: safe
 * from any thread), then read only.  NULL when the library or one of its
 * functions cannot be loaded: the caller returns SD_ENOLIB, whose message
 * (sd_strerror) names the library and the loader's reason. */
const sd_fftw_api *sd_fftw(void);
const sd_umfpack_api *sd_umfpack(void);

/* what a load that failed left: "cannot load FFTW (libfftw3.so.3: ...)",
 * both reasons when both failed; NULL when no load has failed (every
 * library loaded, or none tried) */
const char *sd_dynload_error(void);
#endif
