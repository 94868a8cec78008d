/* validate.c: `softdrop validate`: the same scene by the real-space method,
 * the Fourier method on a periodic grid and the oscillatory quadrature of
 * the inverse transform, side by side; or the real-space profile against a
 * user's own profile file (--against).  Exit 0 when the methods agree
 * within their combined error estimates, 1 when not (naming the quantity). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "cli.h"

#define DEG (180.0 / M_PI)

/* the FFT grid for a scene, or a refusal naming what would fit */
int cli_fft_grid(const cli_options *o, size_t *n, double *L, char *err, size_t len)
{
  const sd_scene *s = &o->scene;
  int ff = strcmp(o->fft_far_field, "none") != 0;
  sd_fft_grid_for_tol(s, ff, n, L);
  if (o->period > 0.0)
    *L = o->period;
  if (o->grid > 0)
    *n = (size_t)o->grid;
  double inv = *n / (2.0 * *L);
  if (fabs(inv - floor(inv + 0.5)) > 1e-9 * inv || inv < 1.0) {
    snprintf(err, len, "--grid N and --period L must give a whole number of points per unit length, N/(2L), with x = 1 on the grid; got N = %zu, L = %g",
             *n, *L);
    return EXIT_INPUT;
  }
  /* the estimate's grid of half the points over half the period must hold
   * x = 1 with the 8 points the slope search keeps from its end */
  if (!((double)*n / (2.0 * *L) + 8.0 < (double)(*n / 4))) {
    double Lmin = *n / 4 > 8 ? (double)*n / (2.0 * (double)(*n / 4 - 8)) : INFINITY;
    snprintf(err, len, "--grid N and --period L must leave the contact line inside the estimate's grid of N/2 points over L/2: N/(2L) + 8 < N/4; got N = %zu, L = %.17g (%s%.3g)",
             *n, *L, isfinite(Lmin) ? "take L > " : "N too small for any L; N >= 64 with L > ", isfinite(Lmin) ? Lmin : 4.0);
    return EXIT_INPUT;
  }
  double need = 1.5 * sd_fft_memory(*n) + 16.0 * (*n / 2 + 1);
  double have = sd_memory_available();
  if (need > have) {
    size_t nmax = 1;
    while (1.5 * sd_fft_memory(2 * nmax) + 16.0 * (nmax + 1) <= have)
      nmax *= 2;
    double dxmax = 2.0 * *L / nmax;
    double amin = dxmax * sqrt(2.0 * log(1e4 / s->tol)) / M_PI;
    snprintf(err, len, "--method fft: the grid needs N = 2^%.0f points (%.3g GB) for --tol %g, more than the %.3g GB free here; the largest grid that fits is N = 2^%.0f at L = %g, which resolves --width down to about %.2g",
             log2((double)*n), need / 1e9, s->tol, have / 1e9, log2((double)nmax), *L, amin);
    return EXIT_INPUT;
  }
  return 0;
}

/* NaN when either is: a difference that is not a number never agrees */
static double rel(double a, double b)
{
  if (isnan(a) || isnan(b))
    return NAN;
  double s = fmax(fabs(a), fabs(b));
  return s > 0 ? fabs(a - b) / s : 0.0;
}

static int against_file(const cli_options *o, const char *path)
{
  char err[1024];
  FILE *f = cli_open_input("--against", path, "profile file", err, sizeof err);
  if (!f) {
    fprintf(stderr, "softdrop: %s\n", err);
    return EXIT_INPUT;
  }
  cli_profile prof;
  int rc = cli_read_profile(f, path, &prof, err, sizeof err);
  fclose(f);
  if (rc) {
    fprintf(stderr, "softdrop: %s\n", err);
    return rc;
  }
  size_t n = prof.n;
  double *x = prof.x, *h = prof.h, *d = prof.dh;
  int has_slope = prof.has_slope;
  sd_result r;
  sd_solution *sol;
  sd_mesh *mesh;
  int st = sd_solve_scene_keep(&o->scene, &r, &sol, &mesh);
  /* sol = NULL with success: the rigid solid, flat (h = h' = 0) */
  if (st != SD_SUCCESS && st != SD_ETOL) {
    fprintf(stderr, "softdrop: real-space solve failed: %s%s%s\n", sd_strerror(st),
            r.stage ? ", in the " : "", r.stage ? r.stage : "");
    cli_profile_free(&prof);
    sd_solution_free(sol); sd_mesh_free(mesh);
    return EXIT_TOL;
  }
  sd_kernel_workspace *ws = sol ? sd_kernel_workspace_alloc(mesh->order) : NULL;
  if (sol && !ws) {
    fprintf(stderr, "softdrop: out of memory\n");
    cli_profile_free(&prof);
    sd_solution_free(sol); sd_mesh_free(mesh);
    return EXIT_TOL;
  }
  double s = sin(r.theta), hmax = 0, amax = 0, xa = 0, rmax = 0, xr = 0, dmax = 0, xd = 0;
  double uw = -INFINITY, ud = INFINITY;
  /* A = 0: h' jumps at x = 1; there the mean of the one-sided limits, as
   * softdrop's own profiles give it (the linear model: A = 0 excludes
   * --nonlinear) */
  double mean1 = 0.0;
  if (sol && o->scene.width == 0.0) {
    double mw, md, uwet, udry;
    mean1 = sd_contact_slopes(sol, &mw, &uwet, &md, &udry) == SD_SUCCESS ? 0.5 * s * (mw + md) : NAN;
  }
  for (size_t i = 0; i < n; i++) {
    double u = x[i] - 1.0;
    double hb = sol ? s * sd_solution_height(sol, u, ws) : 0.0;
    double e = fabs(h[i] - hb);
    if (fabs(hb) > hmax) hmax = fabs(hb);
    if (e > amax) { amax = e; xa = x[i]; }
    if (fabs(hb) > 0 && e / fabs(hb) > rmax) { rmax = e / fabs(hb); xr = x[i]; }
    if (has_slope) {
      double db = !sol ? 0.0 : (u == 0.0 && o->scene.width == 0.0) ? mean1 : s * sd_solution_slope(sol, u);
      if (fabs(d[i] - db) > dmax) { dmax = fabs(d[i] - db); xd = x[i]; }
      if (x[i] <= 1.0 && d[i] > uw) uw = d[i];
      if (x[i] >= 1.0 && d[i] < ud) ud = d[i];
    }
  }
  printf("# softdrop validate --against %s: %zu points, real-space solve with error estimate %.2e\n", path, n, r.error_estimate);
  printf("max |h - h_bie|            %.3e at x = %.10g (%.3e of max |h|)\n", amax, xa, hmax > 0 ? amax / hmax : 0);
  printf("max |h - h_bie| / |h_bie|  %.3e at x = %.10g\n", rmax, xr);
  if (has_slope) {
    printf("max |h' - h'_bie|          %.3e at x = %.10g\n", dmax, xd);
    printf("theta_sl  file %.10f deg  bie %.10f deg (file: its largest slope on x <= 1)\n", atan(uw) * DEG, r.theta_sl * DEG);
    printf("theta_sv  file %.10f deg  bie %.10f deg (file: its smallest slope on x >= 1)\n", -atan(ud) * DEG, r.theta_sv * DEG);
  }
  sd_kernel_workspace_free(ws);
  sd_solution_free(sol);
  sd_mesh_free(mesh);
  cli_profile_free(&prof);
  if (st == SD_ETOL) {
    fprintf(stderr, "softdrop: validate: the real-space solve did not reach --tol %.2e (estimate %.2e): the differences above are not a check\n",
            o->scene.tol, r.error_estimate);
    return EXIT_TOL;
  }
  return EXIT_OK;
}

int cli_validate(int argc, char **argv, int first)
{
  cli_options o;
  const char *against = NULL;
  /* --against is validate's own option; the rest are solve's */
  char **args = malloc((argc + 1) * sizeof(char *));
  int na = 0;
  for (int i = 0; i < argc; i++) {
    if (i >= first && !strcmp(argv[i], "--against")) {
      if (i + 1 >= argc) {
        fprintf(stderr, "softdrop: --against needs a file name\n");
        free(args);
        return EXIT_INPUT;
      }
      against = argv[++i];
      continue;
    }
    args[na++] = argv[i];
  }
  int done, rc0 = cli_setup(na, args, first, "validate", &o, &done);
  free(args);
  if (done)
    return rc0;
  char msg[1024];
  /* the real-space column is the real-space method at the given R,
   * whatever --method and --fixed-volume say */
  o.scene.method = SD_METHOD_BIE;
  o.scene.fixed_volume = 0;
  if (against)
    return against_file(&o, against);
  if (o.scene.young_deg != 90.0 || o.scene.nonlinear) {
    /* the transform needs one solid tension on the whole surface and the
     * linear model: say so, and set the scene beside its limits instead */
    sd_result b;
    int sb = sd_solve_scene(&o.scene, &b);
    double Gw, Gd;
    sd_scene_tensions(&o.scene, &Gw, &Gd);
    printf("# softdrop validate: the Fourier (or Hankel) reference does not apply here:\n");
    if (o.scene.young_deg != 90.0)
      printf("#   --young %g: gamma_SV != gamma_SL, the solid tension jumps at the contact line\n", o.scene.young_deg);
    if (o.scene.nonlinear)
      printf("#   --nonlinear: the exact solid-tension term is not linear in h\n");
    printf("# the real-space result, then the limits it must approach (make check tests them):\n");
    cli_print_result(stdout, &o, &b);
    /* rigid limit S/A -> 0: Young's law; soft limit S -> inf: the lens */
    double ty = acos(Gd - Gw);
    double cl = (Gd * Gd + 1.0 - Gw * Gw) / (2.0 * Gd);
    printf("limit                          theta (deg)      theta_SL (deg)   this scene: theta - limit\n");
    printf("Young (S/A -> 0)               %-16.10f -                %+.3e\n", ty * DEG, (b.theta - ty) * DEG);
    if (fabs(cl) <= 1.0) {
      double tl = acos(cl), tsl = asin(sin(tl) / Gw);
      printf("lens, exact (S -> inf)         %-16.10f %-16.10f %+.3e\n", tl * DEG, tsl * DEG, (b.theta - tl) * DEG);
    } else {
      printf("lens, exact (S -> inf)         none: (G_SV^2 + 1 - G_SL^2) / (2 G_SV) = %g is outside [-1, 1]\n", cl);
    }
    if (sb == SD_ETOL) {
      fprintf(stderr, "softdrop: validate: the real-space solve did not reach --tol %.2e (estimate %.2e)\n",
              o.scene.tol, b.error_estimate);
      return EXIT_TOL;
    }
    if (sb != SD_SUCCESS) {
      fprintf(stderr, "softdrop: real-space solve failed: %s%s%s\n", sd_strerror(sb),
              b.stage ? ", in the " : "", b.stage ? b.stage : "");
      return EXIT_TOL;
    }
    return EXIT_OK;
  }
  size_t n;
  double L;
  int axi = o.scene.geometry == SD_GEOMETRY_AXI;
  int fft_ok = 0;
  if (axi)
    snprintf(msg, sizeof msg, "2D only; the axisymmetric reference is the Hankel transform, in the quadrature column");
  else
    fft_ok = cli_fft_grid(&o, &n, &L, msg, sizeof msg) == 0;
  sd_result b, f;
  int sb = sd_solve_scene(&o.scene, &b);
  if (sb != SD_SUCCESS && sb != SD_ETOL) {
    fprintf(stderr, "softdrop: real-space solve failed: %s\n", sd_strerror(sb));
    return EXIT_TOL;
  }
  int sf = -1;
  if (fft_ok)
    sf = sd_fft_solve_scene(&o.scene, strcmp(o.fft_far_field, "none") != 0, n, L, &f);
  double q0, q1, qw, qd;
  sd_scene sc = o.scene;
  int sq = sc.softness <= 0 ? -1 : axi ? sd_hankel_point_values(&sc, &q0, &q1, &qw, &qd)
                                      : sd_fourier_point_values(&sc, &q0, &q1, &qw, &qd);
  /* the quadrature's own accuracy: QAWF on the 2D transform loses digits to
   * the Gaussian cut-off for A > 0; the Hankel tail is taken analytically */
  double s = sin(b.theta), A = o.scene.width;
  /* the Hankel tail takes the Gaussian cut-off on pieces (1e-15 measured
   * for A from 1e-12 to 1e-2) */
  double qest = axi ? 1e-12 : (A > 0 ? 1e-8 : 1e-11);
  printf("# softdrop validate: %s, S = %g, c = %g, A = %g, tol = %g\n", axi ? "axisymmetric" : "2D",
         sc.softness, sc.gamma_ratio, sc.width, sc.tol);
  int layer = isfinite(sc.thickness);
  if (layer)
    printf("# layer of thickness %.17g on a rigid base: h0 compared relative to the larger height\n",
           sc.thickness);
  if (fft_ok && (sf == SD_SUCCESS || sf == SD_ETOL))
    printf("# bie: %zu unknowns, %.3f s, estimate %.2e | fft: N = 2^%.0f, L = %g, far field %s, %.3f s, estimate %.2e | quadrature (QAWF), estimate %.0e\n",
           b.unknowns, b.seconds, b.error_estimate, log2((double)n), L, o.fft_far_field, f.seconds, f.error_estimate, qest);
  else
    printf("# bie: %zu unknowns, %.3f s, estimate %.2e | fft: not run (%s) | quadrature (%s), estimate %.0e\n",
           b.unknowns, b.seconds, b.error_estimate, fft_ok ? "failed" : msg, axi ? "Hankel" : "QAWF", qest);
  printf("%-10s %22s %22s %22s %10s %10s\n", "quantity", "bie", "fft", "quadrature", "bie-fft", "bie-quad");
  struct { const char *name; double vb, vf, vq; int angle, hasq; } rows[] = {
    {"theta", b.theta, f.theta, NAN, 1, 0},
    {"theta_sl", b.theta_sl, f.theta_sl, sc.width == 0 && sq == 0 ? atan(s * qw) : NAN, 1, sc.width == 0},
    {"theta_sv", b.theta_sv, f.theta_sv, sc.width == 0 && sq == 0 ? -atan(s * qd) : NAN, 1, sc.width == 0},
    {"epsilon", b.epsilon, f.epsilon, NAN, 1, 0},
    {"h0", b.h0, f.h0, sq == 0 ? s * q0 : NAN, 0, 1},
    {"h1", b.h1, f.h1, sq == 0 ? s * q1 : NAN, 0, 1},
  };
  int fail = 0;
  const char *bad = NULL;
  int have_f = fft_ok && (sf == SD_SUCCESS || sf == SD_ETOL);
  for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    double k = rows[i].angle ? DEG : 1.0;
    double df = have_f ? (rows[i].angle ? fabs(rows[i].vb - rows[i].vf) : rel(rows[i].vb, rows[i].vf)) : NAN;
    double dq = rows[i].hasq && sq == 0 ? (rows[i].angle ? fabs(rows[i].vb - rows[i].vq) : rel(rows[i].vb, rows[i].vq)) : NAN;
    if (layer && !strcmp(rows[i].name, "h0")) {
      /* a thin film's h(0) vanishes: relative to the larger height, as
       * the estimates count it */
      double hm = fmax(fabs(b.h0), fabs(b.h1));
      df = have_f ? fabs(b.h0 - f.h0) / hm : NAN;
      dq = sq == 0 ? fabs(b.h0 - s * q0) / hm : NAN;
    }
    char bf[32] = "-", bq[32] = "-", vf[32] = "-", vq[32] = "-";
    if (have_f) { snprintf(bf, sizeof bf, "%.2e", df); snprintf(vf, sizeof vf, "%.15g", rows[i].vf * k); }
    if (rows[i].hasq && sq == 0) { snprintf(bq, sizeof bq, "%.2e", dq); snprintf(vq, sizeof vq, "%.15g", rows[i].vq * k); }
    printf("%-10s %22.15g %22s %22s %10s %10s\n", rows[i].name, rows[i].vb * k, vf, vq, bf, bq);
    /* an angle's difference in radians, a height's relative: as the estimates */
    /* (written so that a NaN, in a value or an estimate, disagrees) */
    int cq = rows[i].hasq && sq == 0;
    if (have_f && !(df <= 2.0 * (b.error_estimate + f.error_estimate) + 1e-14)) { fail = 1; if (!bad) bad = rows[i].name; }
    if (cq && !(dq <= 2.0 * (b.error_estimate + qest) + 1e-14)) { fail = 1; if (!bad) bad = rows[i].name; }
  }
  printf("(angles in degrees; differences: angles in radians, heights relative)\n");
  if (sc.softness > 0 && sq != 0)
    printf("# quadrature: %s\n", sd_strerror(sq));
  if (fail) {
    fprintf(stderr, "softdrop: validate: the methods disagree beyond their estimates in %s\n", bad);
    return EXIT_TOL;
  }
  /* agreement within estimates larger than --tol checks nothing */
  if (sb == SD_ETOL || (have_f && sf == SD_ETOL)) {
    fprintf(stderr, "softdrop: validate: %s did not reach --tol %.2e (estimate %.2e): agreement within that estimate is no check\n",
            sb == SD_ETOL ? "the real-space solve" : "the Fourier solve", sc.tol,
            sb == SD_ETOL ? b.error_estimate : f.error_estimate);
    return EXIT_TOL;
  }
  /* agreement with no reference compared checks nothing either */
  if (!have_f && sq != 0 && sc.softness > 0) {
    if (axi)
      fprintf(stderr, "softdrop: validate: the Hankel quadrature, the axisymmetric reference, could not be had for this scene (%s): nothing was compared\n",
              sd_strerror(sq));
    else
      fprintf(stderr, "softdrop: validate: neither the Fourier solve nor the QAWF quadrature could be had for this scene (%s): nothing was compared\n",
              sd_strerror(sq));
    return EXIT_TOL;
  }
  printf("agree within the combined error estimates\n");
  return EXIT_OK;
}
