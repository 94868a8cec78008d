/* test_layer_dirac: the axisymmetric layer's split-off singular traction
 * (Dirac line forces, A = 0, and the log of unequal tensions on soft
 * solids) against independent sources:
 * 1. its transforms by the layer's change of the ring kernel,
 *    Int s(v) D_T(1 + X, 1 + v) dv and the same with dD_T/dr
 *    (sd_layer_ring_singular), against GSL's adaptive QAGS/QAGIU of s(v)
 *    times sd_layer_ring_point on many pieces (breakpoints at the log of s,
 *    the target, graded toward both), at targets from the axis to r = 5
 *    and T = 1e-3, 0.1, 10, to 1e-13 of the half-space's transforms;
 * 2. whole solves of --geometry axi --width 0 --thickness T against the
 *    Hankel quadrature with the layer's symbol (hankel.c): h(0), h(1)
 *    relatively and the one-sided slopes theta_SL, theta_SV;
 * 3. the thick layer (T = 1e3) against the half-space's solve at A = 0;
 * 4. unequal tensions on a soft solid (--young 60, S = 10; no Hankel
 *    reference there): T = 1e3 against the half-space's solve (the
 *    angles, and a uniform shift of the heights), and at T = 1 the
 *    estimate at --tol 1e-8 covering its difference from a solve at 1e-10.
 * (Thin layers cost the most, 10 to 25 s a solve at 1e-10: the suite keeps
 * T = 1e-2 at --tol 1e-8; README's table has the rest.)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"
#include "layer_check.h"

struct brute { const sd_singular *sg; const sd_layer_ring_panel *w; double X, T; int slope; };

static double integrand(double v, void *vp)
{
  const struct brute *p = vp;
  double D = 0.0, dD = 0.0;
  sd_layer_ring_point(p->w, 1.0 + p->X, 1.0 + v, p->X - v, p->T, &D, &dD);
  return sd_singular_value_axi(p->sg, v) * (p->slope ? dD : D);
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Int_{-1}^inf by QAGS between sorted breakpoints and QAGIU beyond */
static double brute_force(struct brute *p, gsl_integration_workspace *gw, double *err)
{
  double pts[256];
  int n = 0;
  pts[n++] = -1.0;
  pts[n++] = 0.0;
  pts[n++] = p->X;
  for (int k = 0; k <= 7; k++) {
    pts[n++] = p->X + p->T * ldexp(1.0, k);
    pts[n++] = p->X - p->T * ldexp(1.0, k);
  }
  for (int k = 0; k <= 40; k++) { /* toward the log of s at 0 */
    pts[n++] = p->sg->b * ldexp(1.0, -k);
    pts[n++] = -p->sg->b * ldexp(1.0, -k);
  }
  for (int k = 0; k <= 20; k++)
    pts[n++] = ldexp(1.0, k);
  int m = 0;
  for (int i = 0; i < n; i++)
    if (pts[i] >= -1.0)
      pts[m++] = pts[i];
  qsort(pts, (size_t)m, sizeof *pts, cmp);
  gsl_function F = {integrand, p};
  double sum = 0.0, r, e;
  *err = 0.0;
  for (int i = 0; i + 1 < m; i++) {
    if (!(pts[i + 1] > pts[i]))
      continue;
    gsl_integration_qags(&F, pts[i], pts[i + 1], 1e-18, 1e-14, gw->limit, gw, &r, &e);
    sum += r;
    *err += e;
  }
  gsl_integration_qagiu(&F, pts[m - 1], 1e-18, 1e-14, gw->limit, gw, &r, &e);
  *err += e;
  return sum + r;
}

/* 1. the transforms */
static void transforms(void)
{
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_integration_workspace *gw = gsl_integration_workspace_alloc(2000);
  gsl_integration_workspace *qw = gsl_integration_workspace_alloc(1000);
  sd_layer_ring_panel *w = sd_layer_ring_panel_alloc();
  double Ts[3] = {1e-3, 0.1, 10.0};
  double Xs[7] = {-1.0, -0.4, -2e-3, 1e-9, 3e-3, 0.7, 4.0};
  double worst = 0.0;
  for (int it = 0; it < 3; it++)
    for (int is = 0; is < 2; is++) {
      sd_singular sg;
      sd_singular_set(&sg, is ? 1.0 : 1e-2, 0.1, 0.0); /* b = 0.15, 0.5 */
      for (int ix = 0; ix < 7; ix++) {
        double X = Xs[ix], T = Ts[it], D, dD, G = 0.0, Dh = 0.0;
        int st = sd_layer_ring_singular(&sg, X, T, &D, &dD, w);
        int sh = sd_singular_transforms_axi(&sg, X, &G, &Dh, qw);
        double scale = fmax(fabs(G), fabs(Dh)), e0, e1;
        struct brute p = {&sg, w, X, T, 0};
        double bD = brute_force(&p, gw, &e0);
        p.slope = 1;
        double bdD = brute_force(&p, gw, &e1);
        double d = fmax(fabs(D - bD), fabs(dD - bdD)) / scale;
        worst = fmax(worst, d);
        check_true(st == SD_SUCCESS && sh == SD_SUCCESS && d <= 1e-13,
                   "T %g, b %g, X %g: Int s D_T %.15g and Int s dD_T/dr %.15g within 1e-13 of the "
                   "half-space's transforms (scale %.3g) of QAGS's (%.2e; its own estimate %.1e)",
                   T, sg.b, X, D, dD, scale, d, (e0 + e1) / scale);
      }
    }
  printf("# transforms: largest difference from QAGS %.2e of the half-space's transforms\n", worst);
  sd_layer_ring_panel_free(w);
  gsl_integration_workspace_free(qw);
  gsl_integration_workspace_free(gw);
  gsl_set_error_handler(old);
}

static sd_scene axi_scene(double S, double T, double tol)
{
  sd_scene s = test_scene(SD_GEOMETRY_AXI, S, 0.1, 0.0, tol);
  s.thickness = T;
  return s;
}

/* 2. whole solves against the Hankel quadrature (its own error about
 * 1e-12, validate's): h(0) relative to the larger height (a thin film's
 * vanishes), h(1) relative, theta_SL and theta_SV in radians */
static void against_hankel(void)
{
  struct { double S, T, tol; } sc[] = {
    {1e-2, 1e-2, 1e-8}, {1e-2, 0.1, 1e-10}, {1e-2, 1.0, 1e-10}, {1e-2, 10.0, 1e-10},
    {1.0, 1e-2, 1e-8}, {1.0, 0.1, 1e-8}, {1.0, 1.0, 1e-10}, {1.0, 10.0, 1e-10}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = axi_scene(sc[i].S, sc[i].T, sc[i].tol);
    double h0, h1, mw, md;
    int ps = sd_hankel_point_values(&s, &h0, &h1, &mw, &md);
    sd_result r;
    int st = sd_solve_scene(&s, &r);
    double sn = sin(r.theta), d0, d1;
    layer_height_errors(&r, h0, h1, &d0, &d1);
    double dsl = fabs(r.theta_sl - atan(sn * mw)), dsv = fabs(r.theta_sv + atan(sn * md));
    double worst = fmax(fmax(d0, d1), fmax(dsl, dsv));
    check_true(ps == SD_SUCCESS && st == SD_SUCCESS, "axi A = 0, S %g, T %g, tol %g: Hankel %d, real space %d (%s)",
               sc[i].S, sc[i].T, sc[i].tol, ps, st, r.message);
    check_true(worst <= sc[i].tol && worst <= r.error_estimate + 1e-12,
               "axi A = 0, S %g, T %g: h(0), h(1), theta_SL, theta_SV within --tol %g and the estimate %.2e "
               "(+ the quadrature's 1e-12) of the Hankel quadrature (%.2e, %.2e, %.2e, %.2e rad; %zu unknowns, %.2f s)",
               sc[i].S, sc[i].T, sc[i].tol, r.error_estimate, d0, d1, dsl, dsv, r.unknowns, r.seconds);
  }
}

/* 3. and 4. the thick layer against the half-space: the heights shift by
 * (3 S / 2) (1/8) T^-3 Int u^2 (1 - R(u)) du (doc/model.md; the integral
 * 3.8311), the angles stay, both within the two solves' estimates; with
 * --young 60 on a soft solid the split-off log of unequal tensions too */
static void thick_limit(double S, double young, double tol)
{
  const double T = 1e3;
  sd_scene s = axi_scene(S, T, tol), h = axi_scene(S, INFINITY, tol);
  s.young_deg = h.young_deg = young;
  sd_result r, rh;
  int st = sd_solve_scene(&s, &r), sh = sd_solve_scene(&h, &rh);
  check_true(st == SD_SUCCESS && sh == SD_SUCCESS, "axi A = 0, S %g, young %g, T = 1e3 and the half-space: status %d, %d (%s)",
             S, young, st, sh, r.message);
  double est = r.error_estimate + rh.error_estimate;
  double D = 1.5 * S * 0.125 / (T * T * T) * 3.8311;
  double sn = sin(r.theta), snh = sin(rh.theta);
  double d1 = r.h1 / sn - rh.h1 / snh, d0 = r.h0 / sn - rh.h0 / snh;
  if (1.5 * S * 10.0 < 1.0) {
    check_close(d1, D, 0.01, est * fabs(rh.h1 / snh),
                "axi A = 0, S %g, young %g, T = 1e3: h(1) less the half-space's is the thick layer's shift", S, young);
    check_close(d0, D, 0.01, est * fabs(rh.h0 / snh),
                "axi A = 0, S %g, young %g, T = 1e3: h(0) less the half-space's is the thick layer's shift", S, young);
  } else {
    /* k = 3 S G / 2 = 150 against T = 1e3: the leading term is off by
     * O(k/T) (doc/model.md: 4.5 % at k = 15 in 2D), but the shift is still
     * uniform */
    check_close(d0, d1, 1e-3, est * fabs(rh.h0 / snh),
                "axi A = 0, S %g, young %g, T = 1e3: the heights' change is a uniform shift (h(0)'s that of h(1))", S, young);
    check_true(d1 > 0.3 * D && d1 < 1.5 * D,
               "axi A = 0, S %g, young %g, T = 1e3: the shift %.4e of the leading term's order, %.4e (k/T = 0.15)",
               S, young, d1, D);
  }
  check_close(r.theta_sl, rh.theta_sl, 0.0, est, "axi A = 0, S %g, young %g, T = 1e3: theta_SL the half-space's", S, young);
  check_close(r.theta_sv, rh.theta_sv, 0.0, est, "axi A = 0, S %g, young %g, T = 1e3: theta_SV the half-space's", S, young);
  check_close(r.theta, rh.theta, 0.0, est, "axi A = 0, S %g, young %g, T = 1e3: theta the half-space's", S, young);
}

/* 4b. unequal tensions on a soft solid on a thin layer, no reference:
 * the estimate at --tol 1e-8 covers the difference from a solve at 1e-10 */
static void young_convergence(double T)
{
  sd_scene a = axi_scene(10.0, T, 1e-8), b = axi_scene(10.0, T, 1e-10);
  a.young_deg = b.young_deg = 60.0;
  sd_result ra, rb;
  int sa = sd_solve_scene(&a, &ra), sb = sd_solve_scene(&b, &rb);
  check_true(sa == SD_SUCCESS && sb == SD_SUCCESS, "axi --young 60, S 10, T %g: status %d (tol 1e-8), %d (1e-10) (%s)",
             T, sa, sb, rb.message);
  double d = sd_result_distance(&ra, &rb, T);
  check_true(d <= ra.error_estimate + rb.error_estimate && ra.error_estimate <= 1e-8,
             "axi --young 60, S 10, T %g: the solve at --tol 1e-8 (estimate %.2e, %zu unknowns, %.2f s) within its "
             "estimate of the one at 1e-10 (estimate %.2e, %zu unknowns, %.2f s): distance %.2e",
             T, ra.error_estimate, ra.unknowns, ra.seconds, rb.error_estimate, rb.unknowns, rb.seconds, d);
}

int main(void)
{
  transforms();
  against_hankel();
  thick_limit(1e-2, 90.0, 1e-10);
  thick_limit(10.0, 60.0, 1e-8);
  young_convergence(1.0);
  return check_summary();
}
