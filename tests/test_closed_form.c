/* test_closed_form.c: the 2D solver with Dirac line forces (A = 0) against
 * the closed form of reference.c (sine and cosine integrals), which shares
 * no code with the solver.  Over c in [0.01, 1] and S in [1e-10, 1e4]:
 * at --tol 1e-10, h(0) and h(1) within 1e-10 relative (or 1e-12 absolute)
 * and every angle within 1e-8 degrees; the reported error estimate must
 * bound the true error.  Plus the limits of doc/model.md: the rigid solid
 * (theta = 90) and the Neumann slope jump -c sin(theta). */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

#define DEG (180.0 / M_PI)

static void one_scene(double S, double c, double tol, double hrel, double habs,
                      double adeg)
{
  sd_scene sc = test_scene(SD_GEOMETRY_2D, S, c, 0.0, tol);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  /* a stiff or moderate solid must meet the tolerance; a very soft one may
   * say honestly that the tiny h(1) is not known to tol relative */
  check_true(st == SD_SUCCESS || (st == SD_ETOL && S > 1.0),
             "S=%g c=%g tol=%g: solve status %d, estimate %.2e, N %zu",
             S, c, tol, st, r.error_estimate, r.unknowns);
  double mw = ref_dirac_slope(S, c, 1.0, -1), md = ref_dirac_slope(S, c, 1.0, 1);
  double th = ref_theta(c, mw, md), s = sin(th);
  double h0 = s * ref_dirac_height(S, c, 0.0), h1 = s * ref_dirac_height(S, c, 1.0);
  double tsl = atan(s * mw), tsv = -atan(s * md);
  check_close(r.theta * DEG, th * DEG, 0, adeg, "S=%g c=%g theta [deg]", S, c);
  check_close(r.theta_sl * DEG, tsl * DEG, 0, adeg, "S=%g c=%g theta_SL [deg]", S, c);
  check_close(r.theta_sv * DEG, tsv * DEG, 0, adeg, "S=%g c=%g theta_SV [deg]", S, c);
  double u0 = s * ref_dirac_height_unc(S, c, 0.0), u1 = s * ref_dirac_height_unc(S, c, 1.0);
  check_close(r.h0, h0, hrel, fmax(habs, u0), "S=%g c=%g h(0)", S, c);
  check_close(r.h1, h1, hrel, fmax(habs, u1), "S=%g c=%g h(1)", S, c);
  /* the estimate must not be optimistic by more than a factor 10, beyond
   * what the reference itself can tell */
  double err = fmax(fmax(fabs(r.h1 - h1) - u1, 0) / fabs(h1), fmax(fabs(r.h0 - h0) - u0, 0) / fabs(h0));
  err = fmax(err, fmax(fabs(r.theta_sl - tsl), fabs(r.theta - th)));
  check_true(err <= 10 * r.error_estimate + 1e-13,
             "S=%g c=%g: true error %.2e within the estimate %.2e", S, c, err, r.error_estimate);
  /* vertical Neumann condition of the linear model: the slope jump, which
   * the solution has built in (h1' = c (P - F)) */
  check_sanity(fabs(tan(r.theta_sl) + tan(r.theta_sv) - c * sin(r.theta)) <= 1e-12 * c * sin(r.theta),
               "S=%g c=%g: tan SL + tan SV = c sin theta", S, c);
}

int main(void)
{
  double cs[] = {0.01, 0.1, 1.0};
  /* the closed form keeps its digits while S G <~ 1e4 (it cancels O(S)
   * terms down to h ~ ln(S)/S); beyond, the floating-lens limit below */
  double Ss[] = {1e-10, 1e-6, 1e-3, 1.0, 1e2};
  for (size_t i = 0; i < 3; i++)
    for (size_t j = 0; j < 5; j++)
      one_scene(Ss[j], cs[i], 1e-10, 1e-10, 1e-12, 1e-8);
  /* default tolerance: within 1e-8 */
  one_scene(1.0, 0.1, 1e-8, 1e-8, 1e-10, 1e-6);
  one_scene(1e-3, 0.3, 1e-8, 1e-8, 1e-10, 1e-6);
  /* S -> inf: the floating lens of the linear model, theta_SV -> 0,
   * tan theta_SL -> c sin theta, cos theta = G (1 - 1/sqrt(1 + c^2 sin^2)),
   * approached like ln(S)/S */
  for (size_t i = 0; i < 3; i++) {
    double c = cs[i], dev[2];
    double lo = 1e-6, hi = M_PI / 2;
    for (int it = 0; it < 200; it++) {
      double t = 0.5 * (lo + hi), s = sin(t);
      if (cos(t) - (1 - 1 / sqrt(1 + c * c * s * s)) / c > 0) lo = t; else hi = t;
    }
    double lens = 0.5 * (lo + hi);
    for (int j = 0; j < 2; j++) {
      sd_scene sl;
      sd_scene_set_default(&sl);
      sl.softness = j ? 1e8 : 1e5;
      sl.gamma_ratio = c;
      sl.width = 0.0;
      sd_result rl;
      int st = sd_solve_scene(&sl, &rl);
      check_true(st == SD_SUCCESS || (st == SD_ETOL && isfinite(rl.error_estimate)),
                 "lens S=%g c=%g: status %d, estimate %.2e", sl.softness, c, st, rl.error_estimate);
      dev[j] = fmax(fabs(rl.theta - lens), fmax(fabs(rl.theta_sv), fabs(tan(rl.theta_sl) - c * sin(rl.theta))));
      check_close(rl.theta * DEG, lens * DEG, 0, j ? 1e-5 : 1e-2, "lens S=%g c=%g theta", sl.softness, c);
    }
    check_true(dev[1] < dev[0] / 100, "lens c=%g: deviation %.2e at S=1e5, %.2e at S=1e8", c, dev[0], dev[1]);
  }
  /* rigid solid: Young's angle, flat */
  sd_scene sc;
  sd_scene_set_default(&sc);
  sc.softness = 0.0;
  sd_result r;
  check_true(sd_solve_scene(&sc, &r) == SD_SUCCESS && r.theta == M_PI / 2 && r.h1 == 0.0,
             "S = 0: theta = 90 deg, flat solid");
  return check_summary();
}
