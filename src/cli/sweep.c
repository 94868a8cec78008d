/* sweep.c: `softdrop sweep`: many scenes, one table (INTERFACE.md).  One
 * scene option varies (log-spaced unless --linear), the rest are fixed;
 * rows come in order, each flushed as soon as it and all before it are
 * done, so an interrupted sweep keeps every finished row.  Real-space
 * scenes run in parallel (OpenMP) with the rows still in order; --shard K/N
 * keeps every N-th scene from the K-th, so that the shards of a job array
 * concatenated and sorted give the one-run table.  With --output FILE the
 * rows go to FILE.partial, renamed to FILE when the sweep is complete. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <unistd.h>
#include "cli.h"

/* SIGINT or SIGTERM: start no further scene; the finished rows stay */
static volatile sig_atomic_t interrupted = 0;
static void on_signal(int sig) { interrupted = sig; }

static int numeric_key(const char *k)
{
  return !strcmp(k, "softness") || !strcmp(k, "gamma-ratio") || !strcmp(k, "width") ||
         !strcmp(k, "tol") || !strcmp(k, "young");
}

int cli_sweep(int argc, char **argv, int first)
{
  const char *vary = "softness", *table_s = "tsv", *output = NULL, *shard = NULL;
  const char *from_s = NULL, *to_s = NULL, *points_s = NULL;
  int linear = 0;
  char **args = malloc((argc + 1) * sizeof(char *));
  int na = 0;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    const char **dst = NULL;
    if (i >= first) {
      if (!strcmp(a, "--vary")) dst = &vary;
      else if (!strcmp(a, "--from")) dst = &from_s;
      else if (!strcmp(a, "--to")) dst = &to_s;
      else if (!strcmp(a, "--points")) dst = &points_s;
      else if (!strcmp(a, "--shard")) dst = &shard;
      else if (!strcmp(a, "--table")) dst = &table_s;
      else if (!strcmp(a, "--output")) dst = &output;
      else if (!strcmp(a, "--linear")) { linear = 1; continue; }
    }
    if (dst) {
      if (i + 1 >= argc) {
        fprintf(stderr, "softdrop: %s needs a value\n", a);
        free(args);
        return EXIT_INPUT;
      }
      *dst = argv[++i];
      continue;
    }
    args[na++] = argv[i];
  }
  cli_options o;
  int done, rc = cli_setup(na, args, first, "sweep", &o, &done);
  free(args);
  if (done)
    return rc;
  if (o.profile) {
    fprintf(stderr, "softdrop: --profile is for solve; a sweep writes one table\n");
    return EXIT_INPUT;
  }
  if (!numeric_key(vary)) {
    fprintf(stderr, "softdrop: --vary must be one of softness, gamma-ratio, width, tol, young; got '%s'\n", vary);
    return EXIT_INPUT;
  }
  char *end;
  double from = from_s ? strtod(from_s, &end) : NAN;
  if (!from_s || *end || !isfinite(from)) {
    fprintf(stderr, "softdrop: --from needs a finite number (the first value of --%s)\n", vary);
    return EXIT_INPUT;
  }
  double to = to_s ? strtod(to_s, &end) : NAN;
  if (!to_s || *end || !isfinite(to)) {
    fprintf(stderr, "softdrop: --to needs a finite number (the last value of --%s)\n", vary);
    return EXIT_INPUT;
  }
  long points = points_s ? strtol(points_s, &end, 10) : 0;
  if (!points_s || *end || points < 1 || points > 1000000) {
    fprintf(stderr, "softdrop: --points must be a whole number in [1, 1000000]\n");
    return EXIT_INPUT;
  }
  if (!linear && (from <= 0.0 || to <= 0.0)) {
    fprintf(stderr, "softdrop: --from and --to must be > 0 for a log-spaced sweep (or give --linear)\n");
    return EXIT_INPUT;
  }
  int table = !strcmp(table_s, "tsv") ? TABLE_TSV : !strcmp(table_s, "csv") ? TABLE_CSV :
              !strcmp(table_s, "jsonl") ? TABLE_JSONL : -1;
  if (table < 0) {
    fprintf(stderr, "softdrop: --table must be tsv, csv or jsonl, got '%s'\n", table_s);
    return EXIT_INPUT;
  }
  long sk = 1, sn = 1;
  if (shard && (sscanf(shard, "%ld/%ld", &sk, &sn) != 2 || sn < 1 || sk < 1 || sk > sn)) {
    fprintf(stderr, "softdrop: --shard must be K/N with 1 <= K <= N, got '%s'\n", shard);
    return EXIT_INPUT;
  }
  /* every scene of this shard, checked before anything is written */
  long ns = 0;
  cli_options *sc = malloc(points * sizeof *sc);
  for (long i = 0; i < points; i++) {
    if (i % sn != sk - 1)
      continue;
    double t = points == 1 ? 0.0 : (double)i / (points - 1);
    /* in log10 so that decades come out exact (10^-2, not 0.0099999...) */
    double v = linear ? from + (to - from) * t
                      : pow(10.0, log10(from) + t * (log10(to) - log10(from)));
    char val[64], msg[1024];
    snprintf(val, sizeof val, "%.17g", v);
    sc[ns] = o;
    if (cli_apply(&sc[ns], vary, val, NULL)) {
      fprintf(stderr, "softdrop: %s\n", sc[ns].err);
      free(sc);
      return EXIT_INPUT;
    }
    if (sd_scene_check(&sc[ns].scene, msg, sizeof msg)) {
      fprintf(stderr, "softdrop: sweep point %ld (--%s %s): %s\n", i + 1, vary, val, msg);
      free(sc);
      return EXIT_INPUT;
    }
    if (o.scene.method == SD_METHOD_FFT) {
      size_t n;
      double L;
      if (cli_fft_grid(&sc[ns], &n, &L, msg, sizeof msg)) {
        fprintf(stderr, "softdrop: sweep point %ld: %s\n", i + 1, msg);
        free(sc);
        return EXIT_INPUT;
      }
    }
    ns++;
  }
  FILE *out = stdout;
  char *part = NULL;
  if (output) {
    part = malloc(strlen(output) + 16);
    sprintf(part, "%s.partial", output);
    out = fopen(part, "w");
    if (!out) {
      fprintf(stderr, "softdrop: --output: cannot write '%s': %s\n", part, strerror(errno));
      free(part);
      free(sc);
      return EXIT_INPUT;
    }
  }
  cli_print_header(out, &o, table);
  fflush(out);
  int progress = isatty(2), ntol = 0, nfail = 0;
  long nrows = 0;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  int parallel = o.scene.method == SD_METHOD_BIE; /* the FFT planner is not thread-safe */
#pragma omp parallel for ordered schedule(dynamic, 1) if (parallel)
  for (long i = 0; i < ns; i++) {
    if (interrupted)
      continue;
    sd_result r;
    memset(&r, 0, sizeof r);
    int st;
    if (sc[i].scene.method == SD_METHOD_FFT) {
      size_t n;
      double L;
      char msg[1024];
      cli_fft_grid(&sc[i], &n, &L, msg, sizeof msg);
      st = sd_fft_solve_scene(&sc[i].scene, strcmp(sc[i].fft_far_field, "none") != 0, n, L, &r);
    } else if (sc[i].scene.fixed_volume) {
      st = sd_solve_fixed_volume(&sc[i].scene, &r);
    } else {
      st = sd_solve_scene(&sc[i].scene, &r);
    }
#pragma omp ordered
    if (!interrupted) {
      nrows++;
      const char *status = st == SD_SUCCESS ? "ok" : (st == SD_ETOL ? "tol" : "failed");
      if (st == SD_ETOL) ntol++;
      else if (st != SD_SUCCESS) nfail++;
      cli_print_row(out, &sc[i], &r, table, status);
      if (fflush(out) != 0 && !interrupted)
        interrupted = -1; /* a write error: stop as for a signal */
      if (progress)
        fprintf(stderr, "\rsoftdrop sweep: %ld of %ld", i + 1, ns);
    }
  }
  if (progress)
    fprintf(stderr, "\n");
  if (interrupted) {
    int err = errno;
    if (output)
      fclose(out);
    if (interrupted < 0)
      fprintf(stderr, "softdrop: sweep: cannot write %s: %s (%ld of %ld rows written)\n",
              output ? part : "the standard output", strerror(err ? err : EIO), nrows, ns);
    else
      fprintf(stderr, "softdrop: sweep interrupted by signal %d: %ld of %ld rows written%s%s\n",
              (int)interrupted, nrows, ns, output ? " to " : "", output ? part : "");
    free(part);
    free(sc);
    return interrupted < 0 ? EXIT_INPUT : 128 + (int)interrupted;
  }
  int bad = 0;
  if (output) {
    bad = ferror(out) | (fclose(out) != 0);
    if (bad || rename(part, output) != 0) {
      fprintf(stderr, "softdrop: --output: cannot write '%s': %s (finished rows are in %s)\n",
              output, strerror(errno ? errno : EIO), part);
      free(part);
      free(sc);
      return EXIT_INPUT;
    }
  }
  free(part);
  free(sc);
  if (ntol || nfail) {
    fprintf(stderr, "softdrop: warning: %d scene(s) did not reach --tol, %d failed (status column)\n", ntol, nfail);
    return EXIT_TOL;
  }
  return EXIT_OK;
}
