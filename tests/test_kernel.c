/* test_kernel.c: the panel quadrature of the Cauchy and log kernels against
 * exact integrals of polynomials (closed forms by partial fractions and by
 * parts, or adaptive quadrature off the panel), for targets inside, at the
 * end of, near and far from a panel. */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"
#include <gsl/gsl_integration.h>
#include <gsl/gsl_errno.h>

/* exact Int_a^b y^m/(X - y) dy and Int_a^b y^m ln|X - y| dy by the
 * recurrences I_m = X I_{m-1} - (b^m - a^m)/m and, for the log kernel,
 * J_m = [y^{m+1}/(m+1) ln|X-y|]_a^b + I_{m+1}/(m+1) */
static void exact(double a, double b, double X, int mmax, double *I, double *J)
{
  I[0] = log(fabs(X - a)) - log(fabs(X - b));
  for (int m = 1; m <= mmax + 1; m++)
    I[m] = X * I[m - 1] - (pow(b, m) - pow(a, m)) / m;
  for (int m = 0; m <= mmax; m++) {
    double lb = X == b ? 0.0 : pow(b, m + 1) * log(fabs(X - b));
    double la = X == a ? 0.0 : pow(a, m + 1) * log(fabs(X - a));
    J[m] = (lb - la) / (m + 1) + I[m + 1] / (m + 1);
  }
}

struct mono { double X; int m; int log; };
static double mono_f(double y, void *vp)
{
  struct mono *q = vp;
  double d = q->X - y;
  return pow(y, q->m) * (q->log ? log(fabs(d)) : 1.0 / d);
}

/* outside the panel the recurrence is unstable (it grows like X^m while the
 * integrals do not): adaptive quadrature of the smooth integrand instead */
static void outside(double a, double b, double X, int mmax, double *I, double *J)
{
  gsl_set_error_handler_off();
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  for (int m = 0; m <= mmax; m++)
    for (int lg = 0; lg < 2; lg++) {
      struct mono q = {X, m, lg};
      gsl_function F = {mono_f, &q};
      double r, e;
      gsl_integration_qag(&F, a, b, 1e-15, 1e-14, 1000, GSL_INTEG_GAUSS61, w, &r, &e);
      (lg ? J : I)[m] = r;
    }
  gsl_integration_workspace_free(w);
}

int main(void)
{
  size_t order = 16;
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(order);
  /* one panel [a, b] = [0.5, 1.5] as a mesh */
  double ua = 0.5, ub = 1.5;
  int ord = (int)order;
  sd_mesh *mp = sd_mesh_alloc_panels(1, &ua, &ub, &ord);
  sd_mesh m = *mp;
  const double *u = m.u;
  double targets[] = {0.9, 1.2345, 0.5 + 1e-9, 1.5, 0.5, 1.5 + 1e-3, 0.5 - 0.2, 1.5 + 0.7, 4.0, -30.0};
  double c[16], l[16], I[20], J[20];
  for (size_t t = 0; t < sizeof targets / sizeof targets[0]; t++) {
    double X = targets[t];
    int inside_end = X == 0.5 || X == 1.5;
    sd_kernel_panel_weights(&m, 0, X, inside_end ? NULL : c, l, ws);
    if (X >= 0.5 && X <= 1.5)
      exact(0.5, 1.5, X, 15, I, J);
    else
      outside(0.5, 1.5, X, 15, I, J);
    for (int deg = 0; deg <= 15; deg += 5) {
      double sc = 0, sl = 0;
      for (size_t q = 0; q < order; q++) {
        double pv = pow(u[q], deg);
        sc += c[q] * pv;
        sl += l[q] * pv;
      }
      if (!inside_end)
        check_close(sc, I[deg], 1e-12, 1e-13, "Cauchy y^%d at X = %.10g", deg, X);
      check_close(sl, J[deg], 1e-12, 1e-13, "log y^%d at X = %.10g", deg, X);
    }
  }
  /* targets outside the panel, either side, at distances from 1e-12 to
   * 0.95 panel lengths: the exact moments with the Q_k off the cut
   * (forward recurrence close, Miller's backward one farther) up to the
   * rule's far_gap, the plain rule beyond it (orders 24 and 40 at 0.3 and
   * 0.95), for low and high orders, against the exact recurrence or
   * adaptive quadrature of the monomials */
  int orders[] = {4, 8, 24, 40};
  double dist[] = {1e-12, 1e-6, 1e-3, 0.05, 0.3, 0.95};
  for (size_t o = 0; o < sizeof orders / sizeof orders[0]; o++) {
    int n = orders[o];
    sd_mesh *mo = sd_mesh_alloc_panels(1, &ua, &ub, &n);
    sd_kernel_workspace *wo = sd_kernel_workspace_alloc((size_t)n);
    double cn[40], ln[40], In[42], Jn[42]; /* exact() fills I to n */
    for (size_t d = 0; d < sizeof dist / sizeof dist[0]; d++)
      for (int side = 0; side < 2; side++) {
        double X = side ? ub + dist[d] : ua - dist[d];
        sd_kernel_panel_weights(mo, 0, X, cn, ln, wo);
        /* close to the panel the recurrence is stable (X^m grows no faster
         * than the integrals) and adaptive quadrature is not (at 1e-12 it
         * missed the Cauchy integral of 1 by 2e-8) */
        if (dist[d] <= 1e-3)
          exact(0.5, 1.5, X, n - 1, In, Jn);
        else
          outside(0.5, 1.5, X, n - 1, In, Jn);
        for (int deg = 0; deg < n; deg += n > 8 ? 7 : 1) {
          double sc = 0, sl = 0;
          for (int q = 0; q < n; q++) {
            double pv = pow(mo->u[q], deg);
            sc += cn[q] * pv;
            sl += ln[q] * pv;
          }
          check_close(sc, In[deg], 1e-12, 1e-13, "order %d: Cauchy y^%d at X = %.15g", n, deg, X);
          check_close(sl, Jn[deg], 1e-12, 1e-13, "order %d: log y^%d at X = %.15g", n, deg, X);
        }
      }
    sd_kernel_workspace_free(wo);
    sd_mesh_free(mo);
  }
  /* the rules themselves: every order integrates t^(2j) exactly for
   * 2j < 2n, 2 / (2j + 1) (GSL's own weights of orders 38 and 41 .. 63
   * were up to 3e-11 off; rule.c corrects them) */
  for (int n = 2; n <= 64; n++) {
    sd_rule *r = sd_rule_alloc((size_t)n);
    double worst = 0.0;
    for (int j = 0; 2 * j < 2 * n - 1; j += (n > 20 ? 3 : 1)) {
      long double s = 0.0L;
      for (int q = 0; q < n; q++)
        s += (long double)r->w[q] * powl(r->t[q], 2 * j);
      double e = fabs((double)(s - 2.0L / (2 * j + 1))) / (2.0 / (2 * j + 1));
      if (e > worst)
        worst = e;
    }
    /* (a node's rounding moves t^2j by 2j ulps of it: 1.4e-14 at 2j = 62) */
    check_close(worst, 0.0, 0.0, 5e-14, "Gauss-Legendre order %d: t^2j exact to %.1e", n, worst);
    sd_rule_free(r);
  }
  /* running integral Int_a^X y^m dy */
  for (double X = 0.5; X <= 1.5; X += 0.25) {
    double r[16];
    sd_kernel_running_weights(&m, 0, X, r, ws);
    for (int deg = 0; deg <= 15; deg += 3) {
      double s = 0;
      for (size_t q = 0; q < order; q++)
        s += r[q] * pow(u[q], deg);
      check_close(s, (pow(X, deg + 1) - pow(0.5, deg + 1)) / (deg + 1), 1e-13, 1e-14,
                  "running y^%d to %.2f", deg, X);
    }
  }
  sd_kernel_workspace_free(ws);
  sd_mesh_free(mp);
  return check_summary();
}
