/* layer_real.c: accuracy and cost of the finite layer by the real-space
 * method (README, Finite layer on a rigid base).  For c = 0.1, A = 1e-3,
 * S = 1e-2 and 1, T = 1e-4 .. 1e3 at --tol 1e-8 and 1e-10 it solves the
 * scene as `softdrop solve --thickness T` does and prints the unknowns
 * (against the half-space's at the same S, A, tol: its compressed system's
 * and its mesh's nodes), the seconds (in process, median of 3), the error
 * estimate and the true error of the heights against the QAWF point values
 * of the layer's transform (h(0) relative to the larger height, as the
 * estimate counts it), and the status; then the axisymmetric drop, T = 1e-3
 * .. 100, its heights against the Hankel quadrature with the layer.
 * Output: one tab-separated line per scene. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(void)
{
  const double Ts[8] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e2, 1e3}, tols[2] = {1e-8, 1e-10};
  const double Ss[2] = {1e-2, 1.0};
  printf("S\tT\ttol\tunknowns\thalf_unknowns\thalf_nodes\tseconds\testimate\terr_h_qawf\tstatus\n");
  for (int is = 0; is < 2; is++)
    for (int it = 0; it < 2; it++) {
      sd_scene h;
      sd_scene_set_default(&h);
      h.softness = Ss[is];
      h.gamma_ratio = 0.1;
      h.width = 1e-3;
      h.tol = tols[it];
      sd_result rh;
      sd_solve_scene(&h, &rh);
      for (int i = 0; i < 8; i++) {
        sd_scene s = h;
        s.thickness = Ts[i];
        sd_result r;
        double t[3];
        int st = SD_SUCCESS;
        for (int k = 0; k < 3; k++) {
          double t0 = sd_clock();
          st = sd_solve_scene(&s, &r);
          t[k] = sd_clock() - t0;
        }
        qsort(t, 3, sizeof t[0], cmp);
        double q0, q1, qw, qd, e = NAN;
        if (sd_fourier_point_values(&s, &q0, &q1, &qw, &qd) == SD_SUCCESS) {
          double sn = sin(r.theta), hm = fmax(fabs(q0), fabs(q1));
          e = fmax(fabs(r.h0 / sn - q0) / hm, fabs(r.h1 / sn - q1) / fabs(q1));
        }
        printf("%g\t%g\t%g\t%zu\t%zu\t%zu\t%.3f\t%.2g\t%.2g\t%s\n", Ss[is], Ts[i], tols[it], r.unknowns,
               rh.unknowns, rh.nodes, t[1], r.error_estimate, e,
               st == SD_SUCCESS ? "ok" : (st == SD_ETOL ? "tol" : sd_strerror(st)));
        fflush(stdout);
      }
    }
  /* the axisymmetric drop: heights against the Hankel quadrature with the
   * layer; one solve each (0.3 to 3 s) */
  printf("\naxisymmetric\nS\tT\ttol\tunknowns\thalf_unknowns\tseconds\testimate\terr_h_hankel\tstatus\n");
  for (int is = 0; is < 2; is++)
    for (int it = 0; it < 2; it++) {
      sd_scene h;
      sd_scene_set_default(&h);
      h.geometry = SD_GEOMETRY_AXI;
      h.softness = Ss[is];
      h.gamma_ratio = 0.1;
      h.width = 1e-3;
      h.tol = tols[it];
      sd_result rh;
      sd_solve_scene(&h, &rh);
      for (int i = 1; i < 7; i++) {
        sd_scene s = h;
        s.thickness = Ts[i];
        sd_result r;
        double t0 = sd_clock();
        int st = sd_solve_scene(&s, &r);
        double sec = sd_clock() - t0;
        double q0, q1, qw, qd, e = NAN;
        if (sd_hankel_point_values(&s, &q0, &q1, &qw, &qd) == SD_SUCCESS) {
          double sn = sin(r.theta), hm = fmax(fabs(q0), fabs(q1));
          e = fmax(fabs(r.h0 / sn - q0) / hm, fabs(r.h1 / sn - q1) / fabs(q1));
        }
        printf("%g\t%g\t%g\t%zu\t%zu\t%.2f\t%.2g\t%.2g\t%s\n", Ss[is], Ts[i], tols[it], r.unknowns,
               rh.unknowns, sec, r.error_estimate, e,
               st == SD_SUCCESS ? "ok" : (st == SD_ETOL ? "tol" : sd_strerror(st)));
        fflush(stdout);
      }
    }
  return 0;
}
