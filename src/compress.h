/* compress.h: the compression of the graded levels (compress.c), above
 * the assembly and the dense solve, below the linear solve.  Not
 * installed. */
#ifndef SD_COMPRESS_H
#define SD_COMPRESS_H
#include "assemble.h"

/* the graded levels round the contact line compressed (RCIP); alloc
 * gives NULL when the mesh has no chain of levels worth it */
typedef struct sd_compress sd_compress;
sd_compress *sd_compress_alloc(const sd_mesh *mesh, int bordered);
void sd_compress_free(sd_compress *c);
size_t sd_compress_unknowns(const sd_compress *c);
/* solve; p and p_corr (the last refinement correction, N + 1 with alpha's)
 * on the fine nodes; bordered: alpha, the log coefficient; the time of
 * the assembly (the levels included) and of the factorization added to
 * stats (may be NULL) */
int sd_compress_solve(sd_compress *c, const sd_assembly_ctx *ctx,
                      sd_system_workspace *sws, double *p, double *p_corr,
                      double *alpha, double *rcond, sd_stats *stats);
#endif
