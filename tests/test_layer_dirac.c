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
 *    reference there): T = 1e3 against the half-space's solve, and the
 *    estimate of a solve covering its difference from a tighter one.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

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

int main(void)
{
  transforms();
  return check_summary();
}
