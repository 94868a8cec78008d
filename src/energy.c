/* energy.c: energies and area of one 2D solve (doc/model.md, Energies).
 *
 * All three are written with the slope alone, which the solution has
 * exactly (h' = c (P - F)), so no height is needed on the whole line:
 *   F_el = (1/2) Int p h = -Int_0^inf P h' dx        (by parts, P(inf) = 0),
 *   F_S  = 2 Int_0^inf G(x) (sqrt(1 + h'^2) - 1) dx  (exact root; G(x) the
 *          solid tension of the side, G_SL under the drop, G_SV outside),
 *   area = (theta - sin cos)/sin^2 + 2 Int_0^1 x h' dx (by parts),
 *   F_gamma = 2 theta / sin(theta).
 * Axisymmetric (units gamma R^2), with Q = Int_0^r p s ds:
 *   F_el = pi Int p h r dr = -pi Int_0^inf Q h' dr,
 *   F_S  = 2 pi Int_0^inf G(r) (sqrt(1 + h'^2) - 1) r dr,
 *   volume = pi (1 - cos)^2 (2 + cos) / (3 sin^3) + pi Int_0^1 r^2 h' dr,
 *   F_gamma = 2 pi (1 - cos theta) / sin^2(theta).
 * Also the drop on the rigid solid at Young's angle (sd_rigid_drop): the
 * S = 0 result and the reference of --fixed-volume.
 */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

int sd_energies(const sd_solution *sol, double theta, sd_result *res)
{
  const sd_mesh *m = sol->mesh;
  double s = sin(theta);
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(m->order);
  double *r = malloc(m->order * sizeof(double));
  if (!ws || !r) {
    free(r);
    sd_kernel_workspace_free(ws);
    return SD_ENOMEM;
  }
  double el = 0.0, fs = 0.0, ar = 0.0;
  int axi = sol->geometry == SD_GEOMETRY_AXI;
  for (size_t j = 0; j < m->npanels; j++) {
    size_t n = m->prule[j]->order, o = m->start[j];
    for (size_t q = 0; q < n; q++) {
      double u = m->u[o + q], w = m->w[o + q], x = 1.0 + u;
      double P = sd_solution_running(sol, j, u, ws, r);
      double G = u < 0.0 ? sol->G_wet : sol->G_dry; /* the side's solid tension */
      double dh = s * sd_solution_slope_map(sol, (P - sd_solution_forcing(sol, u)) / (G * (axi ? x : 1.0)));
      el -= w * s * P * dh;
      fs += G * w * dh * dh / (sqrt(1.0 + dh * dh) + 1.0) * (axi ? x : 1.0);
      if (u < 0.0)
        ar += w * x * (axi ? x : 1.0) * dh;
    }
  }
  free(r);
  sd_kernel_workspace_free(ws);
  if (axi) {
    double c = cos(theta), omc = 2.0 * sin(0.5 * theta) * sin(0.5 * theta); /* 1 - cos */
    res->F_el = M_PI * el;
    res->F_S = 2.0 * M_PI * fs;
    res->F_gamma = 2.0 * M_PI * omc / (s * s);
    res->volume = M_PI * omc * omc * (2.0 + c) / (3.0 * s * s * s) + M_PI * ar;
    res->area = NAN;
  } else {
    res->F_el = el;
    res->F_S = 2.0 * fs;
    res->F_gamma = 2.0 * theta / s;
    res->area = (theta - s * cos(theta)) / (s * s) + 2.0 * ar;
    res->volume = NAN;
  }
  return isfinite(el) && isfinite(fs) && isfinite(ar) ? SD_SUCCESS : SD_ENAN;
}

/* the drop on the rigid solid at Young's angle: its angle, liquid energy
 * and area (2D) or volume (axi), half-width R = 1 */
void sd_rigid_drop(const sd_scene *scene, double *theta, double *F_gamma,
                   double *size)
{
  double t = scene->young_deg == 90.0 ? 0.5 * M_PI : scene->young_deg * M_PI / 180.0;
  double s = sin(t), c = cos(t);
  *theta = t;
  if (scene->geometry == SD_GEOMETRY_AXI) {
    /* the spherical cap on the unit disc */
    *F_gamma = 2.0 * M_PI * (1.0 - c) / (s * s);
    *size = M_PI * (2.0 - 3.0 * c + c * c * c) / (3.0 * s * s * s);
  } else {
    /* the circular arc over [-1, 1] */
    *F_gamma = 2.0 * t / s;
    *size = (t - s * c) / (s * s);
  }
}
