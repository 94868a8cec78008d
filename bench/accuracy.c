/* accuracy.c: speed against error of the 2D real-space solver (make bench).
 *
 * For scenes over c, S and A, and for each --tol, one full solve (three
 * orders for the error estimate, as the CLI does): unknowns of the reported
 * solve, median wall time of repeated runs, the solver's own estimate, and
 * the true error against the independent references of tests/reference.c
 * (closed form for A = 0, Gaussian convolution for A > 0): the largest of
 * the relative errors of h(0), h(1) (beyond the reference's own rounding
 * bound) and the absolute angle errors in radians.
 * Writes a TSV table on stdout.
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

int main(int argc, char **argv)
{
  int quick = argc > 1 && !strcmp(argv[1], "--quick");
  double cs[] = {0.01, 0.1, 1.0};
  double Ss[] = {1e-10, 1e-6, 1e-3, 1.0, 1e2};
  double As[] = {0.0, 1e-2, 1e-5, 1e-9, 1e-12};
  double tols[] = {1e-6, 1e-8, 1e-10};
  printf("c\tS\tA\ttol\tunknowns\tseconds\terror_estimate\ttrue_error\tworst\n");
  for (size_t ic = 0; ic < 3; ic++)
    for (size_t is = 0; is < 5; is++)
      for (size_t ia = 0; ia < 5; ia++) {
        double c = cs[ic], S = Ss[is], A = As[ia];
        if (quick && (ic != 1 || (is != 2 && is != 3)))
          continue;
        struct ref_values rv;
        ref_scene(S, c, A, &rv);
        double th = rv.theta, h0 = rv.h0, h1 = rv.h1, tsl = rv.theta_sl, tsv = rv.theta_sv;
        for (size_t it = 0; it < 3; it++) {
          sd_scene sc;
          sd_scene_set_default(&sc);
          sc.softness = S;
          sc.gamma_ratio = c;
          sc.width = A;
          sc.tol = tols[it];
          sd_result r;
          double t[5];
          int reps = quick ? 1 : 5, st = 0;
          for (int k = 0; k < reps; k++) {
            st = sd_solve_scene(&sc, &r);
            t[k] = r.seconds;
          }
          qsort(t, reps, sizeof t[0], cmp);
          /* heights relatively, beyond the reference's own rounding bound
           * (per unit sin(theta)) */
          double st2 = sin(th);
          double u0 = A == 0.0 ? ref_dirac_height_unc(S, c, 0.0) : ref_gauss_height_unc(S, c, A, -1.0);
          double u1 = A == 0.0 ? ref_dirac_height_unc(S, c, 1.0) : ref_gauss_height_unc(S, c, A, 0.0);
          double e[5] = {fmax(fabs(r.h0 - h0) - st2 * u0, 0.0) / fabs(h0),
                         fmax(fabs(r.h1 - h1) - st2 * u1, 0.0) / fabs(h1),
                         fabs(r.theta - th), fabs(r.theta_sl - tsl),
                         fabs(r.theta_sv - tsv)};
          const char *names[5] = {"h0", "h1", "theta", "theta_sl", "theta_sv"};
          int w = 0;
          for (int k = 1; k < 5; k++)
            if (e[k] > e[w]) w = k;
          printf("%g\t%g\t%g\t%g\t%zu\t%.4f\t%.2e\t%.2e\t%s%s\n", c, S, A, tols[it],
                 r.unknowns, t[reps / 2], r.error_estimate, e[w], names[w],
                 st == SD_SUCCESS ? "" : " (exit 1)");
          fflush(stdout);
        }
      }
  return 0;
}
