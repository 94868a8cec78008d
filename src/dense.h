/* dense.h: the dense direct solve (dense.c), below the assembly, the
 * compression and the linear, nonlinear and sparse solves that call it.
 * Not installed. */
#ifndef SD_DENSE_H
#define SD_DENSE_H
#include <stddef.h>

/* Dense system storage for up to nmax unknowns, reused by the solves of a
 * scene (its pages are touched once, at allocation). */
typedef struct sd_system_workspace sd_system_workspace;
struct sd_assembly_cache;
struct sd_system_workspace {
  size_t nmax;
  struct sd_assembly_cache *cache; /* borrowed, may be NULL: the rows a
                                      series of solves shares (assemble.h) */
  double *Amat, *b, *rs, *cs, *work;
  double *Acopy, *bcopy; /* the equilibrated system and its residual */
  int *ipiv, *iwork;
};
sd_system_workspace *sd_system_workspace_alloc(size_t nmax);
void sd_system_workspace_free(sd_system_workspace *ws);

/* dense equilibrated LU solve of a row-stored matrix (in place) */
int sd_dense_solve(double *Amat, double *b, int M, sd_system_workspace *sws,
                   double *rcond, double *last_corr);
/* another right-hand side for the factors sd_dense_solve left (refined) */
int sd_dense_resolve(const double *Amat, double *b, int M,
                     sd_system_workspace *sws, double *last_corr);
/* equilibration in place (A~_ij = cs_i a_ij rs_j), for both paths */
int sd_equilibrate(double *Amat, int M, double *rs, double *cs);

/* An equilibrated LU of a row-stored n x n matrix kept for later solves
 * (the compression's small blocks): fill a, factor it in place, then
 * solve for any number of right-hand sides.  No refinement. */
typedef struct {
  int n;
  double *a;       /* the matrix; its LU factors after sd_lu_factor */
  double *rs, *cs; /* the equilibration */
  int *ipiv;
} sd_lu;
sd_lu *sd_lu_alloc(int n);
void sd_lu_free(sd_lu *lu);
int sd_lu_factor(sd_lu *lu);
/* B (row-stored, n x nrhs) := A^-1 B */
int sd_lu_solve(const sd_lu *lu, double *B, int nrhs);
#endif
