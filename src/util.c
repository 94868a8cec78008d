/* util.c: the bottom layer: the monotonic clock, the stats record
 * (sd_stats) through which the numerical routines report the time of
 * their phases without reading a clock themselves, and the scope in which
 * GSL's error handler is off (sd_gsl_quiet_begin, sd_gsl_quiet_end). */
#include <time.h>
#include "util.h"

double sd_clock(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void sd_stats_reset(sd_stats *st)
{
  if (!st)
    return;
  for (int i = 0; i < SD_STAT_PHASES; i++)
    st->seconds[i] = 0.0;
  st->mark = 0.0;
}

void sd_stats_begin(sd_stats *st)
{
  if (st)
    st->mark = sd_clock();
}

void sd_stats_end(sd_stats *st, int phase)
{
  if (st && phase >= 0 && phase < SD_STAT_PHASES)
    st->seconds[phase] += sd_clock() - st->mark;
}

gsl_error_handler_t *sd_gsl_quiet_begin(void)
{
  return gsl_set_error_handler_off();
}

void sd_gsl_quiet_end(gsl_error_handler_t *caller)
{
  gsl_set_error_handler(caller);
}
