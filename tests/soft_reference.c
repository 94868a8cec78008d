/* soft_reference.c: a cancellation-free reference for the 2D drop at any
 * softness, by the split of the transform into the floating lens and its
 * elastic correction (no solver code).
 *
 * With k = 3 S G / 2 and eps = 1/k the transform of h1 = h / sin(theta)
 * (doc/model.md) is
 *     F[h1](q) = S fh(q) 3 / (2 q + 3 S G q^2) = c fh(q) / (q (q + eps)),
 *     fh(q) = 2 (exp(-A^2 q^2 / 2) cos q - sin(q) / q),
 * which splits exactly into
 *     c fh / q^2                         the floating lens, G h'' = -f:
 *                                        h1' = -c F, h1 = c Int_x^inf F;
 *     - c eps fh / (q^2 (q + eps))       its elastic correction.
 * The lens is a closed form in erfc and its integral; the correction is
 * O(eps) and is integrated as it stands, so that nothing of size S ln k
 * cancels: the closed form in sine and cosine integrals (reference.c)
 * cancels terms O(S ln k) down to h(1) ~ c^2 ln(S) / S and loses eps k
 * digits, this route loses none.  Near q = 0, fh = -(2/3) q^2 + ..., so the
 * correction's integrand is bounded (it varies on the scale eps); it is
 * summed on dyadic pieces from eps up to 1, and beyond q = 1 every term is
 * a smooth amplitude times cos or sin of a fixed frequency, integrated by
 * QAWF (or QAGIU at frequency 0).  For small k the lens and the correction
 * cancel instead (h ~ S while the lens is ~ c): use reference.c there.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_erf.h>
#include "reference.h"

struct spar {
  double eps, A, x;
  int deriv;      /* 0: the height integrand, 1: the slope integrand */
  int term;       /* tail: which amplitude (0 .. 3) */
};

/* fh(q) / 2 = exp(-A^2 q^2/2) cos q - sin(q)/q without cancellation */
static double fh_half(double q, double A)
{
  double a2 = 0.5 * A * A * q * q;
  if (q < 0.2) {
    /* cos q - sin q / q = sum (-1)^n 2n q^2n / (2n+1)! */
    double q2 = q * q, t = 1.0, s = 0.0;
    for (int n = 1; n < 12; n++) {
      t *= -q2 / ((2.0 * n) * (2.0 * n + 1.0));
      s += 2.0 * n * t;
    }
    return s + expm1(-a2) * cos(q);
  }
  return exp(-a2) * cos(q) - sin(q) / q;
}

/* the correction's integrand on [0, 1]: fh cos(qx) / (q^2 (q + eps)) or
 * fh sin(qx) / (q (q + eps)) */
static double head(double q, void *vp)
{
  const struct spar *p = vp;
  if (q == 0.0)
    return p->deriv ? 0.0 : -(2.0 / 3.0) / p->eps;
  double f = 2.0 * fh_half(q, p->A);
  if (p->deriv)
    return f * sin(q * p->x) / (q * (q + p->eps));
  return f * cos(q * p->x) / (q * q * (q + p->eps));
}

/* beyond q = 1: fh cos(qx) = e [cos((x-1)q) + cos((x+1)q)]
 *                           - [sin((x+1)q) + sin((1-x)q)] / q,
 *              fh sin(qx) = e [sin((x+1)q) + sin((x-1)q)]
 *                           - [cos((x-1)q) - cos((x+1)q)] / q,
 * e = exp(-A^2 q^2 / 2); each term an amplitude times one trigonometric
 * function of frequency |x -+ 1| */
static double amplitude(double q, void *vp)
{
  const struct spar *p = vp;
  double w = p->deriv ? 1.0 / (q * (q + p->eps)) : 1.0 / (q * q * (q + p->eps));
  double e = exp(-0.5 * p->A * p->A * q * q);
  switch (p->term) {
  case 0: return e * w;        /* with cos(|x-1| q) (height) or sgn sin (slope) */
  case 1: return e * w;        /* with cos((x+1) q) or sin((x+1) q) */
  case 2: return -w / q;       /* with sin((x+1) q), or cos(|x-1| q) */
  default: return (p->deriv ? 1.0 : -1.0) * w / q; /* sgn sin(|1-x| q), or cos((x+1) q) */
  }
}

static int correction(double eps, double A, double x, int deriv, double *value)
{
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
  gsl_integration_workspace *cw = gsl_integration_workspace_alloc(2000);
  gsl_integration_qawo_table *tab = gsl_integration_qawo_table_alloc(1.0, 1.0, GSL_INTEG_COSINE, 60);
  int status = GSL_ENOMEM;
  double total = 0.0, r, e;
  struct spar p = {eps, A, x, deriv, 0};
  if (!w || !cw || !tab)
    goto done;
  status = GSL_SUCCESS;
  /* [0, 1] in dyadic pieces from eps: the integrand changes on that scale */
  gsl_function H = {head, &p};
  double a = 0.0, b = eps < 1.0 ? eps : 1.0;
  while (a < 1.0) {
    int st = gsl_integration_qag(&H, a, b, 1e-300, 3e-15, 2000, GSL_INTEG_GAUSS41, w, &r, &e);
    if (st && e > 1e-13 * fabs(r) + 1e-300)
      status = st;
    total += r;
    if (getenv("SD_DEBUG_REF")) fprintf(stderr, "head %g %g st %d r %.15g\n", a, b, st, r);
    a = b;
    b = 2.0 * b < 1.0 ? 2.0 * b : 1.0;
  }
  /* the tail by terms */
  gsl_function T = {amplitude, &p};
  double om[4], sg[4];
  int is_sin[4];
  double dm = fabs(x - 1.0), sgm = x > 1.0 ? 1.0 : (x < 1.0 ? -1.0 : 0.0);
  if (!deriv) {
    om[0] = dm;      is_sin[0] = 0; sg[0] = 1.0;
    om[1] = x + 1.0; is_sin[1] = 0; sg[1] = 1.0;
    om[2] = x + 1.0; is_sin[2] = 1; sg[2] = 1.0;
    om[3] = dm;      is_sin[3] = 1; sg[3] = -sgm;  /* sin((1-x)q) = -sgn(x-1) sin(|x-1|q) */
  } else {
    om[0] = dm;      is_sin[0] = 1; sg[0] = sgm;
    om[1] = x + 1.0; is_sin[1] = 1; sg[1] = 1.0;
    om[2] = dm;      is_sin[2] = 0; sg[2] = 1.0;
    om[3] = x + 1.0; is_sin[3] = 0; sg[3] = 1.0;
  }
  for (int t = 0; t < 4; t++) {
    p.term = t;
    if (sg[t] == 0.0 || (is_sin[t] && om[t] == 0.0))
      continue;
    int st;
    if (om[t] == 0.0) {
      st = gsl_integration_qagiu(&T, 1.0, 1e-300, 3e-15, 2000, w, &r, &e);
    } else {
      gsl_integration_qawo_table_set(tab, om[t], 1.0, is_sin[t] ? GSL_INTEG_SINE : GSL_INTEG_COSINE);
      st = gsl_integration_qawf(&T, 1.0, 1e-16, 2000, w, cw, tab, &r, &e);
    }
    if (st && e > 1e-13 * fabs(r) + 1e-16)
      status = st;
    total += sg[t] * r;
    if (getenv("SD_DEBUG_REF")) fprintf(stderr, "term %d om %g sin %d st %d r %.15g\n", t, om[t], is_sin[t], st, r);
  }
done:
  gsl_integration_qawo_table_free(tab);
  gsl_integration_workspace_free(cw);
  gsl_integration_workspace_free(w);
  gsl_set_error_handler(old);
  *value = total;
  return status;
}

/* Int_z^inf erfc(t) dt, by quadrature (the closed form exp(-z^2)/sqrt(pi) -
 * z erfc(z) cancels for large z) */
static double erfc_fn(double t, void *vp) { (void)vp; return gsl_sf_erfc(t); }
static double ierfc(double z)
{
  if (z > 27.0)
    return 0.0;
  if (z < 1.0)
    return exp(-z * z) / sqrt(M_PI) - z * erfc(z);
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  gsl_function F = {erfc_fn, NULL};
  double r = NAN, e;
  if (w)
    gsl_integration_qag(&F, z, 28.0, 0.0, 1e-14, 200, GSL_INTEG_GAUSS41, w, &r, &e);
  gsl_integration_workspace_free(w);
  gsl_set_error_handler(old);
  return r;
}

/* the lens per unit c: Int_x^inf F (height) or -F (slope), x >= 0 */
static double lens(double A, double x, int deriv, int side)
{
  if (A == 0.0) {
    if (deriv)
      return (x < 1.0 || (x == 1.0 && side < 0)) ? x : 0.0;
    return x < 1.0 ? -0.5 * (1.0 - x) * (1.0 + x) : 0.0;
  }
  double s = M_SQRT2 * A;
  if (deriv) { /* -F = min(x, 1) - (erf((x-1)/s) + erf((x+1)/s)) / 2 */
    if (x < 1.0)
      return x - 0.5 * erfc((1.0 - x) / s) + 0.5 * erfc((1.0 + x) / s);
    return 0.5 * (erfc((x - 1.0) / s) + erfc((x + 1.0) / s));
  }
  double h = -0.5 * s * (ierfc(fabs(x - 1.0) / s) + ierfc((x + 1.0) / s));
  if (x < 1.0)
    h -= 0.5 * (1.0 - x) * (1.0 + x);
  return h;
}

int ref_soft_height(double S, double c, double A, double x, double *h1)
{
  double eps = c / (1.5 * S), d;
  int st = correction(eps, A, x, 0, &d);
  *h1 = c * lens(A, x, 0, 0) - c * eps / M_PI * d;
  return st;
}

int ref_soft_slope(double S, double c, double A, double x, int side, double *m)
{
  double eps = c / (1.5 * S), d;
  int st = correction(eps, A, x, 1, &d);
  *m = c * lens(A, x, 1, side) + c * eps / M_PI * d;
  return st;
}
