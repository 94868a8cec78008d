/* test_young.c: unequal solid tensions (gamma_SV - gamma_SL = gamma
 * cos(theta_Y)), A > 0, against the limits of doc/model.md (Beyond the paper):
 *  - theta_Y -> 90 joins the symmetric solution continuously;
 *  - S/A -> 0: Young's law, cos(theta) = cos(theta_Y);
 *  - S -> infinity: the floating-lens Neumann triangle of the linear model,
 *    theta_SV -> 0, tan(theta_SL) = sin(theta)/G_SL, cos(theta) = G_SV - G_SL cos(theta_SL);
 *  - S << 1 << S/A: the vertical Neumann balance G_SL tan(theta_SL) +
 *    G_SV tan(theta_SV) = sin(theta), and the mirror symmetry of the local
 *    problem: theta_Y -> 180 - theta_Y inverts theta_SL / theta_SV.
 * The axisymmetric drop is held to Young's law and the lens as well; and
 * the Dirac line (A = 0) between unequal tensions, whose log coefficient is
 * solved for, to the symmetric limit and the rigid limit.
 * Limat's macroscopic theory gives theta_SL / theta_SV = gamma_SV / gamma_SL for
 * that regime; this model gives about the square root of it instead (see
 * doc/model.md, Unequal solid tensions), so that is not asserted here. */
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define DEG (180.0 / M_PI)

static sd_result solve(double S, double c, double A, double young, double tol, int *st)
{
  sd_scene sc = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  sc.young_deg = young;
  sd_result r;
  *st = sd_solve_scene(&sc, &r);
  return r;
}

int main(void)
{
  int st;
  /* continuity at 90 degrees */
  sd_result a = solve(1e-2, 0.1, 1e-3, 90.0, 1e-10, &st);
  sd_result b = solve(1e-2, 0.1, 1e-3, 90.0 + 1e-9, 1e-10, &st);
  check_true(st == SD_SUCCESS, "theta_Y = 90 + 1e-9: status %d, estimate %.2e, N %zu", st, b.error_estimate, b.unknowns);
  check_close(b.theta, a.theta, 0, 1e-10, "theta_Y -> 90: theta joins the symmetric one");
  check_close(b.h1, a.h1, 1e-9, 0, "theta_Y -> 90: h(1) joins the symmetric one");
  /* Young's law for S/A -> 0 */
  double ys[] = {60.0, 120.0};
  for (int i = 0; i < 2; i++) {
    sd_result r = solve(1e-9, 0.1, 1e-3, ys[i], 1e-8, &st);
    check_true(st == SD_SUCCESS, "S/A = 1e-6, theta_Y = %g: status %d, estimate %.2e", ys[i], st, r.error_estimate);
    check_close(r.theta * DEG, ys[i], 0, 1e-5, "S/A = 1e-6: Young's law, theta = theta_Y = %g", ys[i]);
  }
  /* the floating lens, S -> infinity (c = 0.3, theta_Y = 70) */
  {
    double c = 0.3, y = 70.0, G = 1.0 / c, cy = cos(y / DEG);
    double Gw = G - 0.5 * cy, Gd = G + 0.5 * cy, lo = 1e-6, hi = M_PI - 1e-6;
    for (int it = 0; it < 200; it++) {
      double t = 0.5 * (lo + hi), sl = atan(sin(t) / Gw);
      if (cos(t) - (Gd - Gw * cos(sl)) > 0) lo = t; else hi = t;
    }
    double lens = 0.5 * (lo + hi), dev[2];
    double Ss[2] = {1e3, 1e6};
    for (int j = 0; j < 2; j++) {
      sd_result r = solve(Ss[j], c, 1e-7, y, 1e-8, &st); /* A small: the force zone shifts the extremum by O(A) */
      dev[j] = fmax(fabs(r.theta - lens), fabs(r.theta_sv));
      check_true(st == SD_SUCCESS || st == SD_ETOL, "lens S=%g: status %d", Ss[j], st);
      check_close(r.theta * DEG, lens * DEG, 0, j ? 1e-4 : 0.05, "S=%g: the lens triangle, theta", Ss[j]);
    }
    check_true(dev[1] < dev[0] / 100, "lens: deviation %.2e at S=1e3, %.2e at S=1e6", dev[0], dev[1]);
    /* the axisymmetric drop reaches the same (local) triangle */
    sd_scene sa = test_scene(SD_GEOMETRY_AXI, 1e6, c, 1e-7, 1e-8);
    sa.young_deg = y;
    sd_result ra;
    st = sd_solve_scene(&sa, &ra);
    check_true(st == SD_SUCCESS || st == SD_ETOL, "axi lens S=1e6: status %d", st);
    check_close(ra.theta * DEG, lens * DEG, 0, 1e-4, "axi S=1e6: the lens triangle, theta");
  }
  /* axisymmetric Young's law for S/A -> 0 */
  {
    sd_scene sa = test_scene(SD_GEOMETRY_AXI, 1e-9, 0.1, 1e-3, 1e-8);
    sa.young_deg = 60.0;
    sd_result ra;
    st = sd_solve_scene(&sa, &ra);
    check_true(st == SD_SUCCESS, "axi S/A = 1e-6, theta_Y = 60: status %d, estimate %.2e", st, ra.error_estimate);
    check_close(ra.theta * DEG, 60.0, 0, 1e-5, "axi S/A = 1e-6: Young's law, theta = theta_Y = 60");
  }
  /* S << 1 << S/A: vertical balance and mirror symmetry */
  {
    double c = 1.0, r[2];
    double yy[2] = {30.0, 150.0};
    for (int j = 0; j < 2; j++) {
      sd_result q = solve(1e-6, c, 1e-12, yy[j], 1e-8, &st);
      double cy = cos(yy[j] / DEG), Gw = 1.0 / c - 0.5 * cy, Gd = 1.0 / c + 0.5 * cy;
      check_true(st == SD_SUCCESS || st == SD_ETOL, "S = 1e-6, A = 1e-12, theta_Y = %g: status %d", yy[j], st);
      check_close(Gw * tan(q.theta_sl) + Gd * tan(q.theta_sv), sin(q.theta), 1e-4, 0,
                  "theta_Y = %g: G_SL tan SL + G_SV tan SV = sin theta", yy[j]);
      r[j] = q.theta_sl / q.theta_sv;
    }
    check_close(r[0] * r[1], 1.0, 1e-3, 0, "theta_Y 30 <-> 150 inverts theta_SL/theta_SV (%.5f, %.5f)", r[0], r[1]);
  }
  /* A Dirac contact line between unequal tensions (A = 0): the log
   * coefficient alpha of the traction is solved for (bordered system) */
  {
    sd_scene s0 = test_scene(SD_GEOMETRY_2D, 1e-2, 0.1, 0.0, 1e-10), s1 = s0;
    s1.young_deg = 90.0 + 1e-9;
    sd_result r0, r1;
    sd_solution *sol;
    sd_mesh *m;
    int st0 = sd_solve_scene(&s0, &r0), st1 = sd_solve_scene_keep(&s1, &r1, &sol, &m);
    check_true(st0 == SD_SUCCESS && st1 == SD_SUCCESS, "A = 0, theta_Y = 90 and 90 + 1e-9: status %d, %d", st0, st1);
    check_close(r1.theta, r0.theta, 0, 1e-10, "A = 0, theta_Y -> 90: the bordered solve joins the closed-alpha one (theta)");
    check_close(r1.h1, r0.h1, 1e-9, 0, "A = 0, theta_Y -> 90: h(1) too");
    double k = 1.5 * 1e-2 / 0.1;
    /* alpha is not a reported number: the smooth part takes up what the
     * continuity row leaves (measured 3e-4 off on the deeper mesh, 3.2e-3
     * at the reported order of tol 1e-10) */
    check_close(sol ? sol->sing.alpha : NAN, -1.0 / (M_PI * k), 1e-2, 0,
                "A = 0, theta_Y -> 90: the solved alpha near -1/(pi k)");
    sd_solution_free(sol);
    sd_mesh_free(m);
    /* the rigid limit S -> 0: the cusp stays, theta approaches Young's angle;
     * the exact horizontal balance at theta = theta_Y forces
     * G_SV (1 - cos SV) = G_SL (1 - cos SL), i.e. theta_SL / theta_SV ->
     * sqrt(G_SV / G_SL), and with it theta - theta_Y falls faster than c */
    double cc[2] = {0.2, 0.1}, dev[2];
    for (int j = 0; j < 2; j++) {
      sd_scene sy = test_scene(SD_GEOMETRY_2D, 1e-8, cc[j], 0.0, 1e-8);
      sy.young_deg = 60.0;
      sd_result ry;
      int sty = sd_solve_scene(&sy, &ry);
      check_true(sty == SD_SUCCESS || sty == SD_ETOL, "A = 0, S = 1e-8, c = %g, theta_Y = 60: status %d, estimate %.2e",
                 cc[j], sty, ry.error_estimate);
      dev[j] = fabs(ry.theta * DEG - 60.0);
      double Gw, Gd;
      sd_scene_tensions(&sy, &Gw, &Gd);
      /* the horizontal condition rearranged: with theta near theta_Y it is
       * what the deviation checked below says */
      check_sanity(fabs(Gd * (1.0 - cos(ry.theta_sv)) - Gw * (1.0 - cos(ry.theta_sl))) <=
                       1e-3 * Gw * (1.0 - cos(ry.theta_sl)),
                   "A = 0, c = %g: G_SV (1 - cos SV) = G_SL (1 - cos SL) near Young's angle", cc[j]);
    }
    check_true(dev[0] < 1e-3 && dev[1] < dev[0] / 4.0,
               "A = 0: |theta - theta_Y| = %.2e, %.2e deg at c = 0.2, 0.1 (at least second order in c)", dev[0], dev[1]);
    /* the axisymmetric drop with a Dirac line between unequal tensions */
    sd_scene sa = test_scene(SD_GEOMETRY_AXI, 1e-8, 0.1, 0.0, 1e-8);
    sa.young_deg = 60.0;
    sd_result ra;
    int sta = sd_solve_scene(&sa, &ra);
    check_true(sta == SD_SUCCESS || sta == SD_ETOL, "axi A = 0, theta_Y = 60: status %d", sta);
    check_close(ra.theta * DEG, 60.0, 0, 1e-3, "axi A = 0, S = 1e-8: theta near Young's angle");
    /* a soft axisymmetric scene (its deep grading once broke the split-off
     * quadrature): the answer at tol 1e-6 is within 1e-6 of the one at 1e-8 */
    sd_scene sb = test_scene(SD_GEOMETRY_AXI, 1.0, 0.1, 0.0, 1e-6), sf = sb;
    sb.young_deg = sf.young_deg = 45.0;
    sf.tol = 1e-8;
    sd_result rb, rf;
    int stb = sd_solve_scene(&sb, &rb), stf = sd_solve_scene(&sf, &rf);
    check_true(stb == SD_SUCCESS && (stf == SD_SUCCESS || stf == SD_ETOL),
               "axi A = 0, S = 1, theta_Y = 45: status %d, %d, estimates %.2e, %.2e", stb, stf,
               rb.error_estimate, rf.error_estimate);
    check_close(sd_result_distance(&rb, &rf, INFINITY), 0.0, 0.0, 1e-6,
                "axi A = 0, theta_Y = 45: the tol 1e-6 answer within 1e-6 of the tol 1e-8 one");
  }
  /* A soft solid between unequal tensions with A > 0 (k_wet >= 1: the log
   * of the k jump at the contact line is solved for, assemble.c): --tol
   * 1e-10 is reached, and the line forces of width A join the Dirac line
   * (A = 0, its own closed-form singular route) linearly in A: h(1) at
   * A = 1e-12 and 1e-11 extrapolated to A = 0 against the A = 0 solve.
   * (Graded only, the estimate was 1e-8 .. 5e-7 here, and h(1) moved by
   * 4e-8 relative between the gradings.) */
  {
    double Ss[2] = {1e2, 1e4}, cs[2] = {0.1, 0.5};
    for (int i = 0; i < 2; i++) {
      int s0, s1, s2;
      sd_result r0 = solve(Ss[i], cs[i], 0.0, 60.0, 1e-10, &s0);
      sd_result r1 = solve(Ss[i], cs[i], 1e-12, 60.0, 1e-10, &s1);
      sd_result r2 = solve(Ss[i], cs[i], 1e-11, 60.0, 1e-10, &s2);
      check_true(s0 == SD_SUCCESS && s1 == SD_SUCCESS && s2 == SD_SUCCESS,
                 "S=%g c=%g theta_Y=60, A = 0, 1e-12, 1e-11 at tol 1e-10: status %d %d %d (estimates %.1e %.1e %.1e)",
                 Ss[i], cs[i], s0, s1, s2, r0.error_estimate, r1.error_estimate, r2.error_estimate);
      double h1 = r1.h1 - (r2.h1 - r1.h1) / 9.0, h0 = r1.h0 - (r2.h0 - r1.h0) / 9.0;
      double th = r1.theta - (r2.theta - r1.theta) / 9.0;
      check_close(h1, r0.h1, 2e-10, 0, "S=%g c=%g theta_Y=60: h(1) of A -> 0 (linear extrapolation) against A = 0", Ss[i], cs[i]);
      check_close(h0, r0.h0, 2e-10, 0, "S=%g c=%g theta_Y=60: h(0) of A -> 0 against A = 0", Ss[i], cs[i]);
      check_close(th, r0.theta, 0, 2e-10, "S=%g c=%g theta_Y=60: theta of A -> 0 against A = 0", Ss[i], cs[i]);
    }
  }
  return check_summary();
}
