/* test_gaussian.c: the 2D solver with Gaussian line forces (A > 0) against
 * an independent real-space reference: the closed-form Green's function of
 * reference.c convolved with the Gaussian by adaptive quadrature, its slope
 * extrema located by a scan and Brent's minimiser.  Plus two limits of
 * doc/model.md: S/A << 1 leaves the solid flat at the contact line
 * (theta_S -> 180 deg), S/A >> 1 with S << 1 gives the symmetric Neumann
 * cusp (theta_SL = theta_SV). */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

#define DEG (180.0 / M_PI)

static sd_result solve(double S, double c, double A, double tol)
{
  sd_scene sc = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  check_true(st == SD_SUCCESS || (st == SD_ETOL && S > 1.0),
             "S=%g c=%g A=%g tol=%g: status %d, estimate %.2e, N %zu",
             S, c, A, tol, st, r.error_estimate, r.unknowns);
  return r;
}

static void against_reference(double S, double c, double A, double tol,
                              double hrel, double habs, double adeg)
{
  sd_result r = solve(S, c, A, tol);
  double mw, md;
  ref_gauss_extrema(S, c, A, &mw, &md);
  double th = ref_theta(c, mw, md), s = sin(th);
  check_close(r.theta * DEG, th * DEG, 0, adeg, "S=%g c=%g A=%g theta", S, c, A);
  check_close(r.theta_sl * DEG, atan(s * mw) * DEG, 0, adeg, "S=%g c=%g A=%g theta_SL", S, c, A);
  check_close(r.theta_sv * DEG, -atan(s * md) * DEG, 0, adeg, "S=%g c=%g A=%g theta_SV", S, c, A);
  double u0 = s * ref_gauss_height_unc(S, c, A, -1.0), u1 = s * ref_gauss_height_unc(S, c, A, 0.0);
  check_close(r.h0, s * ref_gauss_height(S, c, A, -1.0), hrel, fmax(habs, u0), "S=%g c=%g A=%g h(0)", S, c, A);
  check_close(r.h1, s * ref_gauss_height(S, c, A, 0.0), hrel, fmax(habs, u1), "S=%g c=%g A=%g h(1)", S, c, A);
}

int main(void)
{
  against_reference(1.0, 0.1, 1e-5, 1e-10, 1e-10, 0.0, 1e-8);
  against_reference(1e-3, 0.1, 1e-5, 1e-10, 1e-10, 0.0, 1e-8);
  against_reference(1e2, 0.1, 1e-5, 1e-10, 1e-10, 0.0, 1e-8);
  against_reference(1e-3, 1.0, 1e-2, 1e-10, 1e-10, 0.0, 1e-8);
  against_reference(1e-6, 0.01, 1e-9, 1e-10, 1e-10, 0.0, 1e-8);
  against_reference(1.0, 0.3, 1e-12, 1e-10, 1e-10, 0.0, 1e-8);
  against_reference(1.0, 0.1, 1e-5, 1e-8, 1e-8, 0.0, 1e-6);
  /* k = 1.5e-7 << A: theta_SL is the top of the slope's spike over the
   * elastocapillary length at the pressure step (it was 1.4e-7 deg off
   * with the grading stopped at sqrt(tol)) */
  against_reference(1e-7, 1.0, 0.1, 1e-10, 1e-10, 0.0, 1e-10);
  against_reference(1e-10, 0.1, 1e-3, 1e-10, 1e-10, 0.0, 1e-10);

  /* S/A << 1: the solid stays flat at the contact line */
  sd_result r = solve(1e-9, 0.1, 1e-3, 1e-8);
  check_true(M_PI - r.theta_s < 1e-5, "S/A = 1e-6: pi - theta_S = %.3e deg small",
             (M_PI - r.theta_s) * DEG);
  /* S/A >> 1 with S << 1: symmetric Neumann cusp, theta stays 90 deg */
  r = solve(1e-4, 0.1, 1e-10, 1e-8);
  check_close(r.theta_sl, r.theta_sv, 2e-2, 0, "S/A = 1e6: theta_SL = theta_SV (cusp)");
  check_close(r.theta * DEG, 90.0, 0, 0.05, "S = 1e-4: theta near Young's 90 deg");
  return check_summary();
}
