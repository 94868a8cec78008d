/* util.h: the bottom layer of the library (util.c): nothing of softdrop's
 * below it.  Not installed. */
#ifndef SD_UTIL_H
#define SD_UTIL_H
double sd_clock(void); /* monotonic seconds */
#endif
