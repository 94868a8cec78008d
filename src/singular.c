/* singular.c: the log singularity of the traction at a Dirac contact line.
 *
 * With A = 0 the traction behaves like p ~ alpha ln|x - 1| at the contact
 * line, alpha = -1/(pi k), k = 3 S G / 2: the only way the running force F
 * can jump by 1 while P stays continuous (k Hilb[p] must jump by 1 and
 * Hilb[ln|u|] = -(pi/2) sgn u).  Left in the unknowns it costs a mesh
 * graded to 1e-15 and still converges only like delta^0.6 (doc/model.md).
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

/* ---- axisymmetric: the same s(r - 1) on r >= 0 (one contact line, no
 * image).  Its running moment has a closed form,
 *     Q_s(r) = Int_0^r s(s' - 1) s' ds' = [S1 + M1]_{-1}^{u},
 *     S1 = Int_0^v s (s_running),  M1 = Int_0^v v s = -(v^2/4) ln(1 + b^2/v^2),
 * and its ring-kernel transforms are the 2D line-kernel ones (closed forms
 * over the whole line, less the part v < -1 by quadrature) plus the ring
 * kernel less the line kernel, only log singular, by adaptive quadrature
 * (QAGP with breakpoints at the target and the contact line). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

static double m1_moment(double v, double b)
{
  return v == 0.0 ? 0.0 : -0.25 * v * v * log1p((b / v) * (b / v));
}

/* one contact line, no image: s(u) and Int_0^u s (odd) */
double sd_singular_value_axi(const sd_singular *sg, double u)
{
  return s_value(u, sg->b);
}

/* s(u) - ln|u|, smooth, with its digits at small u (product integration
 * takes the log apart) */
double sd_singular_value_less_log(const sd_singular *sg, double u)
{
  double b = sg->b;
  return -0.5 * log(u * u + b * b) + 0.5 * b * b / (u * u + b * b);
}

double sd_singular_running_axi(const sd_singular *sg, double u)
{
  double b = sg->b;
  return s_running(u, b) - s_running(-1.0, b) + m1_moment(u, b) - m1_moment(-1.0, b);
}

struct axi_params { double b, X; int kind; };

/* the part v < -1 of the line-kernel transforms, v = -1 - t */
static double left_tail(double t, void *vp)
{
  const struct axi_params *ap = vp;
  double r = 1.0 + ap->X, sv = s_value(-1.0 - t, ap->b);
  return ap->kind ? sv / (r + t) : log(r + t) * sv;
}

static double less_line(double v, void *vp)
{
  const struct axi_params *ap = vp;
  double Gd, Dd;
  sd_ring_less_line(1.0 + ap->X, 1.0 + v, ap->X - v, &Gd, &Dd);
  return (ap->kind ? Dd : Gd) * s_value(v, ap->b);
}

static int add_quad(gsl_function *F, double a, double b, gsl_integration_workspace *w,
                    double *sum)
{
  double r, e;
  int st = b == INFINITY ? gsl_integration_qagiu(F, a, 1e-16, 1e-12, w->limit, w, &r, &e)
                         : gsl_integration_qags(F, a, b, 1e-16, 1e-12, w->limit, w, &r, &e);
  *sum += r;
  return st && e > 1e-11 ? SD_ETOL : SD_SUCCESS;
}

int sd_singular_transforms_axi(const sd_singular *sg, double u, double *G,
                               double *D, void *gsl_workspace)
{
  gsl_integration_workspace *w = gsl_workspace; /* GSL's handler is off (callers) */
  double b = sg->b, r = 1.0 + u;
  int status = SD_SUCCESS;
  if (r <= 0.0) {
    /* on the axis G = 3/2: (3/2) Int_{-1}^inf s = (3/2) (-pi b/4 - S1(-1)) */
    if (G) *G = 1.5 * (-0.25 * M_PI * b - s_running(-1.0, b));
    if (D) *D = 0.0;
    return status;
  }
  for (int kind = 0; kind < 2; kind++) {
    double *out = kind ? D : G;
    if (!out)
      continue;
    struct axi_params ap = {b, u, kind};
    gsl_function T = {left_tail, &ap}, L = {less_line, &ap};
    double tl = 0.0, in = 0.0;
    if (add_quad(&T, 0.0, 1.0, w, &tl) || add_quad(&T, 1.0, INFINITY, w, &tl))
      status = SD_ETOL;
    /* breakpoints: -1, the target and r/2 either side of it, the contact
     * line and a geometric ladder from the scale b of s toward it */
    double pts[72];
    int nb = 0;
    pts[nb++] = -1.0;
    double cand[4] = {u - 0.5 * r, u, u + 0.5 * r, 0.0};
    for (int i = 0; i < 4; i++)
      if (cand[i] > -1.0) pts[nb++] = cand[i];
    double reach = fmax(2.0 * fabs(u), 2.0);
    for (double d = b; d < reach && nb < 40; d *= 4.0) {
      pts[nb++] = d;
      if (-d > -1.0) pts[nb++] = -d;
    }
    /* a target close to the contact line: the ladder goes down to its
     * distance, so that no piece sees a log singularity just beyond its end */
    for (double d = 0.25 * b; d > 0.25 * fabs(u) && d > 1e-300 && nb < 62; d *= 0.25) {
      pts[nb++] = d;
      pts[nb++] = -d;
    }
    for (int i = 1; i < nb; i++) /* sort */
      for (int j = i; j > 0 && pts[j] < pts[j - 1]; j--) {
        double t = pts[j]; pts[j] = pts[j - 1]; pts[j - 1] = t;
      }
    double top = pts[nb - 1] + 10.0;
    pts[nb++] = top;
    for (int i = 0; i + 1 < nb; i++)
      if (pts[i + 1] > pts[i] && add_quad(&L, pts[i], pts[i + 1], w, &in))
        status = SD_ETOL;
    if (add_quad(&L, top, INFINITY, w, &in))
      status = SD_ETOL;
    if (kind)
      *out = -1.5 / M_PI * (M_PI * s_hilbert(u, b) - tl) + in;
    else
      *out = 1.5 / M_PI * (s_potential(u, b) + tl) + in;
  }
  return status;
}
