/* quad_reference.c: the closed form of reference.c (A = 0, 2D) evaluated
 * in __float128 (libquadmath), for soft solids: there its terms, O(S ln k),
 * cancel down to h(1) ~ c^2 ln(S)/S, about two factors of k (k = 3 S G/2),
 * which the 113-bit significand absorbs with k^2 eps_q ~ 1e-12 to spare at
 * k = 1.5e11.  Only for k >= 10, where every argument z = |x -+ 1|/k of the
 * sine and cosine integrals is at most 0.2 and their power series
 *     Ci(z) = gamma + ln z + sum (-z^2)^n / (2n (2n)!),
 *     Si(z) = sum (-1)^n z^(2n+1) / ((2n+1) (2n+1)!)
 * converge in a few terms.  An independent check of soft_reference.c. */
#include <quadmath.h>
#include "reference.h"

typedef __float128 q;
#define QPI M_PIq
#define QEULER 0.5772156649015328606065120900824024q

static void sici(q z, q *si, q *ci)
{
  q z2 = z * z, t = 1.0q, s = 0.0q, c = 0.0q;
  /* t = (-1)^n z^(2n) / (2n)! */
  for (int n = 1; n < 40; n++) {
    t *= -z2 / ((2.0q * n - 1.0q) * (2.0q * n));
    c += t / (2.0q * n);
  }
  q u = z;
  for (int n = 0; n < 40; n++) {
    s += u / (2.0q * n + 1.0q);
    u *= -z2 / ((2.0q * n + 2.0q) * (2.0q * n + 3.0q));
  }
  *si = s;
  *ci = QEULER + logq(z) + c;
}

/* kappa(z) = -ln z + Ci cos z + (Si - pi/2) sin z, kappa(0) = gamma */
static q kappa(q z)
{
  if (z == 0.0q)
    return QEULER;
  q si, ci;
  sici(z, &si, &ci);
  /* -ln z + Ci = gamma + series: keep the log out */
  q cim = ci - logq(z);
  return cim + ci * (cosq(z) - 1.0q) + (si - QPI / 2) * sinq(z);
}

/* Ikappa(z) = z - z ln z + f(z) - pi/2, f = Ci sin z - (Si - pi/2) cos z */
static q ikappa(q z)
{
  if (z == 0.0q)
    return 0.0q;
  q si, ci;
  sici(z, &si, &ci);
  return z - z * logq(z) + ci * sinq(z) - si * cosq(z) - QPI / 2 * (1.0q - cosq(z));
}

static q fz(q z)
{
  if (z == 0.0q)
    return QPI / 2;
  q si, ci;
  sici(z, &si, &ci);
  return ci * sinq(z) - (si - QPI / 2) * cosq(z);
}

static q K(q v, q k) { return 1.5q / QPI * kappa(fabsq(v) / k); }
static q intK(q v, q k)
{
  q sg = v > 0 ? 1.0q : (v < 0 ? -1.0q : 0.0q);
  return 1.5q / QPI * k * sg * ikappa(fabsq(v) / k);
}
static q dK(q v, q k, int side)
{
  q sg = v > 0 ? 1.0q : (v < 0 ? -1.0q : (q)side);
  return -1.5q / (QPI * k) * fz(fabsq(v) / k) * sg;
}

double ref_quad_height(double S, double c, double x)
{
  q Sq = S, k = 1.5q * Sq / c, xq = x;
  if (k < 10.0q)
    return 0.0 / 0.0;
  return (double)(Sq * (K(xq - 1, k) + K(xq + 1, k) - intK(xq + 1, k) + intK(xq - 1, k)));
}

double ref_quad_slope(double S, double c, double x, int side)
{
  q Sq = S, k = 1.5q * Sq / c, xq = x;
  if (k < 10.0q)
    return 0.0 / 0.0;
  return (double)(Sq * (dK(xq - 1, k, side) + dK(xq + 1, k, side) - K(xq + 1, k) + K(xq - 1, k)));
}
