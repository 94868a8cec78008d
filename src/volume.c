/* volume.c: the drop at fixed volume (doc/model.md, Energies, fixed volume).
 *
 * The scene's softness, width and thickness are then S0 = gamma/(E R0),
 * a/R0 and the layer's thickness over R0,
 * with R0 the half-width of the drop of the same area on a rigid solid
 * (V = pi R0^2 / 2).  The half-width R follows from
 *     (R/R0)^2 area(S0 R0/R, c, A0 R0/R) = pi / 2,
 * solved by Brent's method on rho = R/R0 (each evaluation a full solve);
 * the energies in units gamma R0 are rho times those in units gamma R,
 * reported relative to the rigid drop (F_gamma = pi, the others 0).
 * Axisymmetric: R0 is the radius of the hemisphere of the same volume,
 * (R/R0)^3 volume = 2 pi / 3, energies in units gamma R0^2 are rho^2 times
 * those in gamma R^2, and the rigid drop has F_gamma = 2 pi.
 * With --young the rigid drop meets the flat solid at Young's angle
 * theta_Y: R0 is the half-width of that drop of the same area (volume),
 * pi / 2 and 2 pi / 3 above become its area and volume at R = 1, and its
 * liquid energy is the reference, so that R/R0 -> 1 and dF -> 0 as S -> 0.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "softdrop.h"
#include "internal.h"

struct vol { const sd_scene *s0; sd_result r; int status; double target; char why[SD_MESSAGE_MAX]; };

static sd_scene scaled(const sd_scene *s0, double rho)
{
  sd_scene s = *s0;
  s.softness = s0->softness / rho;
  s.width = s0->width / rho;
  s.thickness = s0->thickness / rho; /* a layer: T over R0 (INFINITY stays) */
  s.fixed_volume = 0;
  return s;
}

static double volume_residual(double rho, void *vp)
{
  struct vol *v = vp;
  sd_scene s = scaled(v->s0, rho);
  /* unchecked: S0/rho and A0/rho may leave the ranges of a scene at R0;
   * but a trial R whose scene this version does not solve (the
   * axisymmetric layer with --young on a solid that becomes soft at S0/rho)
   * fails with that scene's reason */
  if (v->status == SD_SUCCESS && sd_scene_supported(&s, NULL, 0)) {
    v->status = SD_ENOTIMPL;
    snprintf(v->why, sizeof v->why,
             "--fixed-volume: the trial size R/R0 = %g gives softness %g at R, a scene this version does not solve (%s)",
             rho, s.softness, s.width == 0.0 ? "--width 0 on an axisymmetric layer" : "--young on a soft axisymmetric layer");
    return NAN;
  }
  sd_solution *sol = NULL;
  sd_mesh *mesh = NULL;
  int st = sd_solve_bie_keep(&s, &v->r, &sol, &mesh);
  sd_solution_free(sol);
  sd_mesh_free(mesh);
  if (st != SD_SUCCESS && st != SD_ETOL)
    v->status = st;
  if (v->s0->geometry == SD_GEOMETRY_AXI)
    return rho * rho * rho * v->r.volume - v->target;
  return rho * rho * v->r.area - v->target;
}

int sd_solve_fixed_volume(const sd_scene *scene, sd_result *res)
{
  return sd_solve_fixed_volume_keep(scene, res, NULL, NULL);
}

static int fixed_volume(const sd_scene *scene, sd_result *res,
                        sd_solution **sol, sd_mesh **mesh)
{
  struct vol v;
  memset(&v, 0, sizeof v);
  v.s0 = scene;
  v.status = SD_SUCCESS;
  double theta_y, Fg_rigid;
  sd_rigid_drop(scene, &theta_y, &Fg_rigid, &v.target);
  gsl_function F = {volume_residual, &v};
  double lo = 0.5, hi = 1.5;
  double flo = volume_residual(lo, &v), fhi = volume_residual(hi, &v);
  if (v.status) {
    res->stage = v.r.stage;
    if (v.why[0])
      snprintf(res->message, sizeof res->message, "%s", v.why);
    return v.status;
  }
  res->stage = "bracket of R/R0 for the fixed volume";
  if (!(flo < 0.0 && fhi > 0.0))
    return SD_EMAXITER;
  res->stage = "allocation";
  gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs)
    return SD_ENOMEM;
  res->stage = "Brent iteration on R/R0 for the fixed volume";
  if (gsl_root_fsolver_set(rs, &F, lo, hi) != GSL_SUCCESS) {
    gsl_root_fsolver_free(rs);
    return v.status ? v.status : SD_EMAXITER;
  }
  int status = SD_EMAXITER;
  double rho = 1.0;
  for (int it = 0; it < 100; it++) {
    gsl_root_fsolver_iterate(rs);
    rho = gsl_root_fsolver_root(rs);
    double a = gsl_root_fsolver_x_lower(rs), b = gsl_root_fsolver_x_upper(rs);
    if (v.status)
      break;
    if (gsl_root_test_interval(a, b, 0.0, 0.1 * scene->tol) == GSL_SUCCESS) {
      status = SD_SUCCESS;
      break;
    }
  }
  gsl_root_fsolver_free(rs);
  if (v.status) {
    res->stage = v.r.stage;
    if (v.why[0])
      snprintf(res->message, sizeof res->message, "%s", v.why);
    return v.status;
  }
  if (status)
    return status;
  sd_scene s = scaled(scene, rho);
  sd_solution *ks = NULL;
  sd_mesh *km = NULL;
  status = sd_solve_bie_keep(&s, res, &ks, &km);
  if (sol && mesh) {
    *sol = ks;
    *mesh = km;
  } else {
    sd_solution_free(ks);
    sd_mesh_free(km);
  }
  if (status != SD_SUCCESS && status != SD_ETOL)
    return status;
  int axi = scene->geometry == SD_GEOMETRY_AXI;
  double scale = axi ? rho * rho : rho;
  res->R_over_R0 = rho;
  res->dF_el = scale * res->F_el;
  res->dF_S = scale * res->F_S;
  res->dF_gamma = scale * res->F_gamma - Fg_rigid;
  res->dF_total = res->dF_el + res->dF_S + res->dF_gamma;
  return status;
}

int sd_solve_fixed_volume_keep(const sd_scene *scene, sd_result *res,
                               sd_solution **sol, sd_mesh **mesh)
{
  if (sol) *sol = NULL;
  if (mesh) *mesh = NULL;
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  sd_result_reset(res);
  sd_scene s0 = *scene;
  s0.fixed_volume = 1;
  int status = sd_scene_validate(&s0, res);
  if (!status)
    status = fixed_volume(scene, res, sol, mesh);
  sd_result_describe(scene, status, res);
  sd_gsl_quiet_end(old);
  return status;
}
