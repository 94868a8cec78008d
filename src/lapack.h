/* lapack.h: the few Fortran LAPACK routines softdrop calls (the dense path).
 * Hidden string-length arguments follow the gfortran convention. */
#ifndef SD_LAPACK_H
#define SD_LAPACK_H
#include <stddef.h>
void dgeequ_(const int *m, const int *n, const double *a, const int *lda,
             double *r, double *c, double *rowcnd, double *colcnd,
             double *amax, int *info);
double dlange_(const char *norm, const int *m, const int *n, const double *a,
               const int *lda, double *work, size_t len);
void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv,
             int *info);
void dgecon_(const char *norm, const int *n, const double *a, const int *lda,
             const double *anorm, double *rcond, double *work, int *iwork,
             int *info, size_t len);
void dgetrs_(const char *trans, const int *n, const int *nrhs, const double *a,
             const int *lda, const int *ipiv, double *b, const int *ldb,
             int *info, size_t len);
void dgemm_(const char *ta, const char *tb, const int *m, const int *n,
            const int *k, const double *alpha, const double *a, const int *lda,
            const double *b, const int *ldb, const double *beta, double *c,
            const int *ldc, size_t la, size_t lb);
#endif
