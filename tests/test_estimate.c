/* test_estimate.c: error_estimate against the true error, beyond the 2D
 * A = 0 scenes of test_closed_form.  The true error is measured the way the
 * estimate is defined (doc/interface.md): the largest of the relative errors of
 * h0 and h1 and the absolute errors of the angles in radians.  It must not
 * exceed the estimate, and the estimate must not exceed it absurdly (by
 * more than RATIO, or sit above the scene's tol when the true error is far
 * below it).  References:
 *  - 2D, A > 0: the Gaussian convolution of the closed-form Green's function
 *    (tests/reference.c: h0, h1, the slope extrema, theta by bisection);
 *  - axisymmetric: the Hankel transform by oscillatory quadrature
 *    (hankel.c, an independent route through Bessel transforms): h0, h1 per
 *    unit sin(theta), and at A = 0 the one-sided slopes, hence theta and the
 *    solid angles (bisection of tests/reference.c);
 *  - --young and --nonlinear have no closed form or transform: the same
 *    scene solved at a tol four orders of magnitude finer than the
 *    reported solve is the reference (asserted: its own estimate is at
 *    least 100 times below the estimate checked; the self-convergence of
 *    the method, the one route inside their range).
 * "Not absurdly above" is at most RATIO times the true error, or the
 * rounding floor of the heights on stiff solids (ROUNDING), or the
 * reference's own floor, whichever is largest. */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

/* the estimate compares the reported order n with n + 2 (driver.c) and
 * must stay within ten times the true error */
#define RATIO 10.0
/* the scatter of the heights between converged orders on stiff solids
 * (S = 1e-8, c = 0.1, A = 1e-3: 4e-12 in h(0) between orders 18 and 26) */
#define ROUNDING 1e-12

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(a), fabs(b)); }

/* floor_: what the reference itself may be off (the measured error is known
 * only to within it) */
static void judge(const char *what, int st, const sd_result *r, double err, double floor_)
{
  double e = r->error_estimate;
  check_true(st == SD_SUCCESS || st == SD_ETOL, "%s: status %d", what, st);
  check_true(err <= e + floor_, "%s: true error %.2e within the estimate %.2e (+ the reference's %.0e)",
             what, err, e, floor_);
  check_true(e <= RATIO * fmax(err, fmax(floor_, ROUNDING)),
             "%s: the estimate %.2e within %g times the true error %.2e (floors: the reference's %.0e, "
             "rounding %.0e)", what, e, RATIO, err, floor_, ROUNDING);
}

static void gauss_2d(double S, double c, double A, double tol)
{
  sd_scene sc = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  struct ref_values f;
  ref_scene(S, c, A, &f);
  double err = fmax(fmax(rel(r.h0, f.h0), rel(r.h1, f.h1)),
                    fmax(fabs(r.theta - f.theta), fmax(fabs(r.theta_sl - f.theta_sl), fabs(r.theta_sv - f.theta_sv))));
  double unc = fmax(ref_gauss_height_unc(S, c, A, -1.0) / fabs(f.h0 / sin(f.theta)),
                    ref_gauss_height_unc(S, c, A, 0.0) / fabs(f.h1 / sin(f.theta)));
  char what[160];
  snprintf(what, sizeof what, "2D S=%g c=%g A=%g tol %g (Gaussian convolution, rounding %.0e)", S, c, A, tol, unc);
  judge(what, st, &r, err, fmax(unc, 1e-13));
}

static void hankel_axi(double S, double c, double A, double tol)
{
  sd_scene sc = test_scene(SD_GEOMETRY_AXI, S, c, A, tol);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  double h0, h1, mw, md;
  int hs = sd_hankel_point_values(&sc, &h0, &h1, &mw, &md);
  char what[160];
  snprintf(what, sizeof what, "axi S=%g c=%g A=%g tol %g (Hankel transform)", S, c, A, tol);
  check_true(hs == SD_SUCCESS, "%s: the reference succeeds (status %d)", what, hs);
  double s = sin(r.theta), err = fmax(rel(r.h0 / s, h0), rel(r.h1 / s, h1));
  if (A == 0.0) {
    double th = ref_theta(c, mw, md), sn = sin(th);
    err = fmax(fmax(rel(r.h0, sn * h0), rel(r.h1, sn * h1)),
               fmax(fabs(r.theta - th), fmax(fabs(r.theta_sl - atan(sn * mw)), fabs(r.theta_sv + atan(sn * md)))));
  }
  judge(what, st, &r, err, 1e-12); /* validate's accuracy of the Hankel quadrature */
}

static void finer(sd_scene sc, double ref_tol, const char *label)
{
  sd_result r, f;
  int st = sd_solve_scene(&sc, &r);
  sd_scene sf = sc;
  sf.tol = ref_tol;
  int sr = sd_solve_scene(&sf, &f);
  char what[200];
  snprintf(what, sizeof what, "%s %s S=%g c=%g A=%g tol %g (reference: tol %g, estimate %.1e)", label,
           sc.geometry ? "axi" : "2D", sc.softness, sc.gamma_ratio, sc.width, sc.tol, ref_tol, f.error_estimate);
  check_true(sr == SD_SUCCESS && f.error_estimate < 1e-2 * r.error_estimate,
             "%s: the reference solve succeeds, 100 times finer than the estimate checked", what);
  judge(what, st, &r, sd_result_distance(&r, &f, INFINITY), f.error_estimate);
}

int main(void)
{
  gauss_2d(1e-2, 0.1, 1e-3, 1e-6);
  gauss_2d(1.0, 0.3, 1e-2, 1e-6);
  gauss_2d(1e-4, 0.5, 1e-3, 1e-8);
  hankel_axi(1.0, 0.1, 0.0, 1e-6);
  hankel_axi(1e-2, 0.3, 0.0, 1e-8);
  hankel_axi(1e-1, 0.1, 1e-2, 1e-6);
  hankel_axi(1.0, 0.1, 1e-3, 1e-6);
  sd_scene sy = test_scene(SD_GEOMETRY_2D, 1e-2, 0.1, 1e-3, 1e-6);
  sy.young_deg = 60.0;
  finer(sy, 1e-10, "--young 60");
  sy.width = 0.0;
  finer(sy, 1e-10, "--young 60");
  sy = test_scene(SD_GEOMETRY_AXI, 1.0, 0.1, 1e-3, 1e-5);
  sy.young_deg = 120.0;
  finer(sy, 1e-9, "--young 120");
  sd_scene sn = test_scene(SD_GEOMETRY_2D, 1.0, 0.5, 1e-3, 1e-4);
  sn.nonlinear = 1;
  finer(sn, 1e-10, "--nonlinear");
  sn.width = 0.0;
  sn.tol = 1e-3;
  finer(sn, 1e-9, "--nonlinear");
  return check_summary();
}
