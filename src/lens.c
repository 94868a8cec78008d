/* lens.c: the floating lens split off the traction of a soft solid.
 *
 * For k = 3 S G / 2 >> 1 the solid is nearly a membrane: the drop sits as
 * a floating lens, G h'' = -f, and the traction p = f + G h'' is only its
 * elastic correction, O(1/k).  Heights read as the log potential
 * S (3/2pi) Int ln(1/|x-y|) p then cancel terms O(c) down to h(1) ~ c^2
 * ln(S)/S (MODEL.md, the soft limit): every digit of the traction's
 * rounding counts k times there.  So the lens of the Dirac line forces is
 * taken out in closed form (per unit sin theta, c_w = 1/G on the wet side):
 *
 *     l(x)   = (c_w/2) (x^2 - 1) 1{|x| < 1}               the lens,
 *     p0(x)  = (2/(3S)) Hilb[l'](x) = coef (x lam - 2),     its traction,
 *     P0(x)  = Int_0^x p0 = (coef/2) ((x^2 - 1) lam - 2x),
 *     lam    = ln |(x+1)/(x-1)|,   coef = 2 c_w / (3 pi S) = 1/(pi k_w),
 *
 * with S (3/2pi) Int ln(1/|x-y|) p0 = l exactly (both decay, and their
 * slopes agree: -(3S/2) Hilb[p0] = -c_w F0), and k Hilb[p0] = F0, the
 * running force of the Dirac line forces (zero outside the drop, so this
 * holds for unequal tensions too).  The solve then looks for p - p0, whose
 * right-hand side is -P0 (F = F0): every term of it and of the heights is
 * of the size of the answer, and p0 carries the log singularity of the
 * traction at the contact line that singular.c splits off otherwise.  For
 * k < 1 the lens is not the leading part (h ~ S there) and the split is
 * off.  A > 0 keeps the traction whole: the Dirac lens left p - p0 with
 * p0's log and u ln|u| at the contact line, which its mesh (graded to
 * sqrt(tol) there) does not resolve (h(1) 1e-8 .. 4e-2 relative at
 * S = 0.1 .. 1e8, A = 1e-6, ten times worse than without the split).
 */
#include <math.h>
#include <gsl/gsl_sf_expint.h>
#include "softdrop.h"
#include "internal.h"

void sd_lens_set(sd_lens *lens, const sd_scene *scene, double x_trunc)
{
  lens->x_trunc = x_trunc;
  double Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  double S = scene->softness;
  lens->on = S > 0.0 && 1.5 * S * Gw >= SD_LENS_MIN_K && !scene->nonlinear &&
             scene->geometry == SD_GEOMETRY_2D &&
             scene->width == 0.0;
  lens->c_wet = 1.0 / Gw;
  lens->c_dry = 1.0 / Gd;
  lens->width = scene->width;
  lens->coef = lens->on ? 2.0 / (3.0 * M_PI * S * Gw) : 0.0;
  lens->S = S;
}

/* x lam - 2 and (x^2 - 1) lam - 2x at x = 1 + u >= 0; beyond x = 2 by their
 * series in t = 1/x (both cancel there):
 *   x lam - 2 = 2 sum t^2n / (2n+1),
 *   (x^2 - 1) lam - 2x = -4 sum t^(2n-1) / ((2n-1)(2n+1)),  n >= 1 */
static void lens_parts(double u, double *a, double *b)
{
  double x = 1.0 + u;
  if (x > 2.0) {
    double t = 1.0 / x, t2 = t * t, pw = t2, sa = 0.0, sb = 0.0;
    for (int n = 1; n < 60; n++) { /* pw = t^2n */
      sa += pw / (2.0 * n + 1.0);
      sb += pw / ((2.0 * n - 1.0) * (2.0 * n + 1.0));
      pw *= t2;
      if (pw < 1e-18 * sa)
        break;
    }
    sb *= x; /* t^(2n-1) = x t^2n */
    *a = 2.0 * sa;
    *b = -4.0 * sb;
    return;
  }
  double lam = u == 0.0 ? INFINITY : log((2.0 + u) / fabs(u));
  *a = x * lam - 2.0;
  *b = u == 0.0 ? -2.0 : u * (2.0 + u) * lam - 2.0 * x;
}

double sd_lens_running(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  double a, b;
  lens_parts(u, &a, &b);
  return 0.5 * lens->coef * b;
}

/* The mesh ends at x = L and the traction is taken as zero beyond, as
 * before the split, so the lens traction is cut there too: p0 1{x < L}.
 * Beyond L, p0 = coef (2/(3x^2) + O(x^-4)), whose potential and Hilbert
 * transform at x < L (z = x/L, both images) are, to O(L^-2) relative,
 *   S (3/2pi) Int_L^inf p0 (ln 1/|x-y| + ln 1/(x+y)) dy
 *       = -(S coef / (pi L)) (2 ln L + 2 + J(z)),
 *   J(z) = Int_0^1 ln(1 - z^2 s^2) ds = ((1+z) ln(1+z) - (1-z) ln(1-z))/z - 2,
 *   Hilb[p0 1{|y| > L}](x) = (2 coef / (3 pi L^2)) ln(1 - z^2) / z^2.
 * Left uncut, the tail's force -P0(L) ~ 1/(k L) shifted every height by
 * about S P0(L) ln L (1e-6 relative at S = 100, c = 0.1). */
double sd_lens_height(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  double L = lens->x_trunc, z = (1.0 + u) / L;
  double J = z < 1e-4 ? -z * z / 3.0
                      : ((1.0 + z) * log1p(z) - (1.0 - z) * log1p(-z)) / z - 2.0;
  double cut = -lens->S * lens->coef / (M_PI * L) * (2.0 * log(L) + 2.0 + J);
  double l = u < 0.0 ? 0.5 * lens->c_wet * u * (2.0 + u) : 0.0;
  return l - cut;
}

double sd_lens_tail_hilbert(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  double L = lens->x_trunc, z = (1.0 + u) / L, z2 = z * z;
  double g = z < 1e-4 ? -(1.0 + 0.5 * z2) : log1p(-z2) / z2;
  return 2.0 * lens->coef / (3.0 * M_PI * L * L) * g;
}

/* what the lens takes off the right-hand side, P0 + k Hilb[p0] = P0 + F0 */
double sd_lens_forcing(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  return sd_lens_running(lens, u) + (u < 0.0 ? -(1.0 + u) : 0.0);
}

/* The far field of the whole solution, per unit sin theta, at x >> k:
 * the small-q limit of the transform, fh(q) = -(2/3 + A^2) q^2, gives
 *   h1(x) = (2 c eps / (3 pi)) (1 + 3A^2/2) g(eps x),  eps = 1/k,
 * g the auxiliary function of the sine and cosine integrals (A & S 5.2.7;
 * g(z) ~ 1/z^2), with the tension outside.  Read where x = L/20 = k /
 * sqrt(tol) (solution.c), where it is below tol h(1) / ln k, so that even
 * an O(1) error of it would stay within tol. */
static double aux_g(double z)
{
  if (z >= 50.0) { /* asymptotic series, cut at its smallest term */
    double z2 = 1.0 / (z * z), t = 1.0, s = 1.0;
    for (int n = 1; n < 40; n++) {
      double nt = -t * (2.0 * n) * (2.0 * n + 1.0) * z2;
      if (fabs(nt) > fabs(t))
        break;
      t = nt;
      s += t;
    }
    return s * z2;
  }
  return -gsl_sf_Ci(z) * cos(z) - (gsl_sf_Si(z) - M_PI / 2) * sin(z);
}

double sd_lens_far_height(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  double eps = 2.0 * lens->c_dry / (3.0 * lens->S);
  return 2.0 * lens->c_dry * eps / (3.0 * M_PI) * (1.0 + 1.5 * lens->width * lens->width) *
         aux_g(eps * (1.0 + u));
}
