/* ring.c: panel quadrature of the axisymmetric ring-load kernel (doc/model.md,
 * Axisymmetric drop).
 *
 * A unit ring load of radius s displaces the surface at radius r by S times
 *     G(r, s) = (3 / pi) w K(m),   w = s / (r + s),   m = 4 r s / (r + s)^2,
 * and the slope follows from
 *     dG/dr = (3 / pi) (-s K / (r + s)^2 - 2 s^2 W / ((r + s)^2 (r - s))),
 * W = (E - (1 - m) K) / m, both from the arithmetic-geometric mean with m
 * and m1 = 1 - m = ((r - s)/(r + s))^2 given separately (r - s comes from
 * the offsets, so no digit is lost at the contact line).
 *
 * Near r = s the logarithm is split off exactly: with L = ln(1/m1),
 * K(m) = A(m1) + B(m1) L, B = K(m1)/pi, A and B power series in m1
 * (Abramowitz & Stegun 17.3.26), so
 *     G     = Gs + Gl ln|r - s|,
 *     dG/dr = Ds + Dl ln|r - s| + Dc / (r - s),
 * with coefficients analytic in s near r; the log and Cauchy parts take the
 * product-integration weights of kernel.c.  That needs the coefficients
 * smooth on the panel, true when the panel is short next to r (length <=
 * r/4, so m1 <= 1/9).  A longer panel near the target (the axis side of
 * the drop, the far field) is cut into pieces graded geometrically toward
 * the target, each at least its own length away (plain Gauss with the full
 * kernel), except a core of half-width r/8 around it (split kernel); the
 * panel's Lagrange basis is evaluated on the pieces barycentrically.
 * The continuation of K(m(s)) is singular on the whole circle |s| = r, and
 * the distance from a real piece to that circle is its distance to r, so
 * the same rule of thumb as for the log kernel holds.
 */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

/* K(m) and W(m) = (E - m1 K)/m by the AGM: K = pi/(2 a_N),
 * E - m1 K = K (m/2 - sum_{n>=1} 2^(n-1) c_n^2), c_1 = m / (2 (1 + sqrt m1)),
 * c_{n+1} = c_n^2 / (4 a_{n+1}); every term is positive, none cancels */
static void ellint_kw(double m, double m1, double *K, double *W)
{
  double a = 1.0, b = sqrt(m1);
  double c = 0.5 * m / (1.0 + b);                  /* c_1 */
  double tn = 0.25 * m / ((1.0 + b) * (1.0 + b));  /* c_1^2 / m */
  double sum = 0.0, p2 = 1.0;                      /* 2^(n-1) */
  for (int it = 0; it < 60; it++) {
    double an = 0.5 * (a + b);
    b = sqrt(a * b);
    a = an; /* a_n and b_n; c = c_n, tn = c_n^2 / m */
    sum += p2 * tn;
    if (c <= 1e-17 * a)
      break;
    double f = c / (2.0 * (a + b)); /* c_{n+1} / c_n = c_n / (4 a_{n+1}) */
    tn *= f * f;
    c *= f;
    p2 *= 2.0;
  }
  *K = M_PI / (2.0 * a);
  *W = *K * (0.5 - sum);
}

void sd_ring_kernel(double r, double s, double d, double *G, double *dG)
{
  double rs = r + s;
  double q = d / rs, m1 = q * q, m = 4.0 * r * s / (rs * rs);
  double K, W;
  ellint_kw(m, m1, &K, &W);
  if (G)
    *G = (3.0 / M_PI) * (s / rs) * K;
  if (dG)
    *dG = (3.0 / M_PI) * (-s * K / (rs * rs) - 2.0 * s * s * W / (rs * rs * d));
}

/* the split kernel for m1 <= 1/9: Gs, Gl (G = Gs + Gl ln|d|) and
 * Ds, Dl, Dc (dG/dr = Ds + Dl ln|d| + Dc/d) at r = s + d */
typedef struct { double Gs, Gl, Ds, Dl, Dc, B, b1; } split_kernel; /* b1 = (B - 1/2)/m1 */

static split_kernel ring_split(double r, double s, double d)
{
  double rs = r + s, q = d / rs, m1 = q * q;
  /* A = sum a_n m1^n (ln 4 - d_n), B = (1/2) sum a_n m1^n, and derivatives */
  double an = 1.0, dn = 0.0, pw = 1.0, ln4 = 2.0 * M_LN2;
  double A = ln4, B = 0.5, A1 = 0.0, B1 = 0.0, b1 = 0.0;
  for (int n = 1; n < 80; n++) {
    double f = (2.0 * n - 1.0) / (2.0 * n);
    an *= f * f;
    dn += 2.0 / ((2.0 * n - 1.0) * (2.0 * n));
    double dpw = n * pw; /* n m1^(n-1) */
    b1 += 0.5 * an * pw;
    pw *= m1;
    A += an * pw * (ln4 - dn);
    B += 0.5 * an * pw;
    A1 += an * dpw * (ln4 - dn);
    B1 += 0.5 * an * dpw;
    if (an * pw < 1e-18)
      break;
  }
  double w = s / rs, wr = -s / (rs * rs), m1r = 4.0 * s * d / (rs * rs * rs);
  double lrs = log(rs), k3 = 3.0 / M_PI;
  split_kernel k;
  k.Gs = k3 * w * (A + 2.0 * B * lrs);
  k.Gl = -2.0 * k3 * w * B;
  k.Dc = -2.0 * k3 * w * B;
  k.Dl = -2.0 * k3 * (wr * B + w * B1 * m1r);
  k.Ds = k3 * (wr * (A + 2.0 * B * lrs) + w * (A1 + 2.0 * B1 * lrs) * m1r +
               2.0 * w * B / rs);
  k.B = B;
  k.b1 = b1;
  return k;
}

/* add the integrals over the piece [pa, pb] of panel j (offsets), with the
 * split kernel (the core around the target) or the full one (the others) */
static void add_piece(const sd_mesh *mesh, size_t j, double pa, double pb,
                      double X, int split, double *dg, double *g,
                      sd_kernel_workspace *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order;
  double half = 0.5 * (mesh->ub[j] - mesh->ua[j]), mid = 0.5 * (mesh->ub[j] + mesh->ua[j]);
  double ph = 0.5 * (pb - pa), pm = 0.5 * (pa + pb);
  double c[SD_MAX_ORDER], l[SD_MAX_ORDER], L[SD_MAX_ORDER];
  if (split)
    sd_kernel_interval_weights(rule, pa, pb, X, dg ? c : NULL, l, ws);
  double r = 1.0 + X;
  for (size_t q = 0; q < n; q++) {
    double uq = pm + ph * rule->t[q], wq = ph * rule->w[q];
    double s = 1.0 + uq, d = X - uq, vg, vd = 0.0;
    if (split) {
      split_kernel k = ring_split(r, s, d);
      vg = wq * k.Gs + l[q] * k.Gl;
      if (dg)
        vd = wq * k.Ds + l[q] * k.Dl + c[q] * k.Dc;
    } else {
      double G, dG;
      sd_ring_kernel(r, s, d, &G, dg ? &dG : NULL);
      vg = wq * G;
      if (dg)
        vd = wq * dG;
    }
    sd_rule_lagrange(rule, (uq - mid) / half, L);
    for (size_t m = 0; m < n; m++) {
      if (g) g[m] += vg * L[m];
      if (dg) dg[m] += vd * L[m];
    }
  }
}

void sd_ring_panel_weights(const sd_mesh *mesh, size_t j, double X,
                           double *dg, double *g, sd_kernel_workspace *ws)
{
  const sd_rule *rule = mesh->prule[j];
  size_t n = rule->order, o = mesh->start[j];
  double ua = mesh->ua[j], ub = mesh->ub[j], len = ub - ua, r = 1.0 + X;
  double dist = X > ub ? X - ub : (X < ua ? ua - X : 0.0);
  const double *u = mesh->u + o, *w = mesh->w + o;
  if (r <= 0.0) {
    /* on the axis every ring is at distance s: G(0, s) = 3/2, dG/dr = 0 */
    for (size_t m = 0; m < n; m++) {
      if (g) g[m] = 1.5 * w[m];
      if (dg) dg[m] = 0.0;
    }
    return;
  }
  if (dist >= len) {
    for (size_t m = 0; m < n; m++) {
      double G, dG;
      sd_ring_kernel(r, 1.0 + u[m], X - u[m], &G, dg ? &dG : NULL);
      if (g) g[m] = w[m] * G;
      if (dg) dg[m] = w[m] * dG;
    }
    return;
  }
  if (len <= 0.25 * r) {
    double c[SD_MAX_ORDER], l[SD_MAX_ORDER];
    sd_kernel_interval_weights(rule, ua, ub, X, dg ? c : NULL, l, ws);
    for (size_t m = 0; m < n; m++) {
      split_kernel k = ring_split(r, 1.0 + u[m], X - u[m]);
      if (g) g[m] = w[m] * k.Gs + l[m] * k.Gl;
      if (dg) dg[m] = w[m] * k.Ds + l[m] * k.Dl + c[m] * k.Dc;
    }
    return;
  }
  for (size_t m = 0; m < n; m++) {
    if (g) g[m] = 0.0;
    if (dg) dg[m] = 0.0;
  }
  double delta = 0.125 * r;
  double ca = X - delta > ua ? X - delta : ua, cb = X + delta < ub ? X + delta : ub;
  if (cb > ca)
    add_piece(mesh, j, ca, cb, X, 1, dg, g, ws);
  /* outward pieces, each as long as its distance from the target */
  for (double e = X + delta; e < ub;) {
    double a = e > ua ? e : ua, b = X + 2.0 * (e - X);
    if (b > ub) b = ub;
    if (b > a)
      add_piece(mesh, j, a, b, X, 0, dg, g, ws);
    e = X + 2.0 * (e - X);
  }
  for (double e = X - delta; e > ua;) {
    double b = e < ub ? e : ub, a = X - 2.0 * (X - e);
    if (a < ua) a = ua;
    if (b > a)
      add_piece(mesh, j, a, b, X, 0, dg, g, ws);
    e = X - 2.0 * (X - e);
  }
}

/* The ring kernel less the 2D line kernel at the same point,
 *     Gd = G + (3/(2 pi)) ln|d|,   Dd = dG/dr + (3/(2 pi)) / d,
 * log singular at most (the Cauchy parts cancel without loss: with the
 * split kernel, (Dc + 3/(2 pi)) / d = (6/pi) (B/(2 (r+s)) - (d/(2 (r+s)^2)) b1)) */
void sd_ring_less_line(double r, double s, double d, double *Gd, double *Dd)
{
  double rs = r + s, q = d / rs, c0 = 1.5 / M_PI, ld = log(fabs(d));
  if (q * q <= 1.0 / 9.0) {
    split_kernel k = ring_split(r, s, d);
    double w = s / rs;
    /* Gl + 3/(2 pi) = -(6/pi) (w B - 1/4), w - 1/2 = -d / (2 rs) */
    double glc = -(6.0 / M_PI) * (-d / (2.0 * rs) * k.B + 0.5 * (k.B - 0.5));
    *Gd = k.Gs + (d == 0.0 ? 0.0 : glc * ld);
    *Dd = k.Ds + k.Dl * ld +
          (6.0 / M_PI) * (k.B / (2.0 * rs) - 0.25 * (d / (rs * rs)) * 2.0 * k.b1);
    (void)w;
    return;
  }
  double G, dG;
  sd_ring_kernel(r, s, d, &G, &dG);
  *Gd = G + c0 * ld;
  *Dd = dG + c0 / d;
}
