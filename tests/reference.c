/* reference.c: independent references for the 2D tests.
 *
 * The Green's function of S (3/2pi) ln(1/|x|) regularised by the solid
 * tension: its transform 3 S / (2|q| + 3 S G q^2) inverts in closed form,
 *   K(x)  = (3/2pi) (-ln|x| - g(|x|/k)) + const,   k = 3 S G / 2,
 *   K'(x) = -(3/(2 pi k)) f(|x|/k) sgn(x),
 * with f, g the auxiliary functions of the sine and cosine integrals
 * (Abramowitz & Stegun 5.2.6-7).  The drop (A = 0) superposes two unit
 * line forces and the unit pressure on |x| < 1; for A > 0 the line forces
 * are convolved with the Gaussian by adaptive quadrature.  Nothing here
 * uses the solver's code.
 */
#include <math.h>
#include <gsl/gsl_sf_expint.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include "reference.h"

#define EULER 0.57721566490153286061

static void aux_fg(double z, double *f, double *g)
{
  if (z >= 50.0) { /* asymptotic series, truncated at its smallest term */
    double z2 = 1.0 / (z * z), tf = 1.0, tg = 1.0, sf = 1.0, sg = 1.0;
    for (int n = 1; n < 60; n++) {
      double nf = -tf * (2.0 * n - 1.0) * (2.0 * n) * z2;
      double ng = -tg * (2.0 * n) * (2.0 * n + 1.0) * z2;
      if (fabs(nf) > fabs(tf) || fabs(ng) > fabs(tg)) break;
      tf = nf; tg = ng; sf += tf; sg += tg;
      if (fabs(tf) < 1e-18 && fabs(tg) < 1e-18) break;
    }
    *f = sf / z;
    *g = sg * z2;
    return;
  }
  double ci = gsl_sf_Ci(z), si = gsl_sf_Si(z) - M_PI / 2;
  *f = ci * sin(z) - si * cos(z);
  *g = -ci * cos(z) - si * sin(z);
}

/* K with its constant chosen so that it depends on z = |v|/k alone,
 * K = (3/2pi) kappa(z), kappa(z) = -ln z - g(z), kappa(0) = gamma_E (the
 * constants cancel in a drop, whose net force is zero; keeping ln k out
 * keeps the digits of soft solids) */
static double kappa(double z)
{
  if (z == 0.0)
    return EULER;
  if (z < 1.0) {
    double ci = gsl_sf_Ci(z), si = gsl_sf_Si(z) - M_PI / 2;
    return (ci - log(z)) + ci * (cos(z) - 1.0) + si * sin(z);
  }
  double f, g;
  aux_fg(z, &f, &g);
  return -log(z) - g;
}

static double K(double v, double k) { return 1.5 / M_PI * kappa(fabs(v) / k); }

static double dK(double v, double k, int side)
{
  double z = fabs(v) / k, f, g;
  double sg = v > 0 ? 1.0 : (v < 0 ? -1.0 : (double)side);
  if (z == 0.0)
    return -0.75 / k * sg;
  aux_fg(z, &f, &g);
  return -1.5 / (M_PI * k) * f * sg;
}

/* antiderivative of K, odd: (3/2pi) k sgn(v) Ikappa(z) with
 * Ikappa(z) = z - z ln z + f(z) - pi/2, f(z) - pi/2 written without
 * cancellation for small z */
static double intK(double v, double k)
{
  double z = fabs(v) / k, fm;
  if (z == 0.0)
    return 0.0;
  if (z < 50.0) {
    fm = gsl_sf_Ci(z) * sin(z) - gsl_sf_Si(z) * cos(z) - M_PI * pow(sin(0.5 * z), 2);
  } else {
    double f, g;
    aux_fg(z, &f, &g);
    fm = f - M_PI / 2;
  }
  double sg = v > 0 ? 1.0 : -1.0;
  return 1.5 / M_PI * k * sg * (z - z * log(z) + fm);
}

double ref_dirac_height(double S, double c, double x)
{
  double k = 1.5 * S / c;
  return S * (K(x - 1.0, k) + K(x + 1.0, k) - intK(x + 1.0, k) + intK(x - 1.0, k));
}

double ref_dirac_slope(double S, double c, double x, int side)
{
  double k = 1.5 * S / c;
  return S * (dK(x - 1.0, k, side) + dK(x + 1.0, k, side) - K(x + 1.0, k) + K(x - 1.0, k));
}

/* ---- A > 0: Gaussian convolution of the line-force response */
struct gpar { double k, A, x; int deriv; };

static double gauss_integrand(double y, void *vp)
{
  struct gpar *q = vp;
  double w = exp(-0.5 * (y / q->A) * (y / q->A)) / (sqrt(2.0 * M_PI) * q->A);
  double v = q->x - y;
  return w * (q->deriv ? dK(v, q->k, 1) : K(v, q->k));
}

/* Int g_A(y) K^(d)(v0 - y) dy, split at the kink y = v0 */
static double gauss_conv(double v0, double k, double A, int deriv)
{
  static gsl_integration_workspace *ws = 0;
  if (!ws) ws = gsl_integration_workspace_alloc(2000);
  gsl_set_error_handler_off();
  struct gpar q = {k, A, v0, deriv};
  gsl_function F = {gauss_integrand, &q};
  double lo = -40.0 * A, hi = 40.0 * A, total = 0.0, r, e;
  double pts[3];
  size_t np = 0;
  pts[np++] = lo;
  if (v0 > lo && v0 < hi) pts[np++] = v0;
  pts[np++] = hi;
  for (size_t i = 0; i + 1 < np; i++) {
    int st = gsl_integration_qag(&F, pts[i], pts[i + 1], 1e-16, 1e-13, 2000,
                                 GSL_INTEG_GAUSS61, ws, &r, &e);
    if (st && !(e <= 1e-13 * fabs(r) + 1e-300))
      return NAN; /* a failed reference fails the check that reads it */
    total += r;
  }
  return total;
}

double ref_gauss_slope(double S, double c, double A, double u)
{
  double k = 1.5 * S / c;
  return S * (gauss_conv(u, k, A, 1) + gauss_conv(2.0 + u, k, A, 1) -
              K(2.0 + u, k) + K(u, k));
}

double ref_gauss_height(double S, double c, double A, double u)
{
  double k = 1.5 * S / c;
  return S * (gauss_conv(u, k, A, 0) + gauss_conv(2.0 + u, k, A, 0) -
              intK(2.0 + u, k) + intK(u, k));
}

struct epar { double S, c, A, sign; };
static double neg_slope(double x, void *vp)
{
  struct epar *q = vp;
  return -q->sign * ref_gauss_slope(q->S, q->c, q->A, x);
}

/* golden-section/Brent search on a scan of the force zone */
static double extremum(double S, double c, double A, double sign, double lo, double hi)
{
  struct epar q = {S, c, A, sign};
  gsl_function F = {neg_slope, &q};
  int ns = 200;
  double best = INFINITY, xb = lo;
  for (int i = 0; i <= ns; i++) {
    double x = lo + (hi - lo) * i / ns, v = neg_slope(x, &q);
    if (v < best) { best = v; xb = x; }
  }
  double a = xb - (hi - lo) / ns, b = xb + (hi - lo) / ns;
  if (a < lo) a = lo;
  if (b > hi) b = hi;
  if (xb > a && xb < b) {
    gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (gsl_min_fminimizer_set(m, &F, xb, a, b) == GSL_SUCCESS) {
      for (int it = 0; it < 200; it++) {
        gsl_min_fminimizer_iterate(m);
        a = gsl_min_fminimizer_x_lower(m);
        b = gsl_min_fminimizer_x_upper(m);
        if (gsl_min_test_interval(a, b, 1e-9 * A, 0.0) == GSL_SUCCESS) break;
      }
      best = gsl_min_fminimizer_f_minimum(m);
    }
    gsl_min_fminimizer_free(m);
  }
  return -sign * best;
}

void ref_gauss_extrema(double S, double c, double A, double *mwet, double *mdry)
{
  *mwet = extremum(S, c, A, 1.0, -20.0 * A, 0.0);
  *mdry = extremum(S, c, A, -1.0, 0.0, 20.0 * A);
}

double ref_theta(double c, double mw, double md)
{
  double G = 1.0 / c, lo = 1e-9, hi = M_PI - 1e-9;
  for (int it = 0; it < 200; it++) {
    double t = 0.5 * (lo + hi), s = sin(t);
    double a = s * md, b = s * mw;
    double sa = sqrt(1 + a * a), sb = sqrt(1 + b * b);
    double r = cos(t) - G * (b * b - a * a) / (sa * sb * (sa + sb));
    if (r > 0) lo = t; else hi = t;
  }
  return 0.5 * (lo + hi);
}

/* rounding bound of ref_dirac_height: its terms are O(S ln k) and cancel
 * down to h, so a few ulps of their sum */
double ref_dirac_height_unc(double S, double c, double x)
{
  double k = 1.5 * S / c;
  double t = fabs(K(x - 1.0, k)) + fabs(K(x + 1.0, k)) + fabs(intK(x + 1.0, k)) +
             fabs(intK(x - 1.0, k));
  return 8.0 * 2.2e-16 * S * t;
}

/* the same for ref_gauss_height, plus the quadrature tolerance 1e-13 */
double ref_gauss_height_unc(double S, double c, double A, double u)
{
  double k = 1.5 * S / c;
  double t1 = fabs(gauss_conv(u, k, A, 0)) + fabs(gauss_conv(2.0 + u, k, A, 0));
  double t2 = fabs(intK(2.0 + u, k)) + fabs(intK(u, k));
  return S * (2e-13 * t1 + 8.0 * 2.2e-16 * (t1 + t2));
}

void ref_scene(double S, double c, double A, struct ref_values *v)
{
  double mw, md, h0, h1;
  if (A == 0.0) {
    mw = ref_dirac_slope(S, c, 1.0, -1);
    md = ref_dirac_slope(S, c, 1.0, 1);
    h0 = ref_dirac_height(S, c, 0.0);
    h1 = ref_dirac_height(S, c, 1.0);
  } else {
    ref_gauss_extrema(S, c, A, &mw, &md);
    h0 = ref_gauss_height(S, c, A, -1.0);
    h1 = ref_gauss_height(S, c, A, 0.0);
  }
  ref_values_from(c, mw, md, h0, h1, v);
}

void ref_values_from(double c, double mw, double md, double h0, double h1,
                     struct ref_values *v)
{
  v->theta = ref_theta(c, mw, md);
  double s = sin(v->theta);
  v->theta_sl = atan(s * mw);
  v->theta_sv = -atan(s * md);
  v->h0 = s * h0;
  v->h1 = s * h1;
}
