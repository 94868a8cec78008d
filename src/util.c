/* util.c: the bottom layer: a monotonic clock for the timings the
 * solves report. */
#include <time.h>
#include "util.h"

double sd_clock(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

