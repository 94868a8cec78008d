/* test_library.c: the library called the way another program calls it
 * (softdrop.h only, doc/interface.md "Library"):
 *  - bad scenes come back as SD_EINVAL with the command line's one-line
 *    message (sd_scene_check's text), never as numbers or "singular";
 *  - combinations no method implements come back as SD_ENOTIMPL with the
 *    command line's message;
 *  - the scene's method and fixed_volume are honoured: --method fft
 *    through sd_solve_scene is the Fourier method (the same numbers as
 *    sd_fft_solve_scene on the automatic grid, and within the two
 *    estimates of the real-space method, an independent route), and
 *    fixed_volume holds the volume;
 *  - every field of sd_result is set by every call (the struct is filled
 *    with a byte pattern first; no field may keep it);
 *  - a caller's own GSL error handler is untouched: installed before, it
 *    is never called by the library (whose GSL failures come back as
 *    codes) and is still the handler after each call. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_log.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

static int handler_calls;
static void counting_handler(const char *reason, const char *file, int line, int err)
{
  (void)reason; (void)file; (void)line; (void)err;
  handler_calls++;
}

/* the handler in place now, without changing it */
static gsl_error_handler_t *current_handler(void)
{
  gsl_error_handler_t *h = gsl_set_error_handler(NULL);
  gsl_set_error_handler(h);
  return h;
}

#define PATTERN 0xA5
static void poison(sd_result *r) { memset(r, PATTERN, sizeof *r); }

static int kept_pattern(const void *field, size_t n)
{
  unsigned char p[16];
  memset(p, PATTERN, sizeof p);
  return memcmp(field, p, n) == 0;
}

/* every field of r was written (none keeps the pattern), and the message
 * is a terminated string */
static void all_set(const sd_result *r, const char *what)
{
  const char *bad = NULL;
#define F(x) if (!bad && kept_pattern(&r->x, sizeof r->x)) bad = #x
  F(theta); F(theta_sl); F(theta_sv); F(theta_s); F(epsilon); F(h0); F(h1);
  F(F_el); F(F_S); F(F_gamma); F(area); F(volume); F(unknowns); F(nodes);
  F(seconds); F(error_estimate); F(rcond); F(ferr); F(nonzeros); F(u_wet);
  F(u_dry); F(seconds_assembly); F(seconds_factor); F(R_over_R0); F(dF_el);
  F(dF_S); F(dF_gamma); F(dF_total); F(newton_iterations); F(newton_total);
  F(stage);
#undef F
  if (!bad && !memchr(r->message, '\0', sizeof r->message))
    bad = "message (not terminated)";
  check_true(!bad, "%s: every field of sd_result set%s%s", what, bad ? ", not " : "",
             bad ? bad : "");
}

/* a bad scene: SD_EINVAL, sd_scene_check's message, no numbers */
static void bad_scene(sd_scene sc, const char *option, const char *what)
{
  char want[SD_MESSAGE_MAX];
  int cst = sd_scene_check(&sc, want, sizeof want);
  sd_result r;
  poison(&r);
  handler_calls = 0;
  int st = sd_solve_scene(&sc, &r);
  check_true(st == SD_EINVAL && cst == SD_EINVAL && !strcmp(r.message, want) &&
                 strstr(r.message, option) != NULL,
             "%s: SD_EINVAL (got %d: %s) with the message of the command line '%s'", what, st,
             sd_strerror(st), r.message);
  check_true(isnan(r.theta) && isnan(r.h1) && isnan(r.error_estimate),
             "%s: no numbers (theta %g, h1 %g, estimate %g)", what, r.theta, r.h1, r.error_estimate);
  all_set(&r, what);
  check_true(handler_calls == 0 && current_handler() == counting_handler,
             "%s: the caller's GSL handler stays in place and uncalled", what);
  /* the other entry points that take a scene */
  sd_result q;
  poison(&q);
  int sf = sd_solve_fixed_volume(&sc, &q);
  check_true(sf == SD_EINVAL && !strcmp(q.message, want), "%s: sd_solve_fixed_volume says SD_EINVAL too (%d)", what, sf);
  all_set(&q, "  sd_solve_fixed_volume");
  if (sc.geometry == SD_GEOMETRY_2D) {
    poison(&q);
    sd_scene s2 = sc;
    s2.method = SD_METHOD_FFT;
    int sp = sd_fft_solve_scene(&s2, 1, 1 << 12, 8.0, &q);
    check_true(sp == SD_EINVAL, "%s: sd_fft_solve_scene says SD_EINVAL too (%d: %s)", what, sp, q.message);
    all_set(&q, "  sd_fft_solve_scene");
  }
}

static void unsupported(sd_scene sc, const char *needle, const char *what)
{
  sd_result r;
  poison(&r);
  int st = sd_solve_scene(&sc, &r);
  check_true(st == SD_ENOTIMPL && strstr(r.message, needle) &&
                 strstr(r.message, "is not available in this version of softdrop"),
             "%s: SD_ENOTIMPL (got %d) with the command line's message '%s'", what, st, r.message);
  all_set(&r, what);
}

/* a good scene through sd_solve_scene: status, every field, finiteness of
 * what the command line prints, the handler */
static int good(sd_scene sc, sd_result *r, const char *what)
{
  poison(r);
  handler_calls = 0;
  int st = sd_solve_scene(&sc, r);
  int axi = sc.geometry == SD_GEOMETRY_AXI;
  double v[] = {r->theta, r->theta_sl, r->theta_sv, r->theta_s, r->epsilon, r->h0, r->h1,
                r->F_el, r->F_S, r->F_gamma, axi ? r->volume : r->area, r->error_estimate,
                r->rcond, r->ferr, r->seconds, r->seconds_assembly, r->seconds_factor};
  int finite = 1;
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
    finite &= isfinite(v[i]);
  check_true((st == SD_SUCCESS && r->message[0] == '\0') || (st == SD_ETOL && r->message[0]),
             "%s: status %d (%s), message '%s'", what, st, sd_strerror(st), r->message);
  check_true(finite, "%s: every printed number finite", what);
  all_set(r, what);
  check_true(handler_calls == 0 && current_handler() == counting_handler,
             "%s: the caller's GSL handler (%d calls) is in place after the call", what, handler_calls);
  return st;
}

int main(void)
{
  gsl_set_error_handler(counting_handler);
  /* bad scenes */
  sd_scene sc = test_scene(SD_GEOMETRY_2D, -1.0, 0.1, 1e-3, 1e-6);
  bad_scene(sc, "--softness", "S = -1");
  sc = test_scene(SD_GEOMETRY_2D, 1.0, 0.1, -1e-5, 1e-6);
  bad_scene(sc, "--width", "A = -1e-5");
  sc = test_scene(SD_GEOMETRY_2D, 1.0, 0.0, 1e-3, 1e-6);
  bad_scene(sc, "--gamma-ratio", "c = 0");
  sc = test_scene(SD_GEOMETRY_AXI, 1.0, 0.1, 1e-3, NAN);
  bad_scene(sc, "--tol", "axi tol = NaN");
  sc = test_scene(SD_GEOMETRY_2D, 1.0, 0.1, 1e-3, 1e-6);
  sc.young_deg = 180.0;
  bad_scene(sc, "--young", "young = 180");
  sc = test_scene(SD_GEOMETRY_2D, 1.0, 0.1, 1e-3, 1e-6);
  sc.geometry = (sd_geometry)7;
  bad_scene(sc, "--geometry", "geometry 7");
  sc = test_scene(SD_GEOMETRY_2D, 1.0, 0.1, 1e-3, 1e-6);
  sc.assembly = (sd_assembly)9;
  bad_scene(sc, "--assembly", "assembly 9");

  /* combinations no method implements */
  sc = test_scene(SD_GEOMETRY_AXI, 1e-2, 0.1, 1e-2, 1e-6);
  sc.method = SD_METHOD_FFT;
  unsupported(sc, "--geometry axi with --method fft", "axi with --method fft");
  sc = test_scene(SD_GEOMETRY_2D, 1e-2, 0.1, 1e-2, 1e-6);
  sc.method = SD_METHOD_FFT;
  sc.young_deg = 60.0;
  unsupported(sc, "--young other than 90 with --method fft", "--young with --method fft");
  sc.young_deg = 90.0;
  sc.nonlinear = 1;
  unsupported(sc, "--nonlinear with --method fft", "--nonlinear with --method fft");
  sc.nonlinear = 0;
  sc.fixed_volume = 1;
  unsupported(sc, "--fixed-volume with --method fft", "--fixed-volume with --method fft");

  /* the method is honoured: FFT through sd_solve_scene */
  {
    sd_scene sf = test_scene(SD_GEOMETRY_2D, 1e-2, 0.3, 1e-2, 1e-6), sb = sf;
    sf.method = SD_METHOD_FFT;
    sd_result rf, rb, rd;
    int st = good(sf, &rf, "--method fft via sd_solve_scene");
    size_t n;
    double L;
    sd_fft_grid_for_tol(&sf, 1, &n, &L);
    poison(&rd);
    int sd = sd_fft_solve_scene(&sf, 1, n, L, &rd);
    all_set(&rd, "sd_fft_solve_scene");
    check_true(st == sd && rf.theta == rd.theta && rf.h1 == rd.h1 && rf.unknowns == n,
               "--method fft via sd_solve_scene is sd_fft_solve_scene on the automatic grid (N = %zu; theta %.17g, %.17g)",
               n, rf.theta, rd.theta);
    good(sb, &rb, "--method bie, the same scene");
    double e = rf.error_estimate + rb.error_estimate;
    check_true(sd_result_distance(&rf, &rb, INFINITY) <= e,
               "fft and bie agree within their summed estimates: %.2e <= %.2e", sd_result_distance(&rf, &rb, INFINITY), e);
    sd_result rg;
    poison(&rg);
    int sg = sd_fft_solve_grid(&sf, 1 << 14, 16.0, 1, &rg);
    check_true(sg == SD_SUCCESS, "sd_fft_solve_grid: status %d", sg);
    all_set(&rg, "sd_fft_solve_grid");
    poison(&rg);
    sg = sd_fft_solve_scene(&sf, 1, 1002, 8.0, &rg);
    check_true(sg == SD_EINVAL && strstr(rg.message, "--grid"), "a grid of 1002 points: SD_EINVAL (%d: %s)", sg, rg.message);
  }
  /* fixed_volume is honoured */
  {
    sd_scene sv = test_scene(SD_GEOMETRY_2D, 1e-1, 0.5, 0.0, 1e-6);
    sv.fixed_volume = 1;
    sd_result r, q;
    good(sv, &r, "fixed_volume via sd_solve_scene");
    double rho = r.R_over_R0;
    check_close(rho * rho * r.area, M_PI / 2, 10 * sv.tol, 0, "fixed_volume: (R/R0)^2 area = pi/2 (R/R0 = %.10f)", rho);
    poison(&q);
    sd_solve_fixed_volume(&sv, &q);
    check_true(q.R_over_R0 == rho && q.dF_total == r.dF_total,
               "fixed_volume via sd_solve_scene is sd_solve_fixed_volume");
  }
  /* every field set on the other paths, and the handler, for scenes whose
   * internals meet GSL failures (roundoff in the axisymmetric quadratures,
   * brackets of the extremum searches) */
  {
    sd_result r;
    good(test_scene(SD_GEOMETRY_2D, 0.0, 0.1, 1e-3, 1e-6), &r, "rigid 2D");
    check_true(r.nodes == 0 && r.nonzeros == 0 && r.newton_iterations == 0 && isnan(r.R_over_R0) &&
                   r.theta == M_PI / 2 && r.h1 == 0.0,
               "rigid: nodes %zu, nonzeros %zu, Newton 0, no R/R0, theta 90, h1 0", r.nodes, r.nonzeros);
    good(test_scene(SD_GEOMETRY_AXI, 0.0, 0.1, 0.0, 1e-6), &r, "rigid axi");
    check_true(isnan(r.area) && r.volume == 2 * M_PI / 3, "rigid axi: the hemisphere, no area");
    good(test_scene(SD_GEOMETRY_2D, 1.0, 0.1, 1e-5, 1e-6), &r, "2D A = 1e-5");
    check_true(r.nodes >= r.unknowns && r.nonzeros > 0 && isnan(r.volume) && isnan(r.dF_total),
               "2D: nodes %zu >= unknowns %zu, nonzeros %zu, no volume, no dF", r.nodes, r.unknowns, r.nonzeros);
    good(test_scene(SD_GEOMETRY_AXI, 1.0, 0.1, 0.0, 1e-6), &r, "axi A = 0");
    sd_scene sy = test_scene(SD_GEOMETRY_2D, 1e-2, 0.1, 0.0, 1e-6);
    sy.young_deg = 60.0;
    good(sy, &r, "--young 60, A = 0");
    sd_scene sn = test_scene(SD_GEOMETRY_2D, 1.0, 0.5, 1e-3, 1e-6);
    sn.nonlinear = 1;
    good(sn, &r, "--nonlinear");
    check_true(r.newton_iterations > 0 && r.newton_total >= r.newton_iterations,
               "--nonlinear: Newton steps reported (%d first, %d in all)", r.newton_iterations, r.newton_total);
    /* sd_solve_on_mesh, the lower-level entry */
    sd_scene sm = test_scene(SD_GEOMETRY_2D, 1e-2, 0.1, 1e-3, 1e-6);
    sd_mesh_params par;
    sd_mesh_params_for_tol(sm.tol, &par);
    sd_mesh *m = sd_mesh_alloc(&sm, &par);
    poison(&r);
    int st = m ? sd_solve_on_mesh(&sm, m, &r, NULL, NULL) : SD_ENOMEM;
    check_true(st == SD_SUCCESS, "sd_solve_on_mesh: status %d", st);
    all_set(&r, "sd_solve_on_mesh");
    sd_mesh_free(m);
    /* the Fourier point values and theta alone */
    double h0, h1, mw, md, th;
    st = sd_fourier_point_values(&sm, &h0, &h1, &mw, &md);
    check_true(st == SD_SUCCESS && current_handler() == counting_handler && handler_calls == 0,
               "sd_fourier_point_values: status %d, the caller's handler in place", st);
    st = sd_theta_solve(0.1, NAN, 0.0, &th);
    check_true(st == SD_ENAN, "sd_theta_solve with a NaN slope: SD_ENAN (%d)", st);
    st = sd_theta_solve(0.1, 0.3, -0.2, &th);
    check_true(st == SD_SUCCESS && current_handler() == counting_handler, "sd_theta_solve: the caller's handler in place");
  }
  /* a workspace shared by a series of solves (sd_solve_scene_ws): every
   * scene's numbers bit for bit those of the scene solved alone, whatever
   * came before it: stiff scenes on one mesh (the cache's hits), softer
   * ones on their own, unequal tensions (a row's k from its side), the
   * axisymmetric rows, a scene met again after others */
  {
    sd_workspace *w = sd_workspace_alloc();
    check_true(w != NULL, "sd_workspace_alloc");
    struct { sd_geometry g; double S, c, A, young; } seq[] = {
      {SD_GEOMETRY_2D, 1e-6, 0.1, 1e-5, 90.0}, {SD_GEOMETRY_2D, 1e-4, 0.1, 1e-5, 90.0},
      {SD_GEOMETRY_2D, 1e-2, 0.1, 1e-5, 90.0}, {SD_GEOMETRY_2D, 3.0, 0.1, 1e-5, 90.0},
      {SD_GEOMETRY_2D, 1e-4, 0.5, 1e-3, 60.0}, {SD_GEOMETRY_2D, 2e-4, 0.5, 1e-3, 60.0},
      {SD_GEOMETRY_AXI, 1e-3, 0.1, 1e-4, 90.0}, {SD_GEOMETRY_AXI, 2e-3, 0.1, 1e-4, 90.0},
      {SD_GEOMETRY_2D, 1e-6, 0.1, 1e-5, 90.0}, {SD_GEOMETRY_2D, 0.0, 0.1, 1e-5, 90.0}};
    for (size_t i = 0; i < sizeof seq / sizeof seq[0]; i++) {
      sd_scene sc;
      sd_scene_set_default(&sc);
      sc.geometry = seq[i].g;
      sc.softness = seq[i].S;
      sc.gamma_ratio = seq[i].c;
      sc.width = seq[i].A;
      sc.young_deg = seq[i].young;
      sd_result a, b;
      int sa = sd_solve_scene_ws(&sc, &a, w), sb = sd_solve_scene(&sc, &b);
      check_true(sa == sb && a.theta == b.theta && a.theta_sl == b.theta_sl &&
                     a.theta_sv == b.theta_sv && a.h0 == b.h0 && a.h1 == b.h1 &&
                     a.F_el == b.F_el && a.error_estimate == b.error_estimate &&
                     a.unknowns == b.unknowns,
                 "workspace scene %zu (%s, S %g, c %g, A %g, young %g): the numbers of the "
                 "scene alone, bit for bit (h1 %.17g against %.17g)", i,
                 seq[i].g == SD_GEOMETRY_AXI ? "axi" : "2d", seq[i].S, seq[i].c, seq[i].A,
                 seq[i].young, a.h1, b.h1);
    }
    sd_scene sc;
    sd_scene_set_default(&sc);
    sd_result a, b;
    int sa = sd_solve_scene_ws(&sc, &a, NULL), sb = sd_solve_scene(&sc, &b);
    check_true(sa == sb && a.h1 == b.h1, "sd_solve_scene_ws without a workspace is sd_solve_scene");
    sd_workspace_free(w);
    sd_workspace_free(NULL);
  }
  /* and the handler still works for the caller: a GSL error now reaches it */
  handler_calls = 0;
  gsl_sf_result lr;
  gsl_sf_log_e(-1.0, &lr);
  check_true(handler_calls == 1, "the caller's handler is live after all the calls (%d call for log(-1))", handler_calls);
  return check_summary();
}
