/* util.h: the bottom layer of the library (util.c): nothing of softdrop's
 * below it.  Not installed. */
#ifndef SD_UTIL_H
#define SD_UTIL_H
#include <gsl/gsl_errno.h>

double sd_clock(void); /* monotonic seconds */

/* GSL's error handler off for the span of a call that wants GSL's failures
 * as status codes (the entry points, and the internal ones the command
 * line and the tests call directly); the caller's handler back at its end:
 *     gsl_error_handler_t *h = sd_gsl_quiet_begin(); ... sd_gsl_quiet_end(h);
 * The handler is one for the whole process: never inside a parallel
 * region, and see softdrop.h on threads. */
gsl_error_handler_t *sd_gsl_quiet_begin(void);
void sd_gsl_quiet_end(gsl_error_handler_t *caller);

/* Where a solve's time went, like SuiteSparse's Info arrays: the caller
 * owns it and passes it in, the numerical routines only mark where a
 * phase begins and ends (sd_stats_begin, sd_stats_end), and the clock is
 * read here.  Every function takes NULL (nothing recorded). */
enum { SD_STAT_ASSEMBLY, SD_STAT_FACTOR, SD_STAT_PHASES };
typedef struct {
  double seconds[SD_STAT_PHASES]; /* per phase, summed over its calls */
  double mark;                    /* the clock when the open phase began */
} sd_stats;
void sd_stats_reset(sd_stats *st);            /* every phase to 0 */
void sd_stats_begin(sd_stats *st);            /* a phase begins now */
void sd_stats_end(sd_stats *st, int phase);   /* ... and ends: its time added */
#endif
