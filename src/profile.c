/* profile.c: the solid profile h, its slope h' and the liquid arc H on a
 * set of points that shows the ridge: log-spaced in |x - 1| on both sides
 * of the contact line (from below the finest scale of the scene to the drop
 * size), uniform across the drop, log-spaced far out (doc/model.md, Outputs). */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

/* the points, the wet flags and the liquid arc H for a scene of width A
 * and k = 3 S G / 2, out to far (at most 1e4); h and h' zero */
sd_profile *sd_profile_points(double A, double k, double far, double theta,
                              double h1_value)
{
  double fine = A > 0.0 ? A / 10.0 : (k < 1.0 && k > 0.0 ? k : 1.0) * 1e-4;
  if (fine < 1e-14) fine = 1e-14;
  if (!(far <= 1e4)) far = 1e4;
  const size_t nlog = 120, nuni = 50, nfar = 60;
  size_t n = 2 * nlog + nuni + nfar + 1;
  sd_profile *p = calloc(1, sizeof *p);
  if (!p)
    return NULL;
  p->x = malloc(n * sizeof(double));
  p->u = malloc(n * sizeof(double));
  p->h = calloc(n, sizeof(double));
  p->dh = calloc(n, sizeof(double));
  p->H = malloc(n * sizeof(double));
  p->wet = malloc(n * sizeof(int));
  if (!p->x || !p->u || !p->h || !p->dh || !p->H || !p->wet) {
    sd_profile_free(p);
    return NULL;
  }
  /* the offsets u = x - 1 are the points (x itself loses them near the
   * contact line) */
  double *u = p->u;
  size_t c = 0;
  for (size_t i = 0; i < nuni; i++) /* x in [0, 0.5) */
    u[c++] = -1.0 + 0.5 * i / nuni;
  for (size_t i = 0; i < nlog; i++) /* wet side, |u| from 0.5 down to fine */
    u[c++] = -0.5 * pow(fine / 0.5, (double)i / (nlog - 1));
  u[c++] = 0.0;
  for (size_t i = 0; i < nlog; i++) /* dry side, fine up to 1 */
    u[c++] = fine * pow(1.0 / fine, (double)i / (nlog - 1));
  for (size_t i = 1; i <= nfar; i++)
    u[c++] = pow(far, (double)i / nfar);
  p->n = c;
  double s = sin(theta), R = 1.0 / s, ct = cos(theta) / s;
  for (size_t i = 0; i < c; i++) {
    double x = 1.0 + u[i];
    p->x[i] = x;
    p->wet[i] = x <= 1.0;
    p->H[i] = p->wet[i] ? h1_value + sqrt(fmax(0.0, R * R - x * x)) - ct : 0.0;
  }
  return p;
}

sd_profile *sd_profile_alloc(const sd_solution *sol, double theta,
                             double h1_value)
{
  /* sol = NULL: the rigid solid, flat */
  const sd_mesh *m = sol ? sol->mesh : NULL;
  double A = sol ? sol->width : 0.0, k = sol ? 1.5 * sol->softness / sol->gamma_ratio : 0.0;
  double far = m ? m->ub[m->npanels - 1] : 1e4;
  sd_profile *p = sd_profile_points(A, k, far, theta, h1_value);
  if (!p || !sol)
    return p;
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(m->order);
  if (!ws) {
    sd_profile_free(p);
    return NULL;
  }
  double s = sin(theta);
  /* A = 0: the slope jumps at x = 1; the profile reports there the mean of
   * the one-sided limits h'(1-), h'(1+) (evaluating the slope at u = 0
   * itself would read the running force across the jump) */
  double mean1 = 0.0;
  if (A == 0.0) {
    double mw, md, uw, ud;
    if (sd_contact_slopes(sol, &mw, &uw, &md, &ud) == SD_SUCCESS)
      mean1 = 0.5 * s * (sd_solution_slope_map(sol, mw) + sd_solution_slope_map(sol, md));
    else
      mean1 = NAN;
  }
  for (size_t i = 0; i < p->n; i++) {
    double u = p->u[i];
    p->h[i] = s * sd_solution_height(sol, u, ws);
    /* at the contact line itself (A = 0) the slope jumps: report the
     * mean of the two sides */
    if (u == 0.0 && A == 0.0)
      p->dh[i] = mean1;
    else
      p->dh[i] = s * sd_solution_slope(sol, u);
  }
  sd_kernel_workspace_free(ws);
  return p;
}

void sd_profile_free(sd_profile *p)
{
  if (!p)
    return;
  free(p->x);
  free(p->u);
  free(p->h);
  free(p->dh);
  free(p->H);
  free(p->wet);
  free(p);
}
