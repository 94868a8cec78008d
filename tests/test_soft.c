/* test_soft.c: very soft solids, k = 3 S / (2 c) >> 1, where the heights
 * are O(c ln(S) / S) differences of O(c) terms.
 *
 * The references share no code with the solver and reach S = 1e8 with
 * digits to spare:
 *  - soft_reference.c: the transform split into the floating lens (closed
 *    form) and its elastic correction (quadrature, cancellation-free);
 *  - quad_reference.c: the closed form in Si/Ci evaluated in __float128;
 *  - reference.c: the same closed form and the Gaussian convolution in
 *    double, for the stiffer scenes.
 * Checked: the two soft references against each other; the solver's
 * heights (relative) and angles (radians) against them at --tol 1e-10 and
 * the default tolerance, and its estimate against its true error; the soft
 * branch of the paper's Fig. 4a made exact: S h(1) grows like
 * (4 c^2 sin(theta) / (9 pi)) ln S (the leading elastic correction of the
 * lens: F[h1] = c fh / (q (q + eps)) = lens - c eps fh / (q^2 (q + eps)),
 * and near q = 0 fh = -(2/3) q^2, so h1(1) = (2 c eps / (3 pi)) ln(1/eps) +
 * O(eps), eps = 2c/(3S)); loose tolerances; the axisymmetric drop at the
 * top of the range of A. */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_dawson.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

/* slope extremum of the soft reference on one side (A > 0): a scan of
 * [0, 20A] and golden-section refinement */
static double soft_extremum(double S, double c, double A, int wet)
{
  double lo = wet ? 1.0 - 20.0 * A : 1.0, hi = wet ? 1.0 : 1.0 + 20.0 * A;
  double sign = wet ? 1.0 : -1.0, best = -INFINITY, xb = lo, m;
  const int ns = 80;
  for (int i = 0; i <= ns; i++) {
    double x = lo + (hi - lo) * i / ns;
    ref_soft_slope(S, c, A, x, wet ? -1 : 1, &m);
    if (sign * m > best) { best = sign * m; xb = x; }
  }
  double a = fmax(lo, xb - (hi - lo) / ns), b = fmin(hi, xb + (hi - lo) / ns);
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  for (int it = 0; it < 60 && b - a > 1e-9 * A; it++) {
    double x1 = b - g * (b - a), x2 = a + g * (b - a), m1, m2;
    ref_soft_slope(S, c, A, x1, 1, &m1);
    ref_soft_slope(S, c, A, x2, 1, &m2);
    if (sign * m1 > sign * m2) b = x2; else a = x1;
  }
  ref_soft_slope(S, c, A, 0.5 * (a + b), 1, &m);
  return fmax(best, sign * m) * sign;
}

static double limit_integrand(double q, void *p)
{
  (void)p;
  if (q < 1e-3) /* J0 - 2 J1/q = -q^2/8 + q^4/96 - ..., J0 = 1 - q^2/4 */
    return (-1.0 / 8.0 + q * q / 96.0) * (1.0 - q * q / 4.0);
  double j0 = gsl_sf_bessel_J0(q);
  return (j0 - 2.0 * gsl_sf_bessel_J1(q) / q) * j0 / (q * q);
}

static double axi_soft_limit(double c)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(20000);
  gsl_function F = {limit_integrand, NULL};
  double Q = 2e4, sum = 0.0, v, err;
  for (double a = 0.0; a < Q; a += 100.0) {
    gsl_integration_qag(&F, a, a + 100.0, 1e-15, 1e-13, 20000, GSL_INTEG_GAUSS61, w, &v, &err);
    sum += v;
  }
  gsl_integration_workspace_free(w);
  sum += 1.0 / (2.0 * M_PI * Q * Q);
  return -2.0 * c * c / 3.0 * sum;
}

/* the 2D constant: S h1(1) -> (4c^2/(9 pi)) (ln S + ln(3/(2c))) -
 * (2c^2/(3 pi)) C, C = Int_0^inf (phi(q) cos q - phi(0) 1{q < 1}) / q dq,
 * phi = fh/q^2 = 2 (cos q - sin(q)/q)/q^2 (the correction's integral
 * -(c eps/pi) Int phi cos q/(q + eps) as eps -> 0); beyond q = 1
 * phi cos q = (1 + cos 2q - sin(2q)/q)/q^2: 1/2 and two QAWF terms */
static double phi2d(double q)
{
  if (q < 1e-2) {
    double q2 = q * q;
    return 2.0 * (-1.0 / 3.0 + q2 / 30.0 - q2 * q2 / 840.0 + q2 * q2 * q2 / 45360.0);
  }
  return 2.0 * (cos(q) - sin(q) / q) / (q * q);
}
static double c_head(double q, void *p)
{
  (void)p;
  return q == 0.0 ? 0.0 : (phi2d(q) * cos(q) - phi2d(0.0)) / q;
}
static double c_q3(double q, void *p) { (void)p; return 1.0 / (q * q * q); }
static double c_q4(double q, void *p) { (void)p; return 1.0 / (q * q * q * q); }
static double plane_soft_constant(double c)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(10000);
  gsl_integration_workspace *cw = gsl_integration_workspace_alloc(10000);
  gsl_integration_qawo_table *tc = gsl_integration_qawo_table_alloc(2.0, 1.0, GSL_INTEG_COSINE, 50);
  gsl_integration_qawo_table *ts = gsl_integration_qawo_table_alloc(2.0, 1.0, GSL_INTEG_SINE, 50);
  gsl_function H = {c_head, NULL}, Q3 = {c_q3, NULL}, Q4 = {c_q4, NULL};
  double r1, rc, rs, e;
  /* QAWF reports the limit of its table (GSL_ETABLE) here */
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_integration_qag(&H, 0.0, 1.0, 0.0, 1e-13, 10000, GSL_INTEG_GAUSS61, w, &r1, &e);
  gsl_integration_qawf(&Q3, 1.0, 1e-16, 10000, w, cw, tc, &rc, &e);
  gsl_integration_qawf(&Q4, 1.0, 1e-16, 10000, w, cw, ts, &rs, &e);
  gsl_set_error_handler(old);
  gsl_integration_qawo_table_free(tc);
  gsl_integration_qawo_table_free(ts);
  gsl_integration_workspace_free(w);
  gsl_integration_workspace_free(cw);
  double C = r1 + 0.5 + rc - rs;
  return 4.0 * c * c / (9.0 * M_PI) * log(3.0 / (2.0 * c)) - 2.0 * c * c / (3.0 * M_PI) * C;
}

static void soft_values(double S, double c, double A, struct ref_values *v)
{
  double mw, md, h0, h1;
  if (A == 0.0) {
    ref_soft_slope(S, c, 0.0, 1.0, -1, &mw);
    ref_soft_slope(S, c, 0.0, 1.0, 1, &md);
  } else {
    mw = soft_extremum(S, c, A, 1);
    md = soft_extremum(S, c, A, 0);
  }
  ref_soft_height(S, c, A, 0.0, &h0);
  ref_soft_height(S, c, A, 1.0, &h1);
  ref_values_from(c, mw, md, h0, h1, v);
}

/* the solver against the soft reference: every number within its
 * estimate (and within tol when it says ok); returns the true error */
static double one_scene(double S, double c, double A, double tol, int must_pass)
{
  sd_scene sc = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  struct ref_values v;
  soft_values(S, c, A, &v);
  double e = fmax(fabs(r.h0 - v.h0) / fabs(v.h0), fabs(r.h1 - v.h1) / fabs(v.h1));
  e = fmax(e, fmax(fabs(r.theta - v.theta), fmax(fabs(r.theta_sl - v.theta_sl), fabs(r.theta_sv - v.theta_sv))));
  if (must_pass)
    check_true(st == SD_SUCCESS, "S=%g c=%g A=%g tol=%g: status %d, estimate %.2e",
               S, c, A, tol, st, r.error_estimate);
  else
    check_true(st == SD_SUCCESS || st == SD_ETOL, "S=%g c=%g A=%g tol=%g: status %d (estimate %.2e)",
               S, c, A, tol, st, r.error_estimate);
  /* the reference's own floor: 12 to 14 digits in the heights (S = 1e7,
   * c = 1, A = 1e-6: 6.7e-13 from the solves at tol 1e-10 .. 1e-12, which
   * agree with each other to 7e-15), so the measured error is known to
   * within it */
  check_true(e <= r.error_estimate + 1e-12,
             "S=%g c=%g A=%g tol=%g: true error %.2e within the estimate %.2e (h(1) = %.6e)",
             S, c, A, tol, e, r.error_estimate, r.h1);
  if (st == SD_SUCCESS)
    check_true(e <= tol, "S=%g c=%g A=%g tol=%g: ok means within tol (true error %.2e)",
               S, c, A, tol, e);
  return e;
}

/* ---- the lens's Gaussian part (lens.c, A > 0) by plain adaptive
 * quadrature of GSL's Dawson integral F, none of lens.c's tables:
 * E(t) = (4/pi) Int_t^inf (F - 1/(2v)) dv,
 * H(t) = -t E(t) - (4/pi) Int_0^t (v F - 1/2) dv */
static double dawson_pole_fn(double v, void *p)
{
  (void)p;
  return gsl_sf_dawson(v) - 0.5 / v;
}

static double dawson_mom_fn(double v, void *p)
{
  (void)p;
  return v * gsl_sf_dawson(v) - 0.5;
}

static double quad_E(double t, gsl_integration_workspace *w)
{
  gsl_function F = {dawson_pole_fn, NULL};
  double r, e;
  gsl_integration_qagiu(&F, t, 1e-16, 1e-13, 1000, w, &r, &e);
  return 4.0 / M_PI * r;
}

static double quad_H(double t, gsl_integration_workspace *w)
{
  gsl_function F = {dawson_mom_fn, NULL};
  double r, e;
  gsl_integration_qag(&F, 0.0, t, 1e-16, 1e-13, 1000, GSL_INTEG_GAUSS41, w, &r, &e);
  return -t * quad_E(t, w) - 4.0 / M_PI * r;
}

/* p0 and P0 of the Gaussian lens (2D) against the quadratures above, on
 * both sides of the contact line, relative to their own scale coef */
static void lens_gaussian_part(double A)
{
  sd_scene sc;
  sd_scene_set_default(&sc);
  sc.softness = 1.0;
  sc.width = A;
  sd_lens lens = {0};
  sd_lens_set(&lens, &sc, 1e4);
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  gsl_error_handler_t *old = gsl_set_error_handler_off(); /* their last digits */
  double s = M_SQRT2 * A, worst_p = 0.0, worst_P = 0.0;
  for (int i = -60; i <= 60; i++) {
    double u = 0.9 * i / 60.0 + 1e-3; /* |u| <= 0.9, never 0 */
    double x = 1.0 + u, lam = log((2.0 + u) / fabs(u)), t1 = fabs(u) / s, t2 = (2.0 + u) / s;
    double p0 = lens.coef * (x * lam - 2.0 + 0.5 * M_PI * (quad_E(t1, w) + quad_E(t2, w)));
    double h1 = quad_H(t1, w) * (u < 0.0 ? -1.0 : 1.0), h2 = quad_H(t2, w);
    double P0 = 0.5 * lens.coef * ((x * x - 1.0) * lam - 2.0 * x) -
                lens.coef * 0.5 * M_PI * s * (h1 + h2);
    worst_p = fmax(worst_p, fabs(sd_lens_traction(&lens, u) - p0) / lens.coef);
    worst_P = fmax(worst_P, fabs(sd_lens_running(&lens, u) - P0) / lens.coef);
  }
  check_true(lens.on && worst_p < 1e-14, "lens, A = %g: Gaussian part of p0 against QAGIU of Dawson's integral, %.2g of coef", A, worst_p);
  check_true(lens.on && worst_P < 1e-14, "lens, A = %g: Gaussian part of P0 against QAG of Dawson's integral, %.2g of coef", A, worst_P);
  gsl_set_error_handler(old);
  gsl_integration_workspace_free(w);
  sd_lens_free(&lens);
}

int main(void)
{
  /* 1. the two soft references agree where both hold digits */
  double Sq[] = {1e2, 1e4, 1e6}, cq[] = {0.1, 1.0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++) {
      double S = Sq[i], c = cq[j], a, b, m1, m2;
      ref_soft_height(S, c, 0.0, 1.0, &a);
      ref_soft_height(S, c, 0.0, 0.0, &b);
      ref_soft_slope(S, c, 0.0, 1.0, -1, &m1);
      ref_soft_slope(S, c, 0.0, 1.0, 1, &m2);
      check_close(a, ref_quad_height(S, c, 1.0), 1e-12, 0, "references S=%g c=%g: h1(1)", S, c);
      check_close(b, ref_quad_height(S, c, 0.0), 1e-12, 0, "references S=%g c=%g: h1(0)", S, c);
      check_close(m1, ref_quad_slope(S, c, 1.0, -1), 1e-12, 0, "references S=%g c=%g: h1'(1-)", S, c);
      check_close(m2, ref_quad_slope(S, c, 1.0, 1), 1e-12, 0, "references S=%g c=%g: h1'(1+)", S, c);
    }

  /* 1b. the lens's Gaussian part (its Chebyshev tables) against plain
   * quadrature: t = |x -+ 1|/(sqrt 2 A) from 0 to 14 (A = 0.1) and to 140 */
  lens_gaussian_part(0.1);
  lens_gaussian_part(0.01);

  /* 2. the solver against them */
  one_scene(1e2, 0.1, 0.0, 1e-10, 1);
  one_scene(1e3, 0.1, 0.0, 1e-10, 1);
  one_scene(1e4, 0.01, 0.0, 1e-8, 1);
  /* the heights' constant fixed by the slopes from the far field
   * (solution.c): these exited 1, or were 1e-8 .. 1e-2 off, when it was read
   * off the far potential */
  one_scene(1e6, 0.1, 0.0, 1e-8, 1);
  one_scene(1e8, 0.1, 0.0, 1e-8, 1);
  one_scene(1e8, 0.001, 0.0, 1e-8, 1);
  one_scene(1e8, 0.001, 0.0, 1e-10, 1);
  one_scene(1e7, 1.0, 1e-6, 1e-10, 1);
  one_scene(1e8, 0.5, 1e-6, 1e-8, 1);
  one_scene(1e4, 0.1, 1e-3, 1e-10, 1);
  one_scene(1e8, 0.1, 1e-3, 1e-8, 1);
  one_scene(1e6, 1.0, 0.1, 1e-10, 1);
  one_scene(1e5, 0.1, 1e-6, 1e-8, 1);

  /* 3. the soft branch: S h(1) linear in ln S, slope 4 c^2 sin(theta) / (9 pi) */
  /* (the next term is O(ln(S)/S): over 1e4 .. 1e6 the slope is 2.3e-6
   * off the law, over 1e6 .. 1e8 2.3e-8) */
  {
    double c = 0.1, Sh[3], th[3], Ss[3] = {1e4, 1e6, 1e8}, rtol[2] = {1e-5, 1e-7};
    for (int i = 0; i < 3; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_2D, Ss[i], c, 0.0, 1e-10);
      sd_result r;
      int st = sd_solve_scene(&sc, &r);
      check_true(st == SD_SUCCESS, "soft branch S=%g: status %d", Ss[i], st);
      Sh[i] = Ss[i] * r.h1;
      th[i] = r.theta;
    }
    /* and the constant: S h1(1) against its asymptote (measured 4.6/S
     * relative at S = 1e6 .. 1e8) */
    double K = plane_soft_constant(c), law1 = 4.0 * c * c / (9.0 * M_PI);
    for (int i = 1; i < 3; i++)
      check_close(Sh[i] / sin(th[i]), law1 * log(Ss[i]) + K, 10.0 / Ss[i], 0,
                  "soft branch c=%g, S=%g: S h1(1) against (4c^2/(9pi)) (ln S + ln(3/(2c))) - (2c^2/(3pi)) C",
                  c, Ss[i]);
    for (int i = 0; i < 2; i++) {
      double slope = (Sh[i + 1] - Sh[i]) / log(Ss[i + 1] / Ss[i]);
      double law = 4.0 * c * c * sin(0.5 * (th[i] + th[i + 1])) / (9.0 * M_PI);
      check_close(slope, law, rtol[i], 0,
                  "soft branch c=%g, S=%g..%g: d(S h(1))/d(ln S) = 4 c^2 sin(theta)/(9 pi)", c,
                  Ss[i], Ss[i + 1]);
    }
  }

  /* 3b. the axisymmetric soft branch: S h1(1) tends to a constant, the
   * leading elastic correction of the lens at r = 1,
   *   S h1(1) -> -(2 c^2/3) Int_0^inf (J0(q) - 2 J1(q)/q) J0(q) / q^2 dq
   * (the correction's transform -c fh/(q^2 (1 + k q)), k q >> 1), here by
   * QAG on [0, Q] and the tail's mean 1/(2 pi Q^2) (J0^2 ~ (1 + sin 2q)/(pi q)) */
  {
    double c = 0.1, Sa[3] = {1e6, 1e7, 1e8}, lim = axi_soft_limit(c);
    for (int i = 0; i < 3; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_AXI, Sa[i], c, 0.0, i == 2 ? 1e-10 : 1e-8);
      sd_result r;
      int st = sd_solve_scene(&sc, &r);
      check_true(st == SD_SUCCESS, "axi soft branch S=%g: status %d, estimate %.2e", Sa[i], st,
                 r.error_estimate);
      /* the next term falls like 1/S: measured 0.98/S relative */
      check_close(Sa[i] * r.h1 / sin(r.theta), lim, 3.0 / Sa[i], 0,
                  "axi soft branch c=%g: S h1(1) at S=%g against its limit", c, Sa[i]);
    }
    sd_scene sc = test_scene(SD_GEOMETRY_AXI, 1e8, 1e-3, 0.0, 1e-8);
    sd_result r;
    int st = sd_solve_scene(&sc, &r);
    check_true(st == SD_SUCCESS, "axi S=1e8 c=1e-3: status %d, estimate %.2e", st, r.error_estimate);
  }

  /* 3c. the axisymmetric drop with A > 0 on soft solids (the Dirac lens
   * with its log taken back), against the Hankel transform where it holds
   * (k = 3S/(2c) up to 1.5e6); these exited 1, 1e-9 .. 2e-4 off, without */
  {
    double Sx[4] = {1e3, 1e5, 1e5, 1e4}, cx[4] = {1e-3, 0.1, 0.1, 1.0};
    double Ax[4] = {1e-9, 1e-6, 1e-3, 1e-12}, tx[4] = {1e-8, 1e-8, 1e-10, 1e-8};
    for (int i = 0; i < 4; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_AXI, Sx[i], cx[i], Ax[i], tx[i]);
      sd_result r;
      int st = sd_solve_scene(&sc, &r);
      double h0, h1, mw, md;
      int sh = sd_hankel_point_values(&sc, &h0, &h1, &mw, &md);
      check_true(st == SD_SUCCESS && sh == SD_SUCCESS, "axi S=%g c=%g A=%g tol=%g: status %d (estimate %.2e), reference %d",
                 Sx[i], cx[i], Ax[i], tx[i], st, r.error_estimate, sh);
      double s = sin(r.theta);
      check_close(r.h0, s * h0, tx[i], 0, "axi S=%g c=%g A=%g: h(0) against the Hankel transform", Sx[i], cx[i], Ax[i]);
      check_close(r.h1, s * h1, tx[i], 0, "axi S=%g c=%g A=%g: h(1) against the Hankel transform", Sx[i], cx[i], Ax[i]);
    }
  }

  /* 3d. the library's own quadrature (sd_fourier_point_values, validate's
   * QAWF column) splits the lens off the same way: against the soft
   * reference; whole, it failed from k ~ 1e4 on */
  {
    double Sp[4] = {1e4, 1e6, 1e8, 1e5}, cp[4] = {0.1, 0.1, 1e-3, 1.0}, Ap[4] = {0.0, 0.0, 0.0, 1e-3};
    for (int i = 0; i < 4; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_2D, Sp[i], cp[i], Ap[i], 1e-8);
      double h0, h1, mw, md, r0, r1;
      int st = sd_fourier_point_values(&sc, &h0, &h1, &mw, &md);
      ref_soft_height(Sp[i], cp[i], Ap[i], 0.0, &r0);
      ref_soft_height(Sp[i], cp[i], Ap[i], 1.0, &r1);
      check_true(st == SD_SUCCESS, "QAWF point values S=%g c=%g A=%g: status %d", Sp[i], cp[i], Ap[i], st);
      check_close(h0, r0, 1e-12, 0, "QAWF point values S=%g c=%g A=%g: h1(0)", Sp[i], cp[i], Ap[i]);
      check_close(h1, r1, 1e-12, 0, "QAWF point values S=%g c=%g A=%g: h1(1)", Sp[i], cp[i], Ap[i]);
      if (Ap[i] == 0.0) {
        double m1, m2;
        ref_soft_slope(Sp[i], cp[i], 0.0, 1.0, -1, &m1);
        ref_soft_slope(Sp[i], cp[i], 0.0, 1.0, 1, &m2);
        check_close(mw, m1, 1e-12, 0, "QAWF point values S=%g c=%g: h1'(1-)", Sp[i], cp[i]);
        check_close(md, m2, 1e-12, 1e-16, "QAWF point values S=%g c=%g: h1'(1+)", Sp[i], cp[i]);
      }
    }
  }

  /* 3e. unequal tensions (--young 60) and --nonlinear on soft solids.  The
   * far field that fixes the heights' constant is that of G_d with the
   * source f + n', n = T - G_d h1' (solution.c).  Two checks of it:
   * (i) h(1) does not depend on the point x_m where the far field is
   * matched (before, it moved by 1.6 % from 1e3 to 1e5 with --young 60);
   * (ii) the soft branch, derived here in closed form: with the lens limit
   * T = x under the drop, phi0 of the far field becomes -2 G_d I, and
   * d(S h(1))/d(ln S) = (4 c_d I / (3 pi)) sin(theta), where
   *   linear:    I = 1/(3 G_w), so the slope is 4 c_w c_d sin(theta)/(9 pi);
   *   nonlinear: I = Int_0^1 x^2 / sqrt(G_w^2 - s^2 x^2) dx
   *            = (G_w^2 asin(s/G_w) - s sqrt(G_w^2 - s^2)) / (2 s^3),
   *   the circular lens of the exact tension balance, s = sin(theta).
   * The next term falls like 1/S (measured 0.04/S relative). */
  {
    double Sy[4] = {1e5, 1e6, 1e7, 1e8}, Shy[4], thy[4];
    for (int nl = 0; nl < 2; nl++) {
      int n = nl ? 2 : 4, first = nl ? 1 : 0;
      for (int i = first; i < first + n; i++) {
        sd_scene sc = test_scene(SD_GEOMETRY_2D, Sy[i], 0.1, 0.0, nl && i == 1 ? 1e-10 : (nl ? 1e-8 : 1e-10));
        sc.young_deg = 60.0;
        sc.nonlinear = nl;
        sd_result r;
        sd_solution *sol = NULL;
        sd_mesh *m = NULL;
        int st = sd_solve_scene_keep(&sc, &r, &sol, &m);
        check_true(st == SD_SUCCESS, "%s --young 60 S=%g: status %d, estimate %.2e (tol %g)",
                   nl ? "nonlinear" : "linear", Sy[i], st, r.error_estimate, sc.tol);
        Shy[i] = Sy[i] * r.h1;
        thy[i] = r.theta;
        if (sol && (i == 1 || (!nl && i == 3))) {
          /* (i): matched at 1e3 and 3e4 instead of 1e4 */
          sd_kernel_workspace *ws = sd_kernel_workspace_alloc(m->order);
          double s = sin(r.theta), h[2];
          for (int j = 0; j < 2; j++) {
            sd_solution_far_offset_at(sol, j ? 3e4 : 1e3);
            h[j] = s * sd_solution_height(sol, 0.0, ws);
          }
          sd_solution_far_offset(sol);
          sd_kernel_workspace_free(ws);
          for (int j = 0; j < 2; j++)
            check_close(h[j], r.h1, sc.tol, 0, "%s --young 60 S=%g: h(1) with the far field matched at x = %g",
                        nl ? "nonlinear" : "linear", Sy[i], j ? 3e4 : 1e3);
        }
        if (nl && i == 1) {
          /* the exact Neumann triangle of the three tensions, and its lens
           * limit (the dry solid flat): G_w sin(theta_SL) = sin(theta),
           * G_d - G_w cos(theta_SL) = cos(theta), by bisection here */
          double Gw, Gd;
          sd_scene_tensions(&sc, &Gw, &Gd);
          /* both balances are what the nonlinear solve imposes: sanity */
          check_sanity(fabs(Gw * sin(r.theta_sl) + Gd * sin(r.theta_sv) - sin(r.theta)) < 1e-13,
                       "nonlinear S=1e6: vertical Neumann balance of three tensions");
          check_sanity(fabs(Gd * cos(r.theta_sv) - Gw * cos(r.theta_sl) - cos(r.theta)) < 1e-13,
                       "nonlinear S=1e6: horizontal Neumann balance of three tensions");
          double a = 0.01, b = 3.1;
          for (int it = 0; it < 200; it++) {
            double t = 0.5 * (a + b), ft = Gd - sqrt(Gw * Gw - sin(t) * sin(t)) - cos(t);
            if ((Gd - sqrt(Gw * Gw - sin(a) * sin(a)) - cos(a)) * ft <= 0.0)
              b = t;
            else
              a = t;
          }
          /* theta_SV = O(1/S) moves theta by about as much (measured
           * 1.8e-9 rad at S = 1e6) */
          check_close(r.theta, 0.5 * (a + b), 0.0, 1e-2 / Sy[i],
                      "nonlinear S=1e6: theta against the lens limit of the Neumann triangle (within 1e-2/S)");
        }
        if (sol) {
          sd_solution_free(sol);
          sd_mesh_free(m);
        }
      }
      for (int i = first; i + 1 < first + n; i++) {
        double Gw, Gd, th = 0.5 * (thy[i] + thy[i + 1]), s = sin(th);
        sd_scene sc = test_scene(SD_GEOMETRY_2D, 1.0, 0.1, 0.0, 1e-8);
        sc.young_deg = 60.0;
        sd_scene_tensions(&sc, &Gw, &Gd);
        double I = nl ? (Gw * Gw * asin(s / Gw) - s * sqrt(Gw * Gw - s * s)) / (2.0 * s * s * s)
                      : 1.0 / (3.0 * Gw);
        double slope = (Shy[i + 1] - Shy[i]) / log(Sy[i + 1] / Sy[i]);
        check_close(slope, 4.0 * I * s / (3.0 * M_PI * Gd), 1.0 / Sy[i], 0,
                    "%s --young 60 soft branch S=%g..%g: d(S h(1))/d(ln S) = 4 c_d I sin(theta)/(3 pi)",
                    nl ? "nonlinear" : "linear", Sy[i], Sy[i + 1]);
      }
    }
  }

  /* 3f. the axisymmetric far field's moments (M2/2, -M4/16): h(1) of
   * --young 60 does not move with the matching point, at A = 0 and at
   * A > 0 (the Dirac lens's fixed log then joins the solved alpha) */
  {
    double Az[2] = {0.0, 1e-3};
    for (int i = 0; i < 2; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_AXI, 1e6, 0.1, Az[i], 1e-8);
      sc.young_deg = 60.0;
      sd_result r;
      sd_solution *sol = NULL;
      sd_mesh *m = NULL;
      int st = sd_solve_scene_keep(&sc, &r, &sol, &m);
      check_true(st == SD_SUCCESS && sol, "axi --young 60 S=1e6 A=%g: status %d, estimate %.2e", Az[i], st,
                 r.error_estimate);
      if (!sol)
        continue;
      sd_kernel_workspace *ws = sd_kernel_workspace_alloc(m->order);
      double s = sin(r.theta);
      for (int j = 0; j < 2; j++) {
        sd_solution_far_offset_at(sol, j ? 3e4 : 1e3);
        check_close(s * sd_solution_height(sol, 0.0, ws), r.h1, sc.tol, 0,
                    "axi --young 60 S=1e6 A=%g: h(1) with the far field matched at x = %g", Az[i],
                    j ? 3e4 : 1e3);
      }
      sd_kernel_workspace_free(ws);
      sd_solution_free(sol);
      sd_mesh_free(m);
    }
  }

  /* 4. loose tolerances are met too (the default scene, and S = 100) */
  double tols[] = {1e-2, 1e-3, 1e-4, 1e-5};
  for (int i = 0; i < 4; i++) {
    sd_scene sc;
    sd_scene_set_default(&sc);
    sc.tol = tols[i];
    sd_result r;
    int st = sd_solve_scene(&sc, &r);
    double h1 = sin(r.theta) * ref_gauss_height(sc.softness, sc.gamma_ratio, sc.width, 0.0);
    check_true(st == SD_SUCCESS && fabs(r.h1 - h1) <= tols[i] * fabs(h1),
               "default scene at tol %g: status %d, estimate %.2e, h(1) %.2e off", tols[i], st,
               r.error_estimate, fabs(r.h1 / h1 - 1));
    sc.softness = 100.0;
    st = sd_solve_scene(&sc, &r);
    check_true(st == SD_SUCCESS, "S=100 at tol %g: status %d, estimate %.2e", tols[i], st,
               r.error_estimate);
  }

  /* 5. the axisymmetric drop at A = 0.1, against the Hankel transform */
  {
    sd_scene sc = test_scene(SD_GEOMETRY_AXI, 1.0, 0.1, 0.1, 1e-8);
    sd_result r;
    int st = sd_solve_scene(&sc, &r);
    double h0, h1, mw, md;
    int sh = sd_hankel_point_values(&sc, &h0, &h1, &mw, &md);
    check_true(st == SD_SUCCESS && sh == SD_SUCCESS, "axi A=0.1: status %d, reference %d", st, sh);
    double s = sin(r.theta);
    check_close(r.h0, s * h0, 1e-8, 0, "axi A=0.1: h(0) against the Hankel transform");
    check_close(r.h1, s * h1, 1e-8, 0, "axi A=0.1: h(1) against the Hankel transform");
  }
  return check_summary();
}
