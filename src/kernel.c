/* kernel.c: panel quadrature of the Cauchy kernel 1/(X-y) and the log
 * kernel ln|X-y| (MODEL.md: the log-kernel Green's function of the
 * incompressible half-space, and its derivative, the Hilbert transform).
 *
 * The traction on a panel is its Legendre interpolant.  For a target
 * inside the panel the moments of P_k against both kernels are exact: the
 * Cauchy moments are 2 Q_k(t0) (Legendre functions of the second kind on
 * the cut, forward recurrence, stable for |t0| < 1) and the log moments
 * follow by parts, 2 (Q_{k+1} - Q_{k-1}) / (2k+1).  A target close to the
 * panel but outside it gets a composite Gauss rule graded dyadically
 * toward the near end; a far target the panel's own nodes.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"

/* a target is far from a panel when its distance exceeds FAR_RATIO panel
 * lengths: then the order-n Gauss rule on the panel is accurate to about
 * (3 + sqrt 8)^(-2n) for the kernel's own singularity */
#define FAR_RATIO 1.0
#define MAX_SUB 256

struct sd_kernel_workspace {
  size_t order;
  double *P;      /* Legendre values, order + 1 */
  double *Q;      /* Q_k, order + 2 */
  double *mc, *ml; /* moments */
  double *sa, *sb; /* subinterval stack */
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
  ws->sa = malloc(MAX_SUB * sizeof(double));
  ws->sb = malloc(MAX_SUB * sizeof(double));
  if (!ws->P || !ws->Q || !ws->mc || !ws->ml || !ws->sa || !ws->sb) {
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
  free(ws->sa);
  free(ws->sb);
  free(ws);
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

/* same moments for |t0| > 1 by a composite rule graded toward the near end */
static void near_moments(const sd_rule *rule, double t0, double *mc, double *ml,
                         sd_kernel_workspace *ws)
{
  size_t n = rule->order;
  for (size_t k = 0; k < n; k++) {
    if (mc) mc[k] = 0.0;
    if (ml) ml[k] = 0.0;
  }
  size_t top = 0;
  ws->sa[top] = -1.0;
  ws->sb[top] = 1.0;
  top++;
  while (top > 0) {
    top--;
    double a = ws->sa[top], b = ws->sb[top];
    double dist = t0 > b ? t0 - b : a - t0;
    if (dist < FAR_RATIO * (b - a) && top + 2 < MAX_SUB) {
      double m = 0.5 * (a + b);
      ws->sa[top] = a; ws->sb[top] = m; top++;
      ws->sa[top] = m; ws->sb[top] = b; top++;
      continue;
    }
    double hm = 0.5 * (b - a), cm = 0.5 * (a + b);
    for (size_t q = 0; q < n; q++) {
      double tau = cm + hm * rule->t[q];
      double wq = hm * rule->w[q];
      double d = t0 - tau;
      sd_legendre_values(n - 1, tau, ws->P);
      double kc = wq / d, kl = wq * log(fabs(d));
      for (size_t k = 0; k < n; k++) {
        if (mc) mc[k] += kc * ws->P[k];
        if (ml) ml[k] += kl * ws->P[k];
      }
    }
  }
}

void sd_kernel_panel_weights(const sd_mesh *mesh, size_t j, double X,
                             double *c, double *l, sd_kernel_workspace *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double ua = mesh->ua[j], ub = mesh->ub[j];
  double half = 0.5 * (ub - ua), mid = 0.5 * (ua + ub);
  double dist = X > ub ? X - ub : (X < ua ? ua - X : 0.0);
  const double *u = mesh->u + mesh->start[j], *w = mesh->w + mesh->start[j];
  if (dist >= FAR_RATIO * (ub - ua)) {
    for (size_t m = 0; m < n; m++) {
      double d = X - u[m];
      if (c) c[m] = w[m] / d;
      if (l) l[m] = w[m] * log(fabs(d));
    }
    return;
  }
  double t0 = (X - mid) / half;
  if (dist == 0.0) {
    if (t0 > 1.0) t0 = 1.0;
    if (t0 < -1.0) t0 = -1.0;
    inside_moments(n, t0, c ? ws->mc : NULL, l ? ws->ml : NULL, ws->Q);
  } else {
    near_moments(rule, t0, c ? ws->mc : NULL, l ? ws->ml : NULL, ws);
  }
  /* log kernel in physical units: ln|X-y| = ln(half) + ln|t0 - t|, dy = half dt */
  if (l)
    ws->ml[0] += 2.0 * log(half);
  for (size_t m = 0; m < n; m++) {
    double sc = 0.0, sl = 0.0;
    for (size_t k = 0; k < n; k++) {
      double pr = rule->proj[k * n + m];
      if (c) sc += ws->mc[k] * pr;
      if (l) sl += ws->ml[k] * pr;
    }
    if (c) c[m] = sc;
    if (l) l[m] = half * sl;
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
  for (size_t m = 0; m < n; m++) {
    double s = 0.0;
    for (size_t k = 0; k < n; k++)
      s += ws->mc[k] * rule->proj[k * n + m];
    r[m] = half * s;
  }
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
