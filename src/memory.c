/* memory.c: the address space left under a limit (ulimit -v, RLIMIT_AS).
 *
 * Under such a limit an allocation inside a linked library can fail in a
 * way that is not reported: OpenBLAS maps a buffer on the first BLAS call
 * on the first level-3 call of a thread (the address space grows by
 * 131 MB at the first dgetrf, measured, with OPENBLAS_NUM_THREADS=1 as
 * with 2) and keeps it; when that allocation fails its blas_memory_alloc
 * retries for ever.  libgomp exits the process when it cannot create a
 * thread.  So the library checks the headroom itself: a linear solve
 * needs its own matrices and, the first time in a thread, the buffer
 * free; a parallel region also a stack and a malloc arena per thread; it
 * returns SD_ENOMEM, or runs the region serially, when they do not fit.
 * Without a limit nothing is refused here: mmap then does not fail this
 * way (the kernel overcommits), and malloc failures are checked where
 * they happen.  The thresholds keep a margin over what was measured. */
#include <stdio.h>
#include <sys/resource.h>
#include <unistd.h>
#include "softdrop.h"
#include "internal.h"

#define MB 1048576.0
/* OpenBLAS's buffer: 128 MB + 4 KB (blas_memory_alloc asks malloc for
 * 134221824 bytes in dgetrf, measured), kept for the later calls of the
 * same thread; a thread's first solve needs it free, with a margin */
#define BLAS_BUFFER (144.0 * MB)
static _Thread_local int blas_mapped = 0;
/* a thread: its 8 MB stack and the 64 MB malloc arena it reserves */
#define THREAD_COST (80.0 * MB)

double sd_address_headroom(void)
{
  struct rlimit rl;
  if (getrlimit(RLIMIT_AS, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY)
    return 1e300;
  FILE *f = fopen("/proc/self/statm", "r");
  unsigned long pages = 0;
  long psize = sysconf(_SC_PAGESIZE);
  if (!f)
    return 1e300;
  int ok = fscanf(f, "%lu", &pages) == 1;
  fclose(f);
  if (!ok || psize <= 0)
    return 1e300;
  return (double)rl.rlim_cur - (double)pages * (double)psize;
}

int sd_blas_reserve(double bytes)
{
  double need = bytes + (blas_mapped ? 0.0 : BLAS_BUFFER);
  return sd_address_headroom() >= need ? SD_SUCCESS : SD_ENOMEM;
}

void sd_blas_mapped(void)
{
  blas_mapped = 1;
}

int sd_threads_fit(int nthreads)
{
  return sd_address_headroom() >= nthreads * THREAD_COST + (blas_mapped ? 0.0 : BLAS_BUFFER);
}
