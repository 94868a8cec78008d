/* test_energy.c: the energies of a 2D solve (A = 0) against the Fourier
 * transform of doc/model.md, independently of the real-space solver:
 *  - F_el = (1/2) Int p h = s^2 (1/2pi) Int_0^inf (3S/2) fhat^2 / (q (1+kq)^2) dq
 *    (Parseval, with p^ = s fhat/(1+k|q|) and h^ = s (3S/2) fhat/(|q|(1+k|q|)));
 *  - F_S against its quadratic approximation (G/2) Int h'^2, with
 *    Int h'^2 = s^2 (1/pi) Int_0^inf (9S^2/4) fhat^2/(1+kq)^2 dq: F_S is below
 *    it, by no more than max(h')^2/4 relatively;
 *  - F_gamma = 2 theta / sin theta, with theta against the closed form.
 * The transform integrals: adaptive quadrature on [0, Q] and the tail
 * beyond Q in closed form (fhat^2 -> 4 cos^2 q, averaged to 2). */
#include <stdlib.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_errno.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

struct par { double S, k; int which; };

static double fhat2(double q)
{
  double f = q < 1e-3 ? -(2.0 / 3.0) * q * q + q * q * q * q / 15.0 : 2.0 * (cos(q) - sin(q) / q);
  return f * f;
}

static double integrand(double q, void *vp)
{
  struct par *p = vp;
  double d = 1.0 + p->k * q;
  if (p->which == 0)
    return q == 0.0 ? 0.0 : 1.5 * p->S * fhat2(q) / (q * d * d);
  return 2.25 * p->S * p->S * fhat2(q) / (d * d);
}

struct tailp { double S, k; int which, part; };

/* amplitudes of the tail pieces: smooth, times cos 2q, times sin 2q */
static double tail_amp(double q, void *vp)
{
  struct tailp *t = vp;
  double d = 1.0 + t->k * q;
  double pre = t->which == 0 ? 6.0 * t->S / (q * d * d) : 9.0 * t->S * t->S / (d * d);
  if (t->part == 0) return pre * (0.5 + 0.5 / (q * q));
  if (t->part == 1) return pre * (0.5 - 0.5 / (q * q));
  return -pre / q;
}

/* a quadrature that says it failed, with an error estimate that matters
 * (above 1e-12 of the integral), fails the reference */
static int quad_bad;
static void quad_check(int st, double r, double e)
{
  if (st && !(e <= 1e-12 * fabs(r)))
    quad_bad++;
}

static double transform_integral(double S, double k, int which)
{
  gsl_set_error_handler_off();
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(5000);
  struct par p = {S, k, which};
  gsl_function F = {integrand, &p};
  double Q = 400.0 * M_PI, total = 0.0, r, e;
  for (double a = 0.0; a < Q; a += 20.0 * M_PI) {
    quad_check(gsl_integration_qag(&F, a, a + 20.0 * M_PI, 0.0, 1e-13, 5000, GSL_INTEG_GAUSS61, w, &r, &e), r, e);
    total += r;
  }
  /* tail: fhat^2 = 4 [1/2 + 1/(2q^2) + cos 2q (1/2 - 1/(2q^2)) - sin(2q)/q]:
   * the smooth part by QAGIU, the two oscillatory ones by QAWF */
  gsl_integration_workspace *cw = gsl_integration_workspace_alloc(5000);
  gsl_integration_qawo_table *tc = gsl_integration_qawo_table_alloc(2.0, 1.0, GSL_INTEG_COSINE, 60);
  gsl_integration_qawo_table *ts = gsl_integration_qawo_table_alloc(2.0, 1.0, GSL_INTEG_SINE, 60);
  for (int part = 0; part < 3; part++) {
    struct tailp tp = {S, k, which, part};
    gsl_function T = {tail_amp, &tp};
    if (part == 0)
      quad_check(gsl_integration_qagiu(&T, Q, 0.0, 1e-13, 5000, w, &r, &e), r, e);
    else
      quad_check(gsl_integration_qawf(&T, Q, 1e-18, 5000, w, cw, part == 1 ? tc : ts, &r, &e), r, e);
    total += r;
  }
  gsl_integration_qawo_table_free(tc);
  gsl_integration_qawo_table_free(ts);
  gsl_integration_workspace_free(cw);
  gsl_integration_workspace_free(w);
  return total;
}

/* fixed volume, c = 0.5 (the paper's Fig. 4b, and its axisymmetric
 * counterpart): F_S rises, F_gamma falls faster, the total falls
 * monotonically; F_el rises, then returns towards zero; the volume is held
 * ((R/R0)^2 area = pi/2, or (R/R0)^3 volume = 2 pi/3) */
static void fixed_volume(sd_geometry geometry, double tol)
{
  int axi = geometry == SD_GEOMETRY_AXI;
  const char *g = axi ? "axi" : "2D";
  double S0s[] = {1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2}, fel[6], fs[6], fg[6], ft[6];
  for (int i = 0; i < 6; i++) {
    sd_scene sc = test_scene(geometry, S0s[i], 0.5, 0.0, tol);
    sd_result r;
    int st = sd_solve_fixed_volume(&sc, &r);
    check_true(st == SD_SUCCESS || st == SD_ETOL, "%s fixed volume S0=%g: status %d, R/R0 = %.10f", g, S0s[i], st, r.R_over_R0);
    double rho = r.R_over_R0;
    /* the equation volume.c solves */
    if (axi)
      check_sanity(fabs(rho * rho * rho * r.volume - 2 * M_PI / 3) <= 10 * tol * 2 * M_PI / 3, "axi fixed volume S0=%g: (R/R0)^3 volume = 2 pi/3", S0s[i]);
    else
      check_sanity(fabs(rho * rho * r.area - M_PI / 2) <= 10 * tol * M_PI / 2, "2D fixed volume S0=%g: (R/R0)^2 area = pi/2", S0s[i]);
    fel[i] = r.dF_el; fs[i] = r.dF_S; fg[i] = r.dF_gamma; ft[i] = r.dF_total;
  }
  int rises = 1, falls = 1, faster = 1;
  for (int i = 1; i < 6; i++) {
    rises &= fs[i] > fs[i - 1];
    falls &= ft[i] < ft[i - 1];
    faster &= fg[i] - fg[i - 1] < -(fs[i] - fs[i - 1]);
  }
  check_true(rises, "%s fixed volume: dF_S rises with S0 (%.3e .. %.3e)", g, fs[0], fs[5]);
  check_true(falls, "%s fixed volume: dF_total falls monotonically (%.3e .. %.3e)", g, ft[0], ft[5]);
  check_true(faster, "%s fixed volume: dF_gamma falls faster than dF_S rises", g);
  check_true(fel[2] > fel[0] && fel[2] > 10 * fel[5] && fel[5] > 0,
             "%s fixed volume: dF_el rises (%.3e at 1e-3, %.3e at 0.1), then returns to %.3e", g, fel[0], fel[2], fel[5]);
}

int main(void)
{
  double Ss[] = {1e-3, 1.0, 1e2};
  double cs[] = {0.1, 1.0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++) {
      double S = Ss[i], c = cs[j], k = 1.5 * S / c;
      sd_scene sc = test_scene(SD_GEOMETRY_2D, S, c, 0.0, 1e-10);
      sd_result r;
      int st = sd_solve_scene(&sc, &r);
      check_true(st == SD_SUCCESS || (st == SD_ETOL && r.error_estimate < 1e-8),
                 "S=%g c=%g A=0 tol 1e-10: status %d, estimate %.1e (below the 1e-9 asked of F_el)", S, c, st, r.error_estimate);
      double s = sin(r.theta);
      quad_bad = 0;
      double Fel = s * s / (2.0 * M_PI) * transform_integral(S, k, 0);
      check_close(r.F_el, Fel, 1e-9, 1e-16, "F_el (Parseval), S=%g c=%g", S, c);
      double quad = 0.5 / c * s * s / M_PI * transform_integral(S, k, 1);
      check_true(quad_bad == 0, "S=%g c=%g: the transform integrals' quadratures succeed (%d failed)", S, c, quad_bad);
      double m = tan(r.theta_sl);
      check_true(r.F_S < quad && r.F_S > quad * (1.0 - 0.25 * m * m * 1.01),
                 "F_S = %.12e below its quadratic form %.12e by at most max(h')^2/4 = %.2e (S=%g c=%g)",
                 r.F_S, quad, 0.25 * m * m, S, c);
      double th = r.theta;
      check_sanity(fabs(r.F_gamma - 2.0 * th / sin(th)) <= 1e-15 * r.F_gamma, "F_gamma = 2 theta / sin theta");
      /* theta itself against the closed form, which the liquid terms use */
      double mw = ref_dirac_slope(S, c, 1.0, -1), md = ref_dirac_slope(S, c, 1.0, 1);
      double tr = ref_theta(c, mw, md);
      check_close(r.theta, tr, 0, 1e-12, "theta against the closed form (S=%g c=%g)", S, c);
    }
  /* the paper's laws for h(1) (2D, A = 0): S ln S for S << 1, ln(S)/S for
   * S >> 1: the fitted exponent of h(1)/|ln S| against S */
  {
    double Sp[4] = {1e-7, 1e-6, 1e4, 1e5}, h[4];
    for (int i = 0; i < 4; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_2D, Sp[i], 0.1, 0.0, 1e-6);
      sd_result r;
      int st = sd_solve_scene(&sc, &r);
      check_true(st == SD_SUCCESS || st == SD_ETOL, "S=%g: status %d", Sp[i], st);
      h[i] = r.h1 / fabs(log(Sp[i]));
    }
    double p_small = log(h[1] / h[0]) / log(Sp[1] / Sp[0]);
    double p_large = log(h[3] / h[2]) / log(Sp[3] / Sp[2]);
    check_close(p_small, 1.0, 0, 0.05, "h(1) ~ S ln S for S << 1: fitted exponent of h(1)/|ln S|");
    check_close(p_large, -1.0, 0, 0.05, "h(1) ~ ln(S)/S for S >> 1: fitted exponent of h(1)/ln S");
    /* axisymmetric: h(1) ~ 1/S for S >> 1, no logarithm */
    double ha[2];
    for (int i = 0; i < 2; i++) {
      sd_scene sc = test_scene(SD_GEOMETRY_AXI, Sp[2 + i], 0.1, 0.0, 1e-6);
      sd_result r;
      int st = sd_solve_scene(&sc, &r);
      check_true(st == SD_SUCCESS || st == SD_ETOL, "axi S=%g: status %d", Sp[2 + i], st);
      ha[i] = r.h1;
    }
    double p_axi = log(ha[1] / ha[0]) / log(Sp[3] / Sp[2]);
    check_close(p_axi, -1.0, 0, 0.02, "axisymmetric h(1) ~ 1/S for S >> 1: fitted exponent of h(1)");
  }

  fixed_volume(SD_GEOMETRY_2D, 1e-8);
  fixed_volume(SD_GEOMETRY_AXI, 1e-6);
  return check_summary();
}
