/* singular.c: the log singularity of the traction at a Dirac contact line.
 *
 * With A = 0 the traction behaves like p ~ alpha ln|x - 1| at the contact
 * line, alpha = -1/(pi k), k = 3 S G / 2: the only way the running force F
 * can jump by 1 while P stays continuous (k Hilb[p] must jump by 1 and
 * Hilb[ln|u|] = -(pi/2) sgn u).  Left in the unknowns it costs a mesh
 * graded to 1e-15 and still converges only like delta^0.6 (NUMERICS.md).
 * Here it is split off with a function whose transforms are closed forms,
 *     s(u) = ln|u| - ln sqrt(u^2 + b^2) + (b^2/2) / (u^2 + b^2),
 * the boundary values of ln(z + ib) and i/(z + ib), analytic in the upper
 * half plane, so that
 *     Hilb[s](u) = -sgn(u) atan(b/|u|) + (b/2) u / (u^2 + b^2),
 *     Int_0^u s  = u ln|u| - (u/2) ln(u^2 + b^2) - (b/2) atan(u/b),
 *     Int ln(1/|v-y|) s(y) dy = pi |v| atan(b/|v|) + (pi b/4) ln(v^2 + b^2) - pi b,
 *     Int s = -pi b / 2,   s(u) = O(b^4/u^4) far away.
 * The traction is alpha (s(x-1) + s(x+1)) + p_r, and p_r is smooth
 * enough for the plain geometric mesh.
 */
#include <math.h>
#include "softdrop.h"
#include "internal.h"

void sd_singular_set(sd_singular *sg, double softness, double gamma_ratio,
                     double width)
{
  double k = 1.5 * softness / gamma_ratio;
  if (width > 0.0 || softness == 0.0) {
    sg->alpha = 0.0;
    sg->b = 1.0;
    return;
  }
  sg->alpha = -1.0 / (M_PI * k);
  sg->b = k < 0.5 ? k : 0.5;
}

static double s_value(double u, double b)
{
  double u2 = u * u, b2 = b * b;
  return -0.5 * log1p(b2 / u2) + 0.5 * b2 / (u2 + b2);
}

static double s_hilbert(double u, double b)
{
  double au = fabs(u);
  double sg = u > 0.0 ? 1.0 : (u < 0.0 ? -1.0 : 0.0);
  return -sg * atan(b / au) + 0.5 * b * u / (u * u + b * b);
}

static double s_running(double u, double b)
{
  /* u ln|u| - (u/2) ln(u^2 + b^2), written so that it keeps its digits far out */
  double lg = u == 0.0 ? 0.0 : -0.5 * u * log1p((b / u) * (b / u));
  return lg - 0.5 * b * atan(u / b);
}

static double s_potential(double v, double b)
{
  double av = fabs(v);
  double t = av == 0.0 ? 0.0 : av * atan(b / av);
  return M_PI * t + 0.25 * M_PI * b * log(v * v + b * b) - M_PI * b;
}

/* the even singular traction and its transforms at x = 1 + u, per alpha */
double sd_singular_value(const sd_singular *sg, double u)
{
  return s_value(u, sg->b) + s_value(2.0 + u, sg->b);
}

double sd_singular_hilbert(const sd_singular *sg, double u)
{
  return s_hilbert(u, sg->b) + s_hilbert(2.0 + u, sg->b);
}

/* Int_0^x, using that s_running is odd */
double sd_singular_running(const sd_singular *sg, double u)
{
  return s_running(u, sg->b) + s_running(2.0 + u, sg->b);
}

/* Int_0^inf: half the line integral of the even function */
double sd_singular_total(const sd_singular *sg)
{
  return -0.5 * M_PI * sg->b;
}

double sd_singular_potential(const sd_singular *sg, double u)
{
  return s_potential(u, sg->b) + s_potential(2.0 + u, sg->b);
}
