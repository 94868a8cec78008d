/* test_layer_panel: the layer's whole kernel against a panel
 * (sd_layer_panel_weights) checked against adaptive quadrature.  For a
 * polynomial phi of the panel's degree n - 1 the weights integrate it
 * exactly: sum wg[m] phi(u_m) = Int phi(u) g_T(Z - u) du.  The reference
 * integrates phi g_T by GSL's QAGP (the log at u = Z a breakpoint) and the
 * slope by QAWC (the Cauchy part -(3/2pi) PV Int phi/(Z - u)) plus QAGP of
 * phi r_T'; g_T, r_T are layer.c's functions, checked in test_layer_green
 * against their defining integrals.  Panels short and long against T,
 * targets inside (at a node and between), at an end, near and far. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

typedef struct {
  double Z, T, a, b;
  int n, slope; /* slope: 0 g_T, 1 g_T' (the Cauchy part apart) */
} integrand;

/* phi(u) = sum_k 0.3^k P_k(t), k < n, t the panel coordinate: degree
 * n - 1, with the decaying Legendre coefficients of a density the panel
 * resolves (0.3^16 = 4e-9, 0.3^24 = 3e-13; with a unit top coefficient a
 * plain rule's error at a target one half-length off is 1e-10, for the
 * half-space's Cauchy weights as for these) */
static double phi(double u, double a, double b, int n)
{
  double t = (2.0 * u - a - b) / (b - a), p0 = 1.0, p1 = t, s = 1.0 + 0.3 * t, c = 0.3;
  for (int k = 1; k < n - 1; k++) {
    double p2 = ((2.0 * k + 1.0) * t * p1 - k * p0) / (k + 1.0);
    p0 = p1;
    p1 = p2;
    c *= 0.3;
    s += c * p1;
  }
  return s;
}

static double f_ref(double u, void *vp)
{
  const integrand *q = vp;
  double x = q->Z - u, v = phi(u, q->a, q->b, q->n);
  return q->slope ? v * sd_layer_remainder_slope(x, q->T) : v * sd_layer_green(x / q->T);
}

static double f_cauchy(double u, void *vp)
{
  const integrand *q = vp;
  return phi(u, q->a, q->b, q->n);
}

/* Int_a^b phi g_T(Z - u) (slope 0) or Int phi g_T'(Z - u) (slope 1): QAG
 * on the pieces between a, Z - 2T, Z, Z + 2T, b, those farther than 80 T
 * from Z cut there (g_T < 1e-26 beyond), plus QAWC for the Cauchy part */
static double reference(double a, double b, double Z, double T, int n, int slope,
                        gsl_integration_workspace *w)
{
  integrand q = {Z, T, a, b, n, slope};
  gsl_function F = {f_ref, &q};
  double lo = fmax(a, Z - 80.0 * T), hi = fmin(b, Z + 80.0 * T), r = 0.0, err;
  if (lo >= hi)
    lo = hi = a; /* Z far from the panel: the remainder's part covers it */
  double pts[6];
  size_t np = 0;
  pts[np++] = lo;
  double cand[3] = {Z - 2.0 * T, Z, Z + 2.0 * T};
  for (int i = 0; i < 3; i++)
    if (cand[i] > lo && cand[i] < hi)
      pts[np++] = cand[i];
  pts[np++] = hi;
  for (size_t i = 0; i + 1 < np && pts[0] < pts[np - 1]; i++) {
    double v = 0.0;
    gsl_integration_qags(&F, pts[i], pts[i + 1], 1e-18 * (b - a), 1e-13, 1000, w, &v, &err);
    r += v;
  }
  if (slope) {
    /* g_T' = -(3/2pi)/(Z - u) + r_T'; the Cauchy part on the whole panel:
     * -(3/2pi) PV Int phi / (Z - u) = (3/2pi) PV Int phi / (u - Z) */
    gsl_function C = {f_cauchy, &q};
    double c = 0.0;
    gsl_integration_qawc(&C, a, b, Z, 1e-18, 1e-13, 1000, w, &c, &err);
    r += 1.5 / M_PI * c;
    /* and the remainder beyond the cut, where r_T' is (3/2pi)/(Z - u) to
     * 1e-26: its integral cancels the Cauchy part's there */
    integrand q2 = q;
    gsl_function R = {f_ref, &q2};
    double v = 0.0;
    if (a < lo) {
      gsl_integration_qags(&R, a, lo, 1e-18 * (b - a), 1e-13, 1000, w, &v, &err);
      r += v;
    }
    if (hi < b) {
      gsl_integration_qags(&R, hi, b, 1e-18 * (b - a), 1e-13, 1000, w, &v, &err);
      r += v;
    }
  }
  return r;
}

int main(void)
{
  gsl_set_error_handler_off();
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  sd_kernel_workspace *kws = sd_kernel_workspace_alloc(SD_MAX_ORDER);
  sd_layer_panel *lw = sd_layer_panel_alloc();
  if (!w || !kws || !lw)
    return 1;
  const double Ts[] = {1e-4, 1e-2, 1.0, 1e3};
  const double lens[] = {1e-5, 3e-3, 0.3, 40.0};
  const int orders[] = {16, 24};
  for (int it = 0; it < 4; it++)
    for (int il = 0; il < 4; il++)
      for (int io = 0; io < 2; io++) {
        double T = Ts[it], a = lens[il], b = 2.0 * a; /* coordinates of the panel's size: the references keep their digits */
        int n = orders[io];
        int ord[1] = {n};
        double ua[1] = {a}, ub[1] = {b};
        sd_mesh *m = sd_mesh_alloc_panels(1, ua, ub, ord);
        if (!m)
          return 1;
        /* targets: a node, the middle, an end, near, a few T off, far */
        double len = b - a;
        double Zs[] = {m->u[n / 3], 0.5 * (a + b) + 1e-3 * len, a, b + 0.1 * T,
                       a - 3.0 * T, b + 0.5 * len, a - 5.0 * len, b + 30.0 * T};
        for (int iz = 0; iz < 8; iz++) {
          double Z = Zs[iz], wg[SD_MAX_ORDER], wgd[SD_MAX_ORDER];
          int st = sd_layer_panel_weights(m, 0, Z, T, wg, wgd, kws, lw);
          double sg = 0.0, sd = 0.0;
          for (int q = 0; q < n; q++) {
            sg += wg[q] * phi(m->u[q], a, b, n);
            sd += wgd[q] * phi(m->u[q], a, b, n);
          }
          double rg = reference(a, b, Z, T, n, 0, w), rd = reference(a, b, Z, T, n, 1, w);
          /* the scale: the integrals of |phi| times the half-space's
           * kernels' size over the panel */
          double scale_g = 2.0 * len * (1.0 + fabs(log(fmax(fabs(Z - a), fabs(Z - b)) + len)) +
                                        fabs(log(T)));
          double scale_d = 2.0 * len / fmax(len, fmin(fabs(Z - a), fabs(Z - b)) + 1e-300) +
                           2.0 * len / T;
          check_true(st == 0, "T %g, len %g, n %d, Z %.17g: status", T, len, n, Z);
          check_close(sg, rg, 0.0, 1e-12 * scale_g, "T %g, len %g, n %d, Z - a %.3g: Int phi g_T", T,
                      len, n, Z - a);
          if (Z != a) /* (the principal value diverges at an end) */
            check_close(sd, rd, 0.0, 1e-12 * scale_d, "T %g, len %g, n %d, Z - a %.3g: Int phi g_T'", T,
                      len, n, Z - a);
        }
        sd_mesh_free(m);
      }
  sd_layer_panel_free(lw);
  sd_kernel_workspace_free(kws);
  gsl_integration_workspace_free(w);
  return check_summary();
}
