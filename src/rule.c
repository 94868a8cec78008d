/* rule.c: the Gauss-Legendre panel rule and its Legendre projection.
 *
 * On each panel the traction is represented by its values at the order
 * Gauss-Legendre nodes; proj turns those values into the coefficients of
 * the interpolating Legendre series, c_k = (2k+1)/2 sum_m w_m P_k(t_m) p_m,
 * which is exact for polynomials of degree < order.  The kernel module
 * integrates the series against singular kernels.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_integration.h>
#include "softdrop.h"
#include "internal.h"

void sd_legendre_values(size_t nmax, double t, double *P)
{
  P[0] = 1.0;
  if (nmax == 0)
    return;
  P[1] = t;
  for (size_t k = 1; k < nmax; k++)
    P[k + 1] = ((2.0 * k + 1.0) * t * P[k] - (double)k * P[k - 1]) / (k + 1.0);
}

sd_rule *sd_rule_alloc(size_t order)
{
  if (order < 2 || order > 64)
    return NULL;
  sd_rule *r = calloc(1, sizeof *r);
  if (!r)
    return NULL;
  r->order = order;
  r->t = malloc(order * sizeof(double));
  r->w = malloc(order * sizeof(double));
  r->proj = malloc(order * order * sizeof(double));
  r->bary = malloc(order * sizeof(double));
  double *P = malloc((order + 1) * sizeof(double)); /* P_0 .. P_n */
  gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(order);
  if (!r->t || !r->w || !r->proj || !r->bary || !P || !tab) {
    free(P);
    if (tab)
      gsl_integration_glfixed_table_free(tab);
    sd_rule_free(r);
    return NULL;
  }
  /* GSL's nodes, checked by Newton's method on P_n: its own computation
   * for orders it has no table of left the weights of order 38 summing to
   * 2 - 2e-11, of orders 41 .. 63 off by 1e-12 .. 3e-11.  A node Newton
   * moves by more than a few ulps, or whose weight is more than 1e-14 off
   * 2 / ((1 - t^2) P_n'(t)^2), takes Newton's pair; the others keep GSL's */
  for (size_t m = 0; m < order; m++) {
    double t, w, t_gsl;
    gsl_integration_glfixed_point(-1.0, 1.0, m, &t, &w, tab);
    t_gsl = t;
    double dp = 1.0;
    for (int it = 0; it < 3; it++) {
      sd_legendre_values(order, t, P);
      /* P_n' = n (t P_n - P_{n-1}) / (t^2 - 1); (1 - t)(1 + t) keeps the
       * digits of 1 - t^2 near the ends */
      dp = -(double)order * (t * P[order] - P[order - 1]) / ((1.0 - t) * (1.0 + t));
      t -= P[order] / dp;
    }
    double wn = 2.0 / ((1.0 - t) * (1.0 + t) * dp * dp);
    if (fabs(t - t_gsl) <= 4.0 * DBL_EPSILON * fabs(t_gsl) &&
        fabs(wn - w) <= 1e-14 * wn) {
      r->t[m] = t_gsl;
      r->w[m] = w;
    } else {
      r->t[m] = t;
      r->w[m] = wn;
    }
  }
  /* barycentric weights of Gauss-Legendre nodes: (-1)^m sqrt((1 - t_m^2) w_m) */
  for (size_t m = 0; m < order; m++)
    r->bary[m] = ((m & 1) ? -1.0 : 1.0) * sqrt((1.0 - r->t[m] * r->t[m]) * r->w[m]);
  /* the order-n Gauss rule integrates a smooth density against 1/(tp - t)
   * with the error rho^-2n, rho = tp + sqrt(tp^2 - 1): below e^-40 from
   * tp = cosh(20/n) on (16 points: 0.89 half-lengths off the panel; each
   * node's own weight, a Lagrange basis function's integral, is only good
   * to about rho^-n, 1e-10 there); never farther than one panel length
   * (2 half-lengths), where the low orders of the far panels stop short of
   * e^-40 (8 points: 6e-13) */
  r->far_gap = fmin(2.0, cosh(20.0 / (double)order) - 1.0);
  for (size_t m = 0; m < order; m++) {
    sd_legendre_values(order - 1, r->t[m], P);
    for (size_t k = 0; k < order; k++)
      r->proj[k * order + m] = 0.5 * (2.0 * k + 1.0) * r->w[m] * P[k];
  }
  free(P);
  gsl_integration_glfixed_table_free(tab);
  return r;
}

void sd_rule_free(sd_rule *r)
{
  if (!r)
    return;
  free(r->t);
  free(r->w);
  free(r->proj);
  free(r->bary);
  free(r);
}

/* the Lagrange basis of the rule's nodes at t in [-1, 1], by the
 * barycentric formula (O(order) per point) */
void sd_rule_lagrange(const sd_rule *rule, double t, double *L)
{
  size_t n = rule->order;
  double den = 0.0;
  for (size_t m = 0; m < n; m++) {
    double dt = t - rule->t[m];
    if (dt == 0.0) {
      for (size_t i = 0; i < n; i++)
        L[i] = i == m ? 1.0 : 0.0;
      return;
    }
    L[m] = rule->bary[m] / dt;
    den += L[m];
  }
  for (size_t m = 0; m < n; m++)
    L[m] /= den;
}
