/* layer_ring.c: the axisymmetric ring kernel's change on a finite layer,
 * fast: at a point and integrated against a mesh panel's Lagrange basis
 * (doc/model.md, Finite layer on a rigid base, in real space).
 *
 * The layer's point load.  ring.c's kernel is the ring integral of the
 * half-space's point kernel (3/4pi)/d, G(r, s) = s Int_0^2pi (3/4pi)/d dphi,
 * d^2 = r^2 + s^2 - 2 r s cos phi (Graf's addition theorem), and on a layer
 * of thickness T
 *     D_T(r, s) = G_T - G = (s/T) Int_0^2pi gamma(d/T) dphi,
 *     gamma(xi) = -(3/4pi) Int_0^inf (1 - R(u)) J0(u xi) du,
 * gamma even and analytic for |Im xi| < 2; the layer's whole point kernel
 * p(xi) = gamma(xi) + (3/4pi)/xi decays like K0(y0 xi) (cos y0 = y0).  Both
 * come from the static Chebyshev table of layer_table.h (gamma and
 * gamma'/xi in t = xi^2 on [0, 4], p and p' on [2, 4], [4, 8], [8, 16],
 * the pole's k0 K0(y0 xi) beyond).
 *
 * D_T at a point (rho = r/T, sigma = s/T, delta = (r - s)/T, xi^2 =
 * delta^2 + 4 rho sigma sin^2(phi/2)):
 *  - the circle far from every singularity of gamma(xi(phi)) (the branch
 *    point t = -4 at least 0.9 off the real phi axis): the trapezoidal rule
 *    on the period, at most 25 table calls;
 *  - otherwise the arc xi < 2 by Gauss-Legendre on gamma (smooth), the arc
 *    2 <= xi < 50 on p by pieces graded away from the point xi = 0 (each
 *    piece no longer than its distance from it), and the half-space's
 *    -(3/4pi)/xi on xi >= 2 in closed form (Carlson's R_F and R_D: an
 *    incomplete elliptic integral, no cancellation); with no arc xi < 2,
 *    the closed form is ring.c's -G itself.  Beyond xi = 50 p is below
 *    1e-18: where |r - s| >= 50 T, D_T = -G exactly.
 * The slope dD_T/dr the same way, from gamma'(xi) (rho - sigma cos phi)/xi.
 *
 * Panel weights (sd_layer_ring_panel_weights): Int l_m(s) D_T(r, s) ds on a
 * panel.  D_T(r, s) is analytic in s but at s = +-r +- 2 i T: a panel
 * short next to its distance from r + 2 i T takes its own rule; a longer
 * one within 50 T of the target is cut into pieces of 2 T around it and
 * pieces graded geometrically beyond (each at least its own length away),
 * Gauss-Legendre of order n/2 + 12 on each and the panel's Lagrange basis
 * evaluated there; a panel
 * at least 50 T from the target has G_T = 0 to e^-40, so its weights are
 * minus ring.c's weights of G, and the caller may drop the panel's G and
 * D_T together.
 *
 * The split-off singular traction (sd_layer_ring_singular): Int s(v)
 * D_T(r, 1 + v) dv and the same with dD_T/dr, the layer's change of
 * singular.c's half-space transforms (A = 0, and the log of unequal
 * tensions on soft solids), by a composite Gauss rule (below).
 */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_ellint.h>
#include "internal.h"
#include "layer_table.h"

#define NTERMS(c) ((int)(sizeof c / sizeof *c))
#define SD_3_4PI (0.75 / M_PI)
#define RING_FAR 50.0     /* p(50) = 8e-19, 1.6e-16 of (3/4pi)/50 */
#define RING_ARC_ORDER 20 /* Gauss points on the arc xi < 2 */
#define RING_P_ORDER 12   /* Gauss points on each piece of the arc of p */
#define RING_STRIP 0.9    /* the trapezoidal rule's least strip half-width */
#define PANEL_CORE 4.0    /* the pieces of 2 T cover |s - r| < 4 T */

struct sd_layer_ring_panel {
  sd_rule *arc, *piece;
  sd_rule *singular; /* sd_layer_ring_singular's rule, made when first needed */
  sd_rule *rules[SD_MAX_ORDER + 1]; /* the panel pieces' rules, by order */
  sd_kernel_workspace *kws;
};

sd_layer_ring_panel *sd_layer_ring_panel_alloc(void)
{
  sd_layer_ring_panel *w = calloc(1, sizeof *w);
  if (!w)
    return NULL;
  w->arc = sd_rule_alloc(RING_ARC_ORDER);
  w->piece = sd_rule_alloc(RING_P_ORDER);
  w->kws = sd_kernel_workspace_alloc(SD_MAX_ORDER);
  if (!w->arc || !w->piece || !w->kws) {
    sd_layer_ring_panel_free(w);
    return NULL;
  }
  return w;
}

void sd_layer_ring_panel_free(sd_layer_ring_panel *w)
{
  if (!w)
    return;
  sd_rule_free(w->arc);
  sd_rule_free(w->piece);
  sd_rule_free(w->singular);
  for (int o = 0; o <= SD_MAX_ORDER; o++)
    sd_rule_free(w->rules[o]);
  sd_kernel_workspace_free(w->kws);
  free(w);
}

/* ---- the point load */

/* p(xi) and p'(xi) for xi >= 2 */
static double total(double xi, double *dp)
{
  if (xi >= 16.0) {
    /* the next poles, +-1.809 + 2.487 i, add below 1e-17 here */
    double x = SD_LAYER_Y0 * xi, e = SD_LAYER_K0 * exp(-x);
    if (dp)
      *dp = -SD_LAYER_Y0 * e * gsl_sf_bessel_K1_scaled(x);
    return e * gsl_sf_bessel_K0_scaled(x);
  }
  const double *c, *dc;
  int n, dn;
  double z;
  if (xi < 4.0) {
    c = p_2, n = NTERMS(p_2), dc = dp_2, dn = NTERMS(dp_2), z = xi - 3.0;
  } else if (xi < 8.0) {
    c = p_4, n = NTERMS(p_4), dc = dp_4, dn = NTERMS(dp_4), z = 0.5 * xi - 3.0;
  } else {
    c = p_8, n = NTERMS(p_8), dc = dp_8, dn = NTERMS(dp_8), z = 0.25 * xi - 3.0;
  }
  double v, dv;
  if (!dp)
    return sd_layer_chebyshev(c, n, z);
  sd_layer_chebyshev2(c, n, dc, dn, z, &v, &dv);
  *dp = dv;
  return v;
}

/* gamma(xi) and gamma'(xi)/xi at xi^2 = t, 0 <= t <= 4 */
static double near(double t, double *g1)
{
  double z = 0.5 * t - 1.0, v;
  if (!g1)
    return sd_layer_chebyshev(gamma_t, NTERMS(gamma_t), z);
  sd_layer_chebyshev2(gamma_t, NTERMS(gamma_t), dgamma_t, NTERMS(dgamma_t), z, &v, g1);
  return v;
}

/* gamma(xi) and gamma'(xi)/xi at xi^2 = t, any t >= 0 */
static double point_t(double t, double *g1)
{
  if (t <= 4.0)
    return near(t, g1);
  double xi = sqrt(t), dp, p = total(xi, g1 ? &dp : NULL);
  if (g1)
    *g1 = (dp + SD_3_4PI / t) / xi;
  return p - SD_3_4PI / xi;
}

double sd_layer_point(double xi)
{
  xi = fabs(xi);
  if (!(xi <= INFINITY))
    return NAN;
  return xi == INFINITY ? 0.0 : point_t(xi * xi, NULL);
}

double sd_layer_point_slope(double xi)
{
  double a = fabs(xi), g1;
  if (!(a <= INFINITY))
    return NAN;
  if (a == INFINITY)
    return 0.0;
  point_t(a * a, &g1);
  return xi < 0.0 ? -a * g1 : a * g1;
}

/* ---- the ring: D_T and dD_T/dr at one point */

int sd_layer_ring_point(const sd_layer_ring_panel *w, double r, double s, double d,
                        double thickness, double *D, double *dD)
{
  if (!(r >= 0.0 && s >= 0.0 && r < INFINITY && s < INFINITY && thickness > 0.0 &&
        fabs(d) < INFINITY))
    return SD_EINVAL;
  double vD = 0.0, vdD = 0.0, T = thickness;
  if (isinf(T) || s == 0.0)
    goto done; /* D_T is s times a smooth function */
  if (fabs(d) >= RING_FAR * T) {
    /* p < 1e-18 on the whole circle: G_T = 0, D_T = -G */
    double G, dG;
    sd_ring_kernel(r, s, d, &G, &dG);
    vD = -G, vdD = -dG;
    goto done;
  }
  double rho = r / T, sig = s / T, del = d / T, rs4 = 4.0 * rho * sig;
  if (r == 0.0) {
    /* on the axis every ring point is at d = s: dD/dr = 0 */
    vD = 2.0 * M_PI * sig * point_t(sig * sig, NULL);
    goto done;
  }
  /* gamma(xi(phi)) is singular where t = -4: phi = +-i a */
  double c = (4.0 + del * del) / rs4;
  double a = rs4 > 0.0 ? 2.0 * asinh(sqrt(c)) : INFINITY;
  if (a >= RING_STRIP) {
    /* the trapezoidal rule on the period: error about e^(-2 N 0.9 a) */
    int N = (int)ceil(21.0 / a);
    if (N < 4)
      N = 4;
    double h = M_PI / N, sum = 0.0, dsum = 0.0;
    for (int k = 0; k <= N; k++) {
      double sn = sin(0.5 * h * k), s2 = sn * sn, g1;
      double g = point_t(del * del + rs4 * s2, &g1);
      double wk = (k == 0 || k == N) ? 0.5 * h : h;
      sum += wk * g;
      dsum += wk * g1 * (del + 2.0 * sig * s2); /* rho - sig cos phi */
    }
    vD = 2.0 * sig * sum;
    vdD = 2.0 * sig / T * dsum;
    goto done;
  }
  /* the arc xi < 2 (|delta| < 2): gamma by Gauss-Legendre on [0, Phi2] */
  double sum = 0.0, dsum = 0.0, phi_a = 0.0;
  int arc = fabs(del) < 2.0;
  if (arc) {
    phi_a = 2.0 * asin(sqrt((4.0 - del * del) / rs4));
    const sd_rule *R = w->arc;
    for (size_t q = 0; q < R->order; q++) {
      double phi = 0.5 * phi_a * (1.0 + R->t[q]), wq = 0.5 * phi_a * R->w[q];
      double sn = sin(0.5 * phi), s2 = sn * sn, g1;
      double g = near(fmin(4.0, del * del + rs4 * s2), &g1);
      sum += wq * g;
      dsum += wq * g1 * (del + 2.0 * sig * s2);
    }
  }
  /* the arc 2 <= xi < 50 on p, in pieces graded away from xi = 0 (phi = +-i
   * phi_d) */
  double arg = (RING_FAR * RING_FAR - del * del) / rs4;
  double phi_e = arg >= 1.0 ? M_PI : 2.0 * asin(sqrt(arg));
  double phi_d = 2.0 * asinh(fabs(del) / sqrt(rs4));
  const sd_rule *R = w->piece;
  for (double pa = phi_a; pa < phi_e;) {
    double len = hypot(pa, phi_d), pb = pa + len;
    if (pb > phi_e || phi_e - pb < 0.25 * len)
      pb = phi_e;
    double ph = 0.5 * (pb - pa), pm = 0.5 * (pa + pb);
    for (size_t q = 0; q < R->order; q++) {
      double phi = pm + ph * R->t[q], wq = ph * R->w[q];
      double sn = sin(0.5 * phi), s2 = sn * sn;
      double xi = sqrt(del * del + rs4 * s2), dp;
      double p = total(fmax(xi, 2.0), &dp);
      sum += wq * p;
      dsum += wq * dp * (del + 2.0 * sig * s2) / xi;
    }
    pa = pb;
  }
  if (!arc) {
    /* the half-space's part over the whole circle is -G */
    double G, dG;
    sd_ring_kernel(r, s, d, &G, &dG);
    vD = 2.0 * sig * sum - G;
    vdD = 2.0 * sig / T * dsum - dG;
    goto done;
  }
  /* -(3/4pi) Int 1/xi and (3/4pi) Int (rho - sig cos phi)/xi^3 over
   * [Phi2, pi], where xi >= 2: with Q = (rho + sig)^2, y = cos(Phi2/2),
   * x = Q sin^2(Phi2/2),
   *     A0 = Int dphi/xi   = 2 y R_F(x, 4, Q),
   *     A3 = Int dphi/xi^3 = 2 (y R_F(x, 4, Q)/Q + (4 rho sig/(3 Q)) y^3 R_D(x, Q, 4)),
   *     A1 = Int (rho - sig cos phi)/xi^3 = (A0 + (rho^2 - sig^2) A3) / (2 rho)
   * (rho >= sig/2 here: the trapezoidal rule took the rest) */
  double Q = (rho + sig) * (rho + sig), x = Q * (4.0 - del * del) / rs4;
  double y = cos(0.5 * phi_a);
  double rf = gsl_sf_ellint_RF(x, 4.0, Q, GSL_PREC_DOUBLE);
  double rd = gsl_sf_ellint_RD(x, Q, 4.0, GSL_PREC_DOUBLE);
  double A0 = 2.0 * y * rf;
  double A3 = 2.0 * (y * rf / Q + rs4 / (3.0 * Q) * y * y * y * rd);
  double A1 = (A0 + del * (rho + sig) * A3) / (2.0 * rho);
  vD = 2.0 * sig * (sum - SD_3_4PI * A0);
  vdD = 2.0 * sig / T * (dsum + SD_3_4PI * A1);
done:
  if (D)
    *D = vD;
  if (dD)
    *dD = vdD;
  return SD_SUCCESS;
}

/* ---- panel weights */

/* add the piece [pa, pb] (offsets) of panel j with the rule R */
static int add_piece(const sd_layer_ring_panel *w, const sd_rule *R, const sd_mesh *mesh,
                     size_t j, double pa, double pb, double X, double T, double *wD,
                     double *wdD)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double half = 0.5 * (mesh->ub[j] - mesh->ua[j]), mid = 0.5 * (mesh->ub[j] + mesh->ua[j]);
  double ph = 0.5 * (pb - pa), pm = 0.5 * (pa + pb), L[SD_MAX_ORDER];
  for (size_t q = 0; q < R->order; q++) {
    double uq = pm + ph * R->t[q], wq = ph * R->w[q], D, dD;
    int status = sd_layer_ring_point(w, 1.0 + X, 1.0 + uq, X - uq, T, &D, &dD);
    if (status)
      return status;
    sd_rule_lagrange(rule, (uq - mid) / half, L);
    for (size_t m = 0; m < n; m++) {
      wD[m] += wq * D * L[m];
      if (wdD)
        wdD[m] += wq * dD * L[m];
    }
  }
  return SD_SUCCESS;
}

int sd_layer_ring_panel_weights(const sd_mesh *mesh, size_t j, double X, double thickness,
                                double *wD, double *wdD, int *vanish,
                                sd_layer_ring_panel *w)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order, o = mesh->start[j];
  double ua = mesh->ua[j], ub = mesh->ub[j], len = ub - ua, T = thickness;
  double dist = X > ub ? X - ub : (X < ua ? ua - X : 0.0);
  if (vanish)
    *vanish = 0;
  if (!(T > 0.0) || !(X >= -1.0 && X < INFINITY))
    return SD_EINVAL;
  for (size_t m = 0; m < n; m++) {
    wD[m] = 0.0;
    if (wdD)
      wdD[m] = 0.0;
  }
  if (isinf(T))
    return SD_SUCCESS;
  if (dist >= RING_FAR * T) {
    /* G_T = 0 to e^-40 on the whole panel: D_T = -G */
    sd_ring_panel_weights(mesh, j, X, wdD, wD, w->kws);
    for (size_t m = 0; m < n; m++) {
      wD[m] = -wD[m];
      if (wdD)
        wdD[m] = -wdD[m];
    }
    if (vanish)
      *vanish = 1;
    return SD_SUCCESS;
  }
  if ((dist >= 2.0 * len && dist >= 2.0 * PANEL_CORE * T) || hypot(dist, 2.0 * T) >= 3.0 * len) {
    /* the panel's own rule: D_T(r, s) is analytic in s but for s = +-r +-
     * 2 i T (where the ring's arc reaches xi = +-2i), so its nearest
     * singularity is at least 5 half-lengths off, or 6 half-lengths off
     * the line: the basis times D_T to rho^-n, below 1e-15 from n = 14 */
    const double *u = mesh->u + o, *wt = mesh->w + o;
    for (size_t m = 0; m < n; m++) {
      double D, dD;
      int status = sd_layer_ring_point(w, 1.0 + X, 1.0 + u[m], X - u[m], T, &D, &dD);
      if (status)
        return status;
      wD[m] = wt[m] * D;
      if (wdD)
        wdD[m] = wt[m] * dD;
    }
    return SD_SUCCESS;
  }
  /* pieces: the basis (degree n - 1) times D_T, whose singularity is 2 T
   * off the real line at the target, and at least a piece's length from
   * the graded ones: order n/2 + 12 leaves rho^-24, below 1e-16 */
  size_t nq = n / 2 + 12;
  if (nq > SD_MAX_ORDER)
    nq = SD_MAX_ORDER;
  if (!w->rules[nq] && !(w->rules[nq] = sd_rule_alloc(nq)))
    return SD_ENOMEM;
  const sd_rule *R = w->rules[nq];
  int status = SD_SUCCESS;
  double core = PANEL_CORE * T;
  double ca = fmax(X - core, ua), cb = fmin(X + core, ub);
  if (cb > ca) {
    int k = (int)ceil((cb - ca) / (2.0 * T));
    double h = (cb - ca) / k;
    for (int i = 0; i < k && !status; i++)
      status = add_piece(w, R, mesh, j, ca + h * i, i + 1 == k ? cb : ca + h * (i + 1), X, T,
                         wD, wdD);
  }
  /* outward pieces, each as long as its distance from the target */
  for (double e = X + core; e < ub && !status;) {
    double a = fmax(e, ua), b = fmin(X + 2.0 * (e - X), ub);
    if (b > a)
      status = add_piece(w, R, mesh, j, a, b, X, T, wD, wdD);
    e = X + 2.0 * (e - X);
  }
  for (double e = X - core; e > ua && !status;) {
    double b = fmin(e, ub), a = fmax(X - 2.0 * (X - e), ua);
    if (b > a)
      status = add_piece(w, R, mesh, j, a, b, X, T, wD, wdD);
    e = X - 2.0 * (X - e);
  }
  return status;
}

/* ---- the split-off singular traction s(r - 1) by D_T
 *
 * Int_{-1}^V s(v) D_T(1 + X, 1 + v) dv (and dD_T/dr), V = 1e6 max(1, T) +
 * |X|: beyond, s = -b^4/(4 v^4) against |D_T| = |G| <= 3/2 leaves below
 * 1e-19.  Computed as the layer's change, added to the half-space's
 * transforms (singular.c), not as the whole G_T: the whole one would carry
 * G's log at the target, which the half-space's closed forms take, and
 * where |v - X| >= 50 T, D_T is ring.c's -G itself (G_T = 0), so that part
 * is a smooth quadrature of -s G.
 * The core [-c, c] round the log of s: s = ln|v| + s_a(v), s_a analytic
 * but at +-ib; ln|v| D_T by product integration (kernel.c's log weights
 * of a 20-point rule on the core) and s_a D_T by the same rule, c =
 * min(T, b)/2 halved until D_T's singularities (X +- 2iT, -2 - X +- 2iT)
 * leave its degree-19 interpolant at e^-46 and s_a's the rule.  The rest,
 * [-1, V] cut at -c, c and the window X +- 50 T (inside it D_T is singular
 * at v = X +- 2iT and -2 - X +- 2iT, outside -G at v = X and -2 - X on the
 * line), by the same rule on pieces bisected until it converges to e^-46
 * for each pole (sd_layer_bisect, layer_panel.c, the 2D layer's rule): the
 * log of s at 0, its poles at +-ib, D_T's or G's.  A piece that reaches
 * 1e-3 c unconverged fails (SD_ETOL). */

struct ring_singular {
  const sd_layer_ring_panel *w;
  const sd_singular *sg;
  double X, T, D, dD;
  int status;
};

static void ring_singular_piece(void *vp, double a, double c)
{
  struct ring_singular *rs = vp;
  const sd_rule *R = rs->w->singular;
  double pm = 0.5 * (a + c), ph = 0.5 * (c - a), X = rs->X;
  for (size_t q = 0; q < R->order; q++) {
    double v = pm + ph * R->t[q], sv = ph * R->w[q] * sd_singular_value_axi(rs->sg, v), D, dD;
    int st = sd_layer_ring_point(rs->w, 1.0 + X, 1.0 + v, X - v, rs->T, &D, &dD);
    if (st)
      rs->status = st;
    rs->D += sv * D;
    rs->dD += sv * dD;
  }
}

int sd_layer_ring_singular(const sd_singular *sg, double X, double thickness, double *D,
                           double *dD, sd_layer_ring_panel *w)
{
  double T = thickness;
  if (D)
    *D = 0.0;
  if (dD)
    *dD = 0.0;
  if (!(T > 0.0) || !(X >= -1.0 && X < INFINITY))
    return SD_EINVAL;
  if (isinf(T))
    return SD_SUCCESS;
  if (!w->singular && !(w->singular = sd_rule_alloc(SD_LAYER_SINGULAR_ORDER)))
    return SD_ENOMEM;
  const sd_rule *R = w->singular;
  struct ring_singular rs = {w, sg, X, T, 0.0, 0.0, SD_SUCCESS};
  double b = sg->b, V = 1e6 * fmax(1.0, T) + fabs(X), win = RING_FAR * T;
  size_t m = 2 * SD_LAYER_SINGULAR_ORDER - 1;
  /* the core */
  double c = 0.5 * fmin(T, b);
  while (c > 1e-300 && !(sd_layer_converges(-c, c, X, 2.0 * T, SD_LAYER_SINGULAR_ORDER) &&
                         sd_layer_converges(-c, c, -2.0 - X, 2.0 * T, SD_LAYER_SINGULAR_ORDER) &&
                         sd_layer_converges(-c, c, 0.0, b, m)))
    c *= 0.5;
  double l[SD_MAX_ORDER];
  sd_kernel_interval_weights(R, -c, c, 0.0, NULL, l, w->kws);
  for (size_t q = 0; q < R->order; q++) {
    double v = c * R->t[q], Dq, dDq;
    int st = sd_layer_ring_point(w, 1.0 + X, 1.0 + v, X - v, T, &Dq, &dDq);
    if (st)
      return st;
    double wq = l[q] + c * R->w[q] * sd_singular_value_less_log(sg, v);
    rs.D += wq * Dq;
    rs.dD += wq * dDq;
  }
  /* the cuts, sorted, none inside the core */
  double cut[6] = {-1.0, -c, c, X - win, X + win, V};
  int nc = 0;
  for (int i = 0; i < 6; i++)
    if (cut[i] >= -1.0 && cut[i] <= V && fabs(cut[i]) >= c)
      cut[nc++] = cut[i];
  for (int i = 1; i < nc; i++)
    for (int j = i; j > 0 && cut[j] < cut[j - 1]; j--) {
      double tmp = cut[j];
      cut[j] = cut[j - 1];
      cut[j - 1] = tmp;
    }
  int unconverged = 0;
  for (int i = 0; i + 1 < nc; i++) {
    double a = cut[i], e = cut[i + 1], mid = 0.5 * (a + e);
    if (!(e > a) || (a == -c && e == c))
      continue;
    double off = fabs(mid - X) < win ? 2.0 * T : 0.0;
    sd_layer_pole poles[4] = {{0.0, b}, {0.0, 0.0}, {X, off}, {-2.0 - X, off}};
    unconverged += sd_layer_bisect(a, e, poles, 4, m, 1e-3 * c, ring_singular_piece, &rs);
  }
  if (rs.status)
    return rs.status;
  if (!isfinite(rs.D) || !isfinite(rs.dD))
    return SD_ENAN;
  if (D)
    *D = rs.D;
  if (dD)
    *dD = rs.dD;
  /* a right-hand side or height that is not what it says: a hard failure
   * (SD_ETOL would pass the numbers on as valid) */
  return unconverged ? SD_EMAXITER : SD_SUCCESS;
}
