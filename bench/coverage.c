/* coverage.c: the advertised range scanned as a new user would (make bench).
 *
 * S = 1e-12 .. 1e8 every decade, c in {1e-3, 1e-2, 0.1, 0.5, 1}, A in {0,
 * 1e-12, 1e-9, 1e-6, 1e-3, 0.1}: 630 scenes per geometry, solved at the
 * default --tol 1e-8 (2D and axisymmetric) and at --tol 1e-10 (2D).  Table
 * 1 counts by decade of S the scenes whose status is ok, tol (estimate
 * above --tol, exit 1) or failed.  Table 2 holds, for the 2D scenes, the
 * estimate against the true error of h(0) and h(1) (relative) and, for
 * A = 0, of theta_SL and theta_SV (radians), against references that share
 * no code with the solver: for k = 3 S / (2 c) >= 100 the split into the
 * floating lens and its elastic correction by quadrature
 * (tests/soft_reference.c), below it the closed form in Si/Ci (A = 0) or
 * the Gaussian convolution (A > 0) of tests/reference.c.  A true error
 * above the estimate is an optimistic estimate; "x10" counts estimates more
 * than ten times above a true error that is above 1e-13 (the references'
 * floor) and, separately, above 1e-12 (the heights' own rounding floor on
 * stiff solids: S = 1e-8, c = 0.1, A = 1e-3 scatters by 4e-12 in h(0)
 * between orders 18 and 26, with no trend), each true error taken beyond
 * the reference's own rounding bound.
 * --quick: c = 0.1 and A in {0, 1e-6} only; --2d: the 2D runs only.
 * --layer: the finite layer instead (scan_layer below).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"

#define NS 21
#define FLOOR 1e-13
#define ROUNDING 1e-12

struct tally { int ok, tol, fail; };

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* true errors of one 2D result; returns 0 when no reference could be had */
static int true_error(double S, double c, double A, const sd_result *r, double *e)
{
  double k = 1.5 * S / c, h0, h1, mw = NAN, md = NAN, u0 = 0.0, u1 = 0.0;
  /* the soft quadratures' statuses are often EROUND at their 3e-15 request,
   * with the values still the best they hold: not read */
  if (k >= 100.0) {
    ref_soft_height(S, c, A, 0.0, &h0);
    ref_soft_height(S, c, A, 1.0, &h1);
    if (A == 0.0) {
      ref_soft_slope(S, c, 0.0, 1.0, -1, &mw);
      ref_soft_slope(S, c, 0.0, 1.0, 1, &md);
    }
    u0 = 1e-13 * fabs(h0); /* what the two soft references agree to */
    u1 = 1e-13 * fabs(h1);
  } else if (A == 0.0) {
    h0 = ref_dirac_height(S, c, 0.0);
    h1 = ref_dirac_height(S, c, 1.0);
    mw = ref_dirac_slope(S, c, 1.0, -1);
    md = ref_dirac_slope(S, c, 1.0, 1);
    u0 = ref_dirac_height_unc(S, c, 0.0);
    u1 = ref_dirac_height_unc(S, c, 1.0);
  } else {
    h0 = ref_gauss_height(S, c, A, -1.0);
    h1 = ref_gauss_height(S, c, A, 0.0);
    u0 = ref_gauss_height_unc(S, c, A, -1.0);
    u1 = ref_gauss_height_unc(S, c, A, 0.0);
  }
  if (!isfinite(h0) || !isfinite(h1))
    return 0;
  double s = sin(r->theta);
  /* beyond what the reference itself can tell (its rounding bound) */
  *e = fmax(fmax(fabs(r->h0 - s * h0) - s * u0, 0.0) / fabs(s * h0),
            fmax(fabs(r->h1 - s * h1) - s * u1, 0.0) / fabs(s * h1));
  if (A == 0.0) {
    /* the reference's angles from its own slopes */
    double th = ref_theta(c, mw, md), st2 = sin(th);
    *e = fmax(*e, fabs(r->theta - th));
    *e = fmax(*e, fabs(r->theta_sl - atan(st2 * mw)));
    *e = fmax(*e, fabs(r->theta_sv + atan(st2 * md)));
  }
  return 1;
}

/* The layer's range (2D, --tol 1e-8): T = 1e-4 .. 1e3 every decade, S =
 * 1e-8 .. 1e4 every second decade, c in {1e-3, 0.1, 1}, A in {0, 1e-9,
 * 1e-3}: 441 scenes.  Counted by T: ok / tol / failed, and the true error
 * against the QAWF quadrature of the layer's transform (spectral.c's point
 * values: no code shared with the real-space solver), h(0) relative to the
 * larger height (a thin film's h(0) vanishes; as the estimates count it),
 * h(1) relative, and for A = 0 the one-sided angles from the quadrature's
 * slopes.  The quadrature's own accuracy (1e-8 with A > 0, where the
 * Gaussian cut-off costs it digits, 1e-11 with A = 0, as validate states
 * it) is taken off before a true error is compared with the estimate. */
#define LT 7
static int scan_layer(void)
{
  double Ts[LT] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e3};
  double Ss[] = {1e-8, 1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4}, cs[] = {1e-3, 0.1, 1.0};
  double As[] = {0.0, 1e-9, 1e-3};
  struct tally t[LT];
  int opt[LT], cmp[LT];
  double worst[LT], rel_max[LT];
  memset(t, 0, sizeof t);
  memset(opt, 0, sizeof opt);
  memset(cmp, 0, sizeof cmp);
  for (int i = 0; i < LT; i++)
    worst[i] = rel_max[i] = 0.0;
  double t0 = now();
  printf("# scene\tT\tS\tc\tA\tstatus\testimate\ttrue_error\tquadrature_bound\tunknowns\tseconds\n");
  for (int it = 0; it < LT; it++)
    for (size_t is = 0; is < sizeof Ss / sizeof Ss[0]; is++)
      for (size_t ic = 0; ic < sizeof cs / sizeof cs[0]; ic++)
        for (size_t ia = 0; ia < sizeof As / sizeof As[0]; ia++) {
          sd_scene sc;
          sd_scene_set_default(&sc);
          sc.thickness = Ts[it];
          sc.softness = Ss[is];
          sc.gamma_ratio = cs[ic];
          sc.width = As[ia];
          sd_result r;
          int st = sd_solve_scene(&sc, &r);
          if (st == SD_SUCCESS) t[it].ok++;
          else if (st == SD_ETOL) t[it].tol++;
          else t[it].fail++;
          double q0, q1, mw, md, e = NAN, qb = sc.width > 0.0 ? 1e-8 : 1e-11;
          if ((st == SD_SUCCESS || st == SD_ETOL) &&
              sd_fourier_point_values(&sc, &q0, &q1, &mw, &md) == SD_SUCCESS) {
            double s = sin(r.theta), hm = fmax(fabs(r.h0), fabs(r.h1));
            e = fmax(fabs(r.h0 - s * q0) / hm, fabs(r.h1 - s * q1) / fabs(s * q1));
            if (sc.width == 0.0)
              e = fmax(e, fmax(fabs(r.theta_sl - atan(s * mw)), fabs(r.theta_sv + atan(s * md))));
            cmp[it]++;
            double beyond = e - qb;
            if (beyond > r.error_estimate) {
              opt[it]++;
              worst[it] = fmax(worst[it], beyond / r.error_estimate);
            }
            if (st == SD_SUCCESS)
              rel_max[it] = fmax(rel_max[it], e);
          }
          printf("scene\t%g\t%g\t%g\t%g\t%s\t%.3g\t%.3g\t%.0e\t%zu\t%.3f\n", sc.thickness,
                 sc.softness, sc.gamma_ratio, sc.width,
                 st == SD_SUCCESS ? "ok" : (st == SD_ETOL ? "tol" : "failed"),
                 r.error_estimate, e, qb, r.unknowns, r.seconds);
          fflush(stdout);
        }
  printf("\n# the layer, 2D, --tol 1e-8, by T: ok / tol / failed; compared with the quadrature; "
         "estimate below the true error less the quadrature's bound (worst ratio); "
         "largest true error of an ok scene\n# T\tok / tol / failed\tcompared\tbelow\tworst\tlargest ok error\n");
  struct tally sum = {0, 0, 0};
  for (int it = 0; it < LT; it++) {
    printf("%g\t%d / %d / %d\t%d\t%d\t%.2g\t%.2g\n", Ts[it], t[it].ok, t[it].tol, t[it].fail,
           cmp[it], opt[it], worst[it], rel_max[it]);
    sum.ok += t[it].ok; sum.tol += t[it].tol; sum.fail += t[it].fail;
  }
  printf("all\t%d / %d / %d\nwall [s]\t%.0f\n", sum.ok, sum.tol, sum.fail, now() - t0);
  return 0;
}

int main(int argc, char **argv)
{
  int quick = 0, only2d = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--quick")) quick = 1;
    else if (!strcmp(argv[i], "--2d")) only2d = 1;
    else if (!strcmp(argv[i], "--layer")) return scan_layer();
  }
  double cs_all[] = {1e-3, 1e-2, 0.1, 0.5, 1.0}, As_all[] = {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.1};
  double cs_q[] = {0.1}, As_q[] = {0.0, 1e-6};
  double *cs = quick ? cs_q : cs_all, *As = quick ? As_q : As_all;
  int nc = quick ? 1 : 5, na = quick ? 2 : 6;
  struct tally t[3][NS];
  memset(t, 0, sizeof t);
  double wall[3] = {0, 0, 0};
  int optimistic = 0, loose = 0, loose_rounding = 0, compared = 0;
  double worst_ratio = 0.0; /* true / estimate */
  printf("# scene\tgeometry\ttol\tS\tc\tA\tstatus\testimate\ttrue_error\tunknowns\tseconds\n");
  for (int run = 0; run < 3; run++) {
    if (only2d && run == 1)
      continue;
    double t0 = now();
    for (int is = 0; is < NS; is++)
      for (int ic = 0; ic < nc; ic++)
        for (int ia = 0; ia < na; ia++) {
          sd_scene sc;
          sd_scene_set_default(&sc);
          sc.geometry = run == 1 ? SD_GEOMETRY_AXI : SD_GEOMETRY_2D;
          sc.tol = run == 2 ? 1e-10 : 1e-8;
          sc.softness = pow(10.0, is - 12);
          sc.gamma_ratio = cs[ic];
          sc.width = As[ia];
          sd_result r;
          int st = sd_solve_scene(&sc, &r);
          struct tally *ty = &t[run][is];
          if (st == SD_SUCCESS) ty->ok++;
          else if (st == SD_ETOL) ty->tol++;
          else ty->fail++;
          double e = NAN;
          if (run != 1 && (st == SD_SUCCESS || st == SD_ETOL) &&
              true_error(sc.softness, sc.gamma_ratio, sc.width, &r, &e)) {
            compared++;
            if (e > r.error_estimate) {
              optimistic++;
              if (e / r.error_estimate > worst_ratio) worst_ratio = e / r.error_estimate;
            }
            if (e > FLOOR && r.error_estimate > 10.0 * e) loose++;
            if (e > ROUNDING && r.error_estimate > 10.0 * e) loose_rounding++;
          }
          printf("scene\t%s\t%g\t%g\t%g\t%g\t%s\t%.3g\t%.3g\t%zu\t%.3f\n",
                 run == 1 ? "axi" : "2d", sc.tol, sc.softness, sc.gamma_ratio, sc.width,
                 st == SD_SUCCESS ? "ok" : (st == SD_ETOL ? "tol" : "failed"),
                 r.error_estimate, e, r.unknowns, r.seconds);
          fflush(stdout);
        }
    wall[run] = now() - t0;
  }
  printf("\n# by decade of S: ok / tol / failed\n# S\t2d tol 1e-8\taxi tol 1e-8\t2d tol 1e-10\n");
  struct tally sum[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int is = 0; is < NS; is++) {
    printf("1e%d", is - 12);
    for (int run = 0; run < 3; run++) {
      printf("\t%d / %d / %d", t[run][is].ok, t[run][is].tol, t[run][is].fail);
      sum[run].ok += t[run][is].ok; sum[run].tol += t[run][is].tol; sum[run].fail += t[run][is].fail;
    }
    printf("\n");
  }
  printf("all");
  for (int run = 0; run < 3; run++)
    printf("\t%d / %d / %d", sum[run].ok, sum[run].tol, sum[run].fail);
  printf("\nwall [s]\t%.0f\t%.0f\t%.0f\n", wall[0], wall[1], wall[2]);
  printf("\n# 2D estimates against the true error (%d scenes compared): below it %d "
         "(worst true/estimate %.2g), more than 10 times above a true error > %.0e: %d, "
         "> %.0e: %d\n",
         compared, optimistic, worst_ratio, FLOOR, loose, ROUNDING, loose_rounding);
  return 0;
}
