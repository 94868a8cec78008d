/* speed.c: speed against error, real space against Fourier (make bench).
 *
 * Scenes: c = 0.1; A = 0, 1e-3, 1e-5, 1e-7, 1e-9; S = 1e-3, 1, 1e2.  For
 * each method over a range of resolutions: the real-space solve (full
 * solve with its two orders) at --tol 1e-4 .. 1e-10; the FFT with the
 * far-field correction over grid sizes at the automatic period; the plain
 * FFT (the paper's) over periods at the corrected method's finest spacing.
 * Columns: wall time (median of 3 for runs under a second), memory (the
 * dense matrix and the copy its refinement keeps, or the FFT buffers), and
 * the error against the best independent reference: the closed form for
 * A = 0, the Gaussian convolution for A > 0 (tests/reference.c): the larger
 * of the relative error of h(1) and the absolute error of theta_SL
 * (radians).
 * Grids above 2^26 points, or more than the free memory, are not run.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

struct ref { double h1, tsl; };

static double err_of(const sd_result *r, const struct ref *f, double *eh, double *ea)
{
  *eh = fabs(r->h1 - f->h1) / fabs(f->h1);
  *ea = fabs(r->theta_sl - f->tsl);
  return fmax(*eh, *ea);
}

/* A = 0 read the paper's way: grid extrema of h' (Gibbs) against the
 * mean-plus-jump reading, on the same grids */
static void gibbs_rows(void)
{
  double Ss[] = {1e-3, 1.0}, c = 0.1;
  for (int is = 0; is < 2; is++) {
    double S = Ss[is];
    struct ref f;
    double mw = ref_dirac_slope(S, c, 1.0, -1), md = ref_dirac_slope(S, c, 1.0, 1);
    double th = ref_theta(c, mw, md), s = sin(th);
    f.h1 = s * ref_dirac_height(S, c, 1.0);
    f.tsl = atan(s * mw);
    sd_scene sc;
    sd_scene_set_default(&sc);
    sc.softness = S;
    sc.gamma_ratio = c;
    sc.width = 0.0;
    sc.tol = 1e-8;
    size_t n0;
    double L;
    sd_fft_grid_for_tol(&sc, 1, &n0, &L);
    for (int mode = 1; mode >= 0; mode--)
      for (int p = 16; p <= 24; p += 2) {
        size_t n = (size_t)1 << p;
        sd_result r;
        sd_fft_solve_grid_slopes(&sc, n, L, 1, mode, &r);
        double eh, ea, e = err_of(&r, &f, &eh, &ea);
        printf("%s\t0\t%g\tN 2^%d, L %g\t%.4f\t%.1f\t%.2e\t%.2e\t%.2e\t(theta %.4f deg, exact %.4f)\n",
               mode ? "fft_grid_extrema" : "fft_mean_jump", S, p, L, r.seconds,
               (sd_fft_memory(n) + 16.0 * n) / 1e6, eh, ea, e, r.theta * 180 / M_PI, th * 180 / M_PI);
        fflush(stdout);
      }
  }
}

int main(int argc, char **argv)
{
  if (argc > 1 && !strcmp(argv[1], "--gibbs")) {
    gibbs_rows();
    return 0;
  }
  int quick = argc > 1 && !strcmp(argv[1], "--quick");
  /* --bie: the real-space rows only, to re-measure them after a solver
   * change without the FFT's minutes */
  int bie_only = argc > 1 && !strcmp(argv[1], "--bie");
  double As[] = {0.0, 1e-3, 1e-5, 1e-7, 1e-9};
  double Ss[] = {1e-3, 1.0, 1e2};
  double c = 0.1;
  printf("method\tA\tS\tresolution\tseconds\tmemory_MB\terr_h1\terr_theta_sl\terror\n");
  for (int ia = 0; ia < 5; ia++)
    for (int is = 0; is < 3; is++) {
      double A = As[ia], S = Ss[is];
      if (quick && (is != 0 || ia > 2))
        continue;
      struct ref f;
      struct ref_values rv;
      ref_scene(S, c, A, &rv);
      f.h1 = rv.h1;
      f.tsl = rv.theta_sl;
      sd_scene sc;
      sd_scene_set_default(&sc);
      sc.softness = S;
      sc.gamma_ratio = c;
      sc.width = A;
      double tols[] = {1e-4, 1e-6, 1e-8, 1e-10};
      for (int it = 0; it < 4; it++) {
        sc.tol = tols[it];
        sd_result r;
        double t[3];
        for (int k = 0; k < 3; k++) {
          sd_solve_scene(&sc, &r);
          t[k] = r.seconds;
        }
        qsort(t, 3, sizeof t[0], cmp);
        double eh, ea, e = err_of(&r, &f, &eh, &ea);
        printf("bie\t%g\t%g\ttol %g, N %zu\t%.4f\t%.1f\t%.2e\t%.2e\t%.2e\n", A, S, tols[it], r.unknowns,
               t[1], 16.0 * r.unknowns * r.unknowns / 1e6, eh, ea, e);
        fflush(stdout);
      }
      if (bie_only)
        continue;
      /* FFT, far field corrected: for the automatic periods of tol 1e-6,
       * 1e-8, 1e-10, grids from 256 points per unit length up to the
       * automatic one of tol 1e-10; then the plain method */
      size_t nauto = 0, nfinest = 0;
      double Lc = 0.0;
      double ptol[3] = {1e-6, 1e-8, 1e-10};
      for (int ip = 0; ip < 4; ip++) {
        int ff = ip < 3;
        if (ff) {
          sc.tol = ptol[ip];
          double Lx;
          sd_fft_grid_for_tol(&sc, 1, &nauto, &Lx);
          sc.tol = 1e-10;
          size_t n10;
          double L10;
          sd_fft_grid_for_tol(&sc, 1, &n10, &L10);
          nauto = (size_t)(n10 * (Lx / L10));
          Lc = Lx;
        }
        for (int step = 0; step < 16; step++) {
          size_t n;
          double Lr;
          if (ff) { /* refine the spacing at fixed period */
            n = (size_t)(2.0 * Lc * 256.0) << step;
            Lr = Lc;
          } else { /* the plain method: lengthen the period at the finest spacing */
            if (!nfinest) break;
            Lr = Lc * (1 << step);
            n = nfinest << step;
          }
          if (n > ((size_t)1 << 26) || 1.5 * sd_fft_memory(n) > sd_memory_available())
            break;
          if (ff)
            nfinest = n;
          sd_result r;
          double t[3];
          int reps = 1;
          sd_fft_solve_grid(&sc, n, Lr, ff, &r);
          t[0] = r.seconds;
          if (r.seconds < 1.0) {
            reps = 3;
            for (int k = 1; k < 3; k++) {
              sd_fft_solve_grid(&sc, n, Lr, ff, &r);
              t[k] = r.seconds;
            }
          }
          qsort(t, reps, sizeof t[0], cmp);
          double eh, ea, e = err_of(&r, &f, &eh, &ea);
          printf("%s\t%g\t%g\tN 2^%.0f, L %g\t%.4f\t%.1f\t%.2e\t%.2e\t%.2e\n", ff ? "fft" : "fft_plain",
                 A, S, log2((double)n), Lr, t[reps / 2], (sd_fft_memory(n) + 16.0 * n) / 1e6, eh, ea, e);
          fflush(stdout);
          if (ff && n >= nauto)
            break;
        }
      }
    }
  return 0;
}
