/* sparse.c: the sparse path (--assembly sparse).
 *
 * The rows are assembled as for the dense path, then equilibrated (row and
 * column scaling to entries of at most 1, LAPACK dgeequ), and the entries
 * of the scaled matrix below the drop tolerance delta are left out; the
 * rest is stored compressed-column and factored by UMFPACK (loaded on
 * first use, dynload.c).  The bound that keeps the answers within --tol
 * is not an a priori one: perturbation
 * theory would ask for delta below tol / cond (about 1e-16 at the measured
 * condition numbers 1e5 .. 1e8), which drops nothing.  Instead the sparse
 * factors only precondition: iterative refinement against the full scaled
 * matrix, x <- x + As^-1 (b - A x), converges to the dense answer when the
 * dropped part E satisfies ||As^-1 E|| < 1.  The residual is accumulated in
 * long double (as in sd_dense_solve), so the refinement converges to the
 * solution of the scaled system within about cond * 2^-64, not merely to a
 * small backward error: it stops when a correction no longer changes x
 * (1e-16 relative), or when the residual stalls.  A stop with a backward
 * error ||b - A x|| / (||A|| ||x|| + ||b||) above 1e-13 fails the solve
 * (SD_ETOL is not used: the numbers would be wrong).  One more correction
 * from the final residual is kept for the rounding estimate (ferr).
 * (A first rule that stopped at a backward error of 1e-14 left the soft
 * scenes 1e-8 relative from the dense answer at --tol 1e-12: that stopping
 * test is normwise, and the condition numbers reach 1e8.)
 * delta = sqrt(tol) / 100 keeps the contraction well below 1 per step, so
 * a few steps suffice (measured, README).
 *
 * Sparsity: doc/model.md measured 3-26 % zeros for this formulation; the
 * equilibrated entries decay only like (panel length / distance), one
 * factor 2 per grading level, so at a drop tolerance delta each row keeps
 * about 2 log2(1/delta) levels of a mesh that has 2 log2(L/A) of them.
 */
#include <math.h>
#include <stdlib.h>
#include <umfpack.h>
#include "softdrop.h"
#include "internal.h"
#include "dynload.h"

/* one attempt at drop tolerance delta on the scaled matrix A~ and the
 * scaled right-hand side bs; x = rs y goes to b on success */
static int attempt(const sd_umfpack_api *um, const double *Amat, const double *bs, double *b, size_t N,
                   double delta, const double *rs, double *rcond,
                   double *corr, size_t *nonzeros, int *refinements)
{
  int M = (int)N;
  size_t nnz = 0;
  for (size_t k = 0; k < N * N; k++)
    if (fabs(Amat[k]) > delta)
      nnz++;
  int *Ap = malloc((N + 1) * sizeof(int)), *Ai = malloc(nnz * sizeof(int));
  double *Ax = malloc(nnz * sizeof(double)), *x = calloc(N, sizeof(double));
  double *r = malloc(N * sizeof(double)), *dx = malloc(N * sizeof(double));
  void *Symbolic = NULL, *Numeric = NULL;
  int status = SD_ENOMEM;
  if (!Ap || !Ai || !Ax || !x || !r || !dx)
    goto done;
  size_t k = 0;
  for (size_t j = 0; j < N; j++) { /* column j of A~: entries Amat[N i + j] */
    Ap[j] = (int)k;
    for (size_t i = 0; i < N; i++) {
      double a = Amat[N * i + j];
      if (fabs(a) > delta) {
        Ai[k] = (int)i;
        Ax[k++] = a;
      }
    }
  }
  Ap[N] = (int)k;
  *nonzeros = nnz;
  double Control[UMFPACK_CONTROL], Info[UMFPACK_INFO];
  um->defaults(Control);
  status = SD_ESING;
  if (um->symbolic(M, M, Ap, Ai, Ax, &Symbolic, Control, Info) != UMFPACK_OK)
    goto done;
  if (um->numeric(Ap, Ai, Ax, Symbolic, &Numeric, Control, Info) != UMFPACK_OK)
    goto done;
  *rcond = Info[UMFPACK_RCOND];
  for (size_t i = 0; i < N; i++)
    r[i] = bs[i];
  /* refine until x stops changing, or the backward error
   * ||b - A x|| / (||A|| ||x|| + ||b||) stalls */
  double anorm = 0.0, bnorm = 0.0;
  for (size_t i = 0; i < N; i++) {
    double s = 0.0;
    for (size_t j = 0; j < N; j++)
      s += fabs(Amat[N * i + j]);
    anorm = fmax(anorm, s);
    bnorm = fmax(bnorm, fabs(r[i]));
  }
  status = SD_EMAXITER;
  double last = INFINITY;
  for (int it = 0; it < 30; it++) {
    if (um->solve(UMFPACK_A, Ap, Ai, Ax, dx, r, Numeric, Control, Info) != UMFPACK_OK) {
      status = SD_ESING;
      break;
    }
    double xn = 0.0, dn = 0.0;
    for (size_t i = 0; i < N; i++) {
      x[i] += dx[i];
      xn = fmax(xn, fabs(x[i]));
      dn = fmax(dn, fabs(dx[i]));
    }
    *refinements = it;
    /* the residual against the full scaled matrix */
    /* extended, as in sd_dense_solve, but in one chain: the dense path's
     * four-chain sum (system.c) moves this path's rounding estimate on
     * the hardest test scene (S = 100, tol 1e-12) from 3.9e-13 to 2.0e-12,
     * above that tol */
    double rn = 0.0;
    for (size_t i = 0; i < N; i++) {
      const double *row = Amat + N * i;
      long double s = bs[i];
      for (size_t j = 0; j < N; j++)
        s -= (long double)row[j] * x[j];
      r[i] = (double)s;
      rn = fmax(rn, fabs(r[i]));
    }
    double be = rn / (anorm * xn + bnorm);
    if (dn <= 1e-16 * xn) { /* the correction no longer changes x */
      status = be <= 1e-13 ? SD_SUCCESS : SD_EMAXITER;
      break;
    }
    if (!(be <= 0.5 * last)) {
      /* stalls: the rounding floor if it is near a dense LU's, otherwise
       * the dropped part is too large for the refinement to converge */
      if (be <= 1e-13)
        status = SD_SUCCESS;
      break;
    }
    last = be;
  }
  /* one more correction from the converged residual: what the rounding
   * of the answer costs, as in sd_dense_solve */
  if (status == SD_SUCCESS) {
    if (um->solve(UMFPACK_A, Ap, Ai, Ax, dx, r, Numeric, Control, Info) != UMFPACK_OK)
      status = SD_ESING;
    else
      for (size_t i = 0; i < N; i++)
        x[i] += dx[i];
  }
  if (status == SD_SUCCESS)
    for (size_t i = 0; i < N; i++) {
      b[i] = rs[i] * x[i]; /* b is left alone on failure, for the next try */
      if (corr)
        corr[i] = rs[i] * dx[i]; /* the last correction, as in sd_dense_solve */
    }
done:
  if (Symbolic) um->free_symbolic(&Symbolic);
  if (Numeric) um->free_numeric(&Numeric);
  free(Ap); free(Ai); free(Ax); free(x); free(r); free(dx);
  return status;
}

int sd_sparse_solve(double *Amat, double *b, int M, double tol,
                    sd_system_workspace *sws, double *rcond, double *corr,
                    size_t *nonzeros, int *refinements)
{
  double *rs = sws->rs, *cs = sws->cs, *bs = sws->bcopy;
  const sd_umfpack_api *um = sd_umfpack(); /* UMFPACK, loaded on first use */
  if (!um)
    return SD_ENOLIB;
  int st = sd_equilibrate(Amat, M, rs, cs);
  if (st)
    return st;
  size_t N = (size_t)M;
  for (size_t i = 0; i < N; i++)
    bs[i] = b[i] * cs[i];
  /* a refinement that does not converge retries with a drop tolerance 1000
   * times smaller (the jump of the solid tension, --young, needs it) */
  int status = SD_EMAXITER;
  for (double delta = 0.01 * sqrt(tol); delta > 1e-17; delta *= 1e-3) {
    status = attempt(um, Amat, bs, b, N, delta, rs, rcond, corr, nonzeros, refinements);
    if (status != SD_EMAXITER)
      break;
  }
  return status;
}
