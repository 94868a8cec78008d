/* test_soft_layer: very soft solids (S = 1e6 .. 1e8, k = 3 S G / 2 up to
 * 1.5e9) on a finite layer, where no lens is split off the traction, in
 * real space against independent sources:
 * - h1(0) and h1(1) per unit sin theta against the oscillatory quadrature
 *   of the inverse transform with the layer's symbol
 *   (sd_fourier_point_values, QAWF);
 * - the angles against the Fourier method (FFT grid, its own estimate)
 *   where its grid is small (thin layers);
 * a scene that exits 0 must be within --tol of both, one that exits 1
 * must have its estimate cover the differences (with the references' own
 * estimates), and each must reach the estimate it was measured to reach
 * (doc/model.md, "Very soft solids on a layer"; before the thin film's cut
 * and the layer's order retries S = 1e6 on T = 1e-3 stopped at 2.6e-4
 * and S = 1e8 on T = 1e3 at 6.1e-7).
 */
#include <math.h>
#include <stdio.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"
#include "layer_check.h"

int main(void)
{
  /* c = 0.1, A = 1e-3, --tol 1e-8; reach: the largest estimate allowed;
   * fft: the Fourier method checks the angles too (its grid: 2^22) */
  struct { double S, T, reach; int fft; } sc[] = {
    {1e8, 1e3, 1e-8, 0}, {1e8, 1.0, 1e-8, 0}, {1e6, 1e-2, 1e-8, 1}, {1e6, 1e-3, 2e-7, 1},
    /* k = 1.5e9 on a thin film: the order difference alone had been 6.2
     * times below h(1)'s error; the check on pieces twice as long covers it */
    {1e8, 1e-2, 1e-5, 1}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = test_scene(SD_GEOMETRY_2D, sc[i].S, 0.1, 1e-3, 1e-8);
    s.thickness = sc[i].T;
    sd_scene q = s;
    q.method = SD_METHOD_FFT;
    double h0, h1, mw, md;
    int ps = sd_fourier_point_values(&q, &h0, &h1, &mw, &md);
    sd_result r;
    int st = sd_solve_scene(&s, &r);
    check_true(ps == SD_SUCCESS && (st == SD_SUCCESS || st == SD_ETOL),
               "S %g, T %g: quadrature status %d, real-space status %d (%s)", sc[i].S, sc[i].T,
               ps, st, r.message);
    double d0, d1, da = 0.0, allowed = r.error_estimate + 1e-12; /* the quadrature's own, test_layer_real */
    layer_height_errors(&r, h0, h1, &d0, &d1);
    if (sc[i].fft) {
      sd_result f;
      int sf = sd_solve_scene(&q, &f);
      check_true(sf == SD_SUCCESS, "S %g, T %g: the Fourier method converged (estimate %.2e)",
                 sc[i].S, sc[i].T, f.error_estimate);
      da = fmax(fabs(r.theta - f.theta),
                fmax(fabs(r.theta_sl - f.theta_sl), fabs(r.theta_sv - f.theta_sv)));
      allowed += f.error_estimate;
    }
    double d = fmax(da, fmax(d0, d1));
    check_true(d <= allowed,
               "S %g, T %g: the estimate %.2e covers the differences (h(0) %.2e of max |h|, h(1) "
               "%.2e, angles %.2e rad; allowed %.2e)", sc[i].S, sc[i].T, r.error_estimate, d0, d1,
               da, allowed);
    if (st == SD_SUCCESS)
      check_true(d <= s.tol, "S %g, T %g: converged, so within --tol of the references (%.2e)",
                 sc[i].S, sc[i].T, d);
    check_true(r.error_estimate <= sc[i].reach,
               "S %g, T %g: the estimate %.2e reaches %.0e (%zu unknowns, %.2f s)", sc[i].S,
               sc[i].T, r.error_estimate, sc[i].reach, r.unknowns, r.seconds);
  }
  return check_summary();
}
