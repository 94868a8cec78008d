/* dynload.h: the libraries of the library loaded on their first use
 * (dynload.c): FFTW (the Fourier method, spectral.c) and UMFPACK (the
 * sparse path, sparse.c), so that a process that solves in real space with
 * dense LU never maps them, and LAPACK and BLAS (dense.c, compress.c), so
 * that a process pays for OpenBLAS's start only when it solves, and can
 * start that load on another thread while it builds its mesh and its
 * system.  Not installed. */
#ifndef SD_DYNLOAD_H
#define SD_DYNLOAD_H
#include <stddef.h>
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

/* the LAPACK and BLAS functions dense.c and compress.c call (lapack.h's
 * prototypes: the Fortran interface, hidden string lengths last), and
 * OpenBLAS's thread count and the end of its thread pool, NULL with
 * another BLAS (or OpenBLAS's OpenMP or serial build, without a pool) */
typedef struct {
  void (*dgeequ)(const int *m, const int *n, const double *a, const int *lda,
                 double *r, double *c, double *rowcnd, double *colcnd,
                 double *amax, int *info);
  double (*dlange)(const char *norm, const int *m, const int *n, const double *a,
                   const int *lda, double *work, size_t len);
  void (*dgetrf)(const int *m, const int *n, double *a, const int *lda, int *ipiv,
                 int *info);
  void (*dgecon)(const char *norm, const int *n, const double *a, const int *lda,
                 const double *anorm, double *rcond, double *work, int *iwork,
                 int *info, size_t len);
  void (*dgetrs)(const char *trans, const int *n, const int *nrhs, const double *a,
                 const int *lda, const int *ipiv, double *b, const int *ldb,
                 int *info, size_t len);
  void (*dgemm)(const char *ta, const char *tb, const int *m, const int *n,
                const int *k, const double *alpha, const double *a, const int *lda,
                const double *b, const int *ldb, const double *beta, double *c,
                const int *ldc, size_t la, size_t lb);
  void (*set_num_threads)(int n);
  int (*thread_shutdown)(void);
} sd_lapack_api;

/* The table of each library, resolved once in the process (dlopen of the
 * soname configure found, dlsym of every entry, under pthread_once: safe
 * from any thread), then read only.  NULL when the library or one of its
 * functions cannot be loaded: the caller returns SD_ENOLIB, whose message
 * (sd_strerror) names the library and the loader's reason. */
const sd_fftw_api *sd_fftw(void);
const sd_umfpack_api *sd_umfpack(void);
const sd_lapack_api *sd_lapack(void);

/* Start the load of LAPACK and BLAS on a thread of its own and return:
 * the first sd_lapack() then waits only for what is left of it.  For a
 * program that will solve (the command line, before it parses a scene);
 * once in a process, later calls do nothing; without a thread the load
 * is left to the first use.  A process that started it waits at exit for
 * the load to end (an atexit handler), so that it never exits inside it:
 * call it only where a solve will need LAPACK. */
void sd_dynload_prefetch(void);

/* BLAS on one thread (sd_set_threads): now, if LAPACK and BLAS are
 * loaded, else as soon as they are (OpenBLAS's count, for the process) */
void sd_dynload_blas_one_thread(void);

/* what a load that failed left: "cannot load FFTW (libfftw3.so.3: ...)",
 * every reason when several failed; NULL when no load has failed (every
 * library loaded, or none tried) */
const char *sd_dynload_error(void);
#endif
