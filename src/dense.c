/* dense.c: the dense direct solve shared by the linear and nonlinear
 * solves, the compression and the sparse path: the system workspace,
 * row and column equilibration, LAPACK LU with a reciprocal condition
 * estimate, and iterative refinement with residuals in long double; and
 * the small equilibrated LU object (sd_lu) the compression keeps for its
 * blocks.  LAPACK comes from its table (dynload.c, loaded on first use:
 * SD_ENOLIB when it cannot be); nothing else of softdrop's is called.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h" /* the status codes */
#include "dense.h"
#include "dynload.h"

sd_system_workspace *sd_system_workspace_alloc(size_t nmax)
{
  sd_system_workspace *w = calloc(1, sizeof *w);
  if (!w)
    return NULL;
  w->nmax = nmax;
  w->Amat = malloc(nmax * nmax * sizeof(double));
  w->b = malloc(nmax * sizeof(double));
  w->rs = malloc(nmax * sizeof(double));
  w->cs = malloc(nmax * sizeof(double));
  w->work = malloc(4 * nmax * sizeof(double));
  w->ipiv = malloc(nmax * sizeof(int));
  w->iwork = malloc(nmax * sizeof(int));
  w->Acopy = malloc(nmax * nmax * sizeof(double));
  w->bcopy = malloc(nmax * sizeof(double));
  if (!w->Amat || !w->b || !w->rs || !w->cs || !w->work || !w->ipiv || !w->iwork ||
      !w->Acopy || !w->bcopy) {
    sd_system_workspace_free(w);
    return NULL;
  }
  memset(w->Amat, 0, nmax * nmax * sizeof(double)); /* fault the pages in now */
  return w;
}

void sd_system_workspace_free(sd_system_workspace *w)
{
  if (!w)
    return;
  free(w->Amat); free(w->b); free(w->rs); free(w->cs); free(w->work);
  free(w->ipiv); free(w->iwork); free(w->Acopy); free(w->bcopy);
  free(w);
}

/* Row and column equilibration of the row-stored M x M matrix in place
 * (LAPACK dgeequ on B = A^T): rs scales the rows of B (columns of A), cs
 * its columns (rows of A), A~_ij = cs_i a_ij rs_j; A x = b becomes
 * A~ y = cs b, x = rs y.  Shared by the dense and the sparse path, the
 * first LAPACK call of each: SD_ENOLIB when LAPACK cannot be loaded. */
int sd_equilibrate(double *Amat, int M, double *rs, double *cs)
{
  int info = 0;
  double rowcnd, colcnd, amax;
  const sd_lapack_api *la = sd_lapack();
  if (!la)
    return SD_ENOLIB;
  la->dgeequ(&M, &M, Amat, &M, rs, cs, &rowcnd, &colcnd, &amax, &info);
  if (info != 0)
    return SD_ESING;
  for (int i = 0; i < M; i++)
    for (int j = 0; j < M; j++)
      Amat[(size_t)M * i + j] *= rs[j] * cs[i];
  return SD_SUCCESS;
}

/* r = b - A x for the row-stored N x N matrix A, accumulated in long double
 * (the dense refinement; four chains hide the x87 latency) */
static void residual_extended(const double *A, size_t N, const double *b,
                              const double *x, double *r)
{
  for (size_t i = 0; i < N; i++) {
    const double *row = A + N * i;
    long double a0 = b[i], a1 = 0.0L, a2 = 0.0L, a3 = 0.0L;
    size_t j = 0;
    for (; j + 3 < N; j += 4) {
      a0 -= (long double)row[j] * x[j];
      a1 -= (long double)row[j + 1] * x[j + 1];
      a2 -= (long double)row[j + 2] * x[j + 2];
      a3 -= (long double)row[j + 3] * x[j + 3];
    }
    for (; j < N; j++)
      a0 -= (long double)row[j] * x[j];
    r[i] = (double)((a0 + a1) + (a2 + a3));
  }
}

/* b := A^-1 b with the factors sd_dense_solve left in Amat and sws (the
 * equilibration, the pivots and the equilibrated copy of A): refine with
 * the residual of the equilibrated system in long double, y += B~^-T r,
 * until a correction no longer changes y or the corrections stop halving;
 * the last correction goes to last_corr (may be NULL) */
int sd_dense_resolve(const double *Amat, double *b, int M,
                     sd_system_workspace *sws, double *last_corr)
{
  int info = 0, one = 1;
  double *rs = sws->rs, *cs = sws->cs, *correction = sws->work, *rhs = sws->bcopy;
  double last_max = INFINITY;
  const sd_lapack_api *la = sd_lapack();
  if (!la)
    return SD_ENOLIB;
  for (int i = 0; i < M; i++)
    b[i] *= cs[i];
  memcpy(rhs, b, (size_t)M * sizeof(double));
  la->dgetrs("T", &M, &one, Amat, &M, sws->ipiv, b, &M, &info, 1);
  if (info != 0)
    return SD_ESING; /* LAPACK refused the factors: the solve failed */
  for (int it = 0; it < 10; it++) {
    residual_extended(sws->Acopy, (size_t)M, rhs, b, correction);
    la->dgetrs("T", &M, &one, Amat, &M, sws->ipiv, correction, &M, &info, 1);
    if (info != 0)
      return SD_ESING;
    double y_max = 0.0, corr_max = 0.0;
    for (int j = 0; j < M; j++) {
      b[j] += correction[j];
      y_max = fmax(y_max, fabs(b[j]));
      corr_max = fmax(corr_max, fabs(correction[j]));
    }
    if (!(corr_max > 1e-16 * y_max) || !(corr_max < 0.5 * last_max))
      break;
    last_max = corr_max;
  }
  for (int j = 0; j < M; j++) {
    b[j] *= rs[j];
    if (last_corr)
      last_corr[j] = rs[j] * correction[j];
  }
  return SD_SUCCESS;
}

/* Solve A x = b in place (x in b), A stored by rows (so B = A^T in
 * LAPACK's order, solved with trans T): row and column equilibration
 * (dgeequ), LU (dgetrf), reciprocal condition estimate of the equilibrated
 * matrix (dgecon), then iterative refinement with the residual of the
 * equilibrated system accumulated in long double: each correction d solves
 * B~ d = r with the same factors.  The iteration converges (while eps
 * times the condition number is below 1) to the solution of the
 * equilibrated system within about cond * 2^-64 (the long double
 * residual's rounding) instead of the cond * 2^-53 of one LU: one LU with
 * partial pivoting alone was measured 1e-9 relative off in h(1) at
 * S = 100, c = 0.01, where the refined answer agrees with the sparse path's
 * to 3e-14.  When last_corr is not NULL it receives the last correction in the
 * unknowns of A (N entries): the caller reads from it what the rounding
 * costs its reported numbers (LAPACK's dgerfs bound, eps n / rcond in
 * effect, was 1e-5 for scenes accurate to 1e-12, so a bound cannot serve).
 * A is overwritten; sws gives the scratch. */
int sd_dense_solve(double *Amat, double *b, int M, sd_system_workspace *sws,
                   double *rcond, double *last_corr)
{
  int info = 0, status;
  double *work = sws->work;
  if ((status = sd_equilibrate(Amat, M, sws->rs, sws->cs)))
    return status;
  const sd_lapack_api *la = sd_lapack(); /* loaded: the equilibration used it */
  double anorm = la->dlange("1", &M, &M, Amat, &M, work, 1);
  memcpy(sws->Acopy, Amat, (size_t)M * M * sizeof(double));
  la->dgetrf(&M, &M, Amat, &M, sws->ipiv, &info);
  if (info != 0)
    return SD_ESING;
  la->dgecon("1", &M, Amat, &M, &anorm, rcond, work, sws->iwork, &info, 1);
  if (info != 0 || !(*rcond > 0.0))
    return SD_ESING; /* refused, or exactly singular in the estimate */
  return sd_dense_resolve(Amat, b, M, sws, last_corr); /* dgecon is done with work */
}


sd_lu *sd_lu_alloc(int n)
{
  sd_lu *lu = calloc(1, sizeof *lu);
  if (!lu)
    return NULL;
  lu->n = n;
  lu->a = malloc((size_t)n * n * sizeof(double));
  lu->rs = malloc(n * sizeof(double));
  lu->cs = malloc(n * sizeof(double));
  lu->ipiv = malloc(n * sizeof(int));
  if (!lu->a || !lu->rs || !lu->cs || !lu->ipiv) {
    sd_lu_free(lu);
    return NULL;
  }
  return lu;
}

void sd_lu_free(sd_lu *lu)
{
  if (!lu)
    return;
  free(lu->a); free(lu->rs); free(lu->cs); free(lu->ipiv);
  free(lu);
}

/* row and column equilibration (sd_equilibrate), then LU (dgetrf) of the
 * equilibrated matrix in place */
int sd_lu_factor(sd_lu *lu)
{
  int n = lu->n, info = 0, status;
  if ((status = sd_equilibrate(lu->a, n, lu->rs, lu->cs)))
    return status;
  sd_lapack()->dgetrf(&n, &n, lu->a, &n, lu->ipiv, &info);
  return info ? SD_ESING : SD_SUCCESS;
}

/* B := A^-1 B: A~ Y = cs B with the factors (A row-stored, so LAPACK's
 * transpose), B = rs Y */
int sd_lu_solve(const sd_lu *lu, double *B, int nrhs)
{
  int n = lu->n, info = 0;
  const sd_lapack_api *la = sd_lapack();
  if (!la)
    return SD_ENOLIB;
  double *t = malloc((size_t)n * nrhs * sizeof(double));
  if (!t)
    return SD_ENOMEM;
  for (int i = 0; i < n; i++)
    for (int r = 0; r < nrhs; r++)
      t[(size_t)r * n + i] = lu->cs[i] * B[(size_t)i * nrhs + r];
  la->dgetrs("T", &n, &nrhs, lu->a, &n, lu->ipiv, t, &n, &info, 1);
  for (int i = 0; i < n; i++)
    for (int r = 0; r < nrhs; r++)
      B[(size_t)i * nrhs + r] = lu->rs[i] * t[(size_t)r * n + i];
  free(t);
  return info ? SD_ESING : SD_SUCCESS;
}
