/* angles.c: the macroscopic angle theta from the horizontal Neumann
 * condition (doc/model.md, Angles),
 *
 *     cos(theta) = G_SV cos(theta_SV) - G_SL cos(theta_SL)  (G_SV = G_SL = G
 *     in the paper),
 *     tan(theta_SL) = sin(theta) m_wet,  tan(theta_SV) = -sin(theta) m_dry,
 *
 * where m_wet, m_dry are the extreme slopes per unit sin(theta).  The
 * difference of cosines is written without cancellation, so that tiny
 * slopes (stiff solids) keep their digits.  Brent's method (GSL) on a
 * bracket that always holds the root: the left side is 1 at theta = 0.
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "softdrop.h"
#include "internal.h"

struct neumann { double Gw, Gd, mw, md; };

/* 1/sqrt(1+a^2) - 1/sqrt(1+b^2) without cancellation */
static double cos_difference(double a, double b)
{
  double sa = sqrt(1.0 + a * a), sb = sqrt(1.0 + b * b);
  return (b - a) * (b + a) / (sa * sb * (sa + sb));
}

static double neumann_residual(double theta, void *vp)
{
  struct neumann *q = vp;
  double s = sin(theta);
  /* G_d cos(SV) - G_w cos(SL) = (G_d - G_w) cos(SV) + G_w (cos SV - cos SL) */
  double a = s * q->md;
  return cos(theta) - (q->Gd - q->Gw) / sqrt(1.0 + a * a) -
         q->Gw * cos_difference(a, s * q->mw);
}

int sd_theta_solve(double gamma_ratio, double m_wet, double m_dry, double *theta)
{
  return sd_theta_solve_tensions(1.0 / gamma_ratio, 1.0 / gamma_ratio, m_wet, m_dry, theta);
}

static int theta_solve(double G_wet, double G_dry, double m_wet,
                       double m_dry, double *theta);

int sd_theta_solve_tensions(double G_wet, double G_dry, double m_wet,
                            double m_dry, double *theta)
{
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  int status = theta_solve(G_wet, G_dry, m_wet, m_dry, theta);
  sd_gsl_quiet_end(old);
  return status;
}

static int theta_solve(double G_wet, double G_dry, double m_wet,
                       double m_dry, double *theta)
{
  struct neumann q = {G_wet, G_dry, m_wet, m_dry};
  if (!isfinite(m_wet) || !isfinite(m_dry))
    return SD_ENAN;
  double mid = 0.5 * M_PI;
  double fm = neumann_residual(mid, &q);
  if (fm == 0.0) {
    *theta = mid;
    return SD_SUCCESS;
  }
  double lo = fm < 0.0 ? 0.0 : mid, hi = fm < 0.0 ? mid : M_PI;
  gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs)
    return SD_ENOMEM;
  gsl_function F = {neumann_residual, &q};
  if (gsl_root_fsolver_set(rs, &F, lo, hi) != GSL_SUCCESS) {
    gsl_root_fsolver_free(rs);
    return SD_EMAXITER;
  }
  int status = SD_EMAXITER;
  for (int it = 0; it < 200; it++) {
    gsl_root_fsolver_iterate(rs);
    double a = gsl_root_fsolver_x_lower(rs), b = gsl_root_fsolver_x_upper(rs);
    *theta = gsl_root_fsolver_root(rs);
    if (gsl_root_test_interval(a, b, 1e-16, 1e-15) == GSL_SUCCESS) {
      status = SD_SUCCESS;
      break;
    }
  }
  gsl_root_fsolver_free(rs);
  return status;
}
