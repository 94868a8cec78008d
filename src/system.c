/* system.c: assembly and direct solution of the integrated traction
 * equation (doc/model.md, "Unknown p"):
 *
 *     P(x) + k Hilb[p](x) = F(x),   k = 3 S G / 2,
 *
 * collocated at the Gauss nodes of x >= 0, with the even images of the
 * Hilbert transform, Hilb[p](x) = (1/pi) PV Int_0^inf p(y) (1/(x-y) +
 * 1/(x+y)) dy.  P and F are the running integrals of p and of the line
 * forces f, so the matrix holds no log kernel, derivative or delta.  With
 * A = 0 the log singularity of p is split off first (singular.c): the
 * unknowns are its smooth remainder, the right-hand side gains the
 * closed-form transforms of the split-off part.  The zero net force
 * P(inf) = 0 needs no border: far out the equation reads P = -k Hilb[p] =
 * O(x^-3), which pins it (a bordered system with a multiplier gave the
 * same numbers to 1e-13, with an equilibrated rcond 1e4 times smaller).
 * Axisymmetric rows read Q(r) - G r S Int dG/dr p ds = F(r) (ring.c).
 * Between unequal tensions (A = 0, or A > 0 with k_wet >= 1:
 * sd_border_alpha) alpha itself is an unknown, bordered by the continuity
 * of the smooth part.  Dense LU (LAPACK) after row and column
 * equilibration, with a reciprocal condition estimate, or the sparse path
 * (sparse.c).  This file is the linear solve's dispatch: the scene's
 * solution, bordered or not, compressed (compress.c) or not, dense
 * (dense.c) or sparse (sparse.c), on the rows of assemble.c.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "assemble.h"
#include "compress.h"
#include "lapack.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

/* --assembly auto: the cost model.  Dense LU costs about N^3 / 3 flops at
 * the machine's rate; the sparse path keeps 74 to 97 % of the entries
 * (doc/model.md, README) and UMFPACK on a matrix that dense is slower than
 * LAPACK at every size measured (bench), so auto means dense. */
int sd_assembly_choice(const sd_scene *scene, size_t N)
{
  (void)N;
  return scene->assembly == SD_ASSEMBLY_SPARSE ? SD_ASSEMBLY_SPARSE : SD_ASSEMBLY_DENSE;
}

/* the compression of the graded levels (compress.c) for this scene and
 * mesh, or NULL: the fine system is solved */
static sd_compress *compression_for(const sd_scene *scene, const sd_mesh *mesh)
{
  if (scene->nonlinear || scene->compression != SD_COMPRESSION_AUTO ||
      sd_assembly_choice(scene, mesh->n) != SD_ASSEMBLY_DENSE)
    return NULL;
  return sd_compress_alloc(mesh, sd_border_alpha(scene));
}

size_t sd_system_size(const sd_scene *scene, const sd_mesh *mesh)
{
  sd_compress *cz = compression_for(scene, mesh);
  size_t n = cz ? sd_compress_unknowns(cz) : mesh->n + 1;
  sd_compress_free(cz);
  return n;
}

int sd_solve_linear(const sd_scene *scene, sd_solution *sol,
                    sd_system_workspace *sws, sd_stats *stats)
{
  const sd_mesh *mesh = sol->mesh;
  size_t N = mesh->n;
  double S = scene->softness;
  sd_solution_set_scene(scene, sol);
  if (sol->lens.failed)
    return SD_ENOMEM;
  int bordered = sd_border_alpha(scene);
  size_t Nb = N + (bordered ? 1 : 0);
  int M = (int)Nb;
  sd_compress *cz = compression_for(scene, mesh);
  size_t need = cz ? sd_compress_unknowns(cz) : Nb;
  sd_system_workspace *own = NULL;
  if (!sws || sws->nmax < need)
    sws = own = sd_system_workspace_alloc(need);
  double *sing_col = bordered && !cz ? malloc(N * sizeof(double)) : NULL;
  int status = SD_SUCCESS;
  if (!sws || (bordered && !cz && !sing_col)) {
    status = SD_ENOMEM;
    goto done;
  }
  sol->unknowns = need;
  /* the factorization's matrices and OpenBLAS's buffer must fit (memory.c) */
  if (sd_blas_reserve(3.0 * 8.0 * (double)need * (double)need)) {
    status = SD_ENOMEM;
    goto done;
  }
  if (bordered)
    sol->sing.alpha = 0.0; /* b = F; alpha is solved for with the traction */
  if (cz) {
    /* the graded levels compressed; the traction comes back on the fine
     * nodes (bordered: alpha from the continuity of two solutions) */
    sd_assembly_ctx ctx = {sol->geometry == SD_GEOMETRY_AXI, 1.5 * S * sol->G_wet,
                           1.5 * S * sol->G_dry, scene->width, &sol->sing, &sol->lens,
                           scene->thickness};
    double alpha = 0.0;
    sol->last_correction[N] = 0.0;
    status = sd_compress_solve(cz, &ctx, sws, sol->p, sol->last_correction, &alpha, &sol->rcond,
                               stats);
    if (status)
      goto done;
    if (bordered)
      sol->sing.alpha = alpha;
    sol->nonzeros = need * need;
    sol->assembly = SD_ASSEMBLY_DENSE;
    goto finish;
  }
  double *Amat = sws->Amat, *b = sws->b;
  sd_stats_begin(stats);
  status = sd_assemble_rows(mesh, sol->geometry == SD_GEOMETRY_AXI, 1.5 * S * sol->G_wet,
                            1.5 * S * sol->G_dry, scene->width, scene->thickness, &sol->sing,
                            &sol->lens, Amat, NULL, b, sing_col, M);
  if (!status && bordered) {
    for (size_t i = 0; i < N; i++)
      Amat[Nb * i + N] = sing_col[i];
    double *continuity = Amat + Nb * N;
    for (size_t j = 0; j < Nb; j++)
      continuity[j] = 0.0;
    status = sd_continuity_row(mesh, continuity);
    b[N] = 0.0;
  }
  sd_stats_end(stats, SD_STAT_ASSEMBLY);
  if (status)
    goto done;
  sd_stats_begin(stats);
  sol->assembly = SD_ASSEMBLY_DENSE;
  if (!bordered && sd_assembly_choice(scene, N) == SD_ASSEMBLY_SPARSE) {
    sol->assembly = SD_ASSEMBLY_SPARSE;
    status = sd_sparse_solve(Amat, b, M, scene->tol, sws, &sol->rcond,
                             sol->last_correction, &sol->nonzeros, &sol->refinements);
  } else {
    status = sd_dense_solve(Amat, b, M, sws, &sol->rcond, sol->last_correction);
    sol->nonzeros = Nb * Nb;
  }
  sd_stats_end(stats, SD_STAT_FACTOR);
  if (status)
    goto done;
  memcpy(sol->p, b, N * sizeof(double));
  if (bordered)
    sol->sing.alpha = b[N]; /* column N */
finish:
  for (size_t j = 0; j < N; j++)
    if (!isfinite(sol->p[j])) {
      status = SD_ENAN;
      goto done;
    }
  sd_solution_running_ends(sol);
done:
  if (!status)
    sd_blas_mapped();
  sd_compress_free(cz);
  free(sing_col);
  sd_system_workspace_free(own);
  return status;
}
