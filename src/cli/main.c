/* main.c: the softdrop command: dispatch to the subcommands, map library
 * status codes to exit codes (0 success, 1 tolerance not reached or solve
 * failure, 2 bad input). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <unistd.h>
#include <sys/resource.h>
#include <malloc.h>
#include <stdint.h>
#include <sys/mman.h>
#include <gsl/gsl_errno.h>
#include "cli.h"
#include "dynload.h"

static int cmd_solve(int argc, char **argv, int first)
{
  cli_options o;
  int done, rc0 = cli_setup(argc, argv, first, "solve", &o, &done);
  if (done)
    return rc0;
  /* LAPACK and BLAS load on the other core while the mesh and the system
   * are built (the first factorization waits for what is left); not for
   * the Fourier method or the rigid solid, which never factor */
  if (o.scene.method == SD_METHOD_BIE && o.scene.softness > 0.0)
    sd_dynload_prefetch();
  char msg[1024];
  sd_result r;
  memset(&r, 0, sizeof r);
  sd_solution *sol = NULL;
  sd_mesh *mesh = NULL;
  int status;
  cli_outfile of;
  memset(&of, 0, sizeof of);
  of.fd = -1;
  if (o.profile && o.scene.method == SD_METHOD_FFT && o.scene.width == 0.0) {
    fprintf(stderr, "softdrop: --profile with --method fft needs --width > 0 (the slope's jump at A = 0 is not read from the grid; --method bie writes it)\n");
    return EXIT_INPUT;
  }
  /* the profile's file is created before the solve, so that a bad path
   * costs nothing */
  sd_profile *p = NULL;
  if (o.profile &&
      cli_outfile_open(&of, "--profile", o.profile, msg, sizeof msg)) {
    fprintf(stderr, "softdrop: %s\n", msg);
    return EXIT_INPUT;
  }
  if (o.scene.method == SD_METHOD_FFT) {
    size_t n;
    double L;
    if (cli_fft_grid(&o, &n, &L, msg, sizeof msg)) {
      fprintf(stderr, "softdrop: %s\n", msg);
      cli_outfile_discard(&of);
      return EXIT_INPUT;
    }
    status = sd_fft_solve_scene_profile(&o.scene, strcmp(o.fft_far_field, "none") != 0, n, L, &r,
                                        o.profile ? &p : NULL);
  } else {
    if (o.scene.fixed_volume) {
      status = sd_solve_fixed_volume_keep(&o.scene, &r, &sol, &mesh);
    } else {
      status = sd_solve_scene_keep(&o.scene, &r, &sol, &mesh);
    }
  }
  if ((status == SD_EINVAL || status == SD_ENOTIMPL) && !r.stage && r.message[0]) {
    /* input the library refused before solving (e.g. a --grid the Fourier
     * method cannot use); a failure inside a solve names its stage */
    fprintf(stderr, "softdrop: %s\n", r.message);
    cli_outfile_discard(&of);
    sd_solution_free(sol);
    sd_mesh_free(mesh);
    return EXIT_INPUT;
  }
  if (status != SD_SUCCESS && status != SD_ETOL) {
    cli_outfile_discard(&of);
    fprintf(stderr, "softdrop: solve failed: %s%s%s\n", sd_strerror(status),
            r.stage ? ", in the " : "", r.stage ? r.stage : "");
    return EXIT_TOL;
  }
  int rc = EXIT_OK;
  if (o.profile) {
    /* sol is NULL for the rigid solid: a flat profile; the Fourier
     * method's came with its solve */
    if (o.scene.method != SD_METHOD_FFT)
      p = sd_profile_alloc(sol, r.theta, r.h1);
    if (!p) {
      cli_outfile_discard(&of);
      fprintf(stderr, "softdrop: --profile: out of memory\n");
      rc = EXIT_TOL;
    } else if (p) {
      if (cli_write_profile(&of, &o, &r, p, msg, sizeof msg)) {
        fprintf(stderr, "softdrop: %s\n", msg);
        sd_profile_free(p);
        sd_solution_free(sol);
        sd_mesh_free(mesh);
        return EXIT_INPUT;
      }
      sd_profile_free(p);
    }
  }
  cli_print_result(stdout, &o, &r);
  if (status == SD_ETOL) {
    if (r.ferr > o.scene.tol)
      fprintf(stderr, "softdrop: warning: the rounding of the linear solve alone costs "
              "an estimated %.2e (ferr; rcond %.2e), above --tol %.2e: this tolerance "
              "is out of reach in double precision\n", r.ferr, r.rcond, o.scene.tol);
    else
      fprintf(stderr, "softdrop: warning: error estimate %.2e exceeds --tol %.2e\n",
              r.error_estimate, o.scene.tol);
    rc = EXIT_TOL;
  }
  sd_solution_free(sol);
  sd_mesh_free(mesh);
  return rc;
}

static int dispatch(int argc, char **argv);
int cli_stdout_reported = 0;

/* OpenBLAS (loaded on first use, dynload.c) reads its thread count when
 * it is loaded, and its pthread build then starts its pool: each worker
 * spins on sched_yield for about 0.1 s (CPU taken from a solve of a few
 * tens of milliseconds), and under an address-space limit (ulimit -v)
 * each maps a 128 MB buffer, and retries for ever when that fails.  The
 * command puts the BLAS on one thread anyway (sd_set_threads), so it says
 * so before the load: no pool is started.  The library then checks that
 * the buffer of the calling thread fits before each linear solve
 * (memory.c) and reports "out of memory" when it does not. */
static void one_blas_thread(void)
{
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
}

/* A scene allocates and frees its matrices (about 1 MB each at 350
 * unknowns) several times; glibc serves blocks above 128 KB (a threshold
 * it raises only as far as the largest block freed) by mmap and gives
 * freed heap tops back to the system, so every solve faulted its matrices
 * in afresh: 294000 page faults and 2.3 s of system time in a 200-scene
 * sweep.  Blocks up to 64 MB now come from the heap and stay there for the
 * next solve (8800 faults, 0.1 s; the sweep's wall time 7.2 -> 4.5 s).
 * Not under an address-space limit, where the headroom checks
 * (memory.c) read VmSize and memory kept would count as used. */
static void keep_freed_memory(void)
{
  struct rlimit rl;
  if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
    return;
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  /* and the heap's first 48 MB in transparent huge pages where the system
   * gives them on request (Debian's default, "madvise"): a solve's
   * matrices are then faulted in 2 MB at a time, not 4 kB (one scene at
   * S = 1e-3: 62 -> 48 ms whole process; nothing is touched here, the
   * block is freed and stays at the top of the heap) */
  size_t len = (size_t)48 << 20, huge = (size_t)2 << 20;
  char *p = malloc(len);
  if (p) {
    uintptr_t a = ((uintptr_t)p + huge - 1) & ~(uintptr_t)(huge - 1);
    size_t n = (len - (size_t)(a - (uintptr_t)p)) & ~(huge - 1);
    if (n > 0)
      madvise((void *)a, n, MADV_HUGEPAGE);
    free(p);
    /* the heap's head below the first 2 MB boundary cannot take a huge
     * page, and the first matrices landed there, 4 kB a fault (160 of a
     * scene's 700 faults, each some 10 us on this kind of virtual
     * machine): it is held by a block that is never touched, so that
     * the next block starts on the boundary (a chunk of r + 8 bytes, r
     * asked, is followed by the next one's data) */
    size_t head = (size_t)(a - (uintptr_t)p);
    static void *volatile untouched_head; /* (volatile: the block is kept) */
    if (n > 0 && head >= 4096)
      untouched_head = malloc(head - sizeof(size_t));
    (void)untouched_head;
  }
}

/* a full disk or a closed pipe must not pass for success */
int main(int argc, char **argv)
{
  one_blas_thread();
  keep_freed_memory();
  /* a file-size limit is a write error, and a signal removes the
   * temporary files before it ends the process (output.c) */
  cli_signals_init();
  /* GSL's failures come back as status codes; the handler is one for the
   * process, so it is switched off once here, before a sweep's threads
   * (each library call saves and restores it) */
  gsl_set_error_handler_off();
  int rc = dispatch(argc, argv);
  if ((fflush(stdout) != 0 || ferror(stdout)) && !cli_stdout_reported) {
    fprintf(stderr, "softdrop: cannot write the standard output: %s\n", strerror(errno ? errno : EIO));
    return EXIT_INPUT;
  }
  return rc;
}

static int dispatch(int argc, char **argv)
{
  if (argc < 2)
    return cmd_solve(argc, argv, 1);
  const char *c = argv[1];
  if (!strcmp(c, "--help") || !strcmp(c, "-h") || !strcmp(c, "help")) {
    /* softdrop --help COMMAND: the help of that command, as softdrop
     * COMMAND --help prints it */
    static const char *const commands[] = {"solve", "sweep", "validate", "bench"};
    if (argc == 2) {
      cli_usage(stdout, NULL);
      return EXIT_OK;
    }
    for (size_t i = 0; argc == 3 && i < sizeof commands / sizeof commands[0]; i++)
      if (!strcmp(argv[2], commands[i])) {
        cli_usage(stdout, commands[i]);
        return EXIT_OK;
      }
    if (argc == 3)
      fprintf(stderr, "softdrop: %s: unknown command '%s' (commands: solve, sweep, validate, bench)\n", c, argv[2]);
    else
      fprintf(stderr, "softdrop: %s takes at most one command (solve, sweep, validate or bench), got %d arguments\n", c, argc - 2);
    return EXIT_INPUT;
  }
  if (!strcmp(c, "solve"))
    return cmd_solve(argc, argv, 2);
  if (!strncmp(c, "--", 2))
    return cmd_solve(argc, argv, 1);
  if (!strcmp(c, "validate"))
    return cli_validate(argc, argv, 2);
  if (!strcmp(c, "bench"))
    return cli_bench(argc, argv, 2);
  if (!strcmp(c, "sweep"))
    return cli_sweep(argc, argv, 2);
  fprintf(stderr, "softdrop: unknown command '%s' (commands: solve, sweep, validate, bench; see softdrop --help)\n", c);
  return EXIT_INPUT;
}
