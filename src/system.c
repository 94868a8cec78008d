/* system.c: assembly and direct solution of the integrated traction
 * equation (NUMERICS.md, "Unknown p"):
 *
 *     P(x) + k Hilb[p](x) = F(x),   k = 3 S G / 2,
 *
 * collocated at the Gauss nodes of x >= 0, with the even images of the
 * Hilbert transform, Hilb[p](x) = (1/pi) PV Int_0^inf p(y) (1/(x-y) +
 * 1/(x+y)) dy.  P and F are the running integrals of p and of the line
 * forces f, so the matrix holds no log kernel, derivative or delta.  With
 * A = 0 the log singularity of p is split off first (singular.c): the
 * unknowns are its smooth remainder, the right-hand side gains the
 * closed-form transforms of the split-off part.  The zero net force
 * P(inf) = 0 needs no border: far out the equation reads P = -k Hilb[p] =
 * O(x^-3), which pins it (a bordered system with a multiplier gave the
 * same numbers to 1e-13, with an equilibrated rcond 1e4 times smaller).
 * Dense LU (LAPACK) after row and
 * column equilibration, with a reciprocal condition estimate.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "lapack.h"

sd_solution *sd_solution_alloc(const sd_mesh *mesh)
{
  sd_solution *s = calloc(1, sizeof *s);
  if (!s)
    return NULL;
  s->mesh = mesh;
  s->p = calloc(mesh->n, sizeof(double));
  s->P = calloc(mesh->npanels + 1, sizeof(double));
  if (!s->p || !s->P) {
    sd_solution_free(s);
    return NULL;
  }
  return s;
}

void sd_solution_free(sd_solution *s)
{
  if (!s)
    return;
  free(s->p);
  free(s->P);
  free(s);
}

/* A(i, j) column-major with leading dimension M */
static int assemble(const sd_mesh *mesh, double k, double width,
                    const sd_singular *sg, double *Amat, double *b, int M,
                    sd_kernel_workspace *ws)
{
  size_t N = mesh->n, np = mesh->npanels;
  double *c = malloc(mesh->order * sizeof(double));
  double *r = malloc(mesh->order * sizeof(double));
  if (!c || !r) {
    free(c); free(r);
    return SD_ENOMEM;
  }
  double kp = k / M_PI;
  size_t pi = 0;
  for (size_t i = 0; i < N; i++) {
    double X = mesh->u[i], Ximg = -2.0 - X;
    while (i >= mesh->start[pi + 1])
      pi++;
    for (size_t j = 0; j < np; j++) {
      size_t n = mesh->prule[j]->order;
      double *col = Amat + (size_t)M * mesh->start[j] + i;
      sd_kernel_panel_weights(mesh, j, X, c, NULL, ws);
      for (size_t m = 0; m < n; m++)
        col[(size_t)M * m] = kp * c[m];
      sd_kernel_panel_weights(mesh, j, Ximg, c, NULL, ws);
      for (size_t m = 0; m < n; m++)
        col[(size_t)M * m] -= kp * c[m];
      if (j < pi) {
        for (size_t m = 0; m < n; m++)
          col[(size_t)M * m] += mesh->w[mesh->start[j] + m];
      } else if (j == pi) {
        sd_kernel_running_weights(mesh, j, X, r, ws);
        for (size_t m = 0; m < n; m++)
          col[(size_t)M * m] += r[m];
      }
    }
    b[i] = sd_line_force_cumulative(X, width) -
           sg->alpha * (sd_singular_running(sg, X) + k * sd_singular_hilbert(sg, X));
  }
  free(c);
  free(r);
  return SD_SUCCESS;
}

int sd_solve_linear(const sd_scene *scene, sd_solution *sol)
{
  const sd_mesh *mesh = sol->mesh;
  size_t N = mesh->n;
  int M = (int)N, info = 0, one = 1;
  double S = scene->softness, G = 1.0 / scene->gamma_ratio;
  double k = 1.5 * S * G;
  sol->softness = S;
  sol->gamma_ratio = scene->gamma_ratio;
  sol->width = scene->width;
  double *Amat = malloc((size_t)M * M * sizeof(double));
  double *b = malloc(M * sizeof(double));
  double *rs = malloc(M * sizeof(double)), *cs = malloc(M * sizeof(double));
  double *work = malloc(4 * (size_t)M * sizeof(double));
  int *ipiv = malloc(M * sizeof(int)), *iwork = malloc(M * sizeof(int));
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(mesh->order);
  int status = SD_SUCCESS;
  if (!Amat || !b || !rs || !cs || !work || !ipiv || !iwork || !ws) {
    status = SD_ENOMEM;
    goto done;
  }
  sd_singular_set(&sol->sing, S, scene->gamma_ratio, scene->width);
  status = assemble(mesh, k, scene->width, &sol->sing, Amat, b, M, ws);
  if (status)
    goto done;
  double rowcnd, colcnd, amax;
  dgeequ_(&M, &M, Amat, &M, rs, cs, &rowcnd, &colcnd, &amax, &info);
  if (info != 0) {
    status = SD_ESING;
    goto done;
  }
  for (int j = 0; j < M; j++)
    for (int i = 0; i < M; i++)
      Amat[(size_t)M * j + i] *= rs[i] * cs[j];
  for (int i = 0; i < M; i++)
    b[i] *= rs[i];
  double anorm = dlange_("1", &M, &M, Amat, &M, work, 1);
  dgetrf_(&M, &M, Amat, &M, ipiv, &info);
  if (info != 0) {
    status = SD_ESING;
    goto done;
  }
  dgecon_("1", &M, Amat, &M, &anorm, &sol->rcond, work, iwork, &info, 1);
  dgetrs_("N", &M, &one, Amat, &M, ipiv, b, &M, &info, 1);
  for (size_t j = 0; j < N; j++) {
    sol->p[j] = cs[j] * b[j];
    if (!isfinite(sol->p[j])) {
      status = SD_ENAN;
      goto done;
    }
  }
  /* running integral at the panel ends */
  sol->P[0] = 0.0;
  for (size_t j = 0; j < mesh->npanels; j++) {
    double s = 0.0;
    for (size_t m = mesh->start[j]; m < mesh->start[j + 1]; m++)
      s += mesh->w[m] * sol->p[m];
    sol->P[j + 1] = sol->P[j] + s;
  }
done:
  free(Amat); free(b); free(rs); free(cs); free(work); free(ipiv); free(iwork);
  sd_kernel_workspace_free(ws);
  return status;
}
