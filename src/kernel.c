/* kernel.c: panel quadrature of the Cauchy kernel 1/(X-y) and the log
 * kernel ln|X-y| (doc/model.md: the log-kernel Green's function of the
 * incompressible half-space, and its derivative, the Hilbert transform).
 *
 * The traction on a panel is its Legendre interpolant.  For a target
 * inside the panel the moments of P_k against both kernels are exact: the
 * Cauchy moments are 2 Q_k(t0) (Legendre functions of the second kind on
 * the cut, forward recurrence, stable for |t0| < 1) and the log moments
 * follow by parts, 2 (Q_{k+1} - Q_{k-1}) / (2k+1).  A target close to the
 * panel but outside it gets the same moments with the Q_k off the cut
 * (decaying; forward recurrence close to the panel, Miller's backward one
 * beyond), from its distance to the panel itself so that no digits go in
 * t0 - 1; a far target the panel's own nodes.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"

/* a target is far from a panel when its distance exceeds the rule's
 * far_gap half-lengths (rule.c): then the order-n Gauss rule on the panel
 * is accurate to e^-40 for the kernel's own singularity (or to
 * (3 + sqrt 8)^(-2n) one panel length off, for low orders) */
int sd_kernel_far(const sd_rule *rule, double gap, double len)
{
  return gap >= 0.5 * rule->far_gap * len;
}


struct sd_kernel_workspace {
  size_t order;
  double *P;      /* Legendre values, order + 1 */
  double *Q;      /* Q_k, order + 2 */
  double *mc, *ml; /* moments */
};

sd_kernel_workspace *sd_kernel_workspace_alloc(size_t order)
{
  sd_kernel_workspace *ws = calloc(1, sizeof *ws);
  if (!ws)
    return NULL;
  ws->order = order;
  ws->P = malloc((order + 2) * sizeof(double));
  ws->Q = malloc((order + 2) * sizeof(double));
  ws->mc = malloc(order * sizeof(double));
  ws->ml = malloc(order * sizeof(double));
  if (!ws->P || !ws->Q || !ws->mc || !ws->ml) {
    sd_kernel_workspace_free(ws);
    return NULL;
  }
  return ws;
}

void sd_kernel_workspace_free(sd_kernel_workspace *ws)
{
  if (!ws)
    return;
  free(ws->P);
  free(ws->Q);
  free(ws->mc);
  free(ws->ml);
  free(ws);
}

/* out[m] = sum_k mom[k] proj[k n + m]: moments to node weights (the
 * rule's Legendre projection), summed over k in order for every m at once
 * (the same roundings as one sum per m, in a vector loop) */
static void project(size_t n, const double *proj, const double *mom, double *out)
{
  for (size_t m = 0; m < n; m++)
    out[m] = 0.0;
  for (size_t k = 0; k < n; k++) {
    double a = mom[k];
    const double *pr = proj + k * n;
#pragma omp simd
    for (size_t m = 0; m < n; m++)
      out[m] += a * pr[m];
  }
}

static double xlogx(double x) { return x == 0.0 ? 0.0 : x * log(fabs(x)); }

/* moments of P_k, k < n, on [-1,1] for a target t0 in [-1, 1]:
 * mc[k] = PV int P_k/(t0 - t) dt (only for |t0| < 1), ml[k] = int P_k ln|t0 - t| dt */
static void inside_moments(size_t n, double t0, double *mc, double *ml,
                           double *Q)
{
  if (t0 >= 1.0 || t0 <= -1.0) {
    /* int P_k(t) ln(1 -+ t) dt = (+-1)^k (-2/(k(k+1))), k >= 1 */
    double s = t0 > 0 ? 1.0 : -1.0;
    ml[0] = 2.0 * log(2.0) - 2.0;
    double sk = 1.0;
    for (size_t k = 1; k < n; k++) {
      sk *= s;
      ml[k] = -2.0 * sk / ((double)k * (k + 1.0));
    }
    if (mc)
      for (size_t k = 0; k < n; k++)
        mc[k] = NAN; /* principal value undefined at an end */
    return;
  }
  Q[0] = 0.5 * (log1p(t0) - log1p(-t0));
  Q[1] = t0 * Q[0] - 1.0;
  for (size_t k = 1; k < n; k++)
    Q[k + 1] = ((2.0 * k + 1.0) * t0 * Q[k] - (double)k * Q[k - 1]) / (k + 1.0);
  if (mc)
    for (size_t k = 0; k < n; k++)
      mc[k] = 2.0 * Q[k];
  if (ml) {
    ml[0] = xlogx(1.0 + t0) + xlogx(1.0 - t0) - 2.0;
    for (size_t k = 1; k < n; k++)
      ml[k] = 2.0 * (Q[k + 1] - Q[k - 1]) / (2.0 * k + 1.0);
  }
}

/* Q_0 .. Q_{n} (Legendre functions of the second kind) at tp = 1 + delta
 * > 1, where Int_{-1}^{1} P_k(t) / (tp - t) dt = 2 Q_k(tp) (Neumann).
 * They decay like rho^-k, rho = tp + sqrt(tp^2 - 1), while P_k grows like
 * rho^k: the forward recurrence loses digits as rho^(2k), so it serves
 * only while rho^(2n) <= 16; otherwise Miller's backward recurrence from
 * K = n + 37 / ln(rho^2) (its error rho^(-2(K-n)) < 1e-16), normalized
 * by the exact Q_0 = ln(1 + 2/delta) / 2 */
static void outside_q(size_t n, double delta, double *Q)
{
  double tp = 1.0 + delta, lr2 = 2.0 * log1p(delta + sqrt(delta * (2.0 + delta)));
  double q0 = 0.5 * log1p(2.0 / delta);
  if ((double)n * lr2 <= log(16.0)) {
    Q[0] = q0;
    Q[1] = tp * q0 - 1.0;
    for (size_t k = 1; k < n; k++)
      Q[k + 1] = ((2.0 * k + 1.0) * tp * Q[k] - (double)k * Q[k - 1]) / (k + 1.0);
    return;
  }
  /* here rho^2 > 16^(1/n), so K < 14.4 n; the unnormalized values grow
   * by rho a step down, rho^K < 1e50 from the start at 1e-200 */
  size_t K = n + (size_t)ceil(37.0 / lr2) + 2;
  double qk1 = 0.0, qk = 1e-200; /* q_{K+1}, q_K */
  for (size_t k = K; k >= 1; k--) {
    /* q_{k-1} = ((2k + 1) tp q_k - (k + 1) q_{k+1}) / k */
    double qm = ((2.0 * k + 1.0) * tp * qk - (k + 1.0) * qk1) / (double)k;
    qk1 = qk;
    qk = qm;
    if (k - 1 <= n)
      Q[k - 1] = qm;
  }
  double f = q0 / Q[0];
  for (size_t k = 0; k <= n; k++)
    Q[k] *= f;
}

/* a target outside the panel but near it, at t0 = +-(1 + delta) in the
 * panel's reference coordinates: the exact moments of P_k (outside_q;
 * Q_k(-x) = (-1)^(k+1) Q_k(x)), projected on the nodes like the inside
 * ones; Cauchy weights (the half-length cancels) and log weights per unit
 * half-length, without the ln(half) term */
static void near_moment_weights(const sd_rule *rule, double t0, double delta,
                                double *c, double *l, sd_kernel_workspace *ws)
{
  size_t n = rule->order;
  double *Q = ws->Q, *mc = ws->mc, *ml = ws->ml;
  outside_q(n, delta, Q);
  double sgn = t0 < 0.0 ? -1.0 : 1.0, sk = 1.0; /* sgn^k */
  /* only the moments asked for (the assembly asks the Cauchy ones alone) */
  for (size_t k = 0; k < n; k++) {
    /* at -tp: Int P_k/(-tp - t) = sgn^(k+1) 2 Q_k(tp), Int P_k ln = sgn^k (...) */
    if (c)
      mc[k] = sgn * sk * 2.0 * Q[k];
    if (l)
      ml[k] = k == 0 ? xlogx(2.0 + delta) - xlogx(delta) - 2.0
                     : sk * 2.0 * (Q[k + 1] - Q[k - 1]) / (2.0 * k + 1.0);
    sk *= sgn;
  }
  if (c)
    project(n, rule->proj, mc, c);
  if (l)
    project(n, rule->proj, ml, l);
}

void sd_kernel_panel_weights(const sd_mesh *mesh, size_t j, double X,
                             double *c, double *l, sd_kernel_workspace *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double ua = mesh->ua[j], ub = mesh->ub[j];
  double dist = X > ub ? X - ub : (X < ua ? ua - X : 0.0);
  const double *u = mesh->u + mesh->start[j], *w = mesh->w + mesh->start[j];
  if (sd_kernel_far(rule, dist, ub - ua)) {
    for (size_t m = 0; m < n; m++) {
      double d = X - u[m];
      if (c) c[m] = w[m] / d;
      if (l) l[m] = w[m] * log(fabs(d));
    }
    return;
  }
  sd_kernel_interval_weights(rule, ua, ub, X, c, l, ws);
}

/* the same on any interval [ua, ub] that carries the nodes of rule (the
 * axisymmetric kernel integrates on pieces of a panel) */
void sd_kernel_interval_weights(const sd_rule *rule, double ua, double ub,
                                double X, double *c, double *l,
                                sd_kernel_workspace *ws)
{
  size_t n = rule->order;
  double half = 0.5 * (ub - ua), mid = 0.5 * (ua + ub);
  double dist = X > ub ? X - ub : (X < ua ? ua - X : 0.0);
  if (sd_kernel_far(rule, dist, ub - ua)) {
    for (size_t m = 0; m < n; m++) {
      double d = X - (mid + half * rule->t[m]), w = half * rule->w[m];
      if (c) c[m] = w / d;
      if (l) l[m] = w * log(fabs(d));
    }
    return;
  }
  double t0 = (X - mid) / half;
  if (dist > 0.0) {
    near_moment_weights(rule, t0, dist / half, c, l, ws);
    if (l) {
      double lh = log(half);
      for (size_t m = 0; m < n; m++)
        l[m] = half * (l[m] + lh * rule->w[m]);
    }
    return;
  }
  if (t0 > 1.0) t0 = 1.0;
  if (t0 < -1.0) t0 = -1.0;
  inside_moments(n, t0, c ? ws->mc : NULL, l ? ws->ml : NULL, ws->Q);
  /* log kernel in physical units: ln|X-y| = ln(half) + ln|t0 - t|, dy = half dt */
  if (l)
    ws->ml[0] += 2.0 * log(half);
  if (c)
    project(n, rule->proj, ws->mc, c);
  if (l) {
    project(n, rule->proj, ws->ml, l);
    for (size_t m = 0; m < n; m++)
      l[m] = half * l[m];
  }
}

/* weights r[m] with Integral_{ua}^{X} p dy = sum r[m] p[m], X in the panel */
void sd_kernel_running_weights(const sd_mesh *mesh, size_t j, double X,
                               double *r, sd_kernel_workspace *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double ua = mesh->ua[j], ub = mesh->ub[j];
  double half = 0.5 * (ub - ua), mid = 0.5 * (ua + ub);
  double t0 = (X - mid) / half;
  if (t0 > 1.0) t0 = 1.0;
  if (t0 < -1.0) t0 = -1.0;
  sd_legendre_values(n, t0, ws->P);
  ws->mc[0] = t0 + 1.0;
  for (size_t k = 1; k < n; k++)
    ws->mc[k] = (ws->P[k + 1] - ws->P[k - 1]) / (2.0 * k + 1.0);
  project(n, rule->proj, ws->mc, r);
  for (size_t m = 0; m < n; m++)
    r[m] = half * r[m];
}

/* panel j's interpolant of the node values v as a Legendre series: its
 * value, and its integral from the panel's start, at any point in O(n)
 * (the slope scans evaluate both thousands of times per panel).  The
 * integral is a series of its own, Int_{-1}^{t} P_k = (P_{k+1} -
 * P_{k-1}) / (2k + 1) (P_{-1} = -1) gathered by degree:
 *     e_0 = c_0 - c_1 / 3,  e_1 = c_0 - c_2 / 5,
 *     e_j = c_{j-1} / (2j - 1) - c_{j+1} / (2j + 3)  (c_k = 0 from k = n) */
void sd_panel_series_set(const sd_mesh *mesh, size_t j, const double *v,
                         sd_panel_series *s)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  s->n = n;
  s->half = 0.5 * (mesh->ub[j] - mesh->ua[j]);
  s->mid = 0.5 * (mesh->ub[j] + mesh->ua[j]);
  for (size_t k = 0; k < n; k++) {
    double ck = 0.0;
    for (size_t m = 0; m < n; m++)
      ck += rule->proj[k * n + m] * v[m];
    s->c[k] = ck;
  }
  for (size_t k = 0; k <= n; k++) {
    double up = k + 1 < n ? s->c[k + 1] / (2.0 * k + 3.0) : 0.0;
    double down = k == 0 ? s->c[0] : (k - 1 < n ? s->c[k - 1] / (2.0 * k - 1.0) : 0.0);
    s->e[k] = (k == 1 ? s->c[0] : down) - up;
  }
}

/* the series at X (clamped to the panel), and with run its integral from
 * the panel's start: Int_{-1}^{t} P_k = (P_{k+1} - P_{k-1}) / (2k + 1) */
double sd_panel_series_eval(const sd_panel_series *s, double X, double *run)
{
  double P[SD_MAX_ORDER + 1], t = (X - s->mid) / s->half;
  if (t > 1.0) t = 1.0;
  if (t < -1.0) t = -1.0;
  size_t n = s->n;
  sd_legendre_values(n, t, P);
  double v = 0.0;
  for (size_t k = 0; k < n; k++)
    v += s->c[k] * P[k];
  if (run) {
    double r = s->c[0] * (t + 1.0);
    for (size_t k = 1; k < n; k++)
      r += s->c[k] * (P[k + 1] - P[k - 1]) / (2.0 * k + 1.0);
    *run = s->half * r;
  }
  return v;
}

/* The same, faster, for the slope scans' thousands of samples: both
 * series by Clenshaw's recurrence on the Legendre polynomials' P_{k+1} =
 * (2k+1)/(k+1) t P_k - k/(k+1) P_{k-1} (no polynomial stored, no division
 * on the recurrence's chain), with the integral's own coefficients e.
 * Equal to sd_panel_series_eval within rounding (a few ulps of the
 * largest term), not to the bit: the scans take their signs and brackets
 * from it, the values they report from sd_panel_series_eval. */
double sd_panel_series_scan(const sd_panel_series *s, double X, double *run)
{
  double t = (X - s->mid) / s->half;
  if (t > 1.0) t = 1.0;
  if (t < -1.0) t = -1.0;
  size_t n = s->n;
  /* b_k = c_k + a_k t b_{k+1} - (k+1)/(k+2) b_{k+2}, the sum b_0 */
  double b1 = 0.0, b2 = 0.0, r1 = 0.0, r2 = 0.0;
  if (run) {
    r1 = s->e[n];
    double kk = (double)n - 1.0;
    for (size_t k = n; k-- > 0; kk -= 1.0) {
      double a = (2.0 * kk + 1.0) / (kk + 1.0) * t, g = (kk + 1.0) / (kk + 2.0);
      double b0 = s->c[k] + a * b1 - g * b2, r0 = s->e[k] + a * r1 - g * r2;
      b2 = b1; b1 = b0;
      r2 = r1; r1 = r0;
    }
    *run = s->half * r1;
    return b1;
  }
  double kk = (double)n - 1.0;
  for (size_t k = n; k-- > 0; kk -= 1.0) {
    double a = (2.0 * kk + 1.0) / (kk + 1.0) * t, g = (kk + 1.0) / (kk + 2.0);
    double b0 = s->c[k] + a * b1 - g * b2;
    b2 = b1; b1 = b0;
  }
  return b1;
}

/* value of the panel interpolant at X in the panel */
double sd_kernel_interpolate(const sd_mesh *mesh, size_t j, const double *pj,
                             double X, sd_kernel_workspace *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double half = 0.5 * (mesh->ub[j] - mesh->ua[j]);
  double mid = 0.5 * (mesh->ub[j] + mesh->ua[j]);
  double t0 = (X - mid) / half;
  sd_legendre_values(n - 1, t0, ws->P);
  double s = 0.0;
  for (size_t k = 0; k < n; k++) {
    double ck = 0.0;
    for (size_t m = 0; m < n; m++)
      ck += rule->proj[k * n + m] * pj[m];
    s += ck * ws->P[k];
  }
  return s;
}
