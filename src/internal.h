/* internal.h: helpers shared between library modules, not installed. */
#ifndef SD_INTERNAL_H
#define SD_INTERNAL_H
#include <stddef.h>
#include "softdrop.h"

/* rule.c: P_0(t) .. P_nmax(t) by the three-term recurrence */
void sd_legendre_values(size_t nmax, double t, double *P);
/* rule.c: the Lagrange basis L[m] of the rule's nodes at t (barycentric) */
void sd_rule_lagrange(const sd_rule *rule, double t, double *L);

/* kernel.c: Int_{ua}^{X} p over panel j, and the panel interpolant at X */
void sd_kernel_running_weights(const sd_mesh *mesh, size_t j, double X,
                               double *r, sd_kernel_workspace *ws);
double sd_kernel_interpolate(const sd_mesh *mesh, size_t j, const double *pj,
                             double X, sd_kernel_workspace *ws);
/* weights of sd_kernel_panel_weights on any interval carrying the nodes of rule */
void sd_kernel_interval_weights(const sd_rule *rule, double ua, double ub,
                                double X, double *c, double *l,
                                sd_kernel_workspace *ws);

/* mesh.c: index of the panel holding offset u (clamped to the mesh) */
size_t sd_mesh_find_panel(const sd_mesh *mesh, double u);

/* energy.c: F_el, F_S, F_gamma and the area of one solve into res */
int sd_energies(const sd_solution *sol, double theta, sd_result *res);

/* solution.c: F(x) = Int_0^x f (2D) or Int_0^r f s ds (axisymmetric) */
double sd_solution_forcing(const sd_solution *sol, double u);
/* P(u) = Int_0^x p (2D) or Q = Int_0^r p s ds (axisymmetric), u in panel
 * j, the split-off part included; r: scratch of the panel's order */
double sd_solution_running(const sd_solution *sol, size_t j, double u,
                           sd_kernel_workspace *ws, double *r);
/* alpha times the running integral of the split-off singular traction */
double sd_solution_singular_running(const sd_solution *sol, double u);
/* h'/sin(theta) from (P - F)/G per unit sin(theta) (nonlinear: exact) */
double sd_solution_slope_map(const sd_solution *sol, double v);

/* system.c: the dense system storage, shared with nonlinear.c */
struct sd_system_workspace {
  size_t nmax;
  double *Amat, *b, *rs, *cs, *work;
  double *Acopy, *bcopy; /* the equilibrated system and its residual */
  int *ipiv, *iwork;
};

/* system.c: dense equilibrated LU solve of a row-stored matrix (in place),
 * running integrals at the panel ends, the rows in two parts */
int sd_dense_solve(double *Amat, double *b, int M, sd_system_workspace *sws,
                   double *rcond, double *corr);
/* another right-hand side for the factors sd_dense_solve left (refined) */
int sd_dense_resolve(const double *Amat, double *b, int M,
                     sd_system_workspace *sws, double *corr);
/* system.c: equilibration in place (A~_ij = cs_i a_ij rs_j), for both paths */
int sd_equilibrate(double *Amat, int M, double *rs, double *cs);
void sd_solution_running_ends(sd_solution *sol);
/* system.c: dense or sparse for this scene (--assembly auto: cost model) */
int sd_assembly_choice(const sd_scene *scene, size_t N);
/* system.c: unknowns of the system a linear solve on this mesh factors
 * (compressed, or the nodes and a border) */
size_t sd_system_size(const sd_scene *scene, const sd_mesh *mesh);
/* sparse.c: drop, factor (UMFPACK), refine against the full matrix */
int sd_sparse_solve(double *Amat, double *b, int M, double tol,
                    sd_system_workspace *sws, double *rcond, double *corr,
                    size_t *nonzeros, int *refinements);
int sd_assemble_parts(const sd_scene *scene, sd_solution *sol, double *R,
                      double *K, double *F, double *scol);
/* the row p_r(0-) - p_r(0+) = 0 of a bordered system (N entries) */
int sd_continuity_row(const sd_mesh *mesh, double *row);

/* system.c: the rows of one (small) mesh, for the compression: the scene's
 * part of an assembly */
typedef struct {
  int axi;
  double k_wet, k_dry, width;
  const sd_singular *sg;
  const sd_lens *lens;
} sd_assembly_ctx;
int sd_assemble_mesh(const sd_assembly_ctx *ctx, const sd_mesh *mesh,
                     double *Amat, double *b);
int sd_assemble_rhs(const sd_assembly_ctx *ctx, const sd_mesh *mesh, double *b,
                    double *scol);

/* compress.c: the graded levels round the contact line compressed (RCIP);
 * alloc gives NULL when the mesh has no chain of levels worth it */
typedef struct sd_compress sd_compress;
sd_compress *sd_compress_alloc(const sd_mesh *mesh, int bordered);
void sd_compress_free(sd_compress *c);
size_t sd_compress_unknowns(const sd_compress *c);
/* solve; p and dp (the last refinement correction, N + 1 with alpha's)
 * on the fine nodes; bordered: alpha, the log coefficient */
int sd_compress_solve(sd_compress *c, const sd_assembly_ctx *ctx,
                      sd_system_workspace *sws, double *p, double *dp,
                      double *alpha, double *rcond, double *seconds_assembly,
                      double *seconds_factor);

/* lens.c: the floating lens (Dirac line forces) split off the traction of
 * a soft solid: the running integral P0 of its traction, its height (with
 * the tail beyond the mesh taken off), and P0 + k Hilb[p0] (what it takes
 * off the right-hand side), at x = 1 + u */
void sd_lens_set(sd_lens *lens, const sd_scene *scene, double x_trunc);
/* Hilb[p0 1{|x| > L}], the cut tail's Hilbert transform at x = 1 + u < L */
double sd_lens_tail_hilbert(const sd_lens *lens, double u);
double sd_lens_running(const sd_lens *lens, double u);
double sd_lens_height(const sd_lens *lens, double u);
double sd_lens_forcing(const sd_lens *lens, double u, double k);
/* p0 itself (curvature: the slope extrema for A > 0) */
double sd_lens_traction(const sd_lens *lens, double u);
void sd_lens_free(sd_lens *lens);
/* the far field of the whole solution (x >> k), per unit sin theta */
double sd_lens_far_height(const sd_lens *lens, double u);
/* solution.c: fix the heights' free constant from the far field (lens on) */
void sd_solution_far_offset(sd_solution *sol);

/* driver.c */
double sd_clock(void); /* monotonic seconds */
/* the real-space solve at fixed R of a checked scene (sd_solve_scene_keep
 * without the checks and the dispatch) */
int sd_solve_bie_keep(const sd_scene *scene, sd_result *result,
                      sd_solution **sol, sd_mesh **mesh);
/* solve.c: every field of result to "not computed" (NaN numbers, zero
 * counts and times, no stage, an empty message) */
void sd_result_reset(sd_result *result);
/* solve.c: sd_scene_check and sd_scene_supported into result->message */
int sd_scene_validate(const sd_scene *scene, sd_result *result);
/* solve.c: the message of a status other than SD_SUCCESS, unless one is set */
void sd_result_describe(const sd_scene *scene, int status, sd_result *result);

/* singular.c: the split-off log singularity of a Dirac contact line */
void sd_singular_set(sd_singular *sg, double softness, double gamma_ratio,
                     double width);
double sd_singular_value(const sd_singular *sg, double u);
double sd_singular_hilbert(const sd_singular *sg, double u);
double sd_singular_running(const sd_singular *sg, double u);
double sd_singular_total(const sd_singular *sg);
double sd_singular_potential(const sd_singular *sg, double u);
/* axisymmetric: Int_0^r s(s'-1) s' ds' in closed form, and the ring-kernel
 * transforms Int G(r,s) s(s-1) ds, PV Int dG/dr s(s-1) ds (either may be NULL) */
double sd_singular_running_axi(const sd_singular *sg, double u);
int sd_singular_transforms_axi(const sd_singular *sg, double u, double *G,
                               double *D, void *gsl_workspace);
/* the drop on the rigid solid at Young's angle (volume.c): theta, its
 * liquid energy and its area (2D) or volume (axi), half-width R = 1 */
void sd_rigid_drop(const sd_scene *scene, double *theta, double *F_gamma,
                   double *size);
/* memory.c: sd_blas_reserve: SD_ENOMEM unless bytes and OpenBLAS's buffer
 * fit; sd_threads_fit: whether a parallel region of that many more
 * threads leaves room for the buffer */
int sd_blas_reserve(double bytes);
void sd_blas_mapped(void); /* after a solve: this thread's buffer exists */
int sd_threads_fit(int nthreads);
#endif
