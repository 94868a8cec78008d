/* dynload.c: FFTW and UMFPACK loaded on first use.
 *
 * Only the Fourier method (spectral.c) calls FFTW and only the sparse path
 * (sparse.c, wherever the solve takes it) calls UMFPACK; linked eagerly,
 * the two and UMFPACK's SuiteSparse libraries were 11 of the command's 23
 * shared objects, whose loading and relocation every process paid before
 * main (a few milliseconds of a 37 ms solve).  So each is opened here by
 * the soname configure found (the file its link test resolved, checked to
 * load), the few functions called are looked up once into a table, and the
 * callers go through the table.  The headers are still FFTW's and
 * UMFPACK's own: the tables' types are checked against them below.
 *
 * The tables are the library's one piece of process-wide state: written
 * once, under pthread_once (solves run in several threads in a sweep),
 * read only afterwards; the libraries are never closed.  A library that
 * cannot be loaded leaves a NULL table and a one-line reason, which the
 * callers turn into SD_ENOLIB and sd_strerror into its message.
 */
#include <dlfcn.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <umfpack.h>
#include "dynload.h"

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
#endif

/* one library's load: done once; ok after success, else why says so */
typedef struct {
  pthread_once_t once;
  int ok;
  atomic_int failed; /* set (release) after why is written */
  char why[200];
} sd_load;

static sd_fftw_api fftw_api;
static sd_umfpack_api umfpack_api;
static sd_load fftw_load = {PTHREAD_ONCE_INIT, 0, 0, ""};
static sd_load umfpack_load = {PTHREAD_ONCE_INIT, 0, 0, ""};
/* both reasons, when both loads failed (written by the second failure) */
static pthread_mutex_t failure_lock = PTHREAD_MUTEX_INITIALIZER;
static atomic_int both_failed;
static char both_why[2 * sizeof fftw_load.why + 2];

static void load_failed(sd_load *ld, const char *what, const char *soname)
{
  const char *e = dlerror();
  pthread_mutex_lock(&failure_lock);
  snprintf(ld->why, sizeof ld->why, "cannot load %s (%s)", what,
           e ? e : soname);
  atomic_store_explicit(&ld->failed, 1, memory_order_release);
  if (atomic_load_explicit(&fftw_load.failed, memory_order_relaxed) &&
      atomic_load_explicit(&umfpack_load.failed, memory_order_relaxed)) {
    snprintf(both_why, sizeof both_why, "%s; %s", fftw_load.why, umfpack_load.why);
    atomic_store_explicit(&both_failed, 1, memory_order_release);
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

const char *sd_dynload_error(void)
{
  if (atomic_load_explicit(&both_failed, memory_order_acquire))
    return both_why;
  if (atomic_load_explicit(&fftw_load.failed, memory_order_acquire))
    return fftw_load.why;
  if (atomic_load_explicit(&umfpack_load.failed, memory_order_acquire))
    return umfpack_load.why;
  return NULL;
}
