/* test_axi.c: the axisymmetric drop (doc/model.md, Axisymmetric drop) against
 * references computed here or by another method:
 *  - the ring-kernel panel weights against adaptive quadrature (QAGS on a
 *    breakpoint ladder) of the kernel written with GSL's Carlson integrals,
 *    for panels near the axis (the subdivided case), at the contact line and
 *    far out; the slope weights against the derivative of that reference;
 *  - a uniform pressure on a disc (Johnson, Contact Mechanics 3.4, nu = 1/2):
 *    centre 1.5 p a / E, edge 3 p a / (pi E), and outside
 *    (3/pi) p r [E(a^2/r^2) - (1 - a^2/r^2) K(a^2/r^2)];
 *  - the full solve against the Hankel transform by oscillatory quadrature
 *    (hankel.c): h(0), h(1) and, for A = 0, the one-sided slopes and theta;
 *    F_el and the quadratic F_S against Parseval's relation of the
 *    transform; F_gamma's closed form;
 *  - S -> 0: the ridge is much narrower than R, the slopes approach the 2D ones;
 *  - the rigid limit: hemisphere volume 2 pi / 3 and F_gamma = 2 pi. */
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_ellint.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define DEG (180.0 / M_PI)

/* reference kernel from Carlson's integrals: K(m) = RF(0, 1-m, 1) and
 * E(m) = K - (m/3) RD(0, 1-m, 1), so that E - (1-m) K = m (K - RD/3) */
static void ref_kernel(double r, double s, double d, double *G, double *dG)
{
  double rs = r + s, m1 = (d / rs) * (d / rs);
  double K = gsl_sf_ellint_RF(0.0, m1, 1.0, GSL_PREC_DOUBLE);
  double RD = gsl_sf_ellint_RD(0.0, m1, 1.0, GSL_PREC_DOUBLE);
  *G = 3.0 / M_PI * s / rs * K;
  /* dG/dr = (3/pi) (w_r K + w K'(m) m_r), K'(m) = (E - m1 K) / (2 m m1),
   * m_r = 4 s (s - r) / (r + s)^3 */
  double dm = 4.0 * s * (s - r) / (rs * rs * rs);
  *dG = 3.0 / M_PI * (-s / (rs * rs) * K + s / rs * (K - RD / 3.0) / (2.0 * m1) * dm);
}

struct ref { double X; int kind; int inside; };
static double dens(double u) { return 1.0 / (1.0 + u * u) + 0.3 * u; }

static double integrand(double u, void *vp)
{
  const struct ref *rf = vp;
  double G, dG;
  if (u == rf->X)
    return 0.0;
  ref_kernel(1.0 + rf->X, 1.0 + u, rf->X - u, &G, &dG);
  if (!rf->kind)
    return G * dens(u);
  /* the principal value: subtract the Cauchy part -3/(2 pi) dens(X)/(X - u) */
  return dG * dens(u) + (rf->inside ? 1.5 / M_PI * dens(rf->X) / (rf->X - u) : 0.0);
}

static double reference(double ua, double ub, double X, int kind)
{
  struct ref rf = {X, kind, X > ua && X < ub};
  gsl_function F = {integrand, &rf};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
  double pts[80], r = 1.0 + X, sum = 0.0;
  int n = 0;
  pts[n++] = ua;
  for (int k = -3; k < 12; k++) {
    double d = r * ldexp(1.0, -k);
    if (X - d > ua && X - d < ub) pts[n++] = X - d;
    if (X + d > ua && X + d < ub) pts[n++] = X + d;
  }
  if (rf.inside) pts[n++] = X;
  pts[n++] = ub;
  for (int i = 1; i < n; i++)
    for (int j = i; j > 0 && pts[j] < pts[j - 1]; j--) {
      double t = pts[j]; pts[j] = pts[j - 1]; pts[j - 1] = t;
    }
  for (int i = 0; i + 1 < n; i++) {
    double v, e;
    if (pts[i + 1] > pts[i]) {
      gsl_integration_qags(&F, pts[i], pts[i + 1], 0.0, 2e-14, 2000, w, &v, &e);
      sum += v;
    }
  }
  gsl_integration_workspace_free(w);
  if (rf.inside && kind)
    sum -= 1.5 / M_PI * dens(X) * log(fabs((X - ua) / (X - ub)));
  return sum;
}

static void weights_against_quadrature(void)
{
  const double panels[][2] = {{-1.0, -0.5}, {-0.5, -0.25}, {-1e-6, 0.0}, {0.5, 1.5}, {10.0, 20.0}};
  const double targets[] = {-0.999, -0.9, -0.6, -0.3, -1e-7, 0.7, 1.0, 15.0, 12.0};
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(20);
  double worst_g = 0.0, worst_d = 0.0;
  for (size_t p = 0; p < sizeof panels / sizeof panels[0]; p++) {
    double ua = panels[p][0], ub = panels[p][1];
    int order = 20;
    sd_mesh *m = sd_mesh_alloc_panels(1, &ua, &ub, &order);
    for (size_t t = 0; t < sizeof targets / sizeof targets[0]; t++) {
      double X = targets[t], g[20], dg[20], sg = 0.0, sd = 0.0;
      if (X < ua - 3.0 * (ub - ua) || X > ub + 3.0 * (ub - ua))
        continue;
      sd_ring_panel_weights(m, 0, X, dg, g, ws);
      for (int q = 0; q < 20; q++) {
        sg += g[q] * dens(m->u[q]);
        sd += dg[q] * dens(m->u[q]);
      }
      /* dG/dr: for a target outside the panel the kernel is smooth there and
       * the direct quadrature serves; inside, Carlson's RD loses digits too
       * close to s = r, so the five-point derivative in X of the G
       * reference, with a step far below the distance to the panel ends */
      double rg = reference(ua, ub, X, 0), rd, dl = 0.0;
      if (X <= ua || X >= ub) {
        rd = reference(ua, ub, X, 1);
      } else {
        dl = 1e-3 * fmin(X - ua, ub - X);
        rd = (-reference(ua, ub, X + 2 * dl, 0) + 8 * reference(ua, ub, X + dl, 0) -
              8 * reference(ua, ub, X - dl, 0) + reference(ua, ub, X - 2 * dl, 0)) / (12 * dl);
      }
      double eg = fabs(sg - rg) / fabs(rg), ed = fabs(sd - rd) / fabs(rd);
      if (eg > worst_g) worst_g = eg;
      if (ed > worst_d) worst_d = ed;
    }
    sd_mesh_free(m);
  }
  sd_kernel_workspace_free(ws);
  check_close(worst_g, 0.0, 0.0, 1e-13, "ring kernel G: worst relative error of the panel weights");
  /* the difference quotient's noise, 2e-14 |G| / step, sets the bound next
   * to the axis (step 1e-6 at r = 1e-3); elsewhere the errors are 1e-11 */
  check_close(worst_d, 0.0, 0.0, 1e-8, "ring kernel dG/dr: worst relative error of the panel weights");
}

static void johnson_disc(void)
{
  /* p = 1 on r < 1 on two graded panels per unit, S = 1 */
  double ua[8] = {-1.0, -0.5, -0.25, -0.125}, ub[8] = {-0.5, -0.25, -0.125, 0.0};
  int order[8] = {20, 20, 20, 20};
  sd_mesh *m = sd_mesh_alloc_panels(4, ua, ub, order);
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(20);
  const double X[3] = {-1.0, 0.0, 1.0};
  double h[3];
  for (int t = 0; t < 3; t++) {
    double g[20];
    h[t] = 0.0;
    for (size_t j = 0; j < m->npanels; j++) {
      sd_ring_panel_weights(m, j, X[t], NULL, g, ws);
      for (int q = 0; q < 20; q++)
        h[t] += g[q];
    }
  }
  double r = 2.0, k = 1.0 / r;
  double out = 3.0 / M_PI * r * (gsl_sf_ellint_Ecomp(k, GSL_PREC_DOUBLE) -
                                 (1.0 - k * k) * gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE));
  check_close(h[0], 1.5, 1e-14, 0.0, "uniform pressure on a disc: centre 1.5 p a / E");
  check_close(h[1], 3.0 / M_PI, 1e-14, 0.0, "uniform pressure on a disc: edge 3 p a / (pi E)");
  check_close(h[2], out, 1e-14, 0.0, "uniform pressure on a disc: r = 2a (Johnson 3.4)");
  sd_kernel_workspace_free(ws);
  sd_mesh_free(m);
}

static sd_result solve(sd_geometry geometry, double S, double c, double A, double tol, int *st)
{
  sd_scene sc = test_scene(geometry, S, c, A, tol);
  sd_result r;
  *st = sd_solve_scene(&sc, &r);
  return r;
}

static void against_hankel(void)
{
  const double scenes[][3] = {{1e-2, 0.1, 0.0}, {1.0, 0.1, 0.0}, {1e-4, 0.3, 0.0}, {10.0, 1.0, 0.0},
                              {1.0, 0.3, 1e-2}, {0.1, 1.0, 1e-3}, {1e-2, 0.1, 1e-5},
                              {1e-2, 0.1, 1e-9}, {1.0, 0.1, 1e-12}};
  for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
    double S = scenes[i][0], c = scenes[i][1], A = scenes[i][2];
    int st;
    sd_result r = solve(SD_GEOMETRY_AXI, S, c, A, 1e-10, &st);
    check_true(st == SD_SUCCESS, "axi S = %g, c = %g, A = %g: solved within tol 1e-10 (estimate %.2e, N %zu)",
               S, c, A, r.error_estimate, r.unknowns);
    sd_scene sc = test_scene(SD_GEOMETRY_AXI, S, c, A, 1e-10);
    double h0, h1, mw, md, s = sin(r.theta);
    int sh = sd_hankel_point_values(&sc, &h0, &h1, &mw, &md);
    check_true(sh == SD_SUCCESS, "Hankel quadrature converged (S = %g, c = %g, A = %g)", S, c, A);
    check_close(r.h0, s * h0, 1e-10, 1e-12, "axi h(0) against the Hankel transform, S = %g c = %g A = %g", S, c, A);
    check_close(r.h1, s * h1, 1e-10, 1e-12, "axi h(1) against the Hankel transform, S = %g c = %g A = %g", S, c, A);
    double F1, FS1;
    if (sd_hankel_energies(&sc, &F1, &FS1) == SD_SUCCESS) {
      check_close(r.F_el, s * s * F1, 1e-10, 0.0, "axi F_el against Parseval of the Hankel transform, S = %g c = %g A = %g", S, c, A);
      /* sqrt(1 + m^2) - 1 lies between m^2/2 (1 - m^2/4) and m^2/2 */
      double quad = s * s * FS1, m = tan(r.theta_sl);
      check_true(r.F_S < quad && r.F_S > quad * (1.0 - 0.25 * m * m * 1.01),
                 "axi F_S = %.12e below its quadratic form %.12e (Parseval) by at most max(h')^2/4 = %.2e",
                 r.F_S, quad, 0.25 * m * m);
    } else {
      check_true(0, "Hankel Parseval quadrature converged (S = %g, c = %g, A = %g)", S, c, A);
    }
    double omc = 1.0 - cos(r.theta);
    check_sanity(fabs(r.F_gamma - 2.0 * M_PI * omc / (s * s)) <= 1e-14 * r.F_gamma, "axi F_gamma = 2 pi (1 - cos theta) / sin^2 theta");
    if (A == 0.0) {
      double th;
      sd_theta_solve(c, mw, md, &th);
      double tsl = atan(sin(th) * mw), tsv = -atan(sin(th) * md);
      check_close(r.theta * DEG, th * DEG, 0.0, 1e-8, "axi theta (deg) from the Hankel one-sided slopes, S = %g c = %g", S, c);
      check_close(r.theta_sl * DEG, tsl * DEG, 0.0, 1e-8, "axi theta_SL (deg), S = %g c = %g", S, c);
      check_close(r.theta_sv * DEG, tsv * DEG, 0.0, 1e-8, "axi theta_SV (deg), S = %g c = %g", S, c);
    }
  }
}

static void narrow_ridge(void)
{
  /* S -> 0: the curvature of the contact line is seen at scale S/R only */
  double d[3];
  const double S[3] = {1e-2, 1e-4, 1e-6};
  for (int i = 0; i < 3; i++) {
    int st;
    sd_result a = solve(SD_GEOMETRY_AXI, S[i], 0.1, 0.0, 1e-10, &st);
    sd_result b = solve(SD_GEOMETRY_2D, S[i], 0.1, 0.0, 1e-10, &st);
    d[i] = fabs(a.theta_sl - b.theta_sl) / b.theta_sl;
  }
  check_true(d[1] < d[0] / 10.0 && d[2] < d[1] / 10.0,
             "axi theta_SL approaches the 2D one as S -> 0 (relative differences %.2e, %.2e, %.2e)", d[0], d[1], d[2]);
  check_close(d[2], 0.0, 0.0, 1e-4, "axi and 2D theta_SL at S = 1e-6 (relative)");
}

static void rigid(void)
{
  int st;
  sd_result r = solve(SD_GEOMETRY_AXI, 0.0, 0.1, 1e-5, 1e-10, &st);
  check_sanity(fabs(r.volume - 2.0 * M_PI / 3.0) <= 1e-15 * r.volume, "rigid: hemisphere volume 2 pi / 3");
  check_sanity(fabs(r.F_gamma - 2.0 * M_PI) <= 1e-15 * r.F_gamma, "rigid: F_gamma = 2 pi (cap area)");
  /* a stiff solid: the volume and F_gamma move by O(S) from the hemisphere */
  sd_result s = solve(SD_GEOMETRY_AXI, 1e-6, 0.1, 1e-5, 1e-10, &st);
  check_close(s.volume, 2.0 * M_PI / 3.0, 1e-4, 0.0, "S = 1e-6: volume near the hemisphere");
  check_close(s.F_gamma, 2.0 * M_PI, 1e-4, 0.0, "S = 1e-6: F_gamma near 2 pi");
}

int main(void)
{
  gsl_set_error_handler_off();
  weights_against_quadrature();
  johnson_disc();
  against_hankel();
  narrow_ridge();
  rigid();
  return check_summary();
}
