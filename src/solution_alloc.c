/* solution_alloc.c: the sd_solution object (the traction on a mesh):
 * allocation, and the running integrals at the panel ends that every
 * evaluation of solution.c reads once a solve has filled the traction.
 */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

sd_solution *sd_solution_alloc(const sd_mesh *mesh)
{
  sd_solution *s = calloc(1, sizeof *s);
  if (!s)
    return NULL;
  s->mesh = mesh;
  s->sin_theta = 1.0;
  s->thickness = INFINITY; /* the half-space, until a scene says otherwise */
  s->unknowns = mesh->n;
  s->p = calloc(mesh->n, sizeof(double));
  s->P = calloc(mesh->npanels + 1, sizeof(double));
  s->last_correction = calloc(mesh->n + 1, sizeof(double)); /* + 1: alpha, bordered */
  if (!s->p || !s->P || !s->last_correction) {
    sd_solution_free(s);
    return NULL;
  }
  return s;
}

void sd_solution_free(sd_solution *s)
{
  if (!s)
    return;
  sd_lens_free(&s->lens);
  free(s->p);
  free(s->P);
  free(s->last_correction);
  free(s);
}

/* the running integral of the smooth part at the panel ends */
void sd_solution_running_ends(sd_solution *sol)
{
  const sd_mesh *mesh = sol->mesh;
  sol->P[0] = 0.0;
  for (size_t j = 0; j < mesh->npanels; j++) {
    double s = 0.0;
    for (size_t m = mesh->start[j]; m < mesh->start[j + 1]; m++)
      s += mesh->w[m] * sol->p[m] * (sol->geometry == SD_GEOMETRY_AXI ? 1.0 + mesh->u[m] : 1.0);
    sol->P[j + 1] = sol->P[j] + s;
  }
  sd_solution_far_offset(sol);
}

