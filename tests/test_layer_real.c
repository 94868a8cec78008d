/* test_layer_real: the real-space solve on a finite layer against
 * independent sources:
 * 1. h1(0) and h1(1) (per unit sin theta, which the linear model makes
 *    independent of theta) against the oscillatory quadrature of the
 *    inverse Fourier transform with the layer's symbol
 *    (sd_fourier_point_values, QAWF), at --tol 1e-10, over thin and thick
 *    layers, stiff and soft solids; the estimate must cover the
 *    difference, and the scenes the solve calls converged must be within
 *    their tolerance; with A = 0 (the split-off log) the one-sided slopes
 *    too, hence theta_SL and theta_SV;
 * 2. the angles against the Fourier method (FFT grid, its own estimate)
 *    where it reaches 1e-10 in a second or two, and on thin films under
 *    soft solids, which must converge and be within tol of it;
 * 3. the thick-layer limit: at T = 1e3 the angles are the half-space's and
 *    the heights shift by (3 S (A^2 + 2/3) / (2 pi T^2)) Int_0^inf u (1 -
 *    R(u)) du (doc/model.md), from the real-space half-space solve;
 * 4. the thin film: h(0) -> 0 (it does not answer a uniform pressure);
 * 5. the truncation: the same scene on the line cut twice as far gives
 *    the same numbers to 1e-12;
 * 6. the axisymmetric drop: heights against the Hankel quadrature with the
 *    layer, and the thick layer's shift (its T^-3 law).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"
#include "layer_check.h"

static sd_scene scene(double S, double c, double A, double T, double tol)
{
  sd_scene s = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  s.thickness = T;
  return s;
}


/* 1. heights against QAWF */
static void heights_against_quadrature(void)
{
  struct { double S, c, A, T; } sc[] = {
    {1e-4, 0.1, 1e-3, 1e-3}, {1e-4, 0.1, 1e-3, 0.1}, {1e-4, 0.1, 1e-3, 10.0},
    {1e-2, 0.1, 1e-2, 1e-4}, {1e-2, 0.1, 1e-2, 1e-2}, {1e-2, 0.5, 1e-4, 0.3},
    {1.0, 0.1, 1e-3, 0.1}, {1.0, 0.1, 1e-3, 10.0}, {1.0, 0.1, 1e-3, 1e-3},
    {100.0, 0.1, 1e-3, 0.1}, {100.0, 0.1, 1e-3, 1e-3}, {1e-3, 0.1, 1e-2, 1e3}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = scene(sc[i].S, sc[i].c, sc[i].A, sc[i].T, 1e-10);
    double h0, h1, mw, md;
    sd_scene q = s;
    q.method = SD_METHOD_FFT;
    int ps = sd_fourier_point_values(&q, &h0, &h1, &mw, &md);
    sd_result r;
    int st = sd_solve_scene(&s, &r);
    double d0, d1;
    layer_height_errors(&r, h0, h1, &d0, &d1);
    check_true(ps == SD_SUCCESS && (st == SD_SUCCESS || st == SD_ETOL),
               "S %g, c %g, A %g, T %g: quadrature status %d, real-space status %d (%s)",
               sc[i].S, sc[i].c, sc[i].A, sc[i].T, ps, st, r.message);
    /* (the quadrature's own error: about 1e-13 .. 1e-12 relative, the
     * Gaussian's cut-off of the transform, measured against the FFT at
     * its finest grids in test_layer) */
    check_true(fmax(d0, d1) <= r.error_estimate + 1e-12,
               "S %g, T %g: the estimate %.2e (+ the quadrature's 1e-12) covers the heights' difference from the quadrature "
               "(h(0) %.2e of max |h|, h(1) %.2e)", sc[i].S, sc[i].T, r.error_estimate, d0, d1);
    if (st == SD_SUCCESS)
      check_true(fmax(d0, d1) <= 1e-10, "S %g, T %g: converged, so within --tol 1e-10 of the quadrature "
                 "(%.2e, %.2e; %zu unknowns, %.3f s)", sc[i].S, sc[i].T, d0, d1, r.unknowns, r.seconds);
  }
}

/* 1b. Dirac line forces (A = 0) on a layer: the split-off log's layer
 * transforms; the quadrature gives the one-sided slopes at x = 1 too, so
 * the angles are checked against it as well */
static void dirac_against_quadrature(void)
{
  struct { double S, c, T; } sc[] = {{1e-2, 0.1, 0.1}, {1.0, 0.1, 1e-2}, {1e-2, 0.1, 1e-4}, {100.0, 0.1, 10.0}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = scene(sc[i].S, sc[i].c, 0.0, sc[i].T, 1e-10);
    double h0, h1, mw, md;
    int ps = sd_fourier_point_values(&s, &h0, &h1, &mw, &md);
    sd_result r;
    int st = sd_solve_scene(&s, &r);
    double sn = sin(r.theta), d0, d1;
    layer_height_errors(&r, h0, h1, &d0, &d1);
    double dsl = fabs(r.theta_sl - atan(sn * mw)), dsv = fabs(r.theta_sv + atan(sn * md));
    check_true(ps == SD_SUCCESS && st == SD_SUCCESS, "A = 0, S %g, T %g: quadrature %d, real space %d (%s)",
               sc[i].S, sc[i].T, ps, st, r.message);
    check_true(fmax(fmax(d0, d1), fmax(dsl, dsv)) <= 1e-10,
               "A = 0, S %g, T %g: h(0), h(1), theta_SL, theta_SV within --tol 1e-10 of the quadrature "
               "(%.2e, %.2e, %.2e, %.2e rad; estimate %.2e)", sc[i].S, sc[i].T, d0, d1, dsl, dsv,
               r.error_estimate);
  }
}

/* 2. the angles against the Fourier method */
static void angles_against_fft(void)
{
  struct { double S, c, A, T; } sc[] = {
    {1e-2, 0.1, 1e-2, 0.1}, {1.0, 0.1, 1e-2, 1e-2}, {1e-4, 0.1, 1e-2, 1.0}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = scene(sc[i].S, sc[i].c, sc[i].A, sc[i].T, 1e-10), f = s;
    f.method = SD_METHOD_FFT;
    sd_result r, q;
    int st = sd_solve_scene(&s, &r), sf = sd_solve_scene(&f, &q);
    check_true(st == SD_SUCCESS && sf == SD_SUCCESS, "S %g, T %g: real space %d, Fourier %d",
               sc[i].S, sc[i].T, st, sf);
    double allowed = r.error_estimate + q.error_estimate;
    double dsl = fabs(r.theta_sl - q.theta_sl);
    double dsv = fabs(r.theta_sv - q.theta_sv);
    double dt = fabs(r.theta - q.theta);
    check_true(fmax(dsl, fmax(dsv, dt)) <= allowed && allowed <= 2e-10,
               "S %g, T %g: theta, theta_SL, theta_SV within the two estimates (%.2e, %.2e, %.2e rad; "
               "allowed %.2e)", sc[i].S, sc[i].T, dt, dsl, dsv, allowed);
  }
}

/* 2b. thin films under soft solids (l_T = (S G T^3)^(1/4) >> T), whose
 * panels many T long had left the fine system a near-null mode and the
 * angles 1.6e-10 off at --tol 1e-10 (exit 1; doc/model.md): cut to the
 * layer's scale where the ridge lives, they reach --tol (S = 1, T =
 * 1e-3 at 1e-10; S = 100, T = 1e-4, which had stopped at 1e-5, at 1e-8)
 * with the Fourier method's angles within tol and within the two
 * estimates */
static void thin_film_soft(void)
{
  struct { double S, T, tol; } sc[] = {{1.0, 1e-3, 1e-10}, {100.0, 1e-4, 1e-8}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = scene(sc[i].S, 0.1, 1e-3, sc[i].T, sc[i].tol), f = s;
    f.method = SD_METHOD_FFT;
    sd_result r, q;
    int st = sd_solve_scene(&s, &r), sf = sd_solve_scene(&f, &q);
    check_true(sf == SD_SUCCESS && q.error_estimate <= 0.5 * sc[i].tol,
               "S %g, T %g: Fourier reference %d, estimate %.2e", sc[i].S, sc[i].T, sf,
               q.error_estimate);
    double d = fmax(fabs(r.theta - q.theta),
                    fmax(fabs(r.theta_sl - q.theta_sl), fabs(r.theta_sv - q.theta_sv)));
    check_true(st == SD_SUCCESS && r.error_estimate <= sc[i].tol,
               "S %g, T %g, tol %g: converged (status %d, estimate %.2e)", sc[i].S, sc[i].T,
               sc[i].tol, st, r.error_estimate);
    check_true(d <= sc[i].tol && d <= r.error_estimate + q.error_estimate,
               "S %g, T %g: angles within tol of the Fourier method's (%.2e rad; estimates "
               "%.2e + %.2e)", sc[i].S, sc[i].T, d, r.error_estimate, q.error_estimate);
  }
}

/* 3. the thick layer against the half-space */
static void thick_limit(void)
{
  const double S = 1e-3, c = 0.1, A = 1e-2, T = 1e3;
  sd_scene s = scene(S, c, A, T, 1e-10), h = scene(S, c, A, INFINITY, 1e-10);
  sd_result r, rh;
  int st = sd_solve_scene(&s, &r), sh = sd_solve_scene(&h, &rh);
  check_true(st == SD_SUCCESS && sh == SD_SUCCESS, "T = 1e3 and the half-space: status %d, %d", st, sh);
  /* the shift per unit sin theta (units of h1: S (3/2pi) ...), doc/model.md */
  double D = 3.0 * S * (A * A + 2.0 / 3.0) / (2.0 * M_PI * T * T) * 2.0472;
  double sn = sin(r.theta), snh = sin(rh.theta);
  check_close(r.h1 / sn - rh.h1 / snh, D, 0.01, 1e-14, "T = 1e3: h(1) less the half-space's is the uniform shift");
  check_close(r.h0 / sn - rh.h0 / snh, D, 0.01, 1e-14, "T = 1e3: h(0) less the half-space's is the uniform shift");
  check_close(r.theta_sl, rh.theta_sl, 0.0, 1e-8, "T = 1e3: theta_SL the half-space's");
  check_close(r.theta, rh.theta, 0.0, 1e-8, "T = 1e3: theta the half-space's");
}

/* 4. the thin film does not answer a uniform pressure: h(0) -> 0
 * (exponentially in 1/l_T, l_T = (S G T^3)^(1/4) = 3e-3 here, so 0 to
 * the solve's tolerance relative to h(1)) */
static void thin_limit(void)
{
  const double S = 1e-2, c = 0.1, A = 0.05;
  double Ts[3] = {4e-3, 2e-3, 1e-3};
  for (int i = 0; i < 3; i++) {
    sd_scene s = scene(S, c, A, Ts[i], 1e-10);
    sd_result r;
    int st = sd_solve_scene(&s, &r);
    check_true(st == SD_SUCCESS && fabs(r.h0 / r.h1) <= 1e-10,
               "thin film T = %g: status %d, h(0)/h(1) = %.2e vanishes to --tol", Ts[i], st,
               r.h0 / r.h1);
  }
}

/* 5. the truncation of the line */
static void truncation(void)
{
  sd_scene s = scene(1e-2, 0.1, 1e-3, 0.05, 1e-10);
  sd_mesh_params p;
  sd_mesh_params_for_tol(s.tol, &p);
  sd_result r[2];
  for (int i = 0; i < 2; i++) {
    sd_mesh_params pi = p;
    pi.layer_decays *= 1.0 + i;
    sd_mesh *m = sd_mesh_alloc(&s, &pi);
    int st = m ? sd_solve_on_mesh(&s, m, &r[i], NULL, NULL) : SD_ENOMEM;
    check_true(st == SD_SUCCESS, "truncation %d: status %d", i, st);
    sd_mesh_free(m);
  }
  check_true(sd_result_distance(&r[0], &r[1], s.thickness) <= 1e-12,
             "the line cut twice as far: the same numbers (distance %.2e)",
             sd_result_distance(&r[0], &r[1], s.thickness));
}

/* 6. the axisymmetric drop on a layer: heights against the Hankel
 * transform's quadrature with the layer's symbol (hankel.c), and the thick
 * layer against the half-space's real-space solve shifted by (3 S / 2)
 * (1/8 + A^2/2) T^-3 Int_0^inf u^2 (1 - R(u)) du (doc/model.md; the
 * integral 3.8311) */
static void axisymmetric(void)
{
  struct { double S, c, A, T; } sc[] = {
    {1e-2, 0.1, 1e-2, 0.1}, {1e-2, 0.1, 1e-2, 10.0}, {1.0, 0.1, 1e-2, 0.03}, {1e-3, 0.5, 1e-3, 1.0}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = scene(sc[i].S, sc[i].c, sc[i].A, sc[i].T, 1e-8);
    s.geometry = SD_GEOMETRY_AXI;
    double h0, h1, mw, md;
    int ps = sd_hankel_point_values(&s, &h0, &h1, &mw, &md);
    sd_result r;
    int st = sd_solve_scene(&s, &r);
    double d0, d1;
    layer_height_errors(&r, h0, h1, &d0, &d1);
    check_true(ps == SD_SUCCESS && st == SD_SUCCESS, "axi S %g, T %g: Hankel status %d, real-space status %d (%s)",
               sc[i].S, sc[i].T, ps, st, r.message);
    check_true(fmax(d0, d1) <= 1e-8 && fmax(d0, d1) <= r.error_estimate + 1e-12,
               "axi S %g, c %g, A %g, T %g: heights within --tol 1e-8 and the estimate %.2e of the Hankel quadrature "
               "(h(0) %.2e of max |h|, h(1) %.2e; %zu unknowns, %.2f s)", sc[i].S, sc[i].c, sc[i].A, sc[i].T,
               r.error_estimate, d0, d1, r.unknowns, r.seconds);
  }
  const double S = 1e-2, c = 0.1, A = 1e-2, T = 100.0;
  sd_scene s = scene(S, c, A, T, 1e-10), h = scene(S, c, A, INFINITY, 1e-10);
  s.geometry = h.geometry = SD_GEOMETRY_AXI;
  sd_result r, rh;
  int st = sd_solve_scene(&s, &r), sh = sd_solve_scene(&h, &rh);
  check_true(st == SD_SUCCESS && sh == SD_SUCCESS, "axi T = 100 and the half-space: status %d, %d", st, sh);
  double D = 1.5 * S * (0.125 + 0.5 * A * A) / (T * T * T) * 3.8311;
  /* and the same difference from the Hankel quadrature, to 1e-4 of it
   * (the formula is the leading term: 0.7 % off at this T) */
  double a0, a1, b0, b1, mw, md;
  int qa = sd_hankel_point_values(&s, &a0, &a1, &mw, &md), qb = sd_hankel_point_values(&h, &b0, &b1, &mw, &md);
  check_true(qa == SD_SUCCESS && qb == SD_SUCCESS, "axi T = 100: Hankel status %d, %d", qa, qb);
  check_close(r.h1 / sin(r.theta) - rh.h1 / sin(rh.theta), a1 - b1, 1e-4, 0.0,
              "axi T = 100: the shift of h(1) against the Hankel quadrature's");
  check_close(r.h1 / sin(r.theta) - rh.h1 / sin(rh.theta), D, 0.01, 0.0,
              "axi T = 100: h(1) less the half-space's is the thick layer's uniform shift");
  check_close(r.h0 / sin(r.theta) - rh.h0 / sin(rh.theta), D, 0.01, 0.0,
              "axi T = 100: h(0) less the half-space's is the thick layer's uniform shift");
  check_close(r.theta_sl, rh.theta_sl, 0.0, 1e-9, "axi T = 100: theta_SL the half-space's");
}

int main(void)
{
  heights_against_quadrature();
  dirac_against_quadrature();
  angles_against_fft();
  thin_film_soft();
  thick_limit();
  thin_limit();
  truncation();
  axisymmetric();
  return check_summary();
}
