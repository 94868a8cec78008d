/* dynload.c: FFTW, UMFPACK, LAPACK and BLAS loaded on first use.
 *
 * Only the Fourier method (spectral.c) calls FFTW and only the sparse path
 * (sparse.c, wherever the solve takes it) calls UMFPACK; linked eagerly,
 * the two and UMFPACK's SuiteSparse libraries were 11 of the command's 23
 * shared objects, whose loading and relocation every process paid before
 * main (a few milliseconds of a 37 ms solve).  LAPACK and BLAS (OpenBLAS:
 * 16000 symbol relocations, libgfortran and libquadmath, and an
 * initializer) were most of what was left, 8.6 ms of a 14 ms process start,
 * and no solve calls them before its mesh and its system are built: so
 * sd_dynload_prefetch starts their load on a thread of its own, and the
 * first LAPACK call waits for what is left of it.  Each library is opened
 * here by the soname configure found (the file its link test resolved,
 * checked to load), the few functions called are looked up once into a
 * table, and the callers go through the table.  The headers are still
 * FFTW's, UMFPACK's and lapack.h: the tables' types are checked against
 * them below.
 *
 * The tables are the library's one piece of process-wide state: written
 * once, under pthread_once (solves run in several threads in a sweep),
 * read only afterwards; the libraries are never closed.  A library that
 * cannot be loaded leaves a NULL table and a one-line reason, which the
 * callers turn into SD_ENOLIB and sd_strerror into its message.
 */
#include <dlfcn.h>
#include <pthread.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <umfpack.h>
#include "dynload.h"
#include "lapack.h"

#if defined(__GNUC__)
#define SD_SAME_TYPE(entry, fn)                                                   \
  _Static_assert(__builtin_types_compatible_p(__typeof__(entry), __typeof__(&fn)), \
                 #fn ": the table's type is not the header's")
SD_SAME_TYPE(((sd_fftw_api *)0)->init_threads, fftw_init_threads);
SD_SAME_TYPE(((sd_fftw_api *)0)->plan_with_nthreads, fftw_plan_with_nthreads);
SD_SAME_TYPE(((sd_fftw_api *)0)->plan_guru64_dft_c2r, fftw_plan_guru64_dft_c2r);
SD_SAME_TYPE(((sd_fftw_api *)0)->execute, fftw_execute);
SD_SAME_TYPE(((sd_fftw_api *)0)->destroy_plan, fftw_destroy_plan);
SD_SAME_TYPE(((sd_umfpack_api *)0)->defaults, umfpack_di_defaults);
SD_SAME_TYPE(((sd_umfpack_api *)0)->symbolic, umfpack_di_symbolic);
SD_SAME_TYPE(((sd_umfpack_api *)0)->numeric, umfpack_di_numeric);
SD_SAME_TYPE(((sd_umfpack_api *)0)->solve, umfpack_di_solve);
SD_SAME_TYPE(((sd_umfpack_api *)0)->free_symbolic, umfpack_di_free_symbolic);
SD_SAME_TYPE(((sd_umfpack_api *)0)->free_numeric, umfpack_di_free_numeric);
SD_SAME_TYPE(((sd_lapack_api *)0)->dgeequ, dgeequ_);
SD_SAME_TYPE(((sd_lapack_api *)0)->dlange, dlange_);
SD_SAME_TYPE(((sd_lapack_api *)0)->dgetrf, dgetrf_);
SD_SAME_TYPE(((sd_lapack_api *)0)->dgecon, dgecon_);
SD_SAME_TYPE(((sd_lapack_api *)0)->dgetrs, dgetrs_);
SD_SAME_TYPE(((sd_lapack_api *)0)->dgemm, dgemm_);
#endif

/* one library's load: done once; ok after success, else why says so */
typedef struct {
  pthread_once_t once;
  int ok;
  char why[200];
} sd_load;

static sd_fftw_api fftw_api;
static sd_umfpack_api umfpack_api;
static sd_lapack_api lapack_api;
static sd_load fftw_load = {PTHREAD_ONCE_INIT, 0, ""};
static sd_load umfpack_load = {PTHREAD_ONCE_INIT, 0, ""};
static sd_load lapack_load = {PTHREAD_ONCE_INIT, 0, ""};
/* the reasons of the loads that failed, joined: the k-th failure writes
 * reasons[k - 1] (all k reasons) once, then publishes k (release) */
#define SD_LOADS 3
static pthread_mutex_t failure_lock = PTHREAD_MUTEX_INITIALIZER;
static atomic_int failures;
static char reasons[SD_LOADS][SD_LOADS * (sizeof fftw_load.why + 2)];

static void load_failed(sd_load *ld, const char *what, const char *soname)
{
  const char *e = dlerror();
  pthread_mutex_lock(&failure_lock);
  snprintf(ld->why, sizeof ld->why, "cannot load %s (%s)", what,
           e ? e : soname);
  int k = atomic_load_explicit(&failures, memory_order_relaxed);
  if (k < SD_LOADS) {
    static const sd_load *failed[SD_LOADS];
    failed[k] = ld;
    size_t used = 0;
    for (int i = 0; i <= k && used < sizeof reasons[k]; i++) {
      int w = snprintf(reasons[k] + used, sizeof reasons[k] - used, "%s%s",
                       i ? "; " : "", failed[i]->why);
      used += w > 0 ? (size_t)w : 0;
    }
    atomic_store_explicit(&failures, k + 1, memory_order_release);
  }
  pthread_mutex_unlock(&failure_lock);
}

/* the functions of names[] from handle h into the table's slots, in order */
static int resolve(void *h, const char *const *names, void **slots, size_t n)
{
  for (size_t i = 0; i < n; i++) {
    void *p = dlsym(h, names[i]);
    if (!p)
      return -1;
    memcpy(slots[i], &p, sizeof p); /* a function pointer's bits */
  }
  return 0;
}

static void fftw_open(void)
{
  sd_fftw_api t = {0};
  void *h = dlopen(SD_FFTW_SONAME, RTLD_NOW | RTLD_LOCAL);
  static const char *const names[] = {"fftw_plan_guru64_dft_c2r", "fftw_execute",
                                      "fftw_destroy_plan"};
  void *slots[] = {&t.plan_guru64_dft_c2r, &t.execute, &t.destroy_plan};
  if (!h || resolve(h, names, slots, 3)) {
    load_failed(&fftw_load, "FFTW", SD_FFTW_SONAME);
    return;
  }
#ifdef SD_FFTW_OMP_SONAME
  /* FFTW's threads are optional: without them the transform runs on one */
  void *ho = dlopen(SD_FFTW_OMP_SONAME, RTLD_NOW | RTLD_LOCAL);
  static const char *const omp_names[] = {"fftw_init_threads", "fftw_plan_with_nthreads"};
  void *omp_slots[] = {&t.init_threads, &t.plan_with_nthreads};
  if (!ho || resolve(ho, omp_names, omp_slots, 2))
    t.init_threads = NULL, t.plan_with_nthreads = NULL;
#endif
  fftw_api = t;
  fftw_load.ok = 1;
}

static void umfpack_open(void)
{
  sd_umfpack_api t;
  void *h = dlopen(SD_UMFPACK_SONAME, RTLD_NOW | RTLD_LOCAL);
  static const char *const names[] = {"umfpack_di_defaults", "umfpack_di_symbolic",
                                      "umfpack_di_numeric", "umfpack_di_solve",
                                      "umfpack_di_free_symbolic", "umfpack_di_free_numeric"};
  void *slots[] = {&t.defaults, &t.symbolic, &t.numeric, &t.solve,
                   &t.free_symbolic, &t.free_numeric};
  if (!h || resolve(h, names, slots, 6)) {
    load_failed(&umfpack_load, "UMFPACK", SD_UMFPACK_SONAME);
    return;
  }
  umfpack_api = t;
  umfpack_load.ok = 1;
}

const sd_fftw_api *sd_fftw(void)
{
  pthread_once(&fftw_load.once, fftw_open);
  return fftw_load.ok ? &fftw_api : NULL;
}

const sd_umfpack_api *sd_umfpack(void)
{
  pthread_once(&umfpack_load.once, umfpack_open);
  return umfpack_load.ok ? &umfpack_api : NULL;
}

/* LAPACK (dgetrf_ and the rest) and BLAS (dgemm_): one soname for
 * OpenBLAS, two for the reference LAPACK over a BLAS.  OpenBLAS reads its
 * thread count (OPENBLAS_NUM_THREADS) and starts its pool in its
 * initializer, inside dlopen; a count of one that sd_set_threads asked for
 * before is applied right after it. */
static atomic_int blas_one_wanted, lapack_done;

static void blas_apply_one_thread(void)
{
  if (lapack_api.set_num_threads)
    lapack_api.set_num_threads(1);
  /* the pthread build's workers spin on sched_yield for about 0.1 s before
   * they sleep; on one BLAS thread the pool has no work, so it ends here
   * (OpenBLAS starts it again itself if a later count asks for it) */
  if (lapack_api.thread_shutdown)
    lapack_api.thread_shutdown();
}

/* OpenBLAS's buffer (128 MB, mapped by its first level-3 call and kept;
 * its pool, driver/others/memory.c, hands the first free buffer to
 * whichever thread asks) is faulted in 4 kB at a time: some 230 faults of
 * a scene's 500, each about 10 us on this kind of virtual machine.  So at
 * the load, where the address space is not limited (under a limit the
 * library checks that the buffer fits first, memory.c, and OpenBLAS
 * retries for ever when it does not), the buffer is asked for and given
 * back at once, its first 8 MB marked for huge pages; the prefetch
 * thread (sd_dynload_prefetch, the command line's) then faults in the
 * first 4 MB (what the packing of these systems touches), after the table
 * is published (populate_blas_buffer; a load on the caller's thread, as a
 * library user's, only marks them).  A BLAS
 * that is not OpenBLAS, or an OpenBLAS with thread-local buffers, is left
 * as it is, or gains nothing. */
#define BLAS_HUGE (8u << 20)
#define BLAS_POPULATE (4u << 20)
static void *blas_buffer;

static void *blas_buffer_mark(void *hb)
{
  struct rlimit rl;
  if (getrlimit(RLIMIT_AS, &rl) != 0 || rl.rlim_cur != RLIM_INFINITY)
    return NULL;
  void *(*alloc)(int) = NULL;
  void (*release)(void *) = NULL;
  static const char *const names[] = {"blas_memory_alloc", "blas_memory_free"};
  void *slots[] = {&alloc, &release};
  if (resolve(hb, names, slots, 2)) {
    (void)dlerror();
    return NULL;
  }
  void *buf = alloc(0);
  if (!buf)
    return NULL;
  int marked = !((uintptr_t)buf & 4095u) && madvise(buf, BLAS_HUGE, MADV_HUGEPAGE) == 0;
  release(buf);
  return marked ? buf : NULL;
}

static void populate_blas_buffer(void)
{
#ifdef MADV_POPULATE_WRITE
  if (blas_buffer)
    (void)madvise(blas_buffer, BLAS_POPULATE, MADV_POPULATE_WRITE);
#endif
}

/* RTLD_LAZY: OpenBLAS's 14000 data relocations are bound at the load
 * anyway, its 2000 PLT slots on their first call (as they were when it was
 * linked; RTLD_NOW binding them all was up to 1 ms slower in a program
 * that only loads it) */
static void lapack_open(void)
{
  sd_lapack_api t = {0};
  void *hl = dlopen(SD_LAPACK_SONAME, RTLD_LAZY | RTLD_LOCAL);
  static const char *const names[] = {"dgeequ_", "dlange_", "dgetrf_", "dgecon_", "dgetrs_"};
  void *slots[] = {&t.dgeequ, &t.dlange, &t.dgetrf, &t.dgecon, &t.dgetrs};
  if (!hl || resolve(hl, names, slots, 5)) {
    load_failed(&lapack_load, "LAPACK", SD_LAPACK_SONAME);
    atomic_store(&lapack_done, 1);
    return;
  }
  void *hb = dlopen(SD_BLAS_SONAME, RTLD_LAZY | RTLD_LOCAL);
  static const char *const blas_names[] = {"dgemm_"};
  void *blas_slots[] = {&t.dgemm};
  if (!hb || resolve(hb, blas_names, blas_slots, 1)) {
    load_failed(&lapack_load, "BLAS", SD_BLAS_SONAME);
    atomic_store(&lapack_done, 1);
    return;
  }
  /* OpenBLAS's own two, where the BLAS is OpenBLAS's pthread build */
  static const char *const ob_names[] = {"openblas_set_num_threads", "blas_thread_shutdown_"};
  void *ob_slots[] = {&t.set_num_threads, &t.thread_shutdown};
  for (int i = 0; i < 2; i++)
    if (resolve(hb, ob_names + i, ob_slots + i, 1))
      (void)dlerror();
  lapack_api = t;
  lapack_load.ok = 1;
  if (atomic_load(&blas_one_wanted))
    blas_apply_one_thread();
  blas_buffer = blas_buffer_mark(hb);
  atomic_store(&lapack_done, 1);
}

const sd_lapack_api *sd_lapack(void)
{
  pthread_once(&lapack_load.once, lapack_open);
  return lapack_load.ok ? &lapack_api : NULL;
}

/* the count of one is asked for first, then read where the load is: a load
 * that finishes in between applies it itself, or sees it done here (both
 * may apply it; it is idempotent) */
void sd_dynload_blas_one_thread(void)
{
  atomic_store(&blas_one_wanted, 1);
  if (atomic_load(&lapack_done) && sd_lapack())
    blas_apply_one_thread();
}

static void *prefetch_run(void *arg)
{
  (void)arg;
  if (sd_lapack())
    populate_blas_buffer();
  return NULL;
}

static pthread_once_t prefetch_once = PTHREAD_ONCE_INIT;

/* at exit, before the libraries' destructors (_dl_fini runs after the
 * atexit handlers registered later than it): the load, with its borrow
 * and return of OpenBLAS's buffer, finished, so that OpenBLAS's own exit
 * handler never clears its pool under that return (it would print "BLAS :
 * Bad memory unallocation!" to stdout) nor the loader runs it half-loaded */
static void prefetch_wait(void)
{
  (void)sd_lapack();
}

static void prefetch_start(void)
{
  pthread_t t;
  pthread_attr_t a;
  if (pthread_attr_init(&a) != 0)
    return;
  /* a small stack: the thread only runs the loader and the initializers */
  pthread_attr_setstacksize(&a, (size_t)1 << 20);
  pthread_attr_setdetachstate(&a, PTHREAD_CREATE_DETACHED);
  /* failed: the first use loads */
  if (pthread_create(&t, &a, prefetch_run, NULL) == 0)
    (void)atexit(prefetch_wait);
  pthread_attr_destroy(&a);
}

void sd_dynload_prefetch(void)
{
  pthread_once(&prefetch_once, prefetch_start);
}

const char *sd_dynload_error(void)
{
  int k = atomic_load_explicit(&failures, memory_order_acquire);
  return k > 0 ? reasons[k - 1] : NULL;
}
