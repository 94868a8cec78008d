/* check.h: a tiny test harness: each check prints one line and counts;
 * the program's exit status is 1 on any failure (0 = pass).  A check that
 * cannot run says so (check_skip, counted and printed as "skip"); a check
 * that only restates what the code builds in is a sanity check
 * (check_sanity: printed "sanity:", counted apart from the passed checks,
 * which are the evidence; a failed one still fails). */
#ifndef SD_CHECK_H
#define SD_CHECK_H
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int check_failed, check_passed, check_skipped, check_sane;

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

/* a check that could not be made: its reason, counted as skipped */
static inline void check_skip(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  printf("skip: ");
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
  check_skipped++;
}

/* a sanity check: true by construction of the code when it works, so no
 * evidence of accuracy; counted apart */
static inline void check_sanity(int cond, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  printf("%s: sanity: ", cond ? "ok  " : "FAIL");
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
  if (cond) check_sane++; else check_failed++;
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
  printf("%d passed, %d failed, %d skipped, %d sanity checks passed\n", check_passed,
         check_failed, check_skipped, check_sane);
  return check_failed ? 1 : 0;
}
#endif
