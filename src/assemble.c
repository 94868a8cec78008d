/* assemble.c: the rows of the integrated traction equation (system.c's
 * head comment, doc/model.md "Unknown p"), collocated at the nodes of a
 * mesh: P + k Hilb[p] = F (2D) or Q - G r S D[p] = F (axisymmetric), the
 * split-off singular column, the continuity row of a bordered system, and
 * the scene's part of a solution (tensions, singular part, lens).  In
 * parallel over rows (OpenMP) for large systems (SD_PARALLEL_ROWS).  Below the linear and the nonlinear solves
 * and the compression, which call it; calls only the kernels and the
 * solution's evaluations.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "assemble.h"
#include "lapack.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#ifdef _OPENMP
#include <omp.h>
#endif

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
 * panel j of a row whose node X lies in panel own_panel: whole panels
 * before it, part of its own, nothing after */
static void add_running(const sd_mesh *mesh, size_t j, size_t own_panel, double X,
                        int axi, double *a, double *r, sd_kernel_workspace *ws)
{
  size_t n = mesh->prule[j]->order, o = mesh->start[j];
  const double *u = mesh->u + o, *w = mesh->w + o;
  if (j < own_panel) {
    for (size_t m = 0; m < n; m++)
      a[m] += w[m] * (axi ? 1.0 + u[m] : 1.0);
  } else if (j == own_panel) {
    sd_kernel_running_weights(mesh, j, X, r, ws);
    for (size_t m = 0; m < n; m++)
      a[m] += r[m] * (axi ? 1.0 + u[m] : 1.0);
  }
}

/* the panel that holds node i */
static size_t node_panel(const sd_mesh *mesh, size_t i)
{
  size_t panel = 0;
  while (i >= mesh->start[panel + 1])
    panel++;
  return panel;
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
  double thickness; /* the layer's T, INFINITY for the half-space */
  double reach;     /* beyond it the layer's kernel is dropped */
} rows_job;

/* row i's entry of the split-off singular column (assemble: scol), if
 * asked for: its running-integral and kernel parts apart with Kmat, else
 * their sum */
static void singular_column(const rows_job *job, size_t i, double run, double ker)
{
  if (!job->scol)
    return;
  if (job->Kmat) {
    job->scol[i] = run;
    job->scol[job->mesh->n + i] = ker;
  } else {
    job->scol[i] = run + ker;
  }
}

/* Axisymmetric row i: Q(r) - G r S Int dG/dr(r, s) p(s) ds = F(r), with
 * Q = Int_0^r p s ds; gs = G S of the side (k = 3 G S / 2 passed in). */
static int axi_row(const rows_job *job, size_t i, sd_kernel_workspace *ws, void *qw,
                   sd_layer_ring_panel *rw)
{
  const sd_mesh *mesh = job->mesh;
  const sd_singular *sg = job->sg;
  size_t np = mesh->npanels, own_panel = node_panel(mesh, i);
  int M = job->M, status = SD_SUCCESS;
  double dg[SD_MAX_ORDER], r[SD_MAX_ORDER];
  double X = mesh->u[i], x = 1.0 + X;
  double gs = (X < 0.0 ? job->k_wet : job->k_dry) / 1.5;
  double *row = job->Amat ? job->Amat + (size_t)M * i : NULL;
  for (size_t j = 0; job->Amat && j < np; j++) {
    size_t n = mesh->prule[j]->order, o = mesh->start[j];
    double *a = row + o;
    /* a layer: G_T = G + D_T, nothing where the panel is 50 T off the
     * target (G_T vanishes there to e^-40, layer_ring.c) */
    double wD[SD_MAX_ORDER], wdD[SD_MAX_ORDER];
    int vanish = 0;
    if (rw) {
      int st = sd_layer_ring_panel_weights(mesh, j, X, job->thickness, wD, wdD, &vanish, rw);
      if (st)
        return st;
    }
    if (!vanish)
      sd_ring_panel_weights(mesh, j, X, dg, NULL, ws);
    for (size_t m = 0; m < n; m++) /* (half-space: the cache's K times gs, to the bit) */
      a[m] = vanish ? 0.0 : -gs * (x * (rw ? dg[m] + wdD[m] : dg[m]));
    split_kernel_part(job->Kmat, (size_t)M * i + o, a, n);
    add_running(mesh, j, own_panel, X, 1, a, r, ws);
  }
  if (!job->b)
    return status;
  job->b[i] = sd_line_force_cumulative_axi(X, job->width);
  if (sg->alpha != 0.0 || job->scol) {
    /* the split-off singular traction alpha s(r - 1) moves to the right;
     * a quadrature that misses its tolerance fails the solve: the
     * right-hand side would be wrong, not just less accurate */
    double D = 0.0, dD = 0.0;
    if (sd_singular_transforms_axi(sg, X, NULL, &D, qw))
      status = SD_EMAXITER;
    if (rw) {
      /* a layer: G_T = G + D_T, the change's transform too */
      int st = sd_layer_ring_singular(sg, X, job->thickness, NULL, &dD, rw);
      if (st)
        return st;
      D += dD;
    }
    double run = sd_singular_running_axi(sg, X), ker = -gs * x * D;
    job->b[i] -= sg->alpha * (run + ker);
    singular_column(job, i, run, ker);
  }
  if (job->lens && job->lens->on)
    job->b[i] -= sd_lens_forcing(job->lens, X, 1.5 * gs);
  return status;
}

/* The layer's kernel part of a 2D row for one target Z (the node or its
 * image) and panel j, per unit -2k/3: the weights of the layer's whole
 * slope kernel g_T' (layer_panel.c); nothing beyond the layer's reach,
 * where g_T' is exponentially small */
static int layer_target(const sd_mesh *mesh, size_t j, double Z, double T, double reach,
                        double *wgd, sd_kernel_workspace *ws, sd_layer_panel *lw)
{
  if (sd_layer_panel_gap(mesh, j, Z) > reach) {
    for (size_t m = 0; m < mesh->prule[j]->order; m++)
      wgd[m] = 0.0;
    return SD_SUCCESS;
  }
  return sd_layer_panel_weights(mesh, j, Z, T, NULL, wgd, ws, lw);
}

/* 2D row i: P(x) + k Hilb[p](x) = F(x), with the even image; panel pairs
 * far from both the target and its image take a fused loop (lw: a layer's
 * workspace, NULL for the half-space) */
static int plane_row(const rows_job *job, size_t i, sd_kernel_workspace *ws,
                     sd_layer_panel *lw)
{
  const sd_mesh *mesh = job->mesh;
  const sd_singular *sg = job->sg;
  size_t np = mesh->npanels, own_panel = node_panel(mesh, i);
  int M = job->M;
  double c[SD_MAX_ORDER], ci[SD_MAX_ORDER], r[SD_MAX_ORDER];
  double X = mesh->u[i], Ximg = -2.0 - X;
  /* the solid tension, and so k = 3 S G / 2, of the side the node is on */
  double k = X < 0.0 ? job->k_wet : job->k_dry, k_over_pi = k / M_PI;
  double *row = job->Amat ? job->Amat + (size_t)M * i : NULL;
  for (size_t j = 0; job->Amat && j < np; j++) {
    size_t n = mesh->prule[j]->order, o = mesh->start[j];
    double *a = row + o;
    const double *u = mesh->u + o, *w = mesh->w + o;
    double len = mesh->ub[j] - mesh->ua[j];
    double gap = X > mesh->ub[j] ? X - mesh->ub[j] : mesh->ua[j] - X;
    double gap_image = mesh->ua[j] - Ximg; /* the image lies at x <= 0 */
    if (lw) {
      /* a layer: -(2k/3) Int p(y) (g_T'(x - y) + g_T'(x + y)) dy, with
       * x + y = -(Ximg - u) and g_T' odd */
      int st = layer_target(mesh, j, X, job->thickness, job->reach, c, ws, lw);
      if (!st)
        st = layer_target(mesh, j, Ximg, job->thickness, job->reach, ci, ws, lw);
      if (st)
        return st;
      for (size_t m = 0; m < n; m++)
        a[m] = -(2.0 * k / 3.0) * (c[m] - ci[m]);
    } else if (sd_kernel_far(mesh->prule[j], gap, len) && sd_kernel_far(mesh->prule[j], gap_image, len)) {
      /* 1/(x - y) + 1/(x + y) with x + y = 2 + X + u (elementwise: the
       * vector loop rounds as the scalar one) */
#pragma omp simd
      for (size_t m = 0; m < n; m++)
        a[m] = k_over_pi * (w[m] * (1.0 / (X - u[m]) + 1.0 / (2.0 + X + u[m])));
    } else {
      sd_kernel_panel_weights(mesh, j, X, c, NULL, ws);
      sd_kernel_panel_weights(mesh, j, Ximg, ci, NULL, ws);
      for (size_t m = 0; m < n; m++)
        a[m] = k_over_pi * (c[m] - ci[m]);
    }
    /* (k / pi times the kernel's weights: the cache's R + s K to the bit) */
    split_kernel_part(job->Kmat, (size_t)M * i + o, a, n);
    add_running(mesh, j, own_panel, X, 0, a, r, ws);
  }
  if (!job->b)
    return SD_SUCCESS;
  int sing = sg->alpha != 0.0 || job->scol;
  double run = sing ? sd_singular_running(sg, X) : 0.0;
  double ker = sing ? k * sd_singular_hilbert(sg, X) : 0.0;
  if (sing && lw) {
    /* a layer: the split-off traction's remainder transform too */
    double rs = 0.0;
    int st = sd_layer_singular(sg, X, job->thickness, NULL, &rs, lw);
    if (st)
      return st;
    ker -= (2.0 * k / 3.0) * rs;
  }
  job->b[i] = sd_line_force_cumulative(X, job->width) - sg->alpha * (run + ker);
  if (job->lens && job->lens->on) /* the lens traction, cut at the mesh's end */
    job->b[i] -= sd_lens_forcing(job->lens, X, k) - k * sd_lens_tail_hilbert(job->lens, X);
  singular_column(job, i, run, ker);
  return SD_SUCCESS;
}

/* Rows in parallel from this many on: below, a second thread cost more
 * than it saved (measured on 2 shared cores, in process: 12 against 9 ms
 * at 845 rows, 70 against 71 ms at 2100; a row costs about 30 us there) */
#define SD_PARALLEL_ROWS 2000

/* the threads a parallel region of the calling thread would have */
static int team_size(void)
{
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/* scol (may be NULL): the row's part of the split-off singular traction per
 * unit alpha, for a system that has alpha as an unknown (bordered); with
 * Kmat its running-integral part in scol[0..N-1], its kernel part in
 * scol[N..2N-1] */
int sd_assemble_rows(const sd_mesh *mesh, int axi, double k_wet, double k_dry, double width,
                     double thickness, const sd_singular *sg, const sd_lens *lens,
                     double *Amat, double *Kmat, double *b, double *scol, int M)
{
  rows_job job = {mesh, axi, k_wet, k_dry, width, sg, lens, Amat, Kmat, b, scol, M,
                  thickness, sd_layer_reach(thickness, fmax(k_wet, k_dry))};
  long N = (long)mesh->n;
  int status = SD_SUCCESS;
  int layer = !isinf(thickness);
  /* on a layer the right-hand side has no lens (its layer transforms are
   * not provided: lens.c keeps it off there) */
  if (layer && b && lens && lens->on)
    return SD_ENOTIMPL;
  int need_q = axi && b && (sg->alpha != 0.0 || scol);
  /* once, before the threads: failures come back as codes; the caller's
   * handler is back when the rows are done */
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  /* (an axisymmetric layer's row costs 1 to 4 ms: in parallel from 100
   * rows on) */
  long parallel_rows = layer && axi ? 100 : SD_PARALLEL_ROWS;
#pragma omp parallel if (N >= parallel_rows && sd_threads_fit(team_size()))
  {
    sd_kernel_workspace *ws = sd_kernel_workspace_alloc(mesh->order);
    gsl_integration_workspace *qw = need_q ? gsl_integration_workspace_alloc(1000) : NULL;
    sd_layer_panel *lw = layer && !axi ? sd_layer_panel_alloc() : NULL;
    sd_layer_ring_panel *rw = layer && axi ? sd_layer_ring_panel_alloc() : NULL;
    int mine = !ws || (need_q && !qw) || (layer && !lw && !rw) ? SD_ENOMEM : SD_SUCCESS;
#pragma omp for schedule(dynamic, 16)
    for (long i = 0; i < N; i++) {
      if (mine)
        continue;
      int st = axi ? axi_row(&job, (size_t)i, ws, qw, rw) : plane_row(&job, (size_t)i, ws, lw);
      if (st)
        mine = st;
    }
    if (mine) {
#pragma omp critical
      status = mine;
    }
    if (qw)
      gsl_integration_workspace_free(qw);
    sd_layer_panel_free(lw);
    sd_layer_ring_panel_free(rw);
    sd_kernel_workspace_free(ws);
  }
  sd_gsl_quiet_end(old);
  return status;
}


/* Amat or b may be NULL: the rows without the right-hand side (whose
 * axisymmetric singular part costs a quadrature per row), or the
 * right-hand side alone */
int sd_assemble_mesh(const sd_assembly_ctx *ctx, const sd_mesh *mesh,
                     double *Amat, double *b)
{
  return sd_assemble_rows(mesh, ctx->axi, ctx->k_wet, ctx->k_dry, ctx->width,
                          ctx->thickness, ctx->sg, ctx->lens, Amat, NULL, b, NULL,
                          (int)mesh->n);
}

/* ---- the cache of rows apart from the scene (assemble.h) */
#define CACHE_MESHES 4

typedef struct {
  int axi;
  size_t npanels, n;
  double *ua, *ub;   /* the mesh's panels */
  int *order;
  double *R, *K;     /* n x n each */
  unsigned long used; /* the cache's clock at the last use */
} cache_entry;

struct sd_assembly_cache {
  cache_entry e[CACHE_MESHES];
  unsigned long clock;
};

sd_assembly_cache *sd_assembly_cache_alloc(void)
{
  return calloc(1, sizeof(sd_assembly_cache));
}

static void entry_clear(cache_entry *e)
{
  free(e->ua); free(e->ub); free(e->order); free(e->R); free(e->K);
  memset(e, 0, sizeof *e);
}

void sd_assembly_cache_free(sd_assembly_cache *cache)
{
  if (!cache)
    return;
  for (int i = 0; i < CACHE_MESHES; i++)
    entry_clear(&cache->e[i]);
  free(cache);
}

static int entry_is(const cache_entry *e, int axi, const sd_mesh *m)
{
  if (!e->R || e->axi != axi || e->npanels != m->npanels || e->n != m->n)
    return 0;
  for (size_t j = 0; j < m->npanels; j++)
    if (e->ua[j] != m->ua[j] || e->ub[j] != m->ub[j] ||
        e->order[j] != (int)m->prule[j]->order)
      return 0;
  return 1;
}

/* the k of the rows' unit kernel part: k / pi multiplies the 2D kernel,
 * G S = k / 1.5 the axisymmetric one */
static double kernel_unit(int axi)
{
  return axi ? 1.5 : M_PI;
}

/* R + s K into Amat, s per row from the side of its node */
static void rows_from_parts(const cache_entry *e, const sd_assembly_ctx *ctx,
                            const sd_mesh *m, double *Amat)
{
  size_t N = m->n;
  double unit = kernel_unit(ctx->axi);
  for (size_t i = 0; i < N; i++) {
    double s = (m->u[i] < 0.0 ? ctx->k_wet : ctx->k_dry) / unit;
    const double *r = e->R + i * N, *k = e->K + i * N;
    double *a = Amat + i * N;
    for (size_t q = 0; q < N; q++)
      a[q] = r[q] + s * k[q];
  }
}

int sd_assemble_mesh_cached(const sd_assembly_ctx *ctx, const sd_mesh *mesh,
                            double *Amat, sd_assembly_cache *cache)
{
  /* (a layer's rows are truncated at a reach that depends on k: not kept) */
  if (!cache || !isinf(ctx->thickness))
    return sd_assemble_mesh(ctx, mesh, Amat, NULL);
  int axi = ctx->axi;
  cache->clock++;
  for (int i = 0; i < CACHE_MESHES; i++)
    if (entry_is(&cache->e[i], axi, mesh)) {
      cache->e[i].used = cache->clock;
      rows_from_parts(&cache->e[i], ctx, mesh, Amat);
      return SD_SUCCESS;
    }
  /* under an address-space limit memory kept counts against the solves'
   * headroom (memory.c): a new mesh is kept only with room to spare */
  size_t N = mesh->n, np = mesh->npanels;
  if (sd_address_headroom() < 1e9 + 8.0 * 2.0 * (double)N * (double)N * CACHE_MESHES)
    return sd_assemble_mesh(ctx, mesh, Amat, NULL);
  /* a new mesh: its parts in the least recently used slot */
  cache_entry *e = &cache->e[0];
  for (int i = 1; i < CACHE_MESHES; i++)
    if (cache->e[i].used < e->used)
      e = &cache->e[i];
  entry_clear(e);
  e->ua = malloc(np * sizeof(double));
  e->ub = malloc(np * sizeof(double));
  e->order = malloc(np * sizeof(int));
  e->R = malloc(N * N * sizeof(double));
  e->K = malloc(N * N * sizeof(double));
  if (!e->ua || !e->ub || !e->order || !e->R || !e->K) {
    entry_clear(e); /* no room to keep it: assembled as without a cache */
    return sd_assemble_mesh(ctx, mesh, Amat, NULL);
  }
  double unit = kernel_unit(axi);
  int status = sd_assemble_rows(mesh, axi, unit, unit, ctx->width, ctx->thickness, ctx->sg,
                                ctx->lens, e->R, e->K, NULL, NULL, (int)N);
  if (status) {
    entry_clear(e);
    return status;
  }
  for (size_t j = 0; j < np; j++) {
    e->ua[j] = mesh->ua[j];
    e->ub[j] = mesh->ub[j];
    e->order[j] = (int)mesh->prule[j]->order;
  }
  e->axi = axi;
  e->npanels = np;
  e->n = N;
  e->used = cache->clock;
  rows_from_parts(e, ctx, mesh, Amat);
  return SD_SUCCESS;
}

/* the right-hand side alone, and with scol (may be NULL) the split-off
 * singular column per unit alpha of a bordered system */
int sd_assemble_rhs(const sd_assembly_ctx *ctx, const sd_mesh *mesh, double *b,
                    double *scol)
{
  return sd_assemble_rows(mesh, ctx->axi, ctx->k_wet, ctx->k_dry, ctx->width,
                          ctx->thickness, ctx->sg, ctx->lens, NULL, NULL, b, scol,
                          (int)mesh->n);
}

/* Between unequal tensions k jumps at the contact line, and so does
 * Hilb[p] = (F - P)/k: the traction has a log singularity there, whose
 * coefficient alpha joins the unknowns with the continuity of the smooth
 * part as its row (a bordered system).  With A = 0 always (the Dirac line
 * force's log is there too); with A > 0 on soft solids, k_wet >= 1, with s
 * on the scale 8A (at S = 1e4, c = 0.5, A = 1e-4, tol 1e-8, graded only,
 * the estimate was 5.5e-7, and h(1) moved by 5e-6 with the grading depth;
 * bordered, 2.4e-11).  On stiff solids the log is weak, O(k), and the
 * graded mesh does as well (bordered, estimates rose from 1e-11 to 1e-10
 * at S = 1e-6). */
int sd_border_alpha(const sd_scene *scene)
{
  double Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  return Gw != Gd && (scene->width == 0.0 || 1.5 * scene->softness * Gw >= 1.0);
}

#ifndef SD_AXI_LOG_B
#define SD_AXI_LOG_B 8.0
#endif
void sd_solution_set_scene(const sd_scene *scene, sd_solution *sol)
{
  sd_scene_tensions(scene, &sol->G_wet, &sol->G_dry);
  sol->softness = scene->softness;
  sol->geometry = scene->geometry;
  sol->gamma_ratio = scene->gamma_ratio;
  sol->width = scene->width;
  sol->thickness = scene->thickness;
  sd_singular_set(&sol->sing, scene->softness, scene->gamma_ratio, scene->width);
  sd_lens_free(&sol->lens);
  sd_lens_set(&sol->lens, scene, 1.0 + sol->mesh->ub[sol->mesh->npanels - 1]);
  if (sol->lens.on)
    sol->sing.alpha = 0.0; /* the lens carries the contact line's log */
  if (scene->width > 0.0 && sd_border_alpha(scene))
    sol->sing.b = fmin(0.5, SD_AXI_LOG_B * scene->width);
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
 * forcing F, so that the linear system is (R + K) p1 = F; for a bordered
 * system also the two parts of the split-off singular column in scol (2N;
 * NULL when alpha is not an unknown) */
int sd_assemble_parts(const sd_scene *scene, sd_solution *sol, double *R,
                      double *K, double *F, double *scol)
{
  const sd_mesh *mesh = sol->mesh;
  sd_solution_set_scene(scene, sol);
  if (sol->lens.failed)
    return SD_ENOMEM;
  double S = scene->softness;
  if (scol)
    sol->sing.alpha = 0.0; /* F without the singular part; alpha is solved */
  return sd_assemble_rows(mesh, sol->geometry == SD_GEOMETRY_AXI, 1.5 * S * sol->G_wet,
                          1.5 * S * sol->G_dry, scene->width, scene->thickness, &sol->sing,
                          &sol->lens, R, K, F, scol, (int)mesh->n);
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

