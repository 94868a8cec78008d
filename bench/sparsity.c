/* sparsity.c: how sparse the system can be made (doc/model.md, Numerical facts).
 *
 * For a few scenes (2D) it builds two matrices on the solver's own mesh and
 * counts, after row and column equilibration (LAPACK dgeequ), the entries
 * above a drop tolerance delta:
 *  - "integrated": the matrix the solver factors, rows of
 *    P + k Hilb[p] = F (running integral plus Cauchy kernel);
 *  - "hypersingular": the candidate of doc/model.md, the inverse operator on
 *    h, p = -(2 / (3 pi S)) FP Int h(y) (1/(x-y)^2 + 1/(x+y)^2) dy, plus the
 *    local G h'' of the panel interpolant.  Its finite-part weights are the
 *    X-derivatives of the Cauchy weights (central differences), h'' the
 *    second difference of the panel interpolant; magnitudes to a few digits
 *    are all a count needs.
 * Output: one line per scene, matrix and delta: the fraction kept. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "assemble.h"
#include "lapack.h"

static double kept(double *A, int M, double delta)
{
  double *r = malloc(M * sizeof(double)), *c = malloc(M * sizeof(double));
  double rc, cc, am;
  int info;
  dgeequ_(&M, &M, A, &M, r, c, &rc, &cc, &am, &info);
  size_t n = 0, N = (size_t)M;
  for (size_t i = 0; i < N; i++)
    for (size_t j = 0; j < N; j++)
      if (fabs(A[N * i + j] * r[j] * c[i]) > delta)
        n++;
  free(r);
  free(c);
  return (double)n / ((double)N * N);
}

static void hypersingular(const sd_mesh *m, double S, double G, double *A)
{
  size_t N = m->n;
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(m->order);
  double cp[SD_MAX_ORDER], cm[SD_MAX_ORDER], e[SD_MAX_ORDER];
  double coef = -2.0 / (3.0 * M_PI * S);
  for (size_t i = 0; i < N; i++) {
    double X = m->u[i];
    size_t pi = sd_mesh_find_panel(m, X);
    for (size_t j = 0; j < m->npanels; j++) {
      size_t n = m->prule[j]->order, o = m->start[j];
      double len = m->ub[j] - m->ua[j];
      double dist = X > m->ub[j] ? X - m->ub[j] : (X < m->ua[j] ? m->ua[j] - X : 0.0);
      double h = 1e-6 * fmax(fmin(len, dist > 0.0 ? dist : len), 1e-300);
      for (int img = 0; img < 2; img++) {
        /* the image point -x has the offset -2 - X, and 1/(x+y)^2 = 1/(Y-u)^2 */
        double Y = img ? -2.0 - X : X;
        sd_kernel_panel_weights(m, j, Y + h, cp, NULL, ws);
        sd_kernel_panel_weights(m, j, Y - h, cm, NULL, ws);
        for (size_t q = 0; q < n; q++) /* FP Int h/(Y-y)^2 = -d/dY PV Int h/(Y-y) */
          A[N * i + o + q] -= coef * (cp[q] - cm[q]) / (2.0 * h);
      }
    }
    /* G h'' of the own panel's interpolant */
    size_t n = m->prule[pi]->order, o = m->start[pi];
    double len = m->ub[pi] - m->ua[pi], h = 1e-3 * len;
    for (size_t q = 0; q < n; q++) {
      for (size_t t = 0; t < n; t++)
        e[t] = t == q ? 1.0 : 0.0;
      double f0 = sd_kernel_interpolate(m, pi, e, X, ws);
      double f1 = sd_kernel_interpolate(m, pi, e, X + h, ws);
      double f2 = sd_kernel_interpolate(m, pi, e, X - h, ws);
      A[N * i + o + q] -= G * (f1 - 2.0 * f0 + f2) / (h * h);
    }
  }
  sd_kernel_workspace_free(ws);
}

int main(void)
{
  struct { double S, c, A, tol; } sc[] = {
    {1.0, 0.1, 1e-5, 1e-10}, {1e-2, 0.1, 1e-9, 1e-10}, {1.0, 0.1, 1e-12, 1e-10}, {1.0, 0.1, 1e-12, 1e-6},
  };
  const double deltas[] = {1e-4, 1e-7, 1e-10};
  printf("S\tc\tA\ttol\tN\tmatrix\tdelta\tkept\n");
  for (size_t s = 0; s < sizeof sc / sizeof sc[0]; s++) {
    sd_scene scene;
    sd_scene_set_default(&scene);
    scene.softness = sc[s].S;
    scene.gamma_ratio = sc[s].c;
    scene.width = sc[s].A;
    scene.tol = sc[s].tol;
    sd_mesh_params par;
    sd_mesh_params_for_tol(scene.tol, &par);
    sd_mesh *m = sd_mesh_alloc(&scene, &par);
    size_t N = m->n;
    sd_solution *sol = sd_solution_alloc(m);
    double *R = calloc(N * N, sizeof(double)), *K = calloc(N * N, sizeof(double));
    double *F = malloc(N * sizeof(double)), *A = malloc(N * N * sizeof(double));
    sd_assemble_parts(&scene, sol, R, K, F, NULL);
    for (size_t d = 0; d < sizeof deltas / sizeof deltas[0]; d++) {
      for (size_t k = 0; k < N * N; k++)
        A[k] = R[k] + K[k];
      printf("%g\t%g\t%g\t%g\t%zu\tintegrated\t%g\t%.3f\n", sc[s].S, sc[s].c, sc[s].A, sc[s].tol, N, deltas[d],
             kept(A, (int)N, deltas[d]));
      for (size_t k = 0; k < N * N; k++)
        A[k] = 0.0;
      hypersingular(m, sc[s].S, 1.0 / sc[s].c, A);
      printf("%g\t%g\t%g\t%g\t%zu\thypersingular\t%g\t%.3f\n", sc[s].S, sc[s].c, sc[s].A, sc[s].tol, N, deltas[d],
             kept(A, (int)N, deltas[d]));
      fflush(stdout);
    }
    free(R); free(K); free(F); free(A);
    sd_solution_free(sol);
    sd_mesh_free(m);
  }
  return 0;
}
