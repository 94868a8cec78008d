/* test_layer.c: the finite layer on a rigid base (doc/model.md, Finite
 * layer on a rigid base), against sources that share no code with it:
 *  - the symbol R(u) of layer.c against the layer's boundary-value problem
 *    solved numerically (long double elimination): U'''' - 2U'' + U = 0 on -u < z < 0 (q = 1), in the
 *    basis e^z, z e^z, e^-(z+u), (z+u) e^-(z+u) (bounded entries), bonded
 *    base U = U' = 0, shear-free top U'' + U = 0, normal traction
 *    -U''' + 3U' = 1 (mu = 1); R = 2 U(0), the half-space's U(0) = 1/2;
 *    both limits (R ~ (2/3) u^3 (1 - 9u^2/5 + 23u^4/7), 1 - R ~ (4u^2+4u+2) e^-2u), and the
 *    series' switch-over at u = 1 continuous;
 *  - the Fourier reference with the layer: T -> inf gives the half-space's
 *    numbers; the thin-film limit T -> 0 at fixed S T^3 converges to the
 *    local model h + S G T^3 h'''' = -S T^3 f'' (closed-form Green's
 *    function, Gaussian convolution by quadrature) at second order in T;
 *    h(0) -> 0 as T -> 0; the FFT against QAWF point values with the
 *    layer, within the FFT's own error estimate;
 *  - the Fourier method's profile (read from its grid): the half-space's
 *    against the real-space profile at the same scene, a thin film's
 *    against the film model at every point (second order in T), a thick
 *    layer's (split off the grid) against the half-space's real-space
 *    profile shifted by the thick layer's uniform shift;
 *  - the axisymmetric reference with the layer (hankel.c): thick layers
 *    against the half-space plus the uniform shift derived for the Hankel
 *    transform, thin films against the film model's own Hankel transform
 *    by direct quadrature (second order in T), h(0) -> 0 as T -> 0. */
#include <stdlib.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"
#include "layer_check.h"

/* R(u) from the 4x4 boundary-value system, Gaussian elimination with
 * partial pivoting in long double (the basis functions draw together as
 * u -> 0: about u^-4.5 of the rounding is lost, 3e-12 at u = 0.05 in
 * double) */
static double bvp_symbol(double u)
{
  long double E = expl(-(long double)u), U = u;
  long double m[4][5] = {
    /* top, U'' + U = 0 */
    {2.0L, 2.0L, 2.0L * E, (2.0L * U - 2.0L) * E, 0.0L},
    /* top, -U''' + 3U' = 1 */
    {2.0L, 0.0L, -2.0L * E, -2.0L * U * E, 1.0L},
    /* base, U = 0 */
    {E, -U * E, 1.0L, 0.0L, 0.0L},
    /* base, U' = 0 */
    {E, (1.0L - U) * E, -1.0L, 1.0L, 0.0L}};
  for (int c = 0; c < 4; c++) {
    int piv = c;
    for (int r = c + 1; r < 4; r++)
      if (fabsl(m[r][c]) > fabsl(m[piv][c])) piv = r;
    for (int j = 0; j < 5; j++) {
      long double t = m[c][j]; m[c][j] = m[piv][j]; m[piv][j] = t;
    }
    for (int r = c + 1; r < 4; r++) {
      long double f = m[r][c] / m[c][c];
      for (int j = c; j < 5; j++)
        m[r][j] -= f * m[c][j];
    }
  }
  long double x[4];
  for (int r = 3; r >= 0; r--) {
    long double v = m[r][4];
    for (int j = r + 1; j < 4; j++)
      v -= m[r][j] * x[j];
    x[r] = v / m[r][r];
  }
  /* U(0) = a + c E + d u E */
  return (double)(2.0L * (x[0] + x[2] * E + x[3] * U * E));
}

static void check_symbol(void)
{
  double us[] = {0.05, 0.1, 0.3, 0.5, 0.9, 0.999999, 1.0, 1.000001, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 29.9, 30.1, 40.0};
  double worst = 0.0;
  for (size_t i = 0; i < sizeof us / sizeof *us; i++) {
    double r = sd_layer_symbol(us[i]), ref = bvp_symbol(us[i]);
    check_close(r, ref, 1e-14, 0.0, "R(%g) against the layer's 4x4 boundary-value system", us[i]);
    worst = fmax(worst, fabs(r - ref) / ref);
  }
  printf("# largest relative difference R against the 4x4 system: %.2e\n", worst);
  /* the thin-film limit: R = (2/3) u^3 (1 - 9u^2/5 + 23u^4/7 + O(u^6)),
   * the ratio of the two series (sinh 2u - 2u)/(4u^3/3) = 1 + u^2/5 +
   * 2u^4/105 and (cosh 2u + 2u^2 + 1)/2 = 1 + 2u^2 + u^4/3 */
  double small[] = {1e-2, 1e-3, 1e-4, 1e-6};
  for (int i = 0; i < 4; i++) {
    double u = small[i], lead = 2.0 / 3.0 * u * u * u;
    check_close(sd_layer_symbol(u) / lead - 1.0, -1.8 * u * u + 23.0 / 7.0 * u * u * u * u, 0.0,
                10.0 * pow(u, 6.0) + 4e-16, "R(%g)/((2/3)u^3) - 1 against -9u^2/5 + 23u^4/7", u);
  }
  /* the half-space limit: 1 - R = (4u^2 + 4u + 2) e^{-2u} (1 + O(u^2 e^{-2u})) */
  double big[] = {10.0, 15.0};
  for (int i = 0; i < 2; i++) {
    double u = big[i], e = (4.0 * u * u + 4.0 * u + 2.0) * exp(-2.0 * u);
    check_close(1.0 - sd_layer_symbol(u), e, 8.0 * u * u * exp(-2.0 * u), 2.3e-16, "1 - R(%g) against (4u^2+4u+2) e^-2u", u);
  }
  check_true(sd_layer_symbol(0.0) == 0.0 && sd_layer_symbol(1e3) == 1.0 &&
             isnan(sd_layer_symbol(-1.0)) && sd_layer_factor(5.0, INFINITY) == 1.0,
             "R(0) = 0, R(1e3) = 1, R(-1) NaN, the half-space's factor 1");
  /* continuity at the series' switch-over: the two branches' values an ulp
   * apart differ by R' du, and R' there is about 0.6 */
  double lo = sd_layer_symbol(nextafter(1.0, 0.0)), hi = sd_layer_symbol(1.0);
  check_close(lo, hi, 4e-16, 0.0, "R continuous at the switch-over u = 1");
  /* monotone on a fine walk through both switch-overs */
  int mono = 1;
  double prev = 0.0;
  for (double u = 1e-3; u < 35.0; u *= 1.01) {
    double r = sd_layer_symbol(u);
    if (!(r >= prev) || r > 1.0) mono = 0;
    prev = r;
  }
  check_true(mono, "R increasing and at most 1 on 1e-3 .. 35");
}


/* ---- the Fourier reference with the layer */

static sd_scene layer_scene(double S, double c, double A, double tol, double T)
{
  sd_scene s = test_scene(SD_GEOMETRY_2D, S, c, A, tol);
  s.method = SD_METHOD_FFT;
  s.thickness = T;
  return s;
}

/* the automatic grid's solve; its status */
static int fft_solve(const sd_scene *s, sd_result *r)
{
  size_t n;
  double L;
  sd_fft_grid_for_tol(s, 1, &n, &L);
  return sd_fft_solve_scene(s, 1, n, L, r);
}

/* the thin-film model's Green's function: g = IFT[1/(1 + l^4 q^4)] =
 * (a/2) e^-s (cos s + sin s), s = a|x|, a = 1/(sqrt 2 l); its first and
 * second derivatives */
struct film { double a, A, u; };
static double film_g1(double x, double a)
{
  /* sign(x) times, not copysign: sin(s) < 0 beyond s = pi */
  double s = a * fabs(x);
  return (x < 0.0 ? 1.0 : -1.0) * a * a * exp(-s) * sin(s);
}
static double film_g2(double x, double a)
{
  double s = a * fabs(x);
  return -a * a * a * exp(-s) * (cos(s) - sin(s));
}
static double film_g2_gauss(double y, void *vp)
{
  struct film *f = vp;
  return film_g2(f->u - y, f->a) * exp(-0.5 * y * y / (f->A * f->A)) / (sqrt(2.0 * M_PI) * f->A);
}
/* (g'' * Gaussian)(u) by quadrature, the kink of g'' at y = u a breakpoint */
static double film_g2_smoothed(double u, double a, double A)
{
  struct film f = {a, A, u};
  gsl_function F = {film_g2_gauss, &f};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  double lo = -12.0 * A, hi = 12.0 * A, r = 0.0, e = 0.0;
  if (u > lo && u < hi) {
    double pts[3] = {lo, u, hi};
    gsl_integration_qagp(&F, pts, 3, 0.0, 1e-13, 200, w, &r, &e);
  } else {
    gsl_integration_qag(&F, lo, hi, 0.0, 1e-13, 200, GSL_INTEG_GAUSS61, w, &r, &e);
  }
  gsl_integration_workspace_free(w);
  return r;
}
/* the local model h + S G T^3 h'''' = -S T^3 f'' per unit sin(theta),
 * P = S T^3: h = -P [(g''*phi)(x-1) + (g''*phi)(x+1) - (g'(x+1) - g'(x-1))] */
static double film_height(double P, double G, double A, double x)
{
  double l = pow(P * G, 0.25), a = 1.0 / (M_SQRT2 * l);
  return -P * (film_g2_smoothed(x - 1.0, a, A) + film_g2_smoothed(x + 1.0, a, A) -
               (film_g1(x + 1.0, a) - film_g1(x - 1.0, a)));
}

/* the thin-film limit's order: the errors e0, e1 of h(0), h(1) at the
 * four halvings Ts fall like T^2 (ratios 3 .. 5), and below 1e-3 at the
 * last */
static void check_film_order(const char *what, const double *Ts, const double *e0, const double *e1)
{
  for (int i = 1; i < 4; i++) {
    check_true(e0[i - 1] / e0[i] > 3.0 && e0[i - 1] / e0[i] < 5.0,
               "%s h(0): error falls like T^2, T = %g -> %g: ratio %.3f", what, Ts[i - 1], Ts[i], e0[i - 1] / e0[i]);
    check_true(e1[i - 1] / e1[i] > 3.0 && e1[i - 1] / e1[i] < 5.0,
               "%s h(1): error falls like T^2, T = %g -> %g: ratio %.3f", what, Ts[i - 1], Ts[i], e1[i - 1] / e1[i]);
  }
  check_true(e0[3] < 1e-3 && e1[3] < 1e-3, "%s: at T = %g within 1e-3 of the film model (%.2e, %.2e)",
             what, Ts[3], e0[3], e1[3]);
}

static void check_thin_film(void)
{
  /* S T^3 = P fixed, l_T = (P G)^(1/4) = 1 */
  double P = 0.1, c = 0.1, G = 1.0 / c, A = 1e-2;
  double ref0 = film_height(P, G, A, 0.0), ref1 = film_height(P, G, A, 1.0);
  double hm = fmax(fabs(ref0), fabs(ref1));
  printf("# thin-film model, S T^3 = %g, c = %g, A = %g: h(0) = %.12g, h(1) = %.12g\n", P, c, A, ref0, ref1);
  double Ts[4] = {0.1, 0.05, 0.025, 0.0125}, e0[4], e1[4], th[4], tsl[4], tsv[4];
  int ok = 1;
  for (int i = 0; i < 4; i++) {
    sd_scene s = layer_scene(P / (Ts[i] * Ts[i] * Ts[i]), c, A, 1e-8, Ts[i]);
    sd_result r;
    int st = fft_solve(&s, &r);
    ok = ok && st == SD_SUCCESS;
    double sn = sin(r.theta);
    e0[i] = fabs(r.h0 / sn - ref0) / hm;
    e1[i] = fabs(r.h1 / sn - ref1) / hm;
    th[i] = r.theta;
    tsl[i] = r.theta_sl;
    tsv[i] = r.theta_sv;
    printf("# T = %g, S = %g: h(0) %.12g, h(1) %.12g, theta %.10f deg; relative to the film model %.2e, %.2e (estimate %.1e)\n",
           Ts[i], s.softness, r.h0 / sn, r.h1 / sn, r.theta * 180.0 / M_PI, e0[i], e1[i], r.error_estimate);
  }
  check_true(ok, "thin film: the four FFT solves reach --tol 1e-8");
  check_film_order("thin film (FFT)", Ts, e0, e1);
  /* the angles converge at the same rate: successive differences fall by 4 */
  double *ang[3] = {th, tsl, tsv};
  const char *nm[3] = {"theta", "theta_sl", "theta_sv"};
  for (int j = 0; j < 3; j++) {
    double d1 = ang[j][1] - ang[j][0], d2 = ang[j][2] - ang[j][1], d3 = ang[j][3] - ang[j][2];
    check_true(d1 / d2 > 3.0 && d1 / d2 < 5.0 && d2 / d3 > 3.0 && d2 / d3 < 5.0,
               "thin film %s: successive differences fall like T^2 (ratios %.3f, %.3f)", nm[j], d1 / d2, d2 / d3);
  }
  /* the real-space solve the same way (soft solids on thin layers: S up
   * to 5e4, no lens split off there) */
  ok = 1;
  for (int i = 0; i < 4; i++) {
    sd_scene s = layer_scene(P / (Ts[i] * Ts[i] * Ts[i]), c, A, 1e-8, Ts[i]);
    s.method = SD_METHOD_BIE;
    sd_result r;
    ok = ok && sd_solve_scene(&s, &r) == SD_SUCCESS;
    double sn = sin(r.theta);
    e0[i] = fabs(r.h0 / sn - ref0) / hm;
    e1[i] = fabs(r.h1 / sn - ref1) / hm;
  }
  check_true(ok, "thin film: the four real-space solves reach --tol 1e-8");
  check_film_order("thin film (real space)", Ts, e0, e1);
}

/* h(0) -> 0 as T -> 0 at fixed S: a film answers only the load's
 * curvature, and the uniform pressure under the drop has none */
static void check_h0_vanishes(void)
{
  double prev = INFINITY, Ts[4] = {1.0, 0.1, 0.03, 0.01};
  int mono = 1;
  sd_result rh;
  sd_scene sh = layer_scene(1.0, 0.1, 1e-2, 1e-8, INFINITY);
  fft_solve(&sh, &rh);
  double h0 = 0.0, h1 = 0.0;
  for (int i = 0; i < 4; i++) {
    sd_scene s = layer_scene(1.0, 0.1, 1e-2, 1e-8, Ts[i]);
    sd_result r;
    fft_solve(&s, &r);
    printf("# S = 1: T = %g, h(0) = %.6e, h(1) = %.6e, theta = %.6f deg, theta_sl = %.6f, theta_sv = %.6f\n",
           Ts[i], r.h0, r.h1, r.theta * 180.0 / M_PI, r.theta_sl * 180.0 / M_PI, r.theta_sv * 180.0 / M_PI);
    if (!(fabs(r.h0) < prev)) mono = 0;
    prev = fabs(r.h0);
    h0 = r.h0;
    h1 = r.h1;
    if (i == 3)
      check_true(fabs(90.0 - r.theta * 180.0 / M_PI) < 0.2 * fabs(90.0 - rh.theta * 180.0 / M_PI),
                 "T = 0.01: theta %.6f back toward 90 (half-space %.6f)", r.theta * 180.0 / M_PI,
                 rh.theta * 180.0 / M_PI);
  }
  check_true(mono, "|h(0)| falls as T falls (S = 1, T = 1 .. 0.01; half-space %.4e)", rh.h0);
  check_true(fabs(h0) < 1e-4 * fabs(rh.h0) && fabs(h0) < 1e-3 * fabs(h1),
             "T = 0.01: |h(0)| = %.2e below 1e-4 of the half-space's %.2e and 1e-3 of h(1)", fabs(h0), fabs(rh.h0));
}

/* a profile by sd_solve_profile; its status */
struct prof { size_t n; double *x, *h, *dh, *H; sd_result r; int st; };
static void prof_solve(const sd_scene *s, struct prof *p)
{
  p->st = sd_solve_profile(s, &p->r, &p->n, &p->x, &p->h, &p->dh, &p->H);
}
static void prof_free(struct prof *p)
{
  free(p->x);
  free(p->h);
  free(p->dh);
  free(p->H);
}

/* the largest differences of h and h' at the points both profiles have
 * (the first 291 are the same: both from sd_profile_points with the same
 * A and k), relative to b's largest |h| and |h'| over those points; shift
 * is added to b's heights */
static void prof_diff(const struct prof *a, const struct prof *b, double shift,
                      double xmax, double *eh, double *es, size_t *common)
{
  double hm = 0.0, sm = 0.0, dh = 0.0, ds = 0.0;
  size_t m = 0;
  for (size_t i = 0; i < a->n && i < b->n; i++) {
    if (a->x[i] != b->x[i] || a->x[i] > xmax)
      continue;
    m++;
    hm = fmax(hm, fabs(b->h[i] + shift));
    sm = fmax(sm, fabs(b->dh[i]));
    dh = fmax(dh, fabs(a->h[i] - b->h[i] - shift));
    ds = fmax(ds, fabs(a->dh[i] - b->dh[i]));
  }
  *eh = dh / hm;
  *es = ds / sm;
  *common = m;
}

static void check_profile_half_space(void)
{
  double S = 1e-2, c = 0.1, A = 1e-2;
  sd_scene sf = layer_scene(S, c, A, 1e-8, INFINITY), sb = test_scene(SD_GEOMETRY_2D, S, c, A, 1e-10);
  struct prof pf, pb;
  prof_solve(&sf, &pf);
  prof_solve(&sb, &pb);
  check_true((pf.st == SD_SUCCESS || pf.st == SD_ETOL) && pb.st == SD_SUCCESS,
             "profile, half-space S = %g: FFT status %d, real space status %d", S, pf.st, pb.st);
  if (pf.n == 0 || pb.n == 0)
    return;
  double eh, es;
  size_t m;
  prof_diff(&pf, &pb, 0.0, INFINITY, &eh, &es, &m);
  double allow = 1e-8 + pf.r.error_estimate + pb.r.error_estimate;
  printf("# FFT profile against the real-space profile, S = %g, c = %g, A = %g: %zu points, h %.2e, h' %.2e (estimates %.1e, %.1e)\n",
         S, c, A, m, eh, es, pf.r.error_estimate, pb.r.error_estimate);
  check_true(m >= 291, "profile: %zu common points (the 291 out to x = 2)", m);
  check_true(eh <= allow && es <= allow,
             "FFT profile = real-space profile: h %.2e, h' %.2e of their largest, within --tol and the estimates (%.2e)",
             eh, es, allow);
  prof_free(&pf);
  prof_free(&pb);
}

/* the thin film's profile: the film model at every point, error falling
 * like T^2 (S T^3 fixed, as check_thin_film) */
static void check_profile_thin_film(void)
{
  double P = 0.1, c = 0.1, G = 1.0 / c, A = 1e-2, Ts[2] = {0.025, 0.0125}, e[2], es[2];
  for (int t = 0; t < 2; t++) {
    sd_scene s = layer_scene(P / (Ts[t] * Ts[t] * Ts[t]), c, A, 1e-8, Ts[t]);
    struct prof p;
    prof_solve(&s, &p);
    check_true(p.st == SD_SUCCESS, "thin-film profile, T = %g: status %d", Ts[t], p.st);
    double sn = sin(p.r.theta), hm = 0.0, d = 0.0;
    for (size_t i = 0; i < p.n; i++) {
      double ref = film_height(P, G, A, p.x[i]);
      hm = fmax(hm, fabs(ref));
      d = fmax(d, fabs(p.h[i] / sn - ref));
    }
    e[t] = d / hm;
    /* h(1) of the profile is the solve's */
    size_t i1 = 0;
    while (i1 < p.n && p.x[i1] != 1.0) i1++;
    es[t] = i1 < p.n ? fabs(p.h[i1] - p.r.h1) / fabs(p.r.h1) : INFINITY;
    printf("# thin-film profile, T = %g: %zu points, largest |h - film model| %.2e of the largest |h|\n", Ts[t], p.n, e[t]);
    prof_free(&p);
  }
  check_true(e[0] / e[1] > 3.0 && e[0] / e[1] < 5.0,
             "thin-film profile: the largest error falls like T^2, T = %g -> %g: ratio %.3f", Ts[0], Ts[1], e[0] / e[1]);
  check_true(e[1] < 1e-3, "thin-film profile: within 1e-3 of the film model at T = %g (%.2e)", Ts[1], e[1]);
  check_true(es[0] < 1e-8 && es[1] < 1e-8, "thin-film profile: h at x = 1 is the solve's h(1) (%.1e, %.1e)", es[0], es[1]);
}

/* a thick layer split off the grid (T = 1000): near the drop the
 * half-space's real-space profile shifted by the uniform D of
 * check_thick, the slopes the half-space's */
static void check_profile_thick(double I)
{
  double S = 1e-3, c = 0.1, A = 1e-2, T = 1000.0;
  sd_scene sf = layer_scene(S, c, A, 1e-9, T), sb = test_scene(SD_GEOMETRY_2D, S, c, A, 1e-11);
  struct prof pf, pb;
  prof_solve(&sf, &pf);
  prof_solve(&sb, &pb);
  check_true(pf.st == SD_SUCCESS && pb.st == SD_SUCCESS, "thick-layer profile: FFT status %d, real space %d", pf.st, pb.st);
  if (pf.n == 0 || pb.n == 0)
    return;
  double D = 1.5 * S * (A * A + 2.0 / 3.0) * I / (M_PI * T * T) * sin(pb.r.theta), eh, es, e0, es0;
  size_t m;
  prof_diff(&pf, &pb, D, 2.0, &eh, &es, &m);
  prof_diff(&pf, &pb, 0.0, 2.0, &e0, &es0, &m);
  printf("# thick layer T = %g, profile on x <= 2 against the half-space's real-space one: h %.2e (unshifted %.2e), h' %.2e\n",
         T, eh, e0, es);
  check_true(eh <= 1e-4 * e0 + 1e-9, "thick layer: the profile is the half-space's shifted by D = %.3e (left %.2e, unshifted %.2e)",
             D, eh, e0);
  check_true(es <= 1e-9, "thick layer: slopes the half-space's (%.2e)", es);
  prof_free(&pf);
  prof_free(&pb);
}

/* I = Int_0^inf u (1 - R(u)) du, for the thick layer's shift */
static double one_minus_R(double u, void *vp)
{
  (void)vp;
  return u * (1.0 - sd_layer_symbol(u));
}

/* T -> inf: the half-space's numbers; the difference is the uniform shift
 * D = (3 S a2 / (2 pi T^2)) I of the heights (a2 = A^2 + 2/3, for
 * T >> max(1, k)), which the rigid base takes out of the half-space's
 * logarithmic far field */
static void check_thick(double *Iout)
{
  gsl_function F = {one_minus_R, NULL};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  double I = 0.0, e = 0.0;
  gsl_integration_qag(&F, 0.0, 60.0, 0.0, 1e-13, 200, GSL_INTEG_GAUSS61, w, &I, &e);
  gsl_integration_workspace_free(w);
  double S = 1e-3, c = 0.1, A = 1e-2;
  sd_scene sh = layer_scene(S, c, A, 1e-9, INFINITY);
  sd_result rh;
  int sth = fft_solve(&sh, &rh);
  check_true(sth == SD_SUCCESS, "half-space FFT, S = %g: status %d", S, sth);
  double Ts[3] = {100.0, 300.0, 1000.0};
  for (int i = 0; i < 3; i++) {
    sd_scene s = layer_scene(S, c, A, 1e-9, Ts[i]);
    sd_result r;
    int st = fft_solve(&s, &r);
    check_true(st == SD_SUCCESS, "FFT, T = %g: status %d", Ts[i], st);
    double D = 1.5 * S * (A * A + 2.0 / 3.0) * I / (M_PI * Ts[i] * Ts[i]);
    double sn = sin(r.theta), snh = sin(rh.theta);
    check_close(r.h0 / sn - rh.h0 / snh, D, 0.01, 1e-14, "T = %g: h(0) - h(0) of the half-space against the shift", Ts[i]);
    check_close(r.h1 / sn - rh.h1 / snh, D, 0.01, 1e-14, "T = %g: h(1) - h(1) of the half-space against the shift", Ts[i]);
    check_close(r.theta, rh.theta, 0.0, 1e-9, "T = %g: theta the half-space's", Ts[i]);
    check_close(r.theta_sl, rh.theta_sl, 0.0, 1e-9, "T = %g: theta_sl the half-space's", Ts[i]);
    if (i == 2) {
      sd_scene s6 = layer_scene(S, c, A, 1e-6, Ts[i]), h6 = layer_scene(S, c, A, 1e-6, INFINITY);
      sd_result r6, q6;
      fft_solve(&s6, &r6);
      fft_solve(&h6, &q6);
      double dist = sd_result_distance(&r6, &q6, INFINITY), allow = 1e-6 + r6.error_estimate + q6.error_estimate;
      check_true(dist <= allow, "T = 1e3, --tol 1e-6: the half-space's numbers to --tol and the two estimates (distance %.2e, allowed %.2e)",
                 dist, allow);
    }
  }
  printf("# I = Int u (1 - R(u)) du = %.15g\n", I);
  *Iout = I;
}

/* the FFT against QAWF point values of the inverse transform with the
 * layer, and its estimate against the difference */
static void check_against_qawf(void)
{
  struct { double S, c, A, T; } sc[] = {
    {1.0, 0.1, 1e-2, 0.01}, {1.0, 0.1, 1e-2, 0.1}, {1.0, 0.1, 1e-2, 1.0}, {1.0, 0.1, 1e-2, 10.0},
    {1e-2, 0.5, 1e-2, 0.3}, {100.0, 0.1, 1e-2, 0.05}, {1e-3, 0.1, 1e-2, 100.0}};
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) {
    sd_scene s = layer_scene(sc[i].S, sc[i].c, sc[i].A, 1e-9, sc[i].T);
    double h0, h1, mw, md;
    int ps = sd_fourier_point_values(&s, &h0, &h1, &mw, &md);
    sd_result r;
    int st = fft_solve(&s, &r);
    double d0, d1;
    layer_height_errors(&r, h0, h1, &d0, &d1);
    check_true(ps == SD_SUCCESS && st == SD_SUCCESS, "S = %g, c = %g, T = %g: QAWF status %d, FFT status %d",
               sc[i].S, sc[i].c, sc[i].T, ps, st);
    check_true(d0 <= 1e-8 && d1 <= 1e-8, "S = %g, T = %g: FFT against QAWF, h(0) %.2e (of max |h|), h(1) %.2e <= 1e-8",
               sc[i].S, sc[i].T, d0, d1);
    check_true(fmax(d0, d1) <= r.error_estimate, "S = %g, T = %g: the FFT's estimate %.2e covers the difference %.2e",
               sc[i].S, sc[i].T, r.error_estimate, fmax(d0, d1));
  }
}

/* ---- the axisymmetric reference with the layer (hankel.c) */

static sd_scene axi_scene(double S, double c, double A, double T)
{
  sd_scene s = test_scene(SD_GEOMETRY_2D, S, c, A, 1e-8);
  s.geometry = SD_GEOMETRY_AXI;
  s.thickness = T;
  return s;
}

/* J = Int_0^inf u^2 (1 - R(u)) du, for the axisymmetric thick layer's shift */
static double u2_one_minus_R(double u, void *vp)
{
  (void)vp;
  return u * u * (1.0 - sd_layer_symbol(u));
}

/* T -> inf: the half-space's numbers.  For T >> max(1, k) the layer
 * changes the response only where k T is a few units (k << 1), where
 * 3 S R / (2 + 3 S R G k) - 3 S / (2 + 3 S G k) = (3 S / 2) (R - 1)
 * (1 + O(k)) and the traction's transform is ft = e J0 - 2 J1/k =
 * -(1/8 + A^2/2) k^2 + O(k^4), J0(k r) = 1 + O(k^2): a uniform shift of
 * the heights, D = (3 S / 2) (1/8 + A^2/2) J / T^3 (the 2D shift's T^-2
 * becomes T^-3: the Hankel measure k dk against dq), and the slopes the
 * half-space's to O(D / T^2) */
static void check_hankel_thick(void)
{
  gsl_function F = {u2_one_minus_R, NULL};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  double J = 0.0, e = 0.0;
  gsl_integration_qag(&F, 0.0, 60.0, 0.0, 1e-13, 200, GSL_INTEG_GAUSS61, w, &J, &e);
  gsl_integration_workspace_free(w);
  printf("# J = Int u^2 (1 - R(u)) du = %.15g\n", J);
  double S = 1e-3, c = 0.1, A = 1e-2;
  sd_scene sh = axi_scene(S, c, A, INFINITY);
  double h0, h1, mw, md, F1, FS1;
  int st = sd_hankel_point_values(&sh, &h0, &h1, &mw, &md);
  int ste = sd_hankel_energies(&sh, &F1, &FS1);
  check_true(st == SD_SUCCESS && ste == SD_SUCCESS, "Hankel, half-space S = %g: status %d, %d", S, st, ste);
  double Ts[3] = {100.0, 300.0, 1000.0};
  for (int i = 0; i < 3; i++) {
    sd_scene s = axi_scene(S, c, A, Ts[i]);
    double g0, g1, gw, gd, G1, GS1;
    int sl = sd_hankel_point_values(&s, &g0, &g1, &gw, &gd);
    int sle = sd_hankel_energies(&s, &G1, &GS1);
    check_true(sl == SD_SUCCESS && sle == SD_SUCCESS, "Hankel, T = %g: status %d, %d", Ts[i], sl, sle);
    double D = 1.5 * S * (0.125 + 0.5 * A * A) * J / (Ts[i] * Ts[i] * Ts[i]);
    printf("# Hankel T = %g: h(0) - half-space %.6e, h(1) - half-space %.6e, shift D %.6e (of h(1) %.2e)\n",
           Ts[i], g0 - h0, g1 - h1, D, D / fabs(h1));
    check_close(g0 - h0, D, 0.01, 1e-17, "Hankel T = %g: h(0) - h(0) of the half-space against the shift", Ts[i]);
    check_close(g1 - h1, D, 0.01, 1e-17, "Hankel T = %g: h(1) - h(1) of the half-space against the shift", Ts[i]);
    check_close(gw, mw, 1e-9, 0.0, "Hankel T = %g: the slope at r = 1 the half-space's", Ts[i]);
    check_close(G1, F1, 1e-6, 0.0, "Hankel T = %g: F_el the half-space's", Ts[i]);
    check_close(GS1, FS1, 1e-6, 0.0, "Hankel T = %g: F_S the half-space's", Ts[i]);
    if (i == 2)
      check_true(fabs(g0 - h0 - D) <= 1e-10 * fabs(h0) && fabs(g1 - h1 - D) <= 1e-10 * fabs(h1),
                 "Hankel T = 1e3: the half-space's heights plus D to 1e-10 relative (%.1e, %.1e)",
                 fabs(g0 - h0 - D) / fabs(h0), fabs(g1 - h1 - D) / fabs(h1));
  }
}

/* the axisymmetric thin-film model h + S G T^3 lap^2 h = -S T^3 lap f, by
 * its own Hankel transform: h(r) = P Int_0^inf k^3 ft(k) J0(k r) / (1 +
 * P G k^4) dk, P = S T^3, ft = e J0(k) - 2 J1(k)/k, by QAG period by
 * period out to 1400 pi, the mean of the sums to 1400 pi and 1400.5 pi
 * (the rest falls like k^-2.5 at r = 0, oscillating) */
struct filmax { double P, G, A, r; };
static double filmax_f(double k, void *vp)
{
  struct filmax *f = vp;
  double ft = exp(-0.5 * f->A * f->A * k * k) * gsl_sf_bessel_J0(k) - 2.0 * gsl_sf_bessel_J1(k) / k;
  if (k < 1e-3) /* ft's cancellation: -(1/8 + A^2/2) k^2 */
    ft = -(0.125 + 0.5 * f->A * f->A) * k * k;
  return f->P * k * k * k * ft * gsl_sf_bessel_J0(k * f->r) / (1.0 + f->P * f->G * k * k * k * k);
}
static double filmax_height(double P, double G, double A, double r)
{
  struct filmax f = {P, G, A, r};
  gsl_function F = {filmax_f, &f};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  double sum = 0.0, half = 0.0, v, e;
  for (int n = 0; n < 1400; n++) {
    gsl_integration_qag(&F, n * M_PI, (n + 1) * M_PI, 1e-18, 1e-13, 200, GSL_INTEG_GAUSS61, w, &v, &e);
    sum += v;
  }
  gsl_integration_qag(&F, 1400.0 * M_PI, 1400.5 * M_PI, 1e-18, 1e-13, 200, GSL_INTEG_GAUSS61, w, &half, &e);
  gsl_integration_workspace_free(w);
  return sum + 0.5 * half;
}

static void check_hankel_thin_film(void)
{
  double P = 0.1, c = 0.1, G = 1.0 / c, A = 1e-2;
  double ref0 = filmax_height(P, G, A, 0.0), ref1 = filmax_height(P, G, A, 1.0);
  double hm = fmax(fabs(ref0), fabs(ref1));
  printf("# axisymmetric thin-film model, S T^3 = %g, c = %g, A = %g: h(0) = %.12g, h(1) = %.12g\n", P, c, A, ref0, ref1);
  double Ts[4] = {0.1, 0.05, 0.025, 0.0125}, e0[4], e1[4];
  int ok = 1;
  for (int i = 0; i < 4; i++) {
    sd_scene s = axi_scene(P / (Ts[i] * Ts[i] * Ts[i]), c, A, Ts[i]);
    double h0, h1, mw, md;
    int st = sd_hankel_point_values(&s, &h0, &h1, &mw, &md);
    ok = ok && st == SD_SUCCESS;
    e0[i] = fabs(h0 - ref0) / hm;
    e1[i] = fabs(h1 - ref1) / hm;
    printf("# Hankel T = %g, S = %g: h(0) %.12g, h(1) %.12g; relative to the film model %.2e, %.2e\n",
           Ts[i], s.softness, h0, h1, e0[i], e1[i]);
  }
  check_true(ok, "axisymmetric thin film: the four Hankel point values succeed");
  check_film_order("Hankel thin film", Ts, e0, e1);
}

/* h(0) -> 0 as T -> 0 at fixed S (axisymmetric) */
static void check_hankel_h0_vanishes(void)
{
  double prev = INFINITY, Ts[4] = {1.0, 0.1, 0.03, 0.01}, hh0, hh1, mw, md, h0 = 0.0, h1 = 0.0;
  int mono = 1, ok = 1;
  sd_scene sh = axi_scene(1.0, 0.1, 1e-2, INFINITY);
  ok = sd_hankel_point_values(&sh, &hh0, &hh1, &mw, &md) == SD_SUCCESS;
  for (int i = 0; i < 4; i++) {
    sd_scene s = axi_scene(1.0, 0.1, 1e-2, Ts[i]);
    int st = sd_hankel_point_values(&s, &h0, &h1, &mw, &md);
    ok = ok && st == SD_SUCCESS;
    printf("# Hankel S = 1: T = %g, h(0) = %.6e, h(1) = %.6e, slope at r = 1 %.6e\n", Ts[i], h0, h1, mw);
    if (!(fabs(h0) < prev)) mono = 0;
    prev = fabs(h0);
  }
  check_true(ok, "Hankel S = 1, T = 1 .. 0.01 and the half-space: status success");
  check_true(mono, "Hankel: |h(0)| falls as T falls (S = 1, T = 1 .. 0.01; half-space %.4e)", hh0);
  check_true(fabs(h0) < 1e-4 * fabs(hh0) && fabs(h0) < 1e-3 * fabs(h1),
             "Hankel T = 0.01: |h(0)| = %.2e below 1e-4 of the half-space's %.2e and 1e-3 of h(1) %.2e",
             fabs(h0), fabs(hh0), fabs(h1));
}

int main(void)
{
  gsl_set_error_handler_off();
  check_symbol();
  check_against_qawf();
  double I;
  check_thick(&I);
  check_thin_film();
  check_h0_vanishes();
  check_profile_half_space();
  check_profile_thin_film();
  check_profile_thick(I);
  check_hankel_thick();
  check_hankel_thin_film();
  check_hankel_h0_vanishes();
  return check_summary();
}
