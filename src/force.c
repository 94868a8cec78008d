/* force.c: the drop's line forces, f and their running integral F, in 2D
 * (the Gaussian line force of width A at x = +-1 less the Laplace pressure)
 * and axisymmetric (the ring smoothed by the planar Gaussian less the
 * pressure on the disc), at offsets u = x - 1 from the contact line
 * (doc/model.md, 2D equations and the axisymmetric drop).  Below the lens
 * (lens.c) and the solution (solution.c), which both read them.
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include "softdrop.h"
#include "internal.h"

/* f(x) = g(x-1) + g(x+1) - 1{|x|<1} at x = 1 + u (A > 0 only) */
double sd_line_force(double u, double A)
{
  double s = sqrt(2.0 * M_PI) * A;
  double v = exp(-0.5 * (u / A) * (u / A)) / s;
  double v2 = exp(-0.5 * ((2.0 + u) / A) * ((2.0 + u) / A)) / s;
  return v + v2 - (u < 0.0 ? 1.0 : 0.0);
}

/* F(x) = Int_0^x f, written with erfc so that no digit is lost near the
 * contact line or far from it */
double sd_line_force_cumulative(double u, double A)
{
  if (A == 0.0)
    return u < 0.0 ? -(1.0 + u) : 0.0;
  double r = 1.0 / (M_SQRT2 * A);
  /* erfc(z) = 0 in double beyond z = 27: skip the call far from the force */
  double e1 = fabs(u) * r > 27.0 ? 0.0 : erfc(fabs(u) * r);
  double e2 = (2.0 + u) * r > 27.0 ? 0.0 : erfc((2.0 + u) * r);
  if (u < 0.0)
    return 0.5 * e1 - 0.5 * e2 - (1.0 + u);
  return -0.5 * (e1 + e2);
}

/* Axisymmetric line force: the unit ring at r = 1 smoothed by the planar
 * Gaussian of width A, whose Hankel transform is exp(-A^2 k^2/2) J0(k)
 * (doc/model.md's transform; its real-space g(r-1) agrees with it only to
 * O(A^2)): ring(r) = exp(-(r-1)^2/(2A^2)) I0s(r/A^2) / A^2, with the scaled
 * Bessel function I0s(x) = exp(-x) I0(x); ring -> g(r-1)/sqrt(r) as A -> 0.
 * f(r) = ring(r) - 2 1{r<1} at r = 1 + u. */
static double ring_force(double u, double A)
{
  double z = u / A;
  return exp(-0.5 * z * z) * gsl_sf_bessel_I0_scaled((1.0 + u) / (A * A)) / (A * A);
}

double sd_line_force_axi(double u, double A)
{
  return ring_force(u, A) - (u < 0.0 ? 2.0 : 0.0);
}

/* Int of ring(1+v) (1+v) dv over [a, b] by 20-point Gauss-Legendre (GSL's
 * fixed rule) on pieces of width A: the Gaussian is resolved to rounding */
#define RING_REACH 12.0
struct ring_params { double A; };

static double ring_moment_integrand(double v, void *vp)
{
  const struct ring_params *rp = vp;
  return ring_force(v, rp->A) * (1.0 + v);
}

static double ring_moment(double a, double b, double A)
{
  gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(20);
  if (!tab)
    return NAN;
  struct ring_params rp = {A};
  gsl_function F = {ring_moment_integrand, &rp};
  int n = (int)ceil((b - a) / A);
  if (n < 1) n = 1;
  double h = (b - a) / n, s = 0.0;
  for (int i = 0; i < n; i++)
    s += gsl_integration_glfixed(&F, a + i * h, a + (i + 1) * h, tab);
  gsl_integration_glfixed_table_free(tab);
  return s;
}

/* F(r) = Int_0^r f s ds: below the ring ring-mass - r^2, above it minus the
 * ring mass still outside r (the ring carries exactly 1), so that neither
 * side loses digits */
double sd_line_force_cumulative_axi(double u, double A)
{
  if (A == 0.0)
    return u < 0.0 ? -(1.0 + u) * (1.0 + u) : 0.0;
  double reach = RING_REACH * A, lo = -reach > -1.0 ? -reach : -1.0;
  if (u >= reach)
    return 0.0;
  if (u <= lo)
    return -(1.0 + u) * (1.0 + u);
  if (u < 0.0)
    return ring_moment(lo, u, A) - (1.0 + u) * (1.0 + u);
  return -ring_moment(u, reach, A);
}

