/* test_hard.c: hard scenes (the pitfalls of doc/model.md, Numerical facts): A = 1e-12,
 * S = 1e-12 and 1e8, c = 1e-3 and 1, S/A from 1e-3 to 1e9, and colliding
 * scales (A = 3SG/2).  Each must give finite numbers and either meet --tol
 * (checked against the closed form or the Gaussian convolution where those
 * keep their digits, within the estimate when it says SD_ETOL); a scene
 * without a reference is counted as skipped. */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

/* one scene in either geometry: finite, honest, and against the
 * independent reference where that keeps its digits: the closed form or
 * the Gaussian convolution in 2D (k <= 1e3), the Hankel transform
 * axisymmetric (A = 0 or A >= 1e-3, moderate S) */
static void hard_in(sd_geometry g, double S, double c, double A, double tol)
{
  int axi = g == SD_GEOMETRY_AXI;
  sd_scene sc = test_scene(g, S, c, A, tol);
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  double v[] = {r.theta, r.theta_sl, r.theta_sv, r.h0, r.h1, r.F_el, r.F_S,
                axi ? r.volume : r.area, r.error_estimate};
  int finite = 1;
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
    finite &= isfinite(v[i]);
  const char *gn = axi ? "axi " : "";
  check_true((st == SD_SUCCESS || st == SD_ETOL) && finite,
             "%sS=%g c=%g A=%g tol=%g: status %d, estimate %.2e, N %zu, finite %d", gn, S, c, A, tol,
             st, r.error_estimate, r.unknowns, finite);
  /* the status is defined by the estimate against tol */
  check_sanity(st == SD_SUCCESS ? r.error_estimate <= tol : (st == SD_ETOL && r.error_estimate > tol),
               "%sS=%g c=%g A=%g: status %d agrees with estimate %.2e vs tol %g", gn, S, c, A, st,
               r.error_estimate, tol);
  if (st != SD_SUCCESS && st != SD_ETOL)
    return;
  /* within tol, or within the estimate when tol was out of reach: an
   * estimate must bound the true error */
  double allow = 10 * fmax(tol, st == SD_ETOL ? r.error_estimate : 0.0);
  if (axi) {
    if (S > 1e2 || S < 1e-6 || (A > 0.0 && A < 1e-3)) {
      check_skip("%sS=%g c=%g A=%g: no Hankel reference (it keeps its digits for 1e-6 <= S <= 100 and A = 0 or A >= 1e-3)",
                 gn, S, c, A);
      return;
    }
    double h0, h1, mw, md, s = sin(r.theta);
    int hs = sd_hankel_point_values(&sc, &h0, &h1, &mw, &md);
    check_true(hs == SD_SUCCESS, "  axi S=%g c=%g A=%g: the Hankel reference itself succeeds (status %d)", S, c, A, hs);
    if (hs == SD_SUCCESS)
      check_close(r.h1, s * h1, allow, 1e-14, "  axi h(1) against the Hankel transform");
    return;
  }
  if (1.5 * S / c > 1e3) {
    /* soft: the lens and its correction by quadrature (soft_reference.c),
     * where the closed form and the Gaussian convolution lose digits */
    double h0r, h1r, s = sin(r.theta);
    /* (its QAWF tails report GSL's table limit or roundoff, GSL status 21
     * or 11, with the values converged: test_soft checks them against the
     * __float128 closed form) */
    ref_soft_height(S, c, A, 0.0, &h0r);
    ref_soft_height(S, c, A, 1.0, &h1r);
    check_true(isfinite(h0r) && isfinite(h1r), "  S=%g c=%g A=%g: the soft reference is finite", S, c, A);
    check_close(r.h0, s * h0r, allow, 0, "  h(0) against the soft reference");
    check_close(r.h1, s * h1r, allow, 0, "  h(1) against the soft reference");
    return;
  }
  if (S * 1e4 < 1e-12) {
    check_skip("S=%g c=%g A=%g: no 2D reference (h below 1e-12 for S < 1e-16)", S, c, A);
    return;
  }
  struct ref_values f;
  ref_scene(S, c, A, &f);
  check_true(isfinite(f.theta_sl) && isfinite(f.h1), "  S=%g c=%g A=%g: the reference itself is finite", S, c, A);
  check_close(r.theta_sl, f.theta_sl, 0, allow + 1e-14, "  theta_SL against the reference");
  check_close(r.h1, f.h1, allow, 1e-14, "  h(1) against the reference");
}

static void hard(double S, double c, double A, double tol) { hard_in(SD_GEOMETRY_2D, S, c, A, tol); }
static void hard_axi(double S, double c, double A, double tol) { hard_in(SD_GEOMETRY_AXI, S, c, A, tol); }

int main(void)
{
  hard_axi(1.0, 0.1, 1e-12, 1e-8);
  hard_axi(1e8, 0.1, 0.0, 1e-8);
  hard_axi(1e-12, 0.1, 0.0, 1e-8);
  hard_axi(1e-3, 1e-3, 1e-3, 1e-8);
  hard_axi(1.0, 1.0, 0.0, 1e-8);
  hard_axi(1e-2, 1.0, 1.5e-2, 1e-8); /* A = 3SG/2 */
  hard(1.0, 0.1, 1e-12, 1e-8);     /* the smallest force width */
  hard(1e-12, 0.1, 1e-5, 1e-8);    /* the stiffest solid, S/A = 1e-7 */
  hard(1e-12, 0.1, 0.0, 1e-8);
  hard(1e8, 0.1, 1e-5, 1e-8);      /* the softest */
  hard(1e8, 1e-3, 0.0, 1e-8);      /* k = 1.5e11 */
  hard(1e-3, 1e-3, 1e-5, 1e-8);    /* stiff solid tension: G = 1000 */
  hard(1.0, 1.0, 1e-5, 1e-8);      /* large slopes of the linear model */
  hard(1e-9, 0.1, 1e-6, 1e-8);     /* S/A = 1e-3 */
  hard(1e-3, 0.1, 1e-12, 1e-8);    /* S/A = 1e9 */
  hard(1e-6, 0.1, 1.5e-5, 1e-8);   /* A = 3SG/2: the scales collide */
  hard(1e-2, 1.0, 1.5e-2, 1e-8);   /* again, with c = 1 */
  hard(1e-12, 1e-3, 1e-12, 1e-6);  /* both tiny */
  return check_summary();
}
