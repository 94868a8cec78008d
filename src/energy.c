/* energy.c: energies and area of one 2D solve (MODEL.md, Energies).
 *
 * All three are written with the slope alone, which the solution has
 * exactly (h' = c (P - F)), so no height is needed on the whole line:
 *   F_el = (1/2) Int p h = -Int_0^inf P h' dx        (by parts, P(inf) = 0),
 *   F_S  = 2 Int_0^inf G(x) (sqrt(1 + h'^2) - 1) dx  (exact root; G(x) the
 *          solid tension of the side, G_SL under the drop, G_SV outside),
 *   area = (theta - sin cos)/sin^2 + 2 Int_0^1 x h' dx (by parts),
 *   F_gamma = 2 theta / sin(theta).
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
  for (size_t j = 0; j < m->npanels; j++) {
    size_t n = m->prule[j]->order, o = m->start[j];
    for (size_t q = 0; q < n; q++) {
      double u = m->u[o + q], w = m->w[o + q];
      sd_kernel_running_weights(m, j, u, r, ws);
      double P = sol->P[j];
      for (size_t i = 0; i < n; i++)
        P += r[i] * sol->p[o + i];
      if (sol->sing.alpha != 0.0)
        P += sol->sing.alpha * sd_singular_running(&sol->sing, u);
      double G = u < 0.0 ? sol->G_wet : sol->G_dry; /* the side's solid tension */
      double dh = s * (P - sd_line_force_cumulative(u, sol->width)) / G;
      el -= w * s * P * dh;
      fs += G * w * dh * dh / (sqrt(1.0 + dh * dh) + 1.0);
      if (u < 0.0)
        ar += w * (1.0 + u) * dh;
    }
  }
  free(r);
  sd_kernel_workspace_free(ws);
  res->F_el = el;
  res->F_S = 2.0 * fs;
  res->F_gamma = 2.0 * theta / s;
  res->area = (theta - s * cos(theta)) / (s * s) + 2.0 * ar;
  return isfinite(el) && isfinite(fs) && isfinite(ar) ? SD_SUCCESS : SD_ENAN;
}
