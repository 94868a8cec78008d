/* test_sparse.c: --assembly sparse against the dense path.  The sparse
 * path drops entries of the equilibrated matrix below sqrt(tol)/100 and
 * refines against the full matrix; its answers must agree with the dense
 * ones within --tol (sd_result_distance, the measure of error_estimate) on
 * every kind of scene the other suites use, and it must really drop
 * entries (nonzeros below N^2) while the dense path reports N^2. */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

/* The rounding estimate (ferr): two direct solvers that share nothing but
 * the matrix (LAPACK's dense LU, UMFPACK's sparse one with its own
 * pivoting, both refined) must agree on one mesh within what each says its
 * rounding costs.  The hardest-conditioned scenes of the suites. */
static void rounding_agrees(double S, double c, double A, double young, double tol)
{
  sd_scene s = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  s.young_deg = young;
  sd_mesh_params par;
  sd_mesh_params_for_tol(tol, &par);
  sd_mesh *m = sd_mesh_alloc(&s, &par);
  s.compression = SD_COMPRESSION_OFF; /* the two factorizations of one fine system */
  sd_result d, p;
  sd_solution *sol;
  s.assembly = SD_ASSEMBLY_DENSE;
  int sd = sd_solve_on_mesh(&s, m, &d, &sol, NULL);
  if (!sd) {
    d.ferr = sd_rounding_error(&s, sol, &d);
    sd_solution_free(sol);
  }
  s.assembly = SD_ASSEMBLY_SPARSE;
  int sp = sd_solve_on_mesh(&s, m, &p, &sol, NULL);
  if (!sp) {
    p.ferr = sd_rounding_error(&s, sol, &p);
    sd_solution_free(sol);
  }
  double dist = sd_result_distance(&d, &p, INFINITY), bound = 10.0 * (d.ferr + p.ferr) + 4e-16;
  check_true(sd == SD_SUCCESS && sp == SD_SUCCESS && dist <= bound && d.ferr <= tol && p.ferr <= tol,
             "S = %g c = %g A = %g Y = %g, one mesh of %zu (rcond %.1e): dense and sparse differ "
             "by %.2e, within 10 (ferr %.1e + %.1e)", S, c, A, young, m->n, d.rcond, dist, d.ferr, p.ferr);
  sd_mesh_free(m);
}

/* sd_dense_solve on a Hilbert matrix: n = 6 (condition 3e7 in the max
 * norm) refines until the corrections reach the floor of its long double
 * residual, n cond 2^-64 = 1e-11 (one LU alone leaves 1e-10); n = 14
 * (condition above 1/eps) cannot converge, and the last correction says so
 * (it is the estimate the driver compares with --tol) */
static void hilbert(int n, int expect_bad)
{
  sd_system_workspace *w = sd_system_workspace_alloc((size_t)n);
  double *A = malloc((size_t)n * n * sizeof(double)), *b = malloc(n * sizeof(double));
  double *corr = malloc(n * sizeof(double)), rcond;
  for (int i = 0; i < n; i++) {
    b[i] = 0.0;
    for (int j = 0; j < n; j++) {
      A[n * i + j] = 1.0 / (i + j + 1.0);
      b[i] += A[n * i + j];
    }
  }
  int st = sd_dense_solve(A, b, n, w, &rcond, corr);
  double xn = 0.0, cn = 0.0;
  for (int i = 0; i < n; i++) {
    xn = fmax(xn, fabs(b[i]));
    cn = fmax(cn, fabs(corr[i]));
  }
  double rel = cn / xn;
  check_true(st == SD_SUCCESS && (expect_bad ? rel > 1e-8 : rel < 1e-11),
             "Hilbert n = %d (rcond %.1e): last refinement correction %.1e relative", n, rcond, rel);
  free(A); free(b); free(corr);
  sd_system_workspace_free(w);
}

int main(void)
{
  hilbert(6, 0);
  hilbert(14, 1);
  rounding_agrees(100.0, 0.01, 1e-5, 90.0, 1e-12); /* tiny h(1), rcond 1e-8 */
  rounding_agrees(1.0, 0.1, 1e-12, 90.0, 1e-10);
  rounding_agrees(1e-2, 0.5, 1e-3, 60.0, 1e-8);    /* rcond 1e-16 */
  struct { sd_geometry geometry; double S, c, A, young; } sc[] = {
    {SD_GEOMETRY_2D, 1e-2, 0.1, 0.0, 90.0},  {SD_GEOMETRY_2D, 1.0, 0.1, 1e-5, 90.0},
    {SD_GEOMETRY_2D, 1e-2, 0.1, 1e-9, 90.0}, {SD_GEOMETRY_2D, 1e2, 1.0, 1e-3, 90.0},
    {SD_GEOMETRY_2D, 1e-2, 0.5, 1e-3, 60.0}, {SD_GEOMETRY_AXI, 1.0, 0.3, 1e-3, 90.0},
    {SD_GEOMETRY_AXI, 1e-2, 0.1, 0.0, 90.0},
  };
  const double tols[2] = {1e-6, 1e-10};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++)
    for (int t = 0; t < 2; t++) {
      if (t == 1 && sc[i].young != 90.0)
        continue; /* the --young scenes are slow at 1e-10 (a third solve) */
      sd_scene s = test_scene(sc[i].geometry, sc[i].S, sc[i].c, sc[i].A, tols[t]);
      s.young_deg = sc[i].young;
      s.assembly = SD_ASSEMBLY_DENSE;
      sd_result d, p;
      int sd = sd_solve_scene(&s, &d);
      s.assembly = SD_ASSEMBLY_SPARSE;
      int sp = sd_solve_scene(&s, &p);
      const char *g = s.geometry ? "axi" : "2D";
      /* SD_ETOL is a valid answer too (the estimate may straddle tol) */
      int ok = (sd == SD_SUCCESS || sd == SD_ETOL) && (sp == SD_SUCCESS || sp == SD_ETOL);
      check_true(ok, "%s S = %g c = %g A = %g Y = %g tol %g: solved, dense %d sparse %d",
                 g, s.softness, s.gamma_ratio, s.width, s.young_deg, s.tol, sd, sp);
      if (!ok)
        continue;
      check_close(sd_result_distance(&p, &d, INFINITY), 0.0, 0.0, s.tol,
                  "%s S = %g A = %g tol %g: sparse within tol of dense (%.0f%% of %zu^2 entries kept)",
                  g, s.softness, s.width, s.tol, 100.0 * p.nonzeros / ((double)p.unknowns * p.unknowns), p.unknowns);
      check_true(p.nonzeros < p.unknowns * p.unknowns, "nonzeros: sparse %zu < N^2", p.nonzeros);
      check_sanity(d.nonzeros == d.unknowns * d.unknowns, "nonzeros: dense %zu = N^2", d.nonzeros);
    }
  return check_summary();
}
