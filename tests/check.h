/* check.h: a tiny test harness: each check prints one line and counts;
 * the program's exit status is the number of failures (0 = pass). */
#ifndef SD_CHECK_H
#define SD_CHECK_H
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int check_failed, check_passed;

/* |value - ref| <= rel |ref| + abs */
static inline void check_close(double value, double ref, double rel, double abs,
                        const char *fmt, ...)
{
  double err = fabs(value - ref);
  int ok = isfinite(value) && err <= rel * fabs(ref) + abs;
  va_list ap;
  va_start(ap, fmt);
  printf("%s: ", ok ? "ok  " : "FAIL");
  vprintf(fmt, ap);
  va_end(ap);
  printf(": %.15g vs %.15g (err %.2e, allowed %.2e)\n", value, ref, err,
         rel * fabs(ref) + abs);
  if (ok) check_passed++; else check_failed++;
}

static inline void check_true(int cond, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  printf("%s: ", cond ? "ok  " : "FAIL");
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
  if (cond) check_passed++; else check_failed++;
}

/* the scene most checks start from: defaults, then the four numbers */
#ifdef SOFTDROP_H
static inline sd_scene test_scene(sd_geometry geometry, double S, double c,
                                  double A, double tol)
{
  sd_scene sc;
  sd_scene_set_default(&sc);
  sc.geometry = geometry;
  sc.softness = S;
  sc.gamma_ratio = c;
  sc.width = A;
  sc.tol = tol;
  return sc;
}
#endif

static inline int check_summary(void)
{
  printf("%d passed, %d failed\n", check_passed, check_failed);
  return check_failed ? 1 : 0;
}
#endif
