/* layer.c: the response of a finite incompressible layer bonded to a rigid
 * base (doc/model.md, Finite layer on a rigid base).  In Fourier space the
 * half-space's symbol 3/(2|q|) becomes (3/(2|q|)) R(|q| T) for a layer of
 * thickness T, with
 *     R(u) = (sinh 2u - 2u) / (cosh 2u + 2u^2 + 1),
 * R -> 1 exponentially for u -> inf (1 - R ~ (4u^2 + 4u + 2) e^-2u), R ~ (2/3) u^3 (1 - 9 u^2/5) for
 * u -> 0.  One function for every user of the symbol.
 *
 * In real space (doc/model.md, "in real space"): the layer's 2D Green's
 * function, height per unit line load, is g_T(x) = g_1(x/T),
 *     g_1(xi) = (1/pi) Int_0^inf (3/(2q)) R(q) cos(q xi) dq
 *             = -(3/2pi) ln|xi| + sigma(xi),
 * sigma even and smooth, g_1 -> c0 exp(-y0 |xi|) (cos y0 = y0, the pole
 * q = i y0 of the symbol).  sigma and sigma' come from Chebyshev series
 * (src/layer_table.h, made by tools/gen_layer_green.c from long double
 * quadrature: a static table, since the coefficients do not depend on the
 * scene and a table costs nothing at run time): in t = xi^2 for xi in [0, 2]
 * (even, no log), g_1 and g_1' on [2,4], [4,8], [8,16], the pole's term
 * beyond.  About 1e-16 absolute.
 *
 * The axisymmetric ring kernel's change on a layer, G_T(r, s) - G(r, s) =
 * -(3/2) (s/T) Int_0^inf (1 - R(u)) J0(u r/T) J0(u s/T) du (G of ring.c),
 * by composite Gauss-Legendre quadrature at one point (no table yet).
 */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include "internal.h"
#include "layer_table.h"

double sd_layer_symbol(double u)
{
  if (!(u > 0.0))
    return u == 0.0 ? 0.0 : NAN; /* the symbol's argument |q| T >= 0 */
  if (u < 1.0) {
    /* sinh 2u - 2u = sum_{n>=1} (2u)^(2n+1)/(2n+1)!, no cancellation;
     * at u = 1 the 14th term is below 1e-17 of the sum */
    double v = 2.0 * u, v2 = v * v, term = v * v2 / 6.0, num = 0.0;
    for (int n = 1; n < 30 && term > 1e-18 * num; n++) {
      num += term;
      term *= v2 / ((2.0 * n + 2.0) * (2.0 * n + 3.0));
    }
    return num / (cosh(v) + 2.0 * u * u + 1.0);
  }
  if (u > 30.0)
    return 1.0; /* 1 - R = (4u^2 + 4u + 2) exp(-2u) (1 + ...) < 1e-22 */
  /* numerator and denominator divided by exp(2u)/2: no overflow */
  double e = exp(-2.0 * u);
  return (-expm1(-4.0 * u) - 4.0 * u * e) / (1.0 + e * e + 2.0 * (2.0 * u * u + 1.0) * e);
}

double sd_layer_factor(double q, double thickness)
{
  return isinf(thickness) ? 1.0 : sd_layer_symbol(fabs(q) * thickness);
}

double sd_layer_chebyshev(const double *c, int n, double z)
{
  double b1 = 0.0, b2 = 0.0;
  for (int k = n - 1; k >= 1; k--) {
    double b0 = 2.0 * z * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return z * b1 - b2 + c[0];
}

void sd_layer_chebyshev2(const double *a, int na, const double *b, int nb, double z,
                         double *va, double *vb)
{
  /* the two recurrences interleaved: their latencies overlap */
  double a1 = 0.0, a2 = 0.0, b1 = 0.0, b2 = 0.0, z2 = 2.0 * z;
  for (int k = (na > nb ? na : nb) - 1; k >= 1; k--) {
    double a0 = z2 * a1 - a2 + (k < na ? a[k] : 0.0);
    double b0 = z2 * b1 - b2 + (k < nb ? b[k] : 0.0);
    a2 = a1, a1 = a0, b2 = b1, b1 = b0;
  }
  *va = z * a1 - a2 + a[0];
  *vb = z * b1 - b2 + b[0];
}

#define NTERMS(c) ((int)(sizeof c / sizeof *c))
#define SD_3_2PI (1.5 / M_PI)

/* g_1(xi) (slope 0) or g_1'(xi) (slope 1) for xi >= 2 */
static double green_far(double xi, int slope)
{
  if (xi >= 16.0) {
    /* the next poles, +-1.809 + 2.487 i, add below 1e-17 here */
    double e = SD_LAYER_C0 * exp(-SD_LAYER_Y0 * xi);
    return slope ? -SD_LAYER_Y0 * e : e;
  }
  if (xi < 4.0)
    return slope ? sd_layer_chebyshev(dg_2, NTERMS(dg_2), xi - 3.0)
                 : sd_layer_chebyshev(g_2, NTERMS(g_2), xi - 3.0);
  if (xi < 8.0)
    return slope ? sd_layer_chebyshev(dg_4, NTERMS(dg_4), 0.5 * xi - 3.0)
                 : sd_layer_chebyshev(g_4, NTERMS(g_4), 0.5 * xi - 3.0);
  return slope ? sd_layer_chebyshev(dg_8, NTERMS(dg_8), 0.25 * xi - 3.0)
               : sd_layer_chebyshev(g_8, NTERMS(g_8), 0.25 * xi - 3.0);
}

double sd_layer_sigma(double xi)
{
  xi = fabs(xi);
  if (xi < 2.0)
    return sd_layer_chebyshev(sigma_t, NTERMS(sigma_t), 0.5 * xi * xi - 1.0);
  if (!(xi <= INFINITY))
    return NAN;
  return SD_3_2PI * log(xi) + green_far(xi, 0);
}

double sd_layer_sigma_slope(double xi)
{
  double a = fabs(xi), d;
  if (a < 2.0)
    d = a * sd_layer_chebyshev(dsigma_t, NTERMS(dsigma_t), 0.5 * a * a - 1.0);
  else if (a <= INFINITY)
    d = SD_3_2PI / a + green_far(a, 1);
  else
    return NAN;
  return xi < 0.0 ? -d : d;
}

double sd_layer_green_slope(double xi)
{
  double a = fabs(xi), d;
  if (a < 2.0)
    d = -SD_3_2PI / a + sd_layer_sigma_slope(a);
  else if (a <= INFINITY)
    d = green_far(a, 1);
  else
    return NAN;
  return xi < 0.0 ? -d : d;
}

double sd_layer_green(double xi)
{
  xi = fabs(xi);
  if (xi < 2.0)
    return -SD_3_2PI * log(xi) + sd_layer_sigma(xi);
  return xi <= INFINITY ? green_far(xi, 0) : NAN;
}

double sd_layer_remainder(double x, double thickness)
{
  if (!(thickness > 0.0))
    return NAN;
  if (isinf(thickness))
    return isnan(x) ? NAN : 0.0;
  double xi = fabs(x) / thickness;
  if (xi < 2.0)
    return SD_3_2PI * log(thickness) + sd_layer_sigma(xi);
  /* (3/2pi) (ln T + ln xi) + g_1 with one logarithm */
  return xi <= INFINITY ? SD_3_2PI * log(fabs(x)) + green_far(xi, 0) : NAN;
}

double sd_layer_remainder_slope(double x, double thickness)
{
  if (!(thickness > 0.0))
    return NAN;
  if (isinf(thickness))
    return isnan(x) ? NAN : 0.0;
  return sd_layer_sigma_slope(x / thickness) / thickness;
}

/* 1 - R(u) without cancellation, u >= 0: (e^-2u + 2u^2 + 2u + 1) /
 * (cosh 2u + 2u^2 + 1), numerator and denominator times 2 e^-2u above 1 */
static double symbol_complement(double u)
{
  double p = 2.0 * u * u + 2.0 * u + 1.0, d = 2.0 * u * u + 1.0;
  if (u <= 1.0)
    return (exp(-2.0 * u) + p) / (cosh(2.0 * u) + d);
  double e = exp(-2.0 * u);
  return 2.0 * e * (e + p) / (1.0 + e * e + 2.0 * e * d);
}

/* the ring quadrature: 20-point Gauss-Legendre panels on 0 < u < 25
 * (1 - R(25) < 1e-18) */
#define SD_RING_GAUSS 20
#define SD_RING_UMAX 25.0

struct sd_layer_ring {
  gsl_integration_glfixed_table *gl;
};

sd_layer_ring *sd_layer_ring_alloc(void)
{
  sd_layer_ring *w = malloc(sizeof *w);
  if (!w)
    return NULL;
  w->gl = gsl_integration_glfixed_table_alloc(SD_RING_GAUSS);
  if (!w->gl) {
    free(w);
    return NULL;
  }
  return w;
}

void sd_layer_ring_free(sd_layer_ring *w)
{
  if (!w)
    return;
  gsl_integration_glfixed_table_free(w->gl);
  free(w);
}

int sd_layer_ring_remainder(const sd_layer_ring *w, double r, double s, double thickness,
                            double *D, double *dD)
{
  if (!(r >= 0.0 && s >= 0.0 && r < INFINITY && s < INFINITY && thickness > 0.0))
    return SD_EINVAL;
  double sum = 0.0, dsum = 0.0;
  if (!isinf(thickness)) {
    double rho = r / thickness, sig = s / thickness;
    /* J0(u rho) J0(u sig) oscillates at up to rho + sig: at most 6 radians a
     * panel, where 20 points are exact to rounding */
    double h = fmin(0.5, 6.0 / (rho + sig + 1e-300));
    size_t npanel = (size_t)ceil(SD_RING_UMAX / h);
    h = SD_RING_UMAX / (double)npanel;
    for (size_t p = 0; p < npanel; p++)
      for (size_t i = 0; i < SD_RING_GAUSS; i++) {
        double u, wi;
        gsl_integration_glfixed_point(h * (double)p, h * (double)(p + 1), i, &u, &wi, w->gl);
        double q = wi * symbol_complement(u), js = gsl_sf_bessel_J0(u * sig);
        sum += q * gsl_sf_bessel_J0(u * rho) * js;
        dsum += q * u * gsl_sf_bessel_J1(u * rho) * js;
      }
  }
  if (D)
    *D = -1.5 * s / thickness * sum;
  if (dD) /* d/dr J0(u r/T) = -(u/T) J1(u r/T) */
    *dD = 1.5 * s / (thickness * thickness) * dsum;
  return SD_SUCCESS;
}
