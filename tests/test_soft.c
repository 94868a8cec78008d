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
  /* the reference's own floor: 1e-13 relative in the heights */
  check_true(e <= fmax(r.error_estimate, 1e-13),
             "S=%g c=%g A=%g tol=%g: true error %.2e within the estimate %.2e (h(1) = %.6e)",
             S, c, A, tol, e, r.error_estimate, r.h1);
  if (st == SD_SUCCESS)
    check_true(e <= tol, "S=%g c=%g A=%g tol=%g: ok means within tol (true error %.2e)",
               S, c, A, tol, e);
  return e;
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

  /* 2. the solver against them */
  one_scene(1e2, 0.1, 0.0, 1e-10, 1);
  one_scene(1e3, 0.1, 0.0, 1e-10, 1);
  one_scene(1e4, 0.01, 0.0, 1e-8, 1);
  one_scene(1e6, 0.1, 0.0, 1e-8, 0);
  one_scene(1e8, 0.1, 0.0, 1e-8, 0);
  one_scene(1e8, 0.001, 0.0, 1e-8, 0);
  one_scene(1e4, 0.1, 1e-3, 1e-10, 1);
  one_scene(1e8, 0.1, 1e-3, 1e-8, 1);
  one_scene(1e6, 1.0, 0.1, 1e-10, 1);
  one_scene(1e5, 0.1, 1e-6, 1e-8, 1);

  /* 3. the soft branch: S h(1) linear in ln S, slope 4 c^2 sin(theta) / (9 pi) */
  {
    double c = 0.1, Sh[2], th[2], Ss[2] = {1e5, 1e7};
    for (int i = 0; i < 2; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_2D, Ss[i], c, 0.0, 1e-8);
      sd_result r;
      sd_solve_scene(&sc, &r);
      Sh[i] = Ss[i] * r.h1;
      th[i] = r.theta;
    }
    double slope = (Sh[1] - Sh[0]) / log(Ss[1] / Ss[0]);
    double law = 4.0 * c * c * sin(0.5 * (th[0] + th[1])) / (9.0 * M_PI);
    check_close(slope, law, 1e-4, 0, "soft branch c=%g: d(S h(1))/d(ln S) = 4 c^2 sin(theta)/(9 pi)", c);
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
