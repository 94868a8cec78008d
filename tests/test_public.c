/* test_public.c: the public interface (softdrop.h alone, nothing of the
 * internals) through the shared library: profile arrays that the caller
 * frees, a sweep equal to its scenes solved one by one, the messages of
 * bad input, the version; scenes solved in several threads at once, as
 * the header allows, give the numbers they give alone. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>
#include <gsl/gsl_errno.h>
#include <softdrop.h>
#include "check.h"

struct job { sd_scene scene; sd_result result; int status; };

static void *solve_job(void *arg)
{
  struct job *j = arg;
  j->status = sd_solve_scene(&j->scene, &j->result);
  return NULL;
}

/* four scenes (two real-space, two Fourier: FFTW's planner) at once */
static void concurrent_solves(void)
{
  enum { NJ = 4 };
  struct job jobs[NJ], alone[NJ];
  for (int i = 0; i < NJ; i++) {
    sd_scene_set_default(&jobs[i].scene);
    if (i < 2) {
      jobs[i].scene.softness = i ? 0.5 : 1e-2;
      jobs[i].scene.geometry = i ? SD_GEOMETRY_AXI : SD_GEOMETRY_2D;
    } else {
      jobs[i].scene.method = SD_METHOD_FFT;
      jobs[i].scene.width = 0.05;
      jobs[i].scene.tol = 1e-3;
      jobs[i].scene.softness = i == 2 ? 1.0 : 0.1;
    }
    alone[i] = jobs[i];
    solve_job(&alone[i]);
  }
  /* the header: a program calling from several threads switches GSL's
   * handler off itself */
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  pthread_t t[NJ];
  int started = 0;
  for (int i = 0; i < NJ; i++)
    started += pthread_create(&t[i], NULL, solve_job, &jobs[i]) == 0;
  for (int i = 0; i < NJ; i++)
    pthread_join(t[i], NULL);
  gsl_set_error_handler(old);
  check_true(started == NJ, "%d threads started", started);
  for (int i = 0; i < NJ; i++) {
    const sd_result *a = &jobs[i].result, *b = &alone[i].result;
    check_true(jobs[i].status == alone[i].status &&
               (jobs[i].status == SD_SUCCESS || jobs[i].status == SD_ETOL),
               "scene %d in a thread: status %d as alone", i, jobs[i].status);
    check_close(a->theta, b->theta, 1e-12, 0.0, "scene %d in a thread: theta as alone", i);
    check_close(a->h1, b->h1, 1e-10, 1e-18, "scene %d in a thread: h1 as alone", i);
    check_close(a->F_el, b->F_el, 1e-10, 1e-18, "scene %d in a thread: F_el as alone", i);
  }
}

int main(void)
{
  sd_scene s;
  sd_result r, r1;
  sd_scene_set_default(&s);
  s.softness = 1e-2;

  const char *v = sd_version();
  int dots = 0, digits = 1;
  for (const char *c = v; *c; c++)
    if (*c == '.') dots++; else if (*c < '0' || *c > '9') digits = 0;
  check_true(dots == 2 && digits, "sd_version is MAJOR.MINOR.PATCH: '%s'", v);

  /* the threading control: its range, and numbers that do not depend on it */
  check_true(sd_set_threads(-1) == SD_EINVAL && sd_set_threads(SD_THREADS_MAX + 1) == SD_EINVAL,
             "sd_set_threads refuses -1 and SD_THREADS_MAX + 1");
  /* a system of 2068 rows, above the 2000 from which the rows run in
   * parallel: the same numbers to the last bit on one thread or two */
  sd_scene big = s;
  big.softness = 1e8;
  big.width = 1e-8;
  big.tol = 1e-12;
  big.compression = SD_COMPRESSION_OFF;
  check_true(sd_set_threads(1) == SD_SUCCESS, "sd_set_threads(1) succeeds");
  int stb = sd_solve_scene(&big, &r);
  check_true(sd_set_threads(2) == SD_SUCCESS && sd_set_threads(0) == SD_SUCCESS,
             "sd_set_threads(2) and (0) succeed");
  int stb1 = sd_solve_scene(&big, &r1);
  check_true(stb == stb1 && r.unknowns >= 2000 && r.h0 == r1.h0 && r.h1 == r1.h1 &&
                 r.theta == r1.theta && r.theta_sl == r1.theta_sl && r.theta_sv == r1.theta_sv,
             "one thread or two (%zu rows, status %d): the same h(0), h(1) and angles to the last bit",
             r.unknowns, stb);
  sd_set_threads(1);

  /* the profile: the scene's numbers, and arrays that belong to the caller */
  size_t n;
  double *x, *h, *hp, *H;
  int st = sd_solve_profile(&s, &r, &n, &x, &h, &hp, &H);
  int st1 = sd_solve_scene(&s, &r1);
  check_true(st == SD_SUCCESS && st1 == SD_SUCCESS && n > 100,
             "sd_solve_profile succeeds with %zu points (%s)", n, r.message);
  check_true(r.theta == r1.theta && r.h0 == r1.h0 && r.h1 == r1.h1,
             "its result is sd_solve_scene's, to the bit (theta %.17g)", r.theta);
  if (st == SD_SUCCESS && n > 2) {
    size_t i1 = n, bad_order = 0, bad_H = 0;
    for (size_t i = 0; i < n; i++) {
      if (i > 0 && !(x[i] > x[i - 1])) bad_order++;
      if (x[i] == 1.0) i1 = i;
      if ((x[i] <= 1.0) != isfinite(H[i])) bad_H++;
    }
    check_true(bad_order == 0 && x[0] == 0.0, "x increases from 0 to %g", x[n - 1]);
    check_true(bad_H == 0, "H is finite on the wet side x <= 1 and NaN beyond");
    check_true(i1 < n, "the contact line x = 1 is a point");
    if (i1 < n) {
      check_close(h[i1], r.h1, 1e-9, 1e-15, "h(1) of the profile against the result's h1");
      check_close(H[i1], r.h1, 1e-9, 1e-15, "the liquid meets the solid at x = 1: H(1) = h1");
    }
    check_close(h[0], r.h0, 1e-9, 1e-15, "h(0) of the profile against the result's h0");
    /* h' against the second-order differences of h (uneven spacing) where
     * the profile is smooth (x < 0.9) */
    double worst = 0.0, scale = 0.0;
    for (size_t i = 1; i + 1 < n && x[i + 1] < 0.9; i++) {
      double dl = x[i] - x[i - 1], dr = x[i + 1] - x[i];
      double d = (dl * dl * (h[i + 1] - h[i]) + dr * dr * (h[i] - h[i - 1])) /
                 (dl * dr * (dl + dr));
      worst = fmax(worst, fabs(d - hp[i]));
      scale = fmax(scale, fabs(hp[i]));
    }
    check_true(scale > 0.0 && worst < 3e-3 * scale,
               "h' agrees with the differences of h on x < 0.9 (%.2e of %.2e)", worst, scale);
  }
  sd_free(x);
  free(h);
  free(hp);
  free(H);

  /* the Fourier method's profile: its result sd_solve_scene's, h(0) and
   * h(1) at the grid points x = 0 and 1 the result's; none for A = 0 */
  sd_scene f = s;
  f.method = SD_METHOD_FFT;
  f.tol = 1e-4;
  if (f.width == 0.0)
    f.width = 1e-2;
  st = sd_solve_profile(&f, &r, &n, &x, &h, &hp, &H);
  st1 = sd_solve_scene(&f, &r1);
  check_true((st == SD_SUCCESS || st == SD_ETOL) && st == st1 && n > 100 && x && h && hp && H,
             "a profile from the Fourier method: %s, %zu points (%s)", sd_strerror(st), n, r.message);
  if (n > 0) {
    check_true(r.theta == r1.theta && r.h0 == r1.h0 && r.h1 == r1.h1,
               "fft: its result is sd_solve_scene's, to the bit (theta %.17g)", r.theta);
    size_t i1 = n;
    for (size_t i = 0; i < n; i++)
      if (x[i] == 1.0) i1 = i;
    check_true(x[0] == 0.0 && i1 < n && h[0] == r.h0 && h[i1] == r.h1,
               "fft: h(0) and h(1) of the profile are the result's (grid points)");
  }
  sd_free(x);
  free(h);
  free(hp);
  free(H);
  f.width = 0.0;
  st = sd_solve_profile(&f, &r, &n, &x, &h, &hp, &H);
  check_true(st == SD_ENOTIMPL && n == 0 && !x && !h && !hp && !H && r.message[0],
             "no profile from the Fourier method at A = 0: %s (%s)", sd_strerror(st), r.message);

  /* a sweep: each result is that scene's, in order */
  double vals[3] = { 1e-3, 1e-1, 10.0 };
  sd_result rs[3];
  int sts[3];
  st = sd_sweep(&s, "softness", 3, vals, rs, sts);
  check_true(st == SD_SUCCESS, "sd_sweep over softness succeeds (%s)", sd_strerror(st));
  for (int i = 0; i < 3; i++) {
    sd_scene p = s;
    p.softness = vals[i];
    int sp = sd_solve_scene(&p, &r);
    check_true(sp == sts[i] && r.theta == rs[i].theta && r.h1 == rs[i].h1 && r.F_el == rs[i].F_el,
               "sweep point %d (softness %g) equals its scene solved alone: theta %.17g", i, vals[i],
               rs[i].theta);
  }
  check_true(rs[0].theta > rs[1].theta && rs[1].theta > rs[2].theta,
             "the angle falls as the solid softens (%.6f > %.6f > %.6f rad)", rs[0].theta,
             rs[1].theta, rs[2].theta);
  double yv[2] = { 60.0, 200.0 };
  st = sd_sweep(&s, "young", 2, yv, rs, sts);
  check_true(st == SD_EINVAL && sts[0] == SD_SUCCESS && sts[1] == SD_EINVAL,
             "a sweep with a bad point reports it and solves the rest (%d, %d)", sts[0], sts[1]);
  check_true(!strcmp(rs[1].message, "--young must be in (0, 180) degrees, got 200"),
             "its message is the command line's: '%s'", rs[1].message);
  st = sd_sweep(&s, "colour", 1, yv, rs, NULL);
  check_true(st == SD_EINVAL && strstr(rs[0].message, "--vary must be one of") && isnan(rs[0].theta),
             "an unknown sweep name: %s", rs[0].message);

  /* bad input: SD_EINVAL and sd_scene_check's message */
  sd_scene b = s;
  b.softness = -1;
  char msg[SD_MESSAGE_MAX];
  int sc = sd_scene_check(&b, msg, sizeof msg);
  st = sd_solve_scene(&b, &r);
  check_true(sc == SD_EINVAL && st == SD_EINVAL && !strcmp(msg, r.message) &&
             !strcmp(msg, "--softness must be 0 or in [1e-12, 1e8], got -1"),
             "bad softness: '%s'", r.message);
  check_true(isnan(r.theta) && isnan(r.h1), "a refused scene reports no numbers");
  check_true(!strcmp(sd_strerror(SD_ETOL), "tolerance not reached"), "sd_strerror(SD_ETOL)");

  concurrent_solves();
  return check_summary();
}
