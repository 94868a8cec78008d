/* test_sparse.c: --assembly sparse against the dense path.  The sparse
 * path drops entries of the equilibrated matrix below sqrt(tol)/100 and
 * refines against the full matrix; its answers must agree with the dense
 * ones within --tol (sd_result_distance, the measure of error_estimate) on
 * every kind of scene the other suites use, and it must really drop
 * entries (nonzeros below N^2) while the dense path reports N^2. */
#include <stdlib.h>
#include "softdrop.h"
#include "check.h"

int main(void)
{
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
      check_close(sd_result_distance(&p, &d), 0.0, 0.0, s.tol,
                  "%s S = %g A = %g tol %g: sparse within tol of dense (%.0f%% of %zu^2 entries kept)",
                  g, s.softness, s.width, s.tol, 100.0 * p.nonzeros / ((double)p.unknowns * p.unknowns), p.unknowns);
      check_true(p.nonzeros < p.unknowns * p.unknowns && d.nonzeros == d.unknowns * d.unknowns,
                 "nonzeros: sparse %zu < N^2, dense %zu = N^2", p.nonzeros, d.nonzeros);
    }
  return check_summary();
}
