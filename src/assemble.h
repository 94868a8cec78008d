/* assemble.h: the rows of the traction equation (assemble.c), called by
 * the compression and the linear and nonlinear solves.  Not installed. */
#ifndef SD_ASSEMBLE_H
#define SD_ASSEMBLE_H
#include "internal.h"

/* whether the log coefficient alpha at the contact line is an unknown
 * (unequal tensions: A = 0, or A > 0 with k_wet >= 1) */
int sd_border_alpha(const sd_scene *scene);
/* the scene's part of a solution: tensions, the split-off singular part,
 * the lens */
void sd_solution_set_scene(const sd_scene *scene, sd_solution *sol);
/* the collocation rows of mesh into Amat (M columns; with Kmat the kernel
 * part apart), the right-hand side b and the singular column scol (each
 * may be NULL) */
int sd_assemble_rows(const sd_mesh *mesh, int axi, double k_wet, double k_dry, double width,
                     double thickness, const sd_singular *sg, const sd_lens *lens,
                     double *Amat, double *Kmat, double *b, double *scol, int M);
int sd_assemble_parts(const sd_scene *scene, sd_solution *sol, double *R,
                      double *K, double *F, double *scol);
/* the row p_r(0-) - p_r(0+) = 0 of a bordered system (N entries) */
int sd_continuity_row(const sd_mesh *mesh, double *row);

/* the rows of one (small) mesh, for the compression: the scene's part of
 * an assembly */
typedef struct {
  int axi;
  double k_wet, k_dry, width;
  const sd_singular *sg;
  const sd_lens *lens;
  double thickness; /* the layer's T, INFINITY for the half-space */
} sd_assembly_ctx;
int sd_assemble_mesh(const sd_assembly_ctx *ctx, const sd_mesh *mesh,
                     double *Amat, double *b);
int sd_assemble_rhs(const sd_assembly_ctx *ctx, const sd_mesh *mesh, double *b,
                    double *scol);

/* What a series of solves (a sweep's scenes, one thread) can share: the
 * rows of a mesh apart from the scene.  A row is R + s K, the running
 * integral R and the kernel K per unit s = k / pi (2D) or k / 1.5
 * (axisymmetric, G S), k the side's 3 S G / 2: on the same mesh a stiffer
 * or softer scene needs only the sum.  A few meshes are kept (a scene
 * solves two orders, and retries), the oldest goes first. */
typedef struct sd_assembly_cache sd_assembly_cache;
sd_assembly_cache *sd_assembly_cache_alloc(void);
void sd_assembly_cache_free(sd_assembly_cache *cache);
/* sd_assemble_mesh's Amat (no right-hand side), from the cache's parts of
 * the mesh when it holds them, else assembled apart and kept; cache may
 * be NULL (sd_assemble_mesh) */
int sd_assemble_mesh_cached(const sd_assembly_ctx *ctx, const sd_mesh *mesh,
                            double *Amat, sd_assembly_cache *cache);
#endif
