/* test_nonlinear.c: the exact solid-tension term (--nonlinear), against
 * what doc/model.md (Beyond the paper) says it should show:
 *  - agreement with the linear model to O(c^2) as c -> 0: the fitted order
 *    of the relative difference in theta_SL over c = 0.2, 0.1, 0.05;
 *  - the exact floating-lens limit S -> infinity: the Neumann triangle of
 *    three tensions, cos(theta) = (G_SV^2 + 1 - G_SL^2) / (2 G_SV),
 *    G_SL sin(theta_SL) = sin(theta), theta_SV = 0 (equal tensions:
 *    cos(theta) = c/2), in 2D and axisymmetric, and with theta_Y = 60;
 *  - quadratic convergence of Newton's method (the residual history);
 *  - a clear failure where no solution exists: c = 3 has no lens
 *    (c/2 > 1), so the scene must fail, never print a number;
 *  - A = 0: the limit of narrow Gaussians, and the 120-degree Neumann
 *    triangle of three equal tensions at the point contact line. */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define DEG (180.0 / M_PI)

static sd_result solve(sd_geometry geometry, double S, double c, double A, double young,
                       int nonlinear, double tol, int *st)
{
  sd_scene sc = test_scene(geometry, S, c, A, tol);
  sc.young_deg = young;
  sc.nonlinear = nonlinear;
  sd_result r;
  *st = sd_solve_scene(&sc, &r);
  return r;
}

static void small_slopes(void)
{
  const double c[3] = {0.2, 0.1, 0.05};
  double d[3];
  for (int i = 0; i < 3; i++) {
    int s1, s2;
    sd_result a = solve(SD_GEOMETRY_2D, 1.0, c[i], 1e-3, 90.0, 0, 1e-9, &s1);
    sd_result b = solve(SD_GEOMETRY_2D, 1.0, c[i], 1e-3, 90.0, 1, 1e-9, &s2);
    check_true(s1 == SD_SUCCESS && s2 == SD_SUCCESS, "c = %g: linear and nonlinear solved (estimates %.1e, %.1e)",
               c[i], a.error_estimate, b.error_estimate);
    d[i] = fabs(b.theta_sl - a.theta_sl) / a.theta_sl;
  }
  double p1 = log(d[0] / d[1]) / log(2.0), p2 = log(d[1] / d[2]) / log(2.0);
  check_close(p1, 2.0, 0.0, 0.15, "nonlinear - linear theta_SL, relative, order in c (0.2 -> 0.1)");
  check_close(p2, 2.0, 0.0, 0.1, "nonlinear - linear theta_SL, relative, order in c (0.1 -> 0.05)");
}

static void lens(sd_geometry geometry, double c, double young)
{
  int st;
  sd_result r = solve(geometry, 1e6, c, 1e-7, young, 1, 1e-6, &st);
  /* h(1) -> 0 like ln(S)/S is not known to tol relative there: SD_ETOL is
   * the honest answer, and the angles are still valid */
  check_true(st == SD_SUCCESS || st == SD_ETOL, "lens S = 1e6, c = %g, theta_Y = %g (%s): status %d",
             c, young, geometry ? "axi" : "2D", st);
  sd_scene sc;
  sd_scene_set_default(&sc);
  sc.gamma_ratio = c;
  sc.young_deg = young;
  double Gw, Gd;
  sd_scene_tensions(&sc, &Gw, &Gd);
  double th = acos((Gd * Gd + 1.0 - Gw * Gw) / (2.0 * Gd)), tsl = asin(sin(th) / Gw);
  check_close(r.theta * DEG, th * DEG, 0.0, 2e-4, "exact lens theta (deg), c = %g, theta_Y = %g (%s)", c, young, geometry ? "axi" : "2D");
  check_close(r.theta_sl * DEG, tsl * DEG, 0.0, 2e-4, "exact lens theta_SL (deg)");
  check_close(r.theta_sv * DEG, 0.0, 0.0, 1e-3, "exact lens theta_SV -> 0 (deg)");
}

static void newton_order(void)
{
  /* the first Newton solve, from the scaled linear solution, at c = 1 */
  sd_scene sc = test_scene(SD_GEOMETRY_2D, 1.0, 1.0, 1e-3, 1e-6);
  sc.nonlinear = 1;
  sd_mesh_params par;
  sd_mesh_params_for_tol(sc.tol, &par);
  sd_mesh *m = sd_mesh_alloc(&sc, &par);
  sd_solution *sol = sd_solution_alloc(m);
  sd_newton_report rep;
  double theta;
  int st = sd_solve_nonlinear(&sc, sol, NULL, &theta, &rep, NULL);
  check_true(st == SD_SUCCESS, "nonlinear solve on one mesh: status %d, %d Newton steps first, %d in all",
             st, rep.iterations, rep.total);
  /* while the residual is well above the rounding floor, each step squares
   * it up to a constant (measured 8 to 25) */
  int quadratic = 1, seen = 0;
  for (int k = 0; k + 1 <= rep.iterations; k++) {
    double a = rep.history[k], b = rep.history[k + 1];
    printf("      Newton step %d: residual %.3e -> %.3e\n", k, a, b);
    if (a < 1e-2 && b > 1e-13) {
      seen++;
      if (!(b < 100.0 * a * a))
        quadratic = 0;
    }
  }
  check_true(seen >= 1 && quadratic, "Newton converges quadratically: r_{k+1} < 100 r_k^2 on %d steps (a linear rate would fail it below 1e-4)", seen);
  check_true(rep.history[rep.iterations] < 1e-12, "Newton reaches the rounding floor (%.2e)", rep.history[rep.iterations]);
  sd_solution_free(sol);
  sd_mesh_free(m);
}

static void no_lens(void)
{
  int st;
  solve(SD_GEOMETRY_2D, 1e6, 3.0, 1e-7, 90.0, 1, 1e-6, &st);
  check_true(st != SD_SUCCESS && st != SD_ETOL, "c = 3, S = 1e6: no Neumann triangle, the solve fails (status %d: %s)",
             st, sd_strerror(st));
}

/* A = 0: the log coefficient is solved for; the Dirac line is the limit of
 * narrow Gaussians, and with three equal tensions (c = 1) the exact Neumann
 * conditions at the point contact line are the 120-degree triangle */
static void dirac(void)
{
  const double c[2] = {0.1, 1.0};
  for (int i = 0; i < 2; i++) {
    int s0, s1;
    sd_result a = solve(SD_GEOMETRY_2D, 1.0, c[i], 0.0, 90.0, 1, 1e-6, &s0);
    sd_result b = solve(SD_GEOMETRY_2D, 1.0, c[i], 1e-9, 90.0, 1, 1e-6, &s1);
    check_true((s0 == SD_SUCCESS || s0 == SD_ETOL) && (s1 == SD_SUCCESS || s1 == SD_ETOL),
               "nonlinear A = 0 and A = 1e-9, c = %g: status %d, %d (estimates %.1e, %.1e)", c[i], s0, s1,
               a.error_estimate, b.error_estimate);
    check_close(a.theta * DEG, b.theta * DEG, 0, 1e-5, "nonlinear, c = %g: the Dirac line is the limit A -> 0 (theta, deg)", c[i]);
    check_close(a.theta_sl * DEG, b.theta_sl * DEG, 0, 1e-5, "nonlinear, c = %g: theta_SL, deg", c[i]);
    if (c[i] == 1.0)
      /* the vertical condition is built into the solve: with it the
       * horizontal one makes the triangle */
      check_sanity(fabs((a.theta + a.theta_sl) * DEG - 120.0) <= 1e-9,
                   "nonlinear A = 0, c = 1: theta + theta_SL = 120 deg (three equal tensions)");
  }
}

int main(void)
{
  small_slopes();
  lens(SD_GEOMETRY_2D, 1.0, 90.0);
  lens(SD_GEOMETRY_2D, 0.5, 90.0);
  lens(SD_GEOMETRY_2D, 0.5, 60.0);
  lens(SD_GEOMETRY_AXI, 1.0, 90.0);
  newton_order();
  no_lens();
  dirac();
  return check_summary();
}
