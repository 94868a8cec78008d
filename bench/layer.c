/* layer.c: accuracy and cost of the finite layer by the Fourier method
 * (README, Finite layer on a rigid base).  For S = 1, c = 0.1, A = 1e-3 and
 * T = 1e-4 .. 1e3 at --tol 1e-8 and 1e-10 it solves the scene on the
 * automatic grid (as softdrop solve --method fft --thickness T) and prints
 * the grid, the seconds (the grid solve and its estimate, median of 3), the
 * error estimate and two true errors: h(0) and h(1) against the QAWF point
 * values of the layer's transform (h(0) relative to the larger height, as
 * the estimate counts it), and the largest difference from the grid with
 * half the spacing and twice the period while that grid fits (N <= 2^27):
 * h(0) relative to the larger height, h(1) relative, the angles theta,
 * theta_SL, theta_SV in radians.
 * Output: one tab-separated line per scene. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

/* the distance of the estimate's measure, a thin film's vanishing h(0)
 * counted against the larger height */
static double distance(const sd_result *a, const sd_result *b)
{
  double hm = fmax(fabs(b->h0), fabs(b->h1)), d = fabs(a->h0 - b->h0) / hm;
  d = fmax(d, fabs(a->h1 - b->h1) / fabs(b->h1));
  d = fmax(d, fabs(a->theta - b->theta));
  d = fmax(d, fabs(a->theta_sl - b->theta_sl));
  return fmax(d, fabs(a->theta_sv - b->theta_sv));
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(void)
{
  const double Ts[8] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e2, 1e3}, tols[2] = {1e-8, 1e-10};
  printf("T\ttol\tN\tL\tseconds\testimate\terr_h_qawf\terr_fine\tstatus\n");
  for (int it = 0; it < 2; it++)
    for (int i = 0; i < 8; i++) {
      sd_scene s;
      sd_scene_set_default(&s);
      s.method = SD_METHOD_FFT;
      s.softness = 1.0;
      s.gamma_ratio = 0.1;
      s.width = 1e-3;
      s.tol = tols[it];
      s.thickness = Ts[i];
      size_t n;
      double L, t[3];
      sd_fft_grid_for_tol(&s, 1, &n, &L);
      sd_result r, f;
      int st = SD_SUCCESS;
      for (int k = 0; k < 3; k++) {
        double t0 = sd_clock();
        st = sd_fft_solve_scene(&s, 1, n, L, &r);
        t[k] = sd_clock() - t0;
      }
      qsort(t, 3, sizeof t[0], cmp);
      double h0, h1, mw, md, sn = sin(r.theta);
      int ps = sd_fourier_point_values(&s, &h0, &h1, &mw, &md);
      double eq = ps ? NAN : fmax(fabs(r.h0 / sn - h0) / fmax(fabs(h0), fabs(h1)), fabs(r.h1 / sn - h1) / fabs(h1));
      double ef = NAN;
      if (4 * n <= ((size_t)1 << 27) && (st == SD_SUCCESS || st == SD_ETOL)) {
        int sf = sd_fft_solve_scene(&s, 1, 4 * n, 2.0 * L, &f);
        if (sf == SD_SUCCESS || sf == SD_ETOL)
          ef = distance(&r, &f);
      }
      printf("%g\t%g\t2^%.0f\t%g\t%.3g\t%.2g\t%.2g\t%.2g\t%s\n", Ts[i], tols[it], log2((double)n), L, t[1],
             r.error_estimate, eq, ef, sd_strerror(st));
      fflush(stdout);
    }
  return 0;
}
