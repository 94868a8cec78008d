/* test_spectral.c: the Fourier reference against the independent closed
 * forms of reference.c, and its convergence orders:
 *  - oscillatory quadrature (QAWF) of the inverse transform: h(0), h(1)
 *    and, for A = 0, the one-sided slopes, against the sine/cosine-integral
 *    closed form; for A > 0 against the Gaussian convolution;
 *  - the FFT on a periodic grid at A = 1e-2: angles and heights against the
 *    Gaussian convolution, within its own estimate;
 *  - the periodic images: the plain method's error falls like L^-2, the
 *    far-field-corrected one much faster (measured order >= 4);
 *  - the FFT's error estimate against its true error (the Gaussian
 *    convolution or the closed form): never below it, at most 10 times it,
 *    and the results within --tol of the reference. */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

static sd_scene scene(double S, double c, double A, double tol)
{
  return test_scene(SD_GEOMETRY_2D, S, c, A, tol);
}

int main(void)
{
  double Ss[] = {1e-3, 1.0, 1e2};
  double cs[] = {0.1, 1.0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++) {
      double S = Ss[i], c = cs[j];
      sd_scene s = scene(S, c, 0.0, 1e-10);
      double h0, h1, mw, md;
      int ps = sd_fourier_point_values(&s, &h0, &h1, &mw, &md);
      check_true(ps == SD_SUCCESS, "QAWF point values, S=%g c=%g, A=0: status %d", S, c, ps);
      double u0 = ref_dirac_height_unc(S, c, 0.0), u1 = ref_dirac_height_unc(S, c, 1.0);
      check_close(h0, ref_dirac_height(S, c, 0.0), 1e-11, u0 + 1e-15, "QAWF h(0), S=%g c=%g, A=0", S, c);
      check_close(h1, ref_dirac_height(S, c, 1.0), 1e-11, u1 + 1e-15, "QAWF h(1), S=%g c=%g, A=0", S, c);
      check_close(mw, ref_dirac_slope(S, c, 1.0, -1), 1e-11, 1e-14, "QAWF h'(1-), S=%g c=%g", S, c);
      check_close(md, ref_dirac_slope(S, c, 1.0, 1), 1e-11, 1e-14, "QAWF h'(1+), S=%g c=%g", S, c);
    }
  {
    double S = 1e-3, c = 0.1, A = 1e-3;
    sd_scene s = scene(S, c, A, 1e-10);
    double h0, h1, mw, md;
    int ps = sd_fourier_point_values(&s, &h0, &h1, &mw, &md);
    check_true(ps == SD_SUCCESS, "QAWF point values, A=1e-3: status %d", ps);
    check_close(h0, ref_gauss_height(S, c, A, -1.0), 1e-9, 1e-15, "QAWF h(0), A=1e-3");
    check_close(h1, ref_gauss_height(S, c, A, 0.0), 1e-9, 1e-15, "QAWF h(1), A=1e-3");
  }
  /* the FFT, automatic grid, against the Gaussian convolution */
  {
    double S = 1e-3, c = 0.3, A = 1e-2;
    sd_scene s = scene(S, c, A, 1e-8);
    size_t n;
    double L;
    sd_fft_grid_for_tol(&s, 1, &n, &L);
    sd_result r;
    int st = sd_fft_solve_scene(&s, 1, n, L, &r);
    double mw, md;
    ref_gauss_extrema(S, c, A, &mw, &md);
    double th = ref_theta(c, mw, md), sn = sin(th);
    double e = r.error_estimate;
    check_true(st == SD_SUCCESS || st == SD_ETOL, "FFT A=1e-2: status %d, N %zu, L %g, estimate %.2e", st, n, L, e);
    check_true(e < 1e-6, "FFT A=1e-2: estimate %.2e below 1e-6", e);
    check_close(r.theta, th, 0, 2 * e + 1e-12, "FFT theta within its estimate");
    check_close(r.theta_sl, atan(sn * mw), 0, 2 * e + 1e-12, "FFT theta_SL within its estimate");
    check_close(r.theta_sv, -atan(sn * md), 0, 2 * e + 1e-12, "FFT theta_SV within its estimate");
    check_close(r.h1, sn * ref_gauss_height(S, c, A, 0.0), 2 * e, 1e-15, "FFT h(1) within its estimate");
  }
  /* periodic images: error in h(1) against the period, A = 1e-2, S = 1e-2 */
  {
    double S = 1e-2, c = 0.1, A = 1e-2;
    sd_scene s = scene(S, c, A, 1e-8);
    double mw, md;
    ref_gauss_extrema(S, c, A, &mw, &md);
    double sn = sin(ref_theta(c, mw, md)), h1 = sn * ref_gauss_height(S, c, A, 0.0);
    double err[2][3];
    for (int ff = 0; ff < 2; ff++)
      for (int i = 0; i < 3; i++) {
        double L = 4.0 * (1 << i);
        size_t n = (size_t)(2 * L * 512);
        sd_result r;
        int st = sd_fft_solve_scene(&s, ff, n, L, &r);
        check_true(st == SD_SUCCESS || st == SD_ETOL, "FFT %s, L = %g: status %d", ff ? "far field subtracted" : "plain", L, st);
        err[ff][i] = fabs(r.h1 - h1);
      }
    double p_plain = log2(err[0][1] / err[0][2]), p_sub = log2(err[1][0] / err[1][1]);
    check_close(p_plain, 2.0, 0, 0.3, "plain FFT: image error order in L (errors %.1e %.1e %.1e)",
                err[0][0], err[0][1], err[0][2]);
    check_true(p_sub >= 4.0, "far field subtracted: order %.2f >= 4 (errors %.1e %.1e %.1e)", p_sub,
               err[1][0], err[1][1], err[1][2]);
    check_true(err[1][0] < err[0][0] / 100, "subtraction gains 100x at L = 4: %.1e vs %.1e", err[1][0], err[0][0]);
  }
  /* the estimate against the true error: the automatic grid at S = 1e-3,
   * A = 1e-3 (its error: the images), a coarse period and spacing (L = 4,
   * dx = A/2), and A = 0 (first order in dx at the slope jump, where the
   * band above N/4 alone equals the error): S = 1e-3 and 1e-2 over grids
   * of 2^16 to 2^18 points and L = 8 to 64, S = 1 where L >= 2k (k = 15),
   * S = 1e-6 with k q_N = 0.19 (the tail beyond q_N three times the band),
   * and the automatic grid at --tol 1e-3 */
  {
    struct { double S, c, A, tol; size_t n; double L; } sc[] = {
      {1e-3, 0.1, 1e-3, 1e-8, 0, 0.0},
      {1e-2, 0.1, 1e-2, 1e-8, 2 * 4 * 256, 4.0},
      {1e-3, 0.1, 0.0, 1e-6, 2 * 8 * 16384, 8.0},
      {1e-3, 0.1, 0.0, 1e-6, 1 << 16, 8.0},
      {1e-3, 0.1, 0.0, 1e-6, 1 << 16, 64.0},
      {1e-3, 0.1, 0.0, 1e-6, 1 << 18, 32.0},
      {1e-2, 0.1, 0.0, 1e-6, 1 << 16, 8.0},
      {1e-2, 0.1, 0.0, 1e-6, 1 << 16, 64.0},
      {1e-2, 0.1, 0.0, 1e-6, 1 << 18, 16.0},
      {1.0, 0.1, 0.0, 1e-6, 1 << 16, 64.0},
      {1.0, 0.1, 0.0, 1e-6, 1 << 18, 32.0},
      {1e-6, 0.1, 0.0, 1e-6, 1 << 16, 8.0},
      {1e-3, 0.1, 0.0, 1e-3, 0, 0.0},
    };
    for (int i = 0; i < (int)(sizeof sc / sizeof sc[0]); i++) {
      sd_scene s = scene(sc[i].S, sc[i].c, sc[i].A, sc[i].tol);
      size_t n = sc[i].n;
      double L = sc[i].L;
      if (!n)
        sd_fft_grid_for_tol(&s, 1, &n, &L);
      sd_result r;
      int st = sd_fft_solve_scene(&s, 1, n, L, &r);
      struct ref_values v;
      ref_scene(sc[i].S, sc[i].c, sc[i].A, &v);
      sd_result t = r;
      t.theta = v.theta;
      t.theta_sl = v.theta_sl;
      t.theta_sv = v.theta_sv;
      t.epsilon = 0.5 * (v.theta_sl - v.theta_sv);
      t.h0 = v.h0;
      t.h1 = v.h1;
      double e = r.error_estimate, te = sd_result_distance(&r, &t, INFINITY);
      check_true(e >= te, "FFT S=%g A=%g N=%zu L=%g: estimate %.2e >= true error %.2e",
                 sc[i].S, sc[i].A, n, L, e, te);
      check_true(e <= 10.0 * te, "FFT S=%g A=%g N=%zu L=%g: estimate %.2e <= 10 x true error %.2e",
                 sc[i].S, sc[i].A, n, L, e, te);
      if (!sc[i].n) {
        check_true(st == SD_SUCCESS, "FFT S=%g A=%g, automatic grid: reaches --tol %g (estimate %.2e)",
                   sc[i].S, sc[i].A, sc[i].tol, e);
        check_true(te <= sc[i].tol, "FFT S=%g A=%g, automatic grid: true error %.2e <= --tol %g",
                   sc[i].S, sc[i].A, te, sc[i].tol);
      }
    }
  }
  return check_summary();
}
