/* layer_panel.c: the finite layer's Green's function g_T (layer.c) and its
 * slope integrated against a mesh panel's Lagrange basis, for the 2D
 * real-space solve (doc/model.md, Finite layer, "In real space"):
 *
 *     wg[m] = Int_panel l_m(u) g_T(Z - u) du,   wgd[m] = Int_panel l_m(u) g_T'(Z - u) du,
 *
 * Z a target offset (a node, or the image -2 - X of one).  Computed as the
 * whole kernel, not as the half-space's weights plus the remainder's: far
 * from Z the two cancel to the layer's exponentially small tail, and a
 * thin film's heights (h(1) ~ 1e-9 at T = 1e-4) would keep only the
 * difference's rounding.  So:
 *
 * - within 2T of Z (|xi| < 2, xi = (Z - u)/T): g_T = -(3/2pi) ln|Z - u| +
 *   r_T, the log (Cauchy) part by product integration on that piece of the
 *   panel (kernel.c, the panel's rule placed on the piece, which carries
 *   l_m exactly), and r_T = (3/2pi) ln T + sigma(xi), analytic except on
 *   the imaginary axis through Z beyond +-2T, by Gauss rules;
 * - beyond it g_T = g_1(xi) itself (sigma's series less the log there, or
 *   the pole's term), analytic for Re xi > 0 with its singularity at u = Z,
 *   by Gauss rules.
 *
 * A Gauss rule on an interval converges like rho^-2n, rho the Bernstein
 * ellipse through the nearest singularity (Z + 2iT, or Z): a panel whose
 * own rule reaches e^-46 takes it; any other is cut into pieces, each long
 * enough to stay there with a rule of 12 more points, graded away from Z (a
 * panel of length l at distance d from Z: about 2 log3(l/(d + T)) pieces).
 *
 * Beyond sd_layer_reach(T, k) of the target the whole kernel is
 * exponentially small (g_1 ~ c0 e^-y0 xi, cos y0 = y0): the assembly and
 * the heights drop such panels, the truncation that follows the layer's
 * decay.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include "internal.h"

/* A Gauss rule of q points integrates l_m g, l_m of degree n - 1, with
 * the error of g's best polynomial of degree 2q - n: like rho^-(2q - n).
 * The pieces take q = n + PIECE_EXTRA points (degree n + 2 PIECE_EXTRA
 * for g), the panel's own rule degree n. */
#define PIECE_EXTRA 12
/* the error rho^-m the rule on a piece or a panel must reach */
#define LN_ACCURACY 46.0 /* ln 1e20 */

struct sd_layer_panel {
  sd_rule *rule[SD_MAX_ORDER + 1]; /* the pieces' rule for panels of order n, made when first needed */
  sd_rule *singular; /* sd_layer_singular's rule, made when first needed */
  double L[SD_MAX_ORDER], c[SD_MAX_ORDER], l[SD_MAX_ORDER];
};

sd_layer_panel *sd_layer_panel_alloc(void)
{
  return calloc(1, sizeof(sd_layer_panel));
}

void sd_layer_panel_free(sd_layer_panel *w)
{
  if (!w)
    return;
  for (int n = 0; n <= SD_MAX_ORDER; n++)
    sd_rule_free(w->rule[n]);
  sd_rule_free(w->singular);
  free(w);
}

/* The distance from the target beyond which the layer's whole kernel is
 * dropped: the kernel of the rows is (2k/3) g_T', |g_T'| = (y0 |c0| / T)
 * e^-y0 |x|/T far out, so the dropped part of a row is below (2k/3)
 * (y0 |c0| / T) e^-y0 D/T Int |p| (Int |p| about 2, a few units with A >
 * 0): D = T (ln(1 + k) + 17 ln 10) / y0 leaves (1 + k)^-1 1e-17 (2k/3)
 * 0.146 / T, below 1e-13 for T >= 1e-4; the heights' kernel, |c0| e^-y0
 * D/T per unit load, below 1e-17. */
double sd_layer_reach(double thickness, double k)
{
  double y0 = 0.7390851332151607;
  return thickness * (log1p(k) + 17.0 * M_LN10) / y0;
}

double sd_layer_panel_gap(const sd_mesh *mesh, size_t j, double Z)
{
  return Z > mesh->ub[j] ? Z - mesh->ub[j] : (Z < mesh->ua[j] ? mesh->ua[j] - Z : 0.0);
}

/* whether a Gauss rule of polynomial degree m for g on [a, b] reaches
 * e^-46 for a function singular at Z + i off (off = 2T: the remainder; 0:
 * g_1 beyond 2T) */
static int converges(double a, double b, double Z, double off, size_t m)
{
  double h = 0.5 * (b - a), mid = 0.5 * (a + b);
  double complex zeta = ((Z - mid) + off * I) / h;
  double complex w = zeta + csqrt(zeta - 1.0) * csqrt(zeta + 1.0);
  double rho = cabs(w);
  if (rho < 1.0)
    rho = 1.0 / rho; /* the other branch */
  return (double)m * log(rho) >= LN_ACCURACY;
}

int sd_layer_converges(double a, double b, double Z, double off, size_t m)
{
  return converges(a, b, Z, off, m);
}

/* the kernel on a piece: near (|Z - u| < 2T) the remainder r_T, r_T';
 * far the whole g_T, g_T' */
static void kernel_at(double x, double T, int near, double *v, double *d)
{
  if (near) {
    if (v) *v = sd_layer_remainder(x, T);
    if (d) *d = sd_layer_remainder_slope(x, T);
  } else {
    if (v) *v = sd_layer_green(x / T);
    if (d) *d = sd_layer_green_slope(x / T) / T;
  }
}

/* the pieces' rule on [a, b] inside panel j, added into wg, wgd */
static void add_piece(const sd_mesh *mesh, size_t j, double a, double b, double Z, double T,
                      int near, double *wg, double *wgd, sd_layer_panel *ws)
{
  const sd_rule *rule = mesh->prule[j], *pr = ws->rule[rule->order];
  size_t n = rule->order;
  double mid = 0.5 * (mesh->ua[j] + mesh->ub[j]), half = 0.5 * (mesh->ub[j] - mesh->ua[j]);
  double pm = 0.5 * (a + b), ph = 0.5 * (b - a);
  for (size_t q = 0; q < pr->order; q++) {
    double u = pm + ph * pr->t[q], wq = ph * pr->w[q], v = 0.0, d = 0.0;
    sd_rule_lagrange(rule, (u - mid) / half, ws->L);
    kernel_at(Z - u, T, near, wg ? &v : NULL, wgd ? &d : NULL);
    for (size_t m = 0; m < n; m++) {
      if (wg)
        wg[m] += wq * v * ws->L[m];
      if (wgd)
        wgd[m] += wq * d * ws->L[m];
    }
  }
}

/* [a, b] with Z at or beyond one of its ends, cut into pieces graded away
 * from Z */
static void add_graded(const sd_mesh *mesh, size_t j, double a, double b, double Z, double T,
                       int near, double *wg, double *wgd, sd_layer_panel *ws)
{
  int right = Z <= a;
  double off = near ? 2.0 * T : 0.0, cur = right ? a : b;
  size_t degree = mesh->prule[j]->order + 2 * PIECE_EXTRA;
  while (right ? cur < b : cur > a) {
    double len = 2.0 * (fabs(cur - Z) + T), end;
    for (;;) {
      end = right ? fmin(b, cur + len) : fmax(a, cur - len);
      if (converges(right ? cur : end, right ? end : cur, Z, off, degree) ||
          len < 1e-3 * T)
        break;
      len *= 0.5;
    }
    add_piece(mesh, j, right ? cur : end, right ? end : cur, Z, T, near, wg, wgd, ws);
    cur = end;
  }
}

/* [a, b] (inside panel j) by the panel's own nodes if they converge, else
 * in pieces (split at Z when Z is inside) */
static void add_interval(const sd_mesh *mesh, size_t j, double a, double b, double Z,
                         double T, int near, double *wg, double *wgd, sd_layer_panel *ws)
{
  size_t n = mesh->prule[j]->order, o = mesh->start[j];
  if (a == mesh->ua[j] && b == mesh->ub[j] && converges(a, b, Z, near ? 2.0 * T : 0.0, n)) {
    for (size_t m = 0; m < n; m++) {
      double v = 0.0, d = 0.0, w = mesh->w[o + m];
      kernel_at(Z - mesh->u[o + m], T, near, wg ? &v : NULL, wgd ? &d : NULL);
      if (wg)
        wg[m] += w * v;
      if (wgd)
        wgd[m] += w * d;
    }
  } else if (Z > a && Z < b) {
    add_graded(mesh, j, a, Z, Z, T, near, wg, wgd, ws);
    add_graded(mesh, j, Z, b, Z, T, near, wg, wgd, ws);
  } else {
    add_graded(mesh, j, a, b, Z, T, near, wg, wgd, ws);
  }
}

/* the half-space's part on [a, b] inside panel j: -(3/2pi) (ln|Z - u|,
 * 1/(Z - u)) by product integration, the panel's rule placed on [a, b]
 * (exact for l_m, a polynomial of its order) */
static void add_log(const sd_mesh *mesh, size_t j, double a, double b, double Z, double *wg,
                    double *wgd, sd_kernel_workspace *kws, sd_layer_panel *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double f = -1.5 / M_PI;
  double *c = wgd ? ws->c : NULL, *l = wg ? ws->l : NULL;
  if (a == mesh->ua[j] && b == mesh->ub[j]) {
    sd_kernel_panel_weights(mesh, j, Z, c, l, kws);
    for (size_t m = 0; m < n; m++) {
      if (wg)
        wg[m] += f * l[m];
      if (wgd)
        wgd[m] += f * c[m];
    }
    return;
  }
  sd_kernel_interval_weights(rule, a, b, Z, c, l, kws);
  double mid = 0.5 * (mesh->ua[j] + mesh->ub[j]), half = 0.5 * (mesh->ub[j] - mesh->ua[j]);
  double pm = 0.5 * (a + b), ph = 0.5 * (b - a);
  for (size_t q = 0; q < n; q++) {
    sd_rule_lagrange(rule, (pm + ph * rule->t[q] - mid) / half, ws->L);
    for (size_t m = 0; m < n; m++) {
      if (wg)
        wg[m] += f * l[q] * ws->L[m];
      if (wgd)
        wgd[m] += f * c[q] * ws->L[m];
    }
  }
}

int sd_layer_panel_weights(const sd_mesh *mesh, size_t j, double Z, double thickness,
                           double *wg, double *wgd, sd_kernel_workspace *kws,
                           sd_layer_panel *ws)
{
  size_t n = mesh->prule[j]->order;
  double a = mesh->ua[j], b = mesh->ub[j], T = thickness;
  if (!(T > 0.0) || isinf(T) || !isfinite(Z))
    return SD_EINVAL;
  if (!ws->rule[n] && !(ws->rule[n] = sd_rule_alloc(n + PIECE_EXTRA)))
    return SD_ENOMEM;
  for (size_t m = 0; m < n; m++) {
    if (wg)
      wg[m] = 0.0;
    if (wgd)
      wgd[m] = 0.0;
  }
  /* the near piece [c, d], |Z - u| < 2T, and the far ones either side */
  double c = fmax(a, Z - 2.0 * T), d = fmin(b, Z + 2.0 * T);
  if (c < d) {
    add_log(mesh, j, c, d, Z, wg, wgd, kws, ws);
    add_interval(mesh, j, c, d, Z, T, 1, wg, wgd, ws);
  }
  if (a < fmin(b, c))
    add_interval(mesh, j, a, fmin(b, c), Z, T, 0, wg, wgd, ws);
  if (fmax(a, d) < b)
    add_interval(mesh, j, fmax(a, d), b, Z, T, 0, wg, wgd, ws);
  return SD_SUCCESS;
}

/* ---- the split-off singular traction on a layer (A = 0, or the log of
 * unequal tensions): its transforms by the remainder r_T, per unit alpha
 * (the half-space's are closed forms, singular.c),
 *     value(X) = Int_0^inf sigma(y) (r_T(x - y) + r_T(x + y)) dy,
 *     slope(X) = Int_0^inf sigma(y) (r_T'(x - y) + r_T'(x + y)) dy,
 * sigma(1 + v) = s(v) + s(v + 2) (singular.c), y = 1 + v, v in [-1, V],
 * V = 1e6 max(1, T) + |X|: beyond, sigma = -b^4/(2 v^4) against r_T ~
 * (3/2pi) ln v leaves b^4 ln V / V^3 / 10, below 1e-19 (cut at 1e3, it
 * left 3e-13, 1e-9 of a thin film's heights).
 * A deterministic composite Gauss rule (GSL's adaptive QAGS and QAGP were
 * fooled by the long range with a log at one end: 1e-3 off, with a
 * success status, at X = -1e-3): pieces bisected until the 20-point rule
 * converges to e^-46 for each singularity it must see (converges(),
 * above): the log of s at 0 (the pieces next to it shrink geometrically
 * down to 1e-18, below which its share is 1e-16), the poles of s at +-ib,
 * and r_T's at X + 2iT and, for the image, -2 - X + 2iT. */

/* [a, c] bisected until a Gauss rule of polynomial degree m converges to
 * e^-46 for every one of the poles (converges(), above), or the pieces are
 * minlen short, fn called on each piece from left to right (shared with
 * the axisymmetric layer's, layer_ring.c); returns the number of pieces
 * that stopped at minlen unconverged */
int sd_layer_bisect(double a, double c, const sd_layer_pole *poles, int npoles, size_t m,
                    double minlen, sd_layer_piece_fn fn, void *ctx)
{
  int ok = 1;
  for (int i = 0; i < npoles && ok; i++)
    ok = converges(a, c, poles[i].at, poles[i].off, m);
  if (!ok && c - a > minlen) {
    double mid = 0.5 * (a + c);
    int short_ones = sd_layer_bisect(a, mid, poles, npoles, m, minlen, fn, ctx);
    return short_ones + sd_layer_bisect(mid, c, poles, npoles, m, minlen, fn, ctx);
  }
  fn(ctx, a, c);
  return !ok;
}

struct singular_ctx {
  const sd_singular *sg;
  double X, T, *value, *slope;
  const sd_rule *rule;
};

static void singular_piece(void *vp, double a, double c)
{
  const struct singular_ctx *sc = vp;
  const sd_rule *rule = sc->rule;
  double X = sc->X, T = sc->T;
  double pm = 0.5 * (a + c), ph = 0.5 * (c - a);
  for (size_t q = 0; q < rule->order; q++) {
    double v = pm + ph * rule->t[q], w = ph * rule->w[q];
    double sv = w * sd_singular_value(sc->sg, v);
    if (sc->value)
      *sc->value += sv * (sd_layer_remainder(X - v, T) + sd_layer_remainder(X + v + 2.0, T));
    if (sc->slope)
      *sc->slope += sv * (sd_layer_remainder_slope(X - v, T) +
                          sd_layer_remainder_slope(X + v + 2.0, T));
  }
}

int sd_layer_singular(const sd_singular *sg, double X, double thickness, double *value,
                      double *slope, sd_layer_panel *ws)
{
  double T = thickness, V = 1e6 * fmax(1.0, T) + fabs(X);
  if (!ws->singular && !(ws->singular = sd_rule_alloc(SD_LAYER_SINGULAR_ORDER)))
    return SD_ENOMEM;
  const sd_rule *rule = ws->singular;
  double v = 0.0, d = 0.0;
  /* r_T(X - v) and, for the image, r_T(X + v + 2) (singular at v = -2 - X
   * +- 2iT, left of the line), s's poles, and its log at 0, an end of two
   * pieces; next to the log the pieces stop at 1e-18: its share below is
   * 1e-16 */
  sd_layer_pole poles[4] = {{X, 2.0 * T}, {-2.0 - X, 2.0 * T}, {0.0, sg->b}, {0.0, 0.0}};
  struct singular_ctx sc = {sg, X, T, value ? &v : NULL, slope ? &d : NULL, rule};
  size_t m = 2 * SD_LAYER_SINGULAR_ORDER - 1; /* the rule's degree for a smooth integrand */
  sd_layer_bisect(-1.0, 0.0, poles, 4, m, 1e-18, singular_piece, &sc);
  sd_layer_bisect(0.0, V, poles, 4, m, 1e-18, singular_piece, &sc);
  if (value)
    *value = v;
  if (slope)
    *slope = d;
  return isfinite(v) && isfinite(d) ? SD_SUCCESS : SD_ENAN;
}
