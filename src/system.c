/* system.c: assembly and direct solution of the integrated traction
 * equation (doc/model.md, "Unknown p"):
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
 * Axisymmetric rows read Q(r) - G r S Int dG/dr p ds = F(r) (ring.c).  With
 * A = 0 between unequal tensions alpha itself is an unknown, bordered by the
 * continuity of the smooth part.  Dense LU (LAPACK) after row and column
 * equilibration, with a reciprocal condition estimate, or the sparse path
 * (sparse.c).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "lapack.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

sd_solution *sd_solution_alloc(const sd_mesh *mesh)
{
  sd_solution *s = calloc(1, sizeof *s);
  if (!s)
    return NULL;
  s->mesh = mesh;
  s->sin_theta = 1.0;
  s->unknowns = mesh->n;
  s->p = calloc(mesh->n, sizeof(double));
  s->P = calloc(mesh->npanels + 1, sizeof(double));
  s->dp = calloc(mesh->n + 1, sizeof(double)); /* + 1: alpha, bordered */
  if (!s->p || !s->P || !s->dp) {
    sd_solution_free(s);
    return NULL;
  }
  return s;
}

void sd_solution_free(sd_solution *s)
{
  if (!s)
    return;
  sd_lens_free(&s->lens);
  free(s->p);
  free(s->P);
  free(s->dp);
  free(s);
}

/* with Kmat, the kernel part of the row goes there and Amat keeps the
 * running integral alone (the nonlinear model needs the two apart) */
static void split_kernel_part(double *Kmat, size_t at, double *a, size_t n)
{
  if (!Kmat)
    return;
  for (size_t m = 0; m < n; m++) {
    Kmat[at + m] = a[m];
    a[m] = 0.0;
  }
}

/* the running integral P(X) = Int_0^X p (or Q = Int_0^r p s ds, axi) on
 * panel j of a row whose node X lies in panel pi: whole panels before it,
 * part of its own, nothing after */
static void add_running(const sd_mesh *mesh, size_t j, size_t pi, double X,
                        int axi, double *a, double *r, sd_kernel_workspace *ws)
{
  size_t n = mesh->prule[j]->order, o = mesh->start[j];
  const double *u = mesh->u + o, *w = mesh->w + o;
  if (j < pi) {
    for (size_t m = 0; m < n; m++)
      a[m] += w[m] * (axi ? 1.0 + u[m] : 1.0);
  } else if (j == pi) {
    sd_kernel_running_weights(mesh, j, X, r, ws);
    for (size_t m = 0; m < n; m++)
      a[m] += r[m] * (axi ? 1.0 + u[m] : 1.0);
  }
}

/* the panel that holds node i */
static size_t node_panel(const sd_mesh *mesh, size_t i)
{
  size_t pi = 0;
  while (i >= mesh->start[pi + 1])
    pi++;
  return pi;
}

/* Row i of the collocation matrix is stored contiguously: Amat[i*M + col],
 * i.e. the transpose in LAPACK's column-major order (solved with trans T).
 * The rows are independent: with OpenMP they are shared among threads,
 * each with its own kernel workspace (a sweep's threads run this serially). */
typedef struct {
  const sd_mesh *mesh;
  int axi;
  double k_wet, k_dry, width;
  const sd_singular *sg;
  const sd_lens *lens;
  double *Amat, *Kmat, *b, *scol;
  int M;
} rows_job;

/* row i's entry of the split-off singular column (assemble: scol), if
 * asked for: its running-integral and kernel parts apart with Kmat, else
 * their sum */
static void singular_column(const rows_job *jb, size_t i, double run, double ker)
{
  if (!jb->scol)
    return;
  if (jb->Kmat) {
    jb->scol[i] = run;
    jb->scol[jb->mesh->n + i] = ker;
  } else {
    jb->scol[i] = run + ker;
  }
}

/* Axisymmetric row i: Q(r) - G r S Int dG/dr(r, s) p(s) ds = F(r), with
 * Q = Int_0^r p s ds; gs = G S of the side (k = 3 G S / 2 passed in). */
static int axi_row(const rows_job *jb, size_t i, sd_kernel_workspace *ws, void *qw)
{
  const sd_mesh *mesh = jb->mesh;
  const sd_singular *sg = jb->sg;
  size_t np = mesh->npanels, pi = node_panel(mesh, i);
  int M = jb->M, status = SD_SUCCESS;
  double dg[SD_MAX_ORDER], r[SD_MAX_ORDER];
  double X = mesh->u[i], x = 1.0 + X;
  double gs = (X < 0.0 ? jb->k_wet : jb->k_dry) / 1.5;
  double *row = jb->Amat ? jb->Amat + (size_t)M * i : NULL;
  for (size_t j = 0; jb->Amat && j < np; j++) {
    size_t n = mesh->prule[j]->order, o = mesh->start[j];
    double *a = row + o;
    sd_ring_panel_weights(mesh, j, X, dg, NULL, ws);
    for (size_t m = 0; m < n; m++)
      a[m] = -gs * x * dg[m];
    split_kernel_part(jb->Kmat, (size_t)M * i + o, a, n);
    add_running(mesh, j, pi, X, 1, a, r, ws);
  }
  if (!jb->b)
    return status;
  jb->b[i] = sd_line_force_cumulative_axi(X, jb->width);
  if (sg->alpha != 0.0 || jb->scol) {
    /* the split-off singular traction alpha s(r - 1) moves to the right;
     * a quadrature that misses its tolerance fails the solve: the
     * right-hand side would be wrong, not just less accurate */
    double D = 0.0;
    if (sd_singular_transforms_axi(sg, X, NULL, &D, qw))
      status = SD_EMAXITER;
    double run = sd_singular_running_axi(sg, X), ker = -gs * x * D;
    jb->b[i] -= sg->alpha * (run + ker);
    singular_column(jb, i, run, ker);
  }
  if (jb->lens && jb->lens->on)
    jb->b[i] -= sd_lens_forcing(jb->lens, X, 1.5 * gs);
  return status;
}

/* 2D row i: P(x) + k Hilb[p](x) = F(x), with the even image; panel pairs
 * far from both the target and its image take a fused loop */
static int plane_row(const rows_job *jb, size_t i, sd_kernel_workspace *ws)
{
  const sd_mesh *mesh = jb->mesh;
  const sd_singular *sg = jb->sg;
  size_t np = mesh->npanels, pi = node_panel(mesh, i);
  int M = jb->M;
  double c[SD_MAX_ORDER], r[SD_MAX_ORDER];
  double X = mesh->u[i], Ximg = -2.0 - X;
  /* the solid tension, and so k = 3 S G / 2, of the side the node is on */
  double k = X < 0.0 ? jb->k_wet : jb->k_dry, kp = k / M_PI;
  double *row = jb->Amat ? jb->Amat + (size_t)M * i : NULL;
  for (size_t j = 0; jb->Amat && j < np; j++) {
    size_t n = mesh->prule[j]->order, o = mesh->start[j];
    double *a = row + o;
    const double *u = mesh->u + o, *w = mesh->w + o;
    double len = mesh->ub[j] - mesh->ua[j];
    double dx = X > mesh->ub[j] ? X - mesh->ub[j] : mesh->ua[j] - X;
    double di = mesh->ua[j] - Ximg; /* the image lies at x <= 0 */
    if (dx >= len && di >= len) {
      /* 1/(x - y) + 1/(x + y) with x + y = 2 + X + u */
      for (size_t m = 0; m < n; m++)
        a[m] = kp * w[m] * (1.0 / (X - u[m]) + 1.0 / (2.0 + X + u[m]));
    } else {
      sd_kernel_panel_weights(mesh, j, X, c, NULL, ws);
      for (size_t m = 0; m < n; m++)
        a[m] = kp * c[m];
      sd_kernel_panel_weights(mesh, j, Ximg, c, NULL, ws);
      for (size_t m = 0; m < n; m++)
        a[m] -= kp * c[m];
    }
    split_kernel_part(jb->Kmat, (size_t)M * i + o, a, n);
    add_running(mesh, j, pi, X, 0, a, r, ws);
  }
  if (!jb->b)
    return SD_SUCCESS;
  int sing = sg->alpha != 0.0 || jb->scol;
  double run = sing ? sd_singular_running(sg, X) : 0.0;
  double ker = sing ? k * sd_singular_hilbert(sg, X) : 0.0;
  jb->b[i] = sd_line_force_cumulative(X, jb->width) - sg->alpha * (run + ker);
  if (jb->lens && jb->lens->on) /* the lens traction, cut at the mesh's end */
    jb->b[i] -= sd_lens_forcing(jb->lens, X, k) - k * sd_lens_tail_hilbert(jb->lens, X);
  singular_column(jb, i, run, ker);
  return SD_SUCCESS;
}

/* scol (may be NULL): the row's part of the split-off singular traction per
 * unit alpha, for a system that has alpha as an unknown (bordered); with
 * Kmat its running-integral part in scol[0..N-1], its kernel part in
 * scol[N..2N-1] */
static int assemble(const sd_mesh *mesh, int axi, double k_wet, double k_dry, double width,
                    const sd_singular *sg, const sd_lens *lens, double *Amat,
                    double *Kmat, double *b, double *scol, int M)
{
  rows_job jb = {mesh, axi, k_wet, k_dry, width, sg, lens, Amat, Kmat, b, scol, M};
  long N = (long)mesh->n;
  int status = SD_SUCCESS;
  int need_q = axi && b && (sg->alpha != 0.0 || scol);
  /* once, before the threads: failures come back as codes; the caller's
   * handler is back when the rows are done */
  gsl_error_handler_t *old = gsl_set_error_handler_off();
#pragma omp parallel if (N > 400 && sd_threads_fit(2))
  {
    sd_kernel_workspace *ws = sd_kernel_workspace_alloc(mesh->order);
    gsl_integration_workspace *qw = need_q ? gsl_integration_workspace_alloc(1000) : NULL;
    int mine = !ws || (need_q && !qw) ? SD_ENOMEM : SD_SUCCESS;
#pragma omp for schedule(dynamic, 16)
    for (long i = 0; i < N; i++) {
      if (mine)
        continue;
      int st = axi ? axi_row(&jb, (size_t)i, ws, qw) : plane_row(&jb, (size_t)i, ws);
      if (st)
        mine = st;
    }
    if (mine) {
#pragma omp critical
      status = mine;
    }
    if (qw)
      gsl_integration_workspace_free(qw);
    sd_kernel_workspace_free(ws);
  }
  gsl_set_error_handler(old);
  return status;
}


/* Amat or b may be NULL: the rows without the right-hand side (whose
 * axisymmetric singular part costs a quadrature per row), or the
 * right-hand side alone */
int sd_assemble_mesh(const sd_assembly_ctx *ctx, const sd_mesh *mesh,
                     double *Amat, double *b)
{
  return assemble(mesh, ctx->axi, ctx->k_wet, ctx->k_dry, ctx->width, ctx->sg,
                  ctx->lens, Amat, NULL, b, NULL, (int)mesh->n);
}

/* the right-hand side alone, and with scol (may be NULL) the split-off
 * singular column per unit alpha of a bordered system */
int sd_assemble_rhs(const sd_assembly_ctx *ctx, const sd_mesh *mesh, double *b,
                    double *scol)
{
  return assemble(mesh, ctx->axi, ctx->k_wet, ctx->k_dry, ctx->width, ctx->sg,
                  ctx->lens, NULL, NULL, b, scol, (int)mesh->n);
}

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

/* --assembly auto: the cost model.  Dense LU costs about N^3 / 3 flops at
 * the machine's rate; the sparse path keeps 74 to 97 % of the entries
 * (doc/model.md, README) and UMFPACK on a matrix that dense is slower than
 * LAPACK at every size measured (bench), so auto means dense. */
int sd_assembly_choice(const sd_scene *scene, size_t N)
{
  (void)N;
  return scene->assembly == SD_ASSEMBLY_SPARSE ? SD_ASSEMBLY_SPARSE : SD_ASSEMBLY_DENSE;
}

/* Row and column equilibration of the row-stored M x M matrix in place
 * (LAPACK dgeequ on B = A^T): rs scales the rows of B (columns of A), cs
 * its columns (rows of A), A~_ij = cs_i a_ij rs_j; A x = b becomes
 * A~ y = cs b, x = rs y.  Shared by the dense and the sparse path. */
int sd_equilibrate(double *Amat, int M, double *rs, double *cs)
{
  int info = 0;
  double rowcnd, colcnd, amax;
  dgeequ_(&M, &M, Amat, &M, rs, cs, &rowcnd, &colcnd, &amax, &info);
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
 * the last correction goes to corr (may be NULL) */
int sd_dense_resolve(const double *Amat, double *b, int M,
                     sd_system_workspace *sws, double *corr)
{
  int info = 0, one = 1;
  double *rs = sws->rs, *cs = sws->cs, *d = sws->work, *bc = sws->bcopy;
  double last = INFINITY;
  for (int i = 0; i < M; i++)
    b[i] *= cs[i];
  memcpy(bc, b, (size_t)M * sizeof(double));
  dgetrs_("T", &M, &one, Amat, &M, sws->ipiv, b, &M, &info, 1);
  if (info != 0)
    return SD_ESING; /* LAPACK refused the factors: the solve failed */
  for (int it = 0; it < 10; it++) {
    residual_extended(sws->Acopy, (size_t)M, bc, b, d);
    dgetrs_("T", &M, &one, Amat, &M, sws->ipiv, d, &M, &info, 1);
    if (info != 0)
      return SD_ESING;
    double yn = 0.0, dn = 0.0;
    for (int j = 0; j < M; j++) {
      b[j] += d[j];
      yn = fmax(yn, fabs(b[j]));
      dn = fmax(dn, fabs(d[j]));
    }
    if (!(dn > 1e-16 * yn) || !(dn < 0.5 * last))
      break;
    last = dn;
  }
  for (int j = 0; j < M; j++) {
    b[j] *= rs[j];
    if (corr)
      corr[j] = rs[j] * d[j];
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
 * to 3e-14.  When corr is not NULL it receives the last correction in the
 * unknowns of A (N entries): the caller reads from it what the rounding
 * costs its reported numbers (LAPACK's dgerfs bound, eps n / rcond in
 * effect, was 1e-5 for scenes accurate to 1e-12, so a bound cannot serve).
 * A is overwritten; sws gives the scratch. */
int sd_dense_solve(double *Amat, double *b, int M, sd_system_workspace *sws,
                   double *rcond, double *corr)
{
  int info = 0;
  double *work = sws->work;
  if (sd_equilibrate(Amat, M, sws->rs, sws->cs))
    return SD_ESING;
  double anorm = dlange_("1", &M, &M, Amat, &M, work, 1);
  memcpy(sws->Acopy, Amat, (size_t)M * M * sizeof(double));
  dgetrf_(&M, &M, Amat, &M, sws->ipiv, &info);
  if (info != 0)
    return SD_ESING;
  dgecon_("1", &M, Amat, &M, &anorm, rcond, work, sws->iwork, &info, 1);
  if (info != 0 || !(*rcond > 0.0))
    return SD_ESING; /* refused, or exactly singular in the estimate */
  return sd_dense_resolve(Amat, b, M, sws, corr); /* dgecon is done with work */
}

/* the running integral of the smooth part at the panel ends */
void sd_solution_running_ends(sd_solution *sol)
{
  const sd_mesh *mesh = sol->mesh;
  sol->P[0] = 0.0;
  for (size_t j = 0; j < mesh->npanels; j++) {
    double s = 0.0;
    for (size_t m = mesh->start[j]; m < mesh->start[j + 1]; m++)
      s += mesh->w[m] * sol->p[m] * (sol->geometry == SD_GEOMETRY_AXI ? 1.0 + mesh->u[m] : 1.0);
    sol->P[j + 1] = sol->P[j] + s;
  }
  sd_solution_far_offset(sol);
}

#ifndef SD_AXI_LOG_B
#define SD_AXI_LOG_B 8.0
#endif
static void solution_scene(const sd_scene *scene, sd_solution *sol)
{
  sd_scene_tensions(scene, &sol->G_wet, &sol->G_dry);
  sol->softness = scene->softness;
  sol->geometry = scene->geometry;
  sol->gamma_ratio = scene->gamma_ratio;
  sol->width = scene->width;
  sd_singular_set(&sol->sing, scene->softness, scene->gamma_ratio, scene->width);
  sd_lens_free(&sol->lens);
  sd_lens_set(&sol->lens, scene, 1.0 + sol->mesh->ub[sol->mesh->npanels - 1]);
  if (sol->lens.on)
    sol->sing.alpha = 0.0; /* the lens carries the contact line's log */
  if (sol->lens.on && sol->lens.axi && scene->width > 0.0) {
    /* axisymmetric, A > 0: the lens is the Dirac one (lens.c), whose log at
     * the contact line the smoothed traction does not have: the split-off
     * singular traction takes it back, -coef ln|u| + coef s(u) is smooth,
     * and what the solve looks for varies on the scale A only */
    sd_singular_set(&sol->sing, scene->softness, scene->gamma_ratio, 0.0);
    sol->sing.alpha = sol->lens.coef;
    /* on the scale A: a wider s would add heights O(c b) that the solve
     * must cancel */
    sol->sing.b = fmin(sol->sing.b, SD_AXI_LOG_B * scene->width);
  }
}

/* The two parts of the rows apart (R: running integral, K: kernel) and the
 * forcing F, so that the linear system is (R + K) p1 = F; with A = 0 also
 * the two parts of the split-off singular column in scol (2N, may be NULL:
 * then A > 0 is assumed) */
int sd_assemble_parts(const sd_scene *scene, sd_solution *sol, double *R,
                      double *K, double *F, double *scol)
{
  const sd_mesh *mesh = sol->mesh;
  solution_scene(scene, sol);
  if (sol->lens.failed)
    return SD_ENOMEM;
  double S = scene->softness;
  if (scol)
    sol->sing.alpha = 0.0; /* F without the singular part; alpha is solved */
  return assemble(mesh, sol->geometry == SD_GEOMETRY_AXI, 1.5 * S * sol->G_wet,
                  1.5 * S * sol->G_dry, scene->width, &sol->sing, &sol->lens, R, K, F,
                  scol, (int)mesh->n);
}

/* The continuity row of the bordered system: p_r(0-) = p_r(0+), the
 * interpolants of the two panels that meet at the contact line, so that
 * the smooth part carries no log singularity and alpha takes all of it */
int sd_continuity_row(const sd_mesh *mesh, double *row)
{
  double L[SD_MAX_ORDER];
  int found = 0;
  for (size_t j = 0; j < mesh->npanels; j++) {
    double sign = mesh->ub[j] == 0.0 ? -1.0 : (mesh->ua[j] == 0.0 ? 1.0 : 0.0);
    if (sign == 0.0)
      continue;
    found++;
    /* u = 0 is the panel's end t = -sign */
    size_t n = mesh->prule[j]->order, o = mesh->start[j];
    sd_rule_lagrange(mesh->prule[j], -sign, L);
    for (size_t q = 0; q < n; q++)
      row[o + q] = sign * L[q];
  }
  return found == 2 ? SD_SUCCESS : SD_EINVAL;
}

/* A Dirac contact line between unequal tensions: the log coefficient alpha
 * depends on the running force at the contact line (the jump of k Hilb[p]
 * is 1 there, k jumping too), so it joins the unknowns, with the
 * continuity of the smooth part as its equation (a bordered system) */
static int is_bordered(const sd_scene *scene)
{
  double Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  return scene->width == 0.0 && Gw != Gd;
}

/* the compression of the graded levels (compress.c) for this scene and
 * mesh, or NULL: the fine system is solved */
static sd_compress *compression_for(const sd_scene *scene, const sd_mesh *mesh)
{
  if (scene->nonlinear || scene->compression != SD_COMPRESSION_AUTO ||
      sd_assembly_choice(scene, mesh->n) != SD_ASSEMBLY_DENSE)
    return NULL;
  return sd_compress_alloc(mesh, is_bordered(scene));
}

size_t sd_system_size(const sd_scene *scene, const sd_mesh *mesh)
{
  sd_compress *cz = compression_for(scene, mesh);
  size_t n = cz ? sd_compress_unknowns(cz) : mesh->n + 1;
  sd_compress_free(cz);
  return n;
}

int sd_solve_linear(const sd_scene *scene, sd_solution *sol,
                    sd_system_workspace *sws)
{
  const sd_mesh *mesh = sol->mesh;
  size_t N = mesh->n;
  double S = scene->softness;
  solution_scene(scene, sol);
  if (sol->lens.failed)
    return SD_ENOMEM;
  int bordered = is_bordered(scene);
  size_t Nb = N + (bordered ? 1 : 0);
  int M = (int)Nb;
  sd_compress *cz = compression_for(scene, mesh);
  size_t need = cz ? sd_compress_unknowns(cz) : Nb;
  sd_system_workspace *own = NULL;
  if (!sws || sws->nmax < need)
    sws = own = sd_system_workspace_alloc(need);
  double *scol = bordered && !cz ? malloc(N * sizeof(double)) : NULL;
  int status = SD_SUCCESS;
  if (!sws || (bordered && !cz && !scol)) {
    status = SD_ENOMEM;
    goto done;
  }
  sol->unknowns = need;
  /* the factorization's matrices and OpenBLAS's buffer must fit (memory.c) */
  if (sd_blas_reserve(3.0 * 8.0 * (double)need * (double)need)) {
    status = SD_ENOMEM;
    goto done;
  }
  if (bordered)
    sol->sing.alpha = 0.0; /* b = F; alpha is solved for with the traction */
  if (cz) {
    /* the graded levels compressed; the traction comes back on the fine
     * nodes (bordered: alpha from the continuity of two solutions) */
    sd_assembly_ctx ctx = {sol->geometry == SD_GEOMETRY_AXI, 1.5 * S * sol->G_wet,
                           1.5 * S * sol->G_dry, scene->width, &sol->sing, &sol->lens};
    double alpha = 0.0;
    sol->dp[N] = 0.0;
    status = sd_compress_solve(cz, &ctx, sws, sol->p, sol->dp, &alpha, &sol->rcond,
                               &sol->seconds_assembly, &sol->seconds_factor);
    if (status)
      goto done;
    if (bordered)
      sol->sing.alpha = alpha;
    sol->nonzeros = need * need;
    goto finish;
  }
  double *Amat = sws->Amat, *b = sws->b;
  double t0 = sd_clock();
  status = assemble(mesh, sol->geometry == SD_GEOMETRY_AXI, 1.5 * S * sol->G_wet, 1.5 * S * sol->G_dry, scene->width,
                    &sol->sing, &sol->lens, Amat, NULL, b, scol, M);
  if (!status && bordered) {
    for (size_t i = 0; i < N; i++)
      Amat[Nb * i + N] = scol[i];
    double *last = Amat + Nb * N;
    for (size_t j = 0; j < Nb; j++)
      last[j] = 0.0;
    status = sd_continuity_row(mesh, last);
    b[N] = 0.0;
  }
  sol->seconds_assembly = sd_clock() - t0;
  t0 = sd_clock();
  if (status)
    goto done;
  if (!bordered && sd_assembly_choice(scene, N) == SD_ASSEMBLY_SPARSE) {
    status = sd_sparse_solve(Amat, b, M, scene->tol, sws, &sol->rcond,
                             sol->dp, &sol->nonzeros, &sol->refinements);
  } else {
    status = sd_dense_solve(Amat, b, M, sws, &sol->rcond, sol->dp);
    sol->nonzeros = Nb * Nb;
  }
  sol->seconds_factor = sd_clock() - t0;
  if (status)
    goto done;
  memcpy(sol->p, b, N * sizeof(double));
  if (bordered)
    sol->sing.alpha = b[N]; /* column N */
finish:
  for (size_t j = 0; j < N; j++)
    if (!isfinite(sol->p[j])) {
      status = SD_ENAN;
      goto done;
    }
  sd_solution_running_ends(sol);
done:
  if (!status)
    sd_blas_mapped();
  sd_compress_free(cz);
  free(scol);
  sd_system_workspace_free(own);
  return status;
}
