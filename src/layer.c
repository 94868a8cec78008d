/* layer.c: the response of a finite incompressible layer bonded to a rigid
 * base (doc/model.md, Finite layer on a rigid base).  In Fourier space the
 * half-space's symbol 3/(2|q|) becomes (3/(2|q|)) R(|q| T) for a layer of
 * thickness T, with
 *     R(u) = (sinh 2u - 2u) / (cosh 2u + 2u^2 + 1),
 * R -> 1 exponentially for u -> inf (1 - R ~ (4u^2 + 4u + 2) e^-2u), R ~ (2/3) u^3 (1 - 9 u^2/5) for
 * u -> 0.  One function for every user of the symbol.
 */
#include <math.h>
#include "internal.h"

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
