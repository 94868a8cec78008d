/* compress.c: recursive compression of the graded levels round the contact
 * line (Helsing's RCIP, written as nested block eliminations).
 *
 * The mesh grades geometrically toward the contact line, ratio 2, from a
 * direct zone |u| <= d_1 (the force core, or the first panel at A = 0)
 * out to d_J <= 1/2: the breakpoints d_0 < d_1 < ... < d_J with
 * d_j >= 2 d_{j-1}.  Zone j (|u| <= d_j, every fine panel) is represented
 * on C_j: per side one Gauss panel of the mesh order over [0, d_{j-1}]
 * (interpolated) and the fine panel [d_{j-1}, d_j] itself.  Whatever lies
 * outside zone j sees the zone's inner part from at least d_{j-1} away,
 * over a length d_{j-1}: the kernels (1/(x-y), the running integral's
 * constant) are smooth there and their Legendre interpolants converge like
 * (3 + sqrt 8)^-n, so the fine system restricted to zone j acts on the
 * outside through
 *     R_j = Q_j M_j^-1 P_j  (4n x 4n),   y_j = Q_j M_j^-1 b_j,
 * P_j the interpolation from C_j to the fine nodes, Q_j = W_c^-1 P_j^T W_f
 * its weighted transpose (Q_j P_j = I exactly).  Adding the two panels
 * B = [d_j, d_{j+1}] is a 6n-point problem on C_j + B, with L its matrix
 * (assembled by system.c on that small mesh):
 *     U = R_j L_CB,  S = L_BB - L_BC U,
 *     R_b = [R_j + U S^-1 L_BC R_j, -U S^-1; -S^-1 L_BC R_j, S^-1],
 *     p_B = S^-1 (b_B - L_BC y_j),  y_b = (y_j - U p_B, p_B),
 * and R_{j+1} = Q_cb R_b P_cb, y_{j+1} = Q_cb y_b with P_cb the
 * interpolation from C_{j+1} to C_j + B.  The global system keeps the fine
 * panels outside zone J and C_J, its C rows replaced by
 *     p~_C + R_J M_CO p_O = y_J
 * (p~_C = Q_J p: what the outside sees of the zone).  The fine traction of
 * the zone is reconstructed level by level on the way back down (the field
 * from outside each zone interpolated from C_j), so everything read from
 * the solution works on the fine mesh as before.  The solved system has
 * the size of a mesh that stops at d_J: about 4n unknowns for all the
 * decades between the molecular width and the drop.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "compress.h"
#include "dynload.h"

/* row-major C (m x n) = A (m x k) B (k x n) + beta C, with row strides.
 * BLAS from its table (dynload.c): every product here follows an
 * sd_lu_factor that succeeded, which loaded it (SD_ENOLIB otherwise) */
static void mm_ld(int m, int n, int k, const double *A, int lda, const double *B,
                  int ldb, double beta, double *C, int ldc)
{
  double one = 1.0;
  if (m == 0 || n == 0)
    return;
  sd_lapack()->dgemm("N", "N", &n, &m, &k, &one, B, &ldb, A, &lda, &beta, C, &ldc, 1, 1);
}

static void mm(int m, int n, int k, const double *A, const double *B,
               double beta, double *C)
{
  mm_ld(m, n, k, A, k, B, n, beta, C, n);
}

/* the interpolation (nf x nc, row-major) from coarse panels (Gauss nodes of
 * order n on [ca, cb]; exact ones coincide with a fine panel) to the nodes
 * of the fine mesh; its weighted transpose Q = W_c^-1 P^T W_f (nc x nf) */
static void prolongation(const sd_mesh *fine, int ncp, const double *ca,
                         const double *cb, const sd_rule *rule, double *P,
                         double *Q)
{
  size_t n = rule->order, nc = ncp * n, nf = fine->n;
  double L[SD_MAX_ORDER];
  memset(P, 0, nf * nc * sizeof(double));
  for (size_t i = 0; i < nf; i++) {
    double u = fine->u[i];
    int c = 0;
    while (c + 1 < ncp && u > cb[c])
      c++;
    double half = 0.5 * (cb[c] - ca[c]), mid = 0.5 * (cb[c] + ca[c]);
    sd_rule_lagrange(rule, (u - mid) / half, L);
    for (size_t m = 0; m < n; m++)
      P[i * nc + c * n + m] = L[m];
  }
  for (size_t c = 0; c < nc; c++) {
    double wc = 0.5 * (cb[c / n] - ca[c / n]) * rule->w[c % n];
    for (size_t i = 0; i < nf; i++)
      Q[c * nf + i] = fine->w[i] * P[i * nc + c] / wc;
  }
}

/* the four panels of C_j: [-d_j, -d_{j-1}], [-d_{j-1}, 0], [0, d_{j-1}],
 * [d_{j-1}, d_j]; and the six of C_j + B */
static void c_panels(double d_in, double d_out, double *a, double *b)
{
  a[0] = -d_out; b[0] = -d_in;
  a[1] = -d_in;  b[1] = 0.0;
  a[2] = 0.0;    b[2] = d_in;
  a[3] = d_in;   b[3] = d_out;
}

static sd_mesh *panels_mesh(const sd_mesh *donor, int np, const double *a,
                           const double *b, int n)
{
  int ord[8];
  for (int i = 0; i < np; i++)
    ord[i] = n;
  return sd_mesh_alloc_like(donor, np, a, b, ord);
}

typedef struct {
  double *R, *y;          /* R_j (4n x 4n), y_j (4n per right-hand side) */
  double *U, *Lbc, *Lcb;  /* R_j L_CB (4n x 2n), L_BC (2n x 4n), L_CB */
  double *bB, *Pcb;       /* b on B (2n per right-hand side), P_cb (6n x 4n) */
  sd_lu *S;               /* the Schur complement (2n) */
} level_t;

struct sd_compress {
  const sd_mesh *mesh;
  int n, J;
  size_t c0, i0;     /* first dry panel; d_j = ub[c0 + i0 + j] */
  level_t *lev;      /* j = 1 .. J-1 */
  sd_lu *Z;          /* M_1, the direct zone */
  int nr;            /* right-hand sides: b, and the singular column */
  double *P1, *bZ;   /* P_1 (nZ x 4n), b_1 */
  size_t z0, nZ;     /* fine nodes of the direct zone */
  double *Q1;        /* Q_1 (4n x nZ), until the levels are compressed */
  double *H, *Rn;    /* the 2D level cache (plane_level_rows), or NULL;
                        the same */
  double *RJ, *yJ;   /* R_J, y_J */
  double *bf;        /* the right-hand sides on the fine nodes, one after
                        the other (N each) */
};

/* the breakpoint d_i: the outer end of the i-th panel on the dry side of
 * the contact line (the panel c0 starts at u = 0) */
static double dry_breakpoint(const sd_mesh *m, size_t c0, size_t i)
{
  return m->ub[c0 + i];
}

/* the levels of the mesh: 0 when it has no graded chain to compress (the
 * caller solves the fine system) */
static int find_levels(const sd_mesh *m, int n, size_t *c0_out, size_t *i0_out)
{
  size_t np = m->npanels, c0 = 0;
  while (c0 < np && m->ua[c0] != 0.0)
    c0++;
  if (c0 == 0 || c0 >= np)
    return 0;
  /* the chain (the direct zone's panels included) must be mirrored on the
   * wet side, of one order, and leave panels outside it on both sides */
  size_t imax = 0;
  int found = 0;
  double dend = m->levels_end > 0.0 ? m->levels_end : 0.5;
  for (size_t i = 0; c0 + i + 1 < np && i + 2 <= c0; i++) {
    double d = dry_breakpoint(m, c0, i);
    if (d > dend)
      break;
    if (m->ua[c0 - 1 - i] != -d || (int)m->prule[c0 + i]->order != n ||
        (int)m->prule[c0 - 1 - i]->order != n)
      break;
    imax = i;
    found = 1;
  }
  if (!found)
    return 0;
  size_t i0 = imax;
  while (i0 > 0 && dry_breakpoint(m, c0, i0) >= 1.999 * dry_breakpoint(m, c0, i0 - 1))
    i0--;
  *c0_out = c0;
  *i0_out = i0;
  return (int)(imax - i0);
}

sd_compress *sd_compress_alloc(const sd_mesh *mesh, int bordered)
{
  if (mesh->npanels < 4)
    return NULL;
  int n = (int)mesh->prule[0]->order;
  size_t c0, i0;
  int J = find_levels(mesh, n, &c0, &i0);
  if (J < 2)
    return NULL;
  sd_compress *c = calloc(1, sizeof *c);
  if (!c)
    return NULL;
  c->mesh = mesh;
  c->n = n;
  c->J = J;
  c->c0 = c0;
  c->i0 = i0;
  c->nr = bordered ? 2 : 1;
  c->lev = calloc(J, sizeof(level_t));
  if (!c->lev) {
    free(c);
    return NULL;
  }
  return c;
}

void sd_compress_free(sd_compress *c)
{
  if (!c)
    return;
  for (int j = 0; j < c->J; j++) {
    level_t *l = &c->lev[j];
    free(l->R); free(l->y); free(l->U); free(l->Lbc); free(l->Lcb);
    free(l->bB); free(l->Pcb);
    sd_lu_free(l->S);
  }
  free(c->lev);
  sd_lu_free(c->Z);
  free(c->P1); free(c->Q1); free(c->H); free(c->Rn); free(c->bZ); free(c->RJ); free(c->yJ); free(c->bf);
  free(c);
}

size_t sd_compress_unknowns(const sd_compress *c)
{
  const sd_mesh *m = c->mesh;
  size_t dJ = c->i0 + c->J; /* index of d_J */
  size_t wet_out = m->start[c->c0 - 1 - dJ];    /* nodes before zone J */
  size_t dry_out = m->n - m->start[c->c0 + dJ + 1];
  return wet_out + 4 * (size_t)c->n + dry_out;
}

/* 2D rows of a level from cached weights.  The levels are exact halvings,
 * so the Cauchy weights Int L_m(y) / (X - y) dy of the six panels at the
 * six panels' nodes are the same at every level (scale-invariant); the
 * running-integral weights scale with d; the even image 1/(x + y), smooth
 * at distance 2, takes the panel's Gauss rule.  H (6n x 6n) and Rn (the
 * running weights over d) are filled once, from the first such level
 * (level_cache_fill), before the first factorization. */
static int level_cache_fill(const sd_mesh *lm, double d, double *H, double *Rn)
{
  size_t N = lm->n, np = lm->npanels;
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(lm->order);
  if (!ws)
    return SD_ENOMEM;
  double c[SD_MAX_ORDER], r[SD_MAX_ORDER];
  for (size_t i = 0; i < N; i++) {
    double X = lm->u[i];
    size_t own_panel = i / lm->prule[0]->order;
    for (size_t j = 0; j < np; j++) {
      size_t n = lm->prule[j]->order, o = lm->start[j];
      sd_kernel_panel_weights(lm, j, X, c, NULL, ws);
      if (j == own_panel)
        sd_kernel_running_weights(lm, j, X, r, ws);
      for (size_t m = 0; m < n; m++) {
        H[i * N + o + m] = c[m];
        Rn[i * N + o + m] = (j < own_panel ? lm->w[o + m] : (j == own_panel ? r[m] : 0.0)) / d;
      }
    }
  }
  sd_kernel_workspace_free(ws);
  return SD_SUCCESS;
}

static void plane_level_rows(const sd_mesh *lm, const sd_assembly_ctx *ctx,
                             double d, const double *H, const double *Rn, double *A)
{
  size_t N = lm->n;
  const double *u = lm->u, *w = lm->w;
  for (size_t i = 0; i < N; i++) {
    double X = u[i], kp = (X < 0.0 ? ctx->k_wet : ctx->k_dry) / M_PI, X2 = 2.0 + X;
    const double *h = H + i * N, *rn = Rn + i * N;
    double *a = A + i * N;
    /* (elementwise: the vector division rounds as the scalar one) */
#pragma omp simd
    for (size_t q = 0; q < N; q++)
      a[q] = kp * (h[q] + w[q] / (X2 + u[q])) + d * rn[q];
  }
}

/* level j's breakpoints d_{j-1}, d_j, d_{j+1} and its six panels */
static void level_panels(const sd_compress *c, int j, double *d_in, double *d,
                         double *d_out, double *la, double *lb)
{
  *d_in = dry_breakpoint(c->mesh, c->c0, c->i0 + j - 1);
  *d = dry_breakpoint(c->mesh, c->c0, c->i0 + j);
  *d_out = dry_breakpoint(c->mesh, c->c0, c->i0 + j + 1);
  double a[6] = {-*d_out, -*d, -*d_in, 0.0, *d_in, *d}, b[6] = {-*d, -*d_in, 0.0, *d_in, *d, *d_out};
  memcpy(la, a, sizeof a);
  memcpy(lb, b, sizeof b);
}

/* whether the level of breakpoints d_in, d, d_out (level_panels) takes
 * its rows from the 2D cache: exact halvings on the half-space (a layer's
 * kernel has the scale T: its levels are assembled each) */
static int level_cached(const sd_assembly_ctx *ctx, double d_in, double d, double d_out)
{
  return !ctx->axi && d_in == 0.5 * d && d_out == 2.0 * d && isinf(ctx->thickness);
}

/* What needs no LAPACK or BLAS, done before the first factorization (the
 * command line's load of them runs meanwhile, dynload.c): the right-hand
 * sides on the fine nodes, the direct zone's matrix and its P_1, Q_1, and
 * the 2D level cache */
static int compress_prepare(sd_compress *c, const sd_assembly_ctx *ctx)
{
  const sd_mesh *m = c->mesh;
  int n = c->n, n4 = 4 * n, n6 = 6 * n, nr = c->nr, status = SD_ENOMEM;
  size_t c0 = c->c0, i0 = c->i0, N = m->n;
  sd_mesh *lm = NULL;
  double ca[6], cb[6];
  c->bf = malloc(nr * N * sizeof(double));
  if (!c->bf || (status = sd_assemble_rhs(ctx, m, c->bf, nr > 1 ? c->bf + N : NULL)))
    return status;
  status = SD_ENOMEM;
  /* the direct zone: every fine panel within d_1 */
  size_t pa = c0 - 2 - i0, pb = c0 + i0 + 1; /* its first and last panel */
  c->z0 = m->start[pa];
  c->nZ = m->start[pb + 1] - c->z0;
  int nZ = (int)c->nZ;
  int *ord = malloc((pb - pa + 1) * sizeof(int));
  if (!ord)
    return status;
  for (size_t j = pa; j <= pb; j++)
    ord[j - pa] = (int)m->prule[j]->order;
  lm = sd_mesh_alloc_like(m, pb - pa + 1, m->ua + pa, m->ub + pa, ord);
  free(ord);
  if (!lm)
    return status;
  c->Z = sd_lu_alloc(nZ);
  c->bZ = malloc((size_t)nr * nZ * sizeof(double));
  c->P1 = malloc((size_t)nZ * n4 * sizeof(double));
  c->Q1 = malloc((size_t)nZ * n4 * sizeof(double));
  if (!c->Z || !c->bZ || !c->P1 || !c->Q1)
    goto done;
  for (int r = 0; r < nr; r++)
    memcpy(c->bZ + (size_t)r * nZ, c->bf + r * N + c->z0, c->nZ * sizeof(double));
  if ((status = sd_assemble_mesh(ctx, lm, c->Z->a, NULL)))
    goto done;
  c_panels(dry_breakpoint(m, c0, i0), dry_breakpoint(m, c0, i0 + 1), ca, cb);
  prolongation(lm, 4, ca, cb, m->prule[c0], c->P1, c->Q1);
  sd_mesh_free(lm);
  lm = NULL;
  /* the 2D level cache, from the first level that takes it */
  status = SD_SUCCESS;
  for (int j = 1; j < c->J; j++) {
    double d_in, d, d_out, la[6], lb[6];
    level_panels(c, j, &d_in, &d, &d_out, la, lb);
    if (!level_cached(ctx, d_in, d, d_out))
      continue;
    status = SD_ENOMEM;
    c->H = malloc((size_t)n6 * n6 * sizeof(double));
    c->Rn = malloc((size_t)n6 * n6 * sizeof(double));
    if (!c->H || !c->Rn || !(lm = panels_mesh(m, 6, la, lb, n)))
      goto done;
    status = level_cache_fill(lm, d, c->H, c->Rn);
    break;
  }
done:
  sd_mesh_free(lm);
  return status;
}

/* the direct zone and the levels: R_j, y_j up to R_J, y_J */
static int compress_levels(sd_compress *c, const sd_assembly_ctx *ctx)
{
  const sd_mesh *m = c->mesh;
  int n = c->n, n2 = 2 * n, n4 = 4 * n, n6 = 6 * n, status = SD_ENOMEM;
  size_t c0 = c->c0, i0 = c->i0;
  const sd_rule *rule = m->prule[c0];
  sd_mesh *lm = NULL;
  double *A = NULL, *Q = NULL, *X = NULL, *Rb = NULL, *T = NULL;
  double *R = NULL, *Ry = NULL;  /* the direct zone's solves */
  int nr = c->nr, nZ = (int)c->nZ;
  size_t N = m->n;
  Q = malloc((size_t)n6 * n4 * sizeof(double));
  R = malloc((size_t)nZ * (n4 + nr) * sizeof(double));
  c->RJ = malloc((size_t)n4 * n4 * sizeof(double));
  c->yJ = malloc((size_t)nr * n4 * sizeof(double));
  if (!Q || !R || !c->RJ || !c->yJ)
    goto done;
  if ((status = sd_lu_factor(c->Z)))
    goto done;
  /* M_1^-1 [P_1, b_1], then Q_1 of it: R_1 and y_1 */
  int w = n4 + nr;
  for (int i = 0; i < nZ; i++) {
    memcpy(R + (size_t)i * w, c->P1 + (size_t)i * n4, n4 * sizeof(double));
    for (int r = 0; r < nr; r++)
      R[(size_t)i * w + n4 + r] = c->bZ[(size_t)r * nZ + i];
  }
  if ((status = sd_lu_solve(c->Z, R, w)))
    goto done;
  status = SD_ENOMEM;
  if (!(Ry = malloc((size_t)n4 * w * sizeof(double))))
    goto done;
  mm(n4, w, nZ, c->Q1, R, 0.0, Ry);
  for (int i = 0; i < n4; i++) {
    memcpy(c->RJ + (size_t)i * n4, Ry + (size_t)i * w, n4 * sizeof(double));
    for (int r = 0; r < nr; r++)
      c->yJ[(size_t)r * n4 + i] = Ry[(size_t)i * w + n4 + r];
  }
  /* the levels: C_j + B_j, j = 1 .. J-1 */
  X = malloc((size_t)n6 * n6 * sizeof(double));
  Rb = malloc((size_t)n6 * n6 * sizeof(double));
  T = malloc((size_t)n6 * n4 * sizeof(double));
  A = malloc((size_t)n6 * n6 * sizeof(double));
  if (!X || !Rb || !T || !A) {
    status = SD_ENOMEM;
    goto done;
  }
  for (int j = 1; j < c->J; j++) {
    level_t *l = &c->lev[j];
    double d_in, d, d_out, la[6], lb[6];
    level_panels(c, j, &d_in, &d, &d_out, la, lb);
    status = SD_ENOMEM;
    if (!lm)
      lm = panels_mesh(m, 6, la, lb, n);
    else if (sd_mesh_set_panels(lm, la, lb))
      goto done;
    l->R = c->RJ;  /* R_j, y_j move into the level; new ones for j+1 */
    l->y = c->yJ;
    c->RJ = malloc((size_t)n4 * n4 * sizeof(double));
    c->yJ = malloc((size_t)nr * n4 * sizeof(double));
    l->U = malloc((size_t)n4 * n2 * sizeof(double));
    l->Lbc = malloc((size_t)n2 * n4 * sizeof(double));
    l->Lcb = malloc((size_t)n4 * n2 * sizeof(double));
    l->bB = malloc((size_t)nr * n2 * sizeof(double));
    l->Pcb = malloc((size_t)n6 * n4 * sizeof(double));
    l->S = sd_lu_alloc(n2);
    if (!lm || !c->RJ || !c->yJ || !l->U || !l->Lbc || !l->Lcb || !l->bB ||
        !l->Pcb || !l->S)
      goto done;
    double *Sm = l->S->a;
    /* (2D: from the cache, level_cached) */
    if (c->H && level_cached(ctx, d_in, d, d_out))
      plane_level_rows(lm, ctx, d, c->H, c->Rn, A);
    else if ((status = sd_assemble_mesh(ctx, lm, A, NULL)))
      goto done;
    for (int r = 0; r < nr; r++) {
      memcpy(l->bB + r * n2, c->bf + r * N + m->start[c0 - 2 - i0 - j], n * sizeof(double));
      memcpy(l->bB + r * n2 + n, c->bf + r * N + m->start[c0 + i0 + j + 1], n * sizeof(double));
    }
    /* local nodes: B = panels 0 and 5, C = panels 1..4 (in C_j's order) */
#define BI(r) ((r) < n ? (r) : (r) + n4)
    for (int r = 0; r < n2; r++) {
      for (int s = 0; s < n4; s++) {
        l->Lbc[(size_t)r * n4 + s] = A[(size_t)BI(r) * n6 + n + s];
        l->Lcb[(size_t)s * n2 + r] = A[(size_t)(n + s) * n6 + BI(r)];
      }
      for (int s = 0; s < n2; s++)
        Sm[(size_t)r * n2 + s] = A[(size_t)BI(r) * n6 + BI(s)];
    }
    mm(n4, n2, n4, l->R, l->Lcb, 0.0, l->U);
    mm(n2, n2, n4, l->Lbc, l->U, -1.0, Sm); /* L_BC U - L_BB */
    for (int r = 0; r < n2 * n2; r++)
      Sm[r] = -Sm[r]; /* S = L_BB - L_BC U */
    if ((status = sd_lu_factor(l->S)))
      goto done;
    /* V = S^-1 L_BC R_j (2n x 4n), in Rb's B rows */
    double *V = X; /* scratch */
    mm(n2, n4, n4, l->Lbc, l->R, 0.0, V);
    if ((status = sd_lu_solve(l->S, V, n4)))
      goto done;
    /* R_b in C + B order (rows and columns: C 0..4n-1, B 4n..6n-1) */
    double *RbCC = Rb;
    for (int r = 0; r < n4; r++)
      memcpy(RbCC + (size_t)r * n6, l->R + (size_t)r * n4, n4 * sizeof(double));
    /* C,C: R_j + U V; C,B: -U S^-1; B,C: -V; B,B: S^-1 */
    double *tmp = malloc((size_t)n4 * n4 * sizeof(double));
    double *Si = malloc((size_t)n2 * n2 * sizeof(double));
    double *US = malloc((size_t)n4 * n2 * sizeof(double));
    if (!tmp || !Si || !US) {
      free(tmp); free(Si); free(US);
      status = SD_ENOMEM;
      goto done;
    }
    mm(n4, n4, n2, l->U, V, 0.0, tmp);
    for (int r = 0; r < n2 * n2; r++)
      Si[r] = (r / n2 == r % n2) ? 1.0 : 0.0;
    if ((status = sd_lu_solve(l->S, Si, n2))) {
      free(tmp); free(Si); free(US);
      goto done;
    }
    mm(n4, n2, n2, l->U, Si, 0.0, US);
    for (int r = 0; r < n4; r++) {
      for (int s = 0; s < n4; s++)
        Rb[(size_t)r * n6 + s] += tmp[(size_t)r * n4 + s];
      for (int s = 0; s < n2; s++)
        Rb[(size_t)r * n6 + n4 + s] = -US[(size_t)r * n2 + s];
    }
    for (int r = 0; r < n2; r++) {
      for (int s = 0; s < n4; s++)
        Rb[(size_t)(n4 + r) * n6 + s] = -V[(size_t)r * n4 + s];
      for (int s = 0; s < n2; s++)
        Rb[(size_t)(n4 + r) * n6 + n4 + s] = Si[(size_t)r * n2 + s];
    }
    free(tmp); free(Si); free(US);
    /* y_b per right-hand side: p_B = S^-1 (b_B - L_BC y_j),
     * p~_C = y_j - U p_B */
    double yb[2][6 * SD_MAX_ORDER];
    for (int t = 0; t < nr; t++) {
      const double *yj = l->y + (size_t)t * n4, *bBt = l->bB + (size_t)t * n2;
      double *y6 = yb[t];
      for (int r = 0; r < n2; r++) {
        double s = bBt[r];
        for (int q = 0; q < n4; q++)
          s -= l->Lbc[(size_t)r * n4 + q] * yj[q];
        y6[n4 + r] = s;
      }
      if ((status = sd_lu_solve(l->S, y6 + n4, 1)))
        goto done;
      for (int r = 0; r < n4; r++) {
        double s = yj[r];
        for (int q = 0; q < n2; q++)
          s -= l->U[(size_t)r * n2 + q] * y6[n4 + q];
        y6[r] = s;
      }
    }
    /* P_cb, Q_cb from C_{j+1} to the local mesh; reorder to C + B */
    double cA[4], cB[4];
    c_panels(d, d_out, cA, cB);
    double *Pl = T, *Ql = Q; /* local order (6n x 4n), (4n x 6n) */
    prolongation(lm, 4, cA, cB, rule, Pl, Ql);
    for (int r = 0; r < n6; r++) {
      int dst = r < n ? n4 + r : (r < 5 * n ? r - n : r);
      /* local node r -> position dst in C + B order (B: wet then dry) */
      memcpy(l->Pcb + (size_t)dst * n4, Pl + (size_t)r * n4, n4 * sizeof(double));
    }
    /* Q in C + B column order: X (4n x 6n), its C columns (local nodes
     * n .. 5n - 1) here, the B ones below */
    for (int q = 0; q < n4; q++)
      memcpy(X + (size_t)q * n6, Ql + (size_t)q * n6 + n, n4 * sizeof(double));
    /* B is a panel of C_{j+1} itself: P_cb and Q_cb are the identity there */
    for (int r = 0; r < n2; r++)
      for (int q = 0; q < n4; q++) {
        int col = r < n ? r : r + n2; /* Bw: column block 0, Bd: block 3 */
        l->Pcb[(size_t)(n4 + r) * n4 + q] = q == col ? 1.0 : 0.0;
        X[(size_t)q * n6 + n4 + r] = q == col ? 1.0 : 0.0;
      }
    /* R_{j+1} = Q_cb R_b P_cb, y_{j+1} = Q_cb y_b, block by block: the wet
     * (dry) half of C_j interpolates column block 1 (2) of C_{j+1} */
    mm_ld(n6, n, n2, Rb, n6, l->Pcb + n, n4, 0.0, T + n, n4);
    mm_ld(n6, n, n2, Rb + n2, n6, l->Pcb + (size_t)n2 * n4 + n2, n4, 0.0, T + n2, n4);
    for (int r = 0; r < n6; r++) {
      memcpy(T + (size_t)r * n4, Rb + (size_t)r * n6 + n4, n * sizeof(double));
      memcpy(T + (size_t)r * n4 + 3 * n, Rb + (size_t)r * n6 + 5 * n, n * sizeof(double));
    }
    memcpy(c->RJ, T + (size_t)n4 * n4, (size_t)n * n4 * sizeof(double));
    memcpy(c->RJ + (size_t)3 * n * n4, T + (size_t)5 * n * n4, (size_t)n * n4 * sizeof(double));
    mm_ld(n, n4, n2, X + (size_t)n * n6, n6, T, n4, 0.0, c->RJ + (size_t)n * n4, n4);
    mm_ld(n, n4, n2, X + (size_t)n2 * n6 + n2, n6, T + (size_t)n2 * n4, n4, 0.0,
          c->RJ + (size_t)n2 * n4, n4);
    for (int t = 0; t < nr; t++) {
      double *yJ = c->yJ + (size_t)t * n4, *y6 = yb[t];
      memcpy(yJ, y6 + n4, n * sizeof(double));
      memcpy(yJ + 3 * n, y6 + 5 * n, n * sizeof(double));
      mm_ld(n, 1, n2, X + (size_t)n * n6, n6, y6, 1, 0.0, yJ + n, 1);
      mm_ld(n, 1, n2, X + (size_t)n2 * n6 + n2, n6, y6 + n2, 1, 0.0, yJ + n2, 1);
    }
#undef BI
  }
  status = SD_SUCCESS;
done:
  sd_mesh_free(lm);
  free(A); free(Q); free(X); free(Rb); free(T);
  free(R); free(Ry);
  /* Q_1 and the level cache serve the levels only */
  free(c->Q1); free(c->H); free(c->Rn);
  c->Q1 = c->H = c->Rn = NULL;
  return status;
}

/* From the field e (on C_J) that the outside makes in zone J, the fine
 * traction of the zone for right-hand side t, level by level down to the
 * direct zone; with t < 0 (no right-hand side) the same map for a
 * correction. */
static int reconstruct(const sd_compress *c, const double *eJ, int t,
                       double *p)
{
  const sd_mesh *m = c->mesh;
  int n = c->n, n2 = 2 * n, n4 = 4 * n, n6 = 6 * n, status;
  size_t c0 = c->c0, i0 = c->i0;
  double e[4 * SD_MAX_ORDER], pe[6 * SD_MAX_ORDER], yC[4 * SD_MAX_ORDER],
      pB[2 * SD_MAX_ORDER];
  memcpy(e, eJ, n4 * sizeof(double));
  for (int j = c->J - 1; j >= 1; j--) {
    const level_t *l = &c->lev[j];
    mm(n6, 1, n4, l->Pcb, e, 0.0, pe);
    /* the zone j's compressed answer to the field: y_j - R_j pe_C */
    for (int r = 0; r < n4; r++) {
      double s = t >= 0 ? l->y[(size_t)t * n4 + r] : 0.0;
      for (int q = 0; q < n4; q++)
        s -= l->R[(size_t)r * n4 + q] * pe[q];
      yC[r] = s;
    }
    for (int r = 0; r < n2; r++) {
      double s = (t >= 0 ? l->bB[(size_t)t * n2 + r] : 0.0) - pe[n4 + r];
      for (int q = 0; q < n4; q++)
        s -= l->Lbc[(size_t)r * n4 + q] * yC[q];
      pB[r] = s;
    }
    if ((status = sd_lu_solve(l->S, pB, 1)))
      return status;
    size_t wet = m->start[c0 - 2 - i0 - j], dry = m->start[c0 + i0 + j + 1];
    memcpy(p + wet, pB, n * sizeof(double));
    memcpy(p + dry, pB + n, n * sizeof(double));
    /* the field in zone j: from outside zone j+1 and from B */
    for (int r = 0; r < n4; r++) {
      double s = pe[r];
      for (int q = 0; q < n2; q++)
        s += l->Lcb[(size_t)r * n2 + q] * pB[q];
      e[r] = s;
    }
  }
  int nZ = (int)c->nZ;
  double *z = p + c->z0;
  for (int i = 0; i < nZ; i++) {
    double s = t >= 0 ? c->bZ[(size_t)t * nZ + i] : 0.0;
    for (int q = 0; q < n4; q++)
      s -= c->P1[(size_t)i * n4 + q] * e[q];
    z[i] = s;
  }
  return sd_lu_solve(c->Z, z, 1);
}

int sd_compress_solve(sd_compress *c, const sd_assembly_ctx *ctx,
                      sd_system_workspace *sws, double *p, double *p_corr,
                      double *alpha, double *rcond, sd_stats *stats)
{
  const sd_mesh *m = c->mesh;
  int n = c->n, n4 = 4 * n, nr = c->nr;
  size_t c0 = c->c0, dJ = c->i0 + c->J, np = m->npanels, N = m->n;
  sd_stats_begin(stats);
  /* what needs no BLAS first: the levels' preparation and the global
   * system's rows, then the levels' compression, the first LAPACK call */
  int status = compress_prepare(c, ctx);
  if (status)
    return status;
  /* the global mesh: the fine panels outside zone J, and C_J */
  size_t nwet = c0 - 1 - dJ, ndry = np - (c0 + dJ + 1), ncp = nwet + 4 + ndry;
  double *ua = malloc(ncp * sizeof(double)), *ub = malloc(ncp * sizeof(double));
  int *ord = malloc(ncp * sizeof(int));
  sd_mesh *cm = NULL;
  double *McC = NULL, *RM = NULL, *x_corr = NULL, *p_sing = NULL, *continuity = NULL;
  status = SD_ENOMEM;
  if (!ua || !ub || !ord)
    goto done;
  for (size_t j = 0; j < nwet; j++) {
    ua[j] = m->ua[j]; ub[j] = m->ub[j]; ord[j] = (int)m->prule[j]->order;
  }
  c_panels(dry_breakpoint(m, c0, dJ - 1), dry_breakpoint(m, c0, dJ), ua + nwet, ub + nwet);
  for (size_t j = 0; j < 4; j++)
    ord[nwet + j] = n;
  for (size_t j = 0; j < ndry; j++) {
    size_t f = c0 + dJ + 1 + j;
    ua[nwet + 4 + j] = m->ua[f]; ub[nwet + 4 + j] = m->ub[f];
    ord[nwet + 4 + j] = (int)m->prule[f]->order;
  }
  cm = sd_mesh_alloc_like(m, ncp, ua, ub, ord);
  if (!cm)
    goto done;
  size_t Nc = cm->n, oc = cm->start[nwet], odry = m->start[c0 + dJ + 1];
  if (sws->nmax < Nc) {
    status = SD_EINVAL;
    goto done;
  }
  double *A = sws->Amat, *b = sws->b;
  McC = malloc((size_t)n4 * Nc * sizeof(double));
  RM = malloc((size_t)n4 * Nc * sizeof(double));
  x_corr = malloc(Nc * sizeof(double));
  if (nr > 1) {
    /* the singular column's solution and its correction; the continuity row */
    p_sing = malloc(2 * N * sizeof(double));
    continuity = calloc(N, sizeof(double));
  }
  if (!McC || !RM || !x_corr || (nr > 1 && (!p_sing || !continuity)))
    goto done;
  if ((status = sd_assemble_mesh_cached(ctx, cm, A, sws->cache)))
    goto done;
  /* the C rows: p~_C + R_J M_CO p_O = y_J */
  memcpy(McC, A + oc * Nc, (size_t)n4 * Nc * sizeof(double));
  for (int r = 0; r < n4; r++)
    for (int q = 0; q < n4; q++)
      McC[(size_t)r * Nc + oc + q] = 0.0;
  if ((status = compress_levels(c, ctx)))
    goto done;
  mm(n4, (int)Nc, n4, c->RJ, McC, 0.0, RM);
  for (int r = 0; r < n4; r++) {
    double *row = A + (oc + r) * Nc;
    memcpy(row, RM + (size_t)r * Nc, Nc * sizeof(double));
    for (int q = 0; q < n4; q++)
      row[oc + q] = r == q ? 1.0 : 0.0;
  }
  sd_stats_end(stats, SD_STAT_ASSEMBLY);
  /* one factorization; the singular column (bordered) is a second
   * right-hand side for it */
  for (int t = 0; t < nr; t++) {
    double *pt = t ? p_sing : p, *pt_corr = t ? p_sing + N : p_corr;
    const double *bf = c->bf + (size_t)t * N;
    memcpy(b, bf, oc * sizeof(double));
    memcpy(b + oc + n4, bf + odry, (Nc - oc - n4) * sizeof(double));
    memcpy(b + oc, c->yJ + (size_t)t * n4, n4 * sizeof(double));
    sd_stats_begin(stats);
    status = t ? sd_dense_resolve(A, b, (int)Nc, sws, x_corr)
               : sd_dense_solve(A, b, (int)Nc, sws, rcond, x_corr);
    sd_stats_end(stats, SD_STAT_FACTOR);
    if (status)
      goto done;
    /* the outside's field in zone J, then the zone's fine traction (and
     * the same map for the last refinement correction) */
    for (int pass = 0; pass < 2; pass++) {
      const double *x = pass ? x_corr : b;
      double *out = pass ? pt_corr : pt;
      double e[4 * SD_MAX_ORDER];
      for (int r = 0; r < n4; r++) {
        double sum = 0.0;
        for (size_t q = 0; q < Nc; q++)
          sum += McC[(size_t)r * Nc + q] * x[q];
        e[r] = sum;
      }
      memcpy(out, x, oc * sizeof(double));
      memcpy(out + odry, x + oc + n4, (Nc - oc - n4) * sizeof(double));
      if ((status = reconstruct(c, e, pass ? -1 : t, out)))
        goto done;
    }
  }
  if (nr > 1) {
    /* M p + alpha s = b with the continuity row c.p = 0 (system.c): by
     * linearity p = p_b - alpha p_s, alpha = c.p_b / c.p_s; the correction
     * of alpha follows to first order */
    if ((status = sd_continuity_row(m, continuity)))
      goto done;
    double c_pb = 0.0, c_ps = 0.0, c_dpb = 0.0, c_dps = 0.0;
    for (size_t i = 0; i < N; i++) {
      c_pb += continuity[i] * p[i];
      c_ps += continuity[i] * p_sing[i];
      c_dpb += continuity[i] * p_corr[i];
      c_dps += continuity[i] * p_sing[N + i];
    }
    if (!(c_ps != 0.0)) {
      status = SD_ESING;
      goto done;
    }
    double a = c_pb / c_ps, da = (c_dpb - a * c_dps) / c_ps;
    for (size_t i = 0; i < N; i++) {
      p[i] -= a * p_sing[i];
      p_corr[i] -= a * p_sing[N + i] + da * p_sing[i];
    }
    p_corr[N] = da;
    *alpha = a;
  }
  status = SD_SUCCESS;
done:
  sd_mesh_free(cm);
  free(ua); free(ub); free(ord); free(McC); free(RM); free(x_corr);
  free(p_sing); free(continuity);
  return status;
}
