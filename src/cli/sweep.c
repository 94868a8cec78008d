/* sweep.c: `softdrop sweep`: many scenes, one table (doc/interface.md).  One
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
         !strcmp(k, "tol") || !strcmp(k, "young") || !strcmp(k, "thickness");
}

/* the scene of one sweep point: the base options with the varied value */
static int point_options(const cli_options *base, const char *vary, double v,
                         cli_options *o, char *val, size_t vlen)
{
  snprintf(val, vlen, "%.17g", v);
  *o = *base;
  return cli_apply(o, vary, val, NULL);
}

/* complete lines in a file: what a table really holds after a failed write */
static long count_lines(const char *path, int *partial)
{
  FILE *f = fopen(path, "r");
  long n = 0;
  int c, last = '\n';
  *partial = 0;
  if (!f)
    return -1;
  while ((c = getc(f)) != EOF) {
    if (c == '\n')
      n++;
    last = c;
  }
  fclose(f);
  *partial = last != '\n';
  return n;
}

/* digits only (no sign, no spaces, no hexadecimal), at most 18 of them */
static int whole_number(const char *s, long *v)
{
  if (!s || !*s || strspn(s, "0123456789") != strlen(s) || strlen(s) > 18)
    return -1;
  *v = strtol(s, NULL, 10);
  return 0;
}

/* --shard K/N, both whole numbers */
static int parse_shard(const char *s, long *k, long *n)
{
  const char *slash = strchr(s, '/');
  char a[32];
  if (!slash || (size_t)(slash - s) >= sizeof a)
    return -1;
  memcpy(a, s, slash - s);
  a[slash - s] = '\0';
  return whole_number(a, k) || whole_number(slash + 1, n) ? -1 : 0;
}

/* SIGINT, SIGTERM and SIGHUP stop the sweep in order (SIGHUP unless it
 * was ignored when softdrop started: nohup) */
static void catch_stop_signals(void)
{
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction old, sa;
    if (sigs[i] == SIGHUP && sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(sigs[i], &sa, NULL);
  }
}

int cli_sweep(int argc, char **argv, int first)
{
  const char *vary = "softness", *table_s = "tsv", *output = NULL, *shard = NULL;
  const char *from_s = NULL, *to_s = NULL, *points_s = NULL;
  int linear = 0;
  char **args = malloc((argc + 1) * sizeof(char *));
  if (!args) {
    fprintf(stderr, "softdrop: out of memory\n");
    return EXIT_TOL;
  }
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
  cli_options *o = malloc(2 * sizeof *o); /* the base scene and a scratch one */
  if (!o) {
    free(args);
    fprintf(stderr, "softdrop: out of memory\n");
    return EXIT_TOL;
  }
  int done, rc = cli_setup(na, args, first, "sweep", o, &done);
  free(args);
  if (done) {
    free(o);
    return rc;
  }
  rc = EXIT_INPUT;
  double *vals = NULL;
  char *part = NULL;
  int anon = 0;
  FILE *out = stdout;
  char msg[1024], val[64];
  if (o->profile) {
    fprintf(stderr, "softdrop: --profile is for solve; a sweep writes one table\n");
    goto out;
  }
  if (!numeric_key(vary)) {
    fprintf(stderr, "softdrop: --vary must be one of softness, gamma-ratio, width, tol, young, thickness; got '%s'\n", vary);
    goto out;
  }
  /* the sweep sets the varied option: given as well, it would be ignored */
  if (cli_given(o, vary)) {
    fprintf(stderr, "softdrop: --%s conflicts with --vary %s (the sweep sets it from --from to --to)\n", vary, vary);
    goto out;
  }
  double from, to;
  if (!from_s) {
    fprintf(stderr, "softdrop: sweep needs --from (the first value of --%s)\n", vary);
    goto out;
  }
  if (cli_parse_number(from_s, &from)) {
    fprintf(stderr, "softdrop: --from needs a finite number (the first value of --%s), got '%s'\n", vary, from_s ? from_s : "");
    goto out;
  }
  long points = 0;
  if (whole_number(points_s, &points) || points < 1 || points > 1000000) {
    fprintf(stderr, "softdrop: --points must be a whole number in [1, 1000000], got '%s'\n", points_s ? points_s : "");
    goto out;
  }
  /* one point is --from: --to may be left out, or equal it */
  if (points == 1 && !to_s) {
    to = from;
  } else if (!to_s) {
    fprintf(stderr, "softdrop: sweep needs --to (the last value of --%s) when --points is above 1\n", vary);
    goto out;
  } else if (cli_parse_number(to_s, &to)) {
    fprintf(stderr, "softdrop: --to needs a finite number (the last value of --%s), got '%s'\n", vary, to_s ? to_s : "");
    goto out;
  } else if (points == 1 && to != from) {
    fprintf(stderr, "softdrop: --to %s conflicts with --points 1 (the one point is --from %s: leave --to out, or equal to --from)\n", to_s, from_s);
    goto out;
  }
  if (!linear && (from <= 0.0 || to <= 0.0)) {
    fprintf(stderr, "softdrop: --from and --to must be > 0 for a log-spaced sweep (or give --linear)\n");
    goto out;
  }
  int table = !strcmp(table_s, "tsv") ? TABLE_TSV : !strcmp(table_s, "csv") ? TABLE_CSV :
              !strcmp(table_s, "jsonl") ? TABLE_JSONL : -1;
  if (table < 0) {
    fprintf(stderr, "softdrop: --table must be tsv, csv or jsonl, got '%s'\n", table_s);
    goto out;
  }
  long sk = 1, sn = 1;
  if (shard) {
    if (parse_shard(shard, &sk, &sn) || sn < 1 || sk < 1 || sk > sn) {
      fprintf(stderr, "softdrop: --shard must be K/N with 1 <= K <= N, got '%s'\n", shard);
      goto out;
    }
  }
  if (output && cli_check_target("--output", output, msg, sizeof msg)) {
    fprintf(stderr, "softdrop: %s\n", msg);
    goto out;
  }
  /* every scene of this shard, checked as solve checks it before anything
   * is written; only the varied values are kept */
  long ns = points / sn + 1;
  vals = malloc(ns * sizeof *vals);
  if (!vals) {
    fprintf(stderr, "softdrop: sweep: out of memory for %ld points\n", ns);
    rc = EXIT_TOL;
    goto out;
  }
  ns = 0;
  for (long i = sk - 1; i < points; i += sn) {
    double t = points == 1 ? 0.0 : (double)i / (points - 1);
    /* in log10 so that decades come out exact (10^-2, not 0.0099999...) */
    double v = linear ? from + (to - from) * t
                      : pow(10.0, log10(from) + t * (log10(to) - log10(from)));
    cli_options *p = &o[1];
    if (point_options(o, vary, v, p, val, sizeof val)) {
      fprintf(stderr, "softdrop: sweep point %ld: %s\n", i + 1, p->err);
      goto out;
    }
    if (cli_check_scene(p, "sweep", msg, sizeof msg)) {
      fprintf(stderr, "softdrop: sweep point %ld (--%s %s): %s\n", i + 1, vary, val, msg);
      goto out;
    }
    if (o->scene.method == SD_METHOD_FFT) {
      size_t n;
      double L;
      if (cli_fft_grid(p, &n, &L, msg, sizeof msg)) {
        fprintf(stderr, "softdrop: sweep point %ld: %s\n", i + 1, msg);
        goto out;
      }
    }
    vals[ns++] = v;
  }
  /* from here a stop signal ends the sweep in order, with the rows kept */
  catch_stop_signals();
  if (output) {
    int fd = cli_partial_open(output, &part, msg, sizeof msg);
    if (fd < 0 || !(out = fdopen(fd, "w"))) {
      if (fd >= 0) {
        fprintf(stderr, "softdrop: --output: cannot write '%s': %s\n", part, strerror(errno));
        close(fd);
        cli_temp_remove(&part); /* unlinked, and no longer pending */
      } else {
        fprintf(stderr, "softdrop: %s\n", msg);
      }
      out = stdout;
      goto out;
    }
    /* FILE.partial, or a temporary name when FILE is too long for it */
    size_t lo = strlen(output);
    anon = strncmp(part, output, lo) || strcmp(part + lo, ".partial");
  }
  int progress = isatty(2), ntol = 0, nfail = 0;
  volatile int werr = 0;
  long nrows = 0;
  /* the header of the first row's options: --vary thickness puts the
   * thickness key in, which the half-space base leaves out */
  cli_options *hdr = &o[1];
  if (ns > 0)
    point_options(o, vary, vals[0], hdr, val, sizeof val);
  else
    *hdr = *o;
  cli_print_header(out, hdr, table);
  if (fflush(out) != 0)
    werr = errno ? errno : EIO;
  /* the FFT planner is not thread-safe; under a tight address-space limit
   * a thread (stack, malloc arena, OpenBLAS buffer) may not fit, and
   * libgomp exits when it cannot create one */
  int parallel = o->scene.method == SD_METHOD_BIE && sd_address_headroom() > 1e9;
  /* a scene started before a signal is finished and its row written, in
   * order: the rows held back for the order are never thrown away */
  /* each thread's scenes share what their solves can (sd_workspace: the
   * rows of the meshes they have in common); a thread that cannot have
   * one solves without */
#pragma omp parallel if (parallel)
  {
  sd_workspace *ws = sd_workspace_alloc();
#pragma omp for ordered schedule(dynamic, 1)
  for (long i = 0; i < ns; i++) {
    int run = !interrupted && !werr;
    sd_result r;
    memset(&r, 0, sizeof r);
    int st = SD_SUCCESS;
    cli_options pc;
    char v[64];
    if (run) {
      point_options(o, vary, vals[i], &pc, v, sizeof v);
      if (pc.scene.method == SD_METHOD_FFT) {
        size_t n;
        double L;
        char m[1024];
        cli_fft_grid(&pc, &n, &L, m, sizeof m);
        st = sd_fft_solve_scene(&pc.scene, strcmp(pc.fft_far_field, "none") != 0, n, L, &r);
      } else if (pc.scene.fixed_volume) {
        st = sd_solve_fixed_volume(&pc.scene, &r);
      } else {
        st = sd_solve_scene_ws(&pc.scene, &r, ws);
      }
    }
#pragma omp ordered
    if (run && !werr) {
      const char *status = st == SD_SUCCESS ? "ok" : (st == SD_ETOL ? "tol" : "failed");
      if (st == SD_ETOL) ntol++;
      else if (st != SD_SUCCESS) nfail++;
      errno = 0;
      cli_print_row(out, &pc, &r, table, status);
      if (fflush(out) != 0 || ferror(out))
        werr = errno ? errno : EIO; /* a write error: stop as for a signal */
      else
        nrows++;
      if (progress)
        fprintf(stderr, "\rsoftdrop sweep: %ld of %ld", i + 1, ns);
    }
  }
  sd_workspace_free(ws);
  }
  if (progress)
    fprintf(stderr, "\n");
  if (werr) {
    /* say what the file really holds, in whole rows; a partial last line
     * is cut off */
    if (output && anon) {
      /* a temporary file stands for FILE.partial: removed, not left */
      fclose(out);
      out = stdout;
      cli_temp_remove(&part);
      fprintf(stderr, "softdrop: sweep: cannot write the table of --output '%s': %s (its rows were in a temporary file, the name being too long for FILE.partial: removed)\n",
              output, strerror(werr));
    } else if (output) {
      fclose(out);
      out = stdout;
      int partial;
      long lines = count_lines(part, &partial);
      if (partial && lines >= 0) {
        FILE *t = fopen(part, "r");
        long keep = 0, seen = 0;
        int c;
        while (t && seen < lines && (c = getc(t)) != EOF) {
          keep++;
          if (c == '\n')
            seen++;
        }
        if (t)
          fclose(t);
        if (truncate(part, keep) != 0)
          lines = -1;
      }
      long hdr = table == TABLE_JSONL ? 0 : 1;
      long held = lines < 0 ? -1 : (lines > hdr ? lines - hdr : 0);
      if (held < 0)
        fprintf(stderr, "softdrop: sweep: cannot write %s: %s (its content is unknown)\n", part, strerror(werr));
      else
        fprintf(stderr, "softdrop: sweep: cannot write %s: %s (it holds %ld of %ld rows%s)\n", part,
                strerror(werr), held, ns, lines >= hdr && hdr ? " after the header" : (hdr ? ", not even the header" : ""));
    } else {
      fprintf(stderr, "softdrop: sweep: cannot write the standard output: %s (%ld of %ld rows written)\n",
              strerror(werr), nrows, ns);
      cli_stdout_reported = 1;
    }
    rc = EXIT_INPUT;
    goto out;
  }
  if (interrupted) {
    if (output) {
      fclose(out);
      out = stdout;
    }
    if (output && anon) {
      /* a temporary file stands for FILE.partial: removed, not left */
      cli_temp_remove(&part);
      fprintf(stderr, "softdrop: sweep interrupted by signal %d: %ld of %ld rows written to a temporary file (the name of --output is too long for FILE.partial), removed\n",
              (int)interrupted, nrows, ns);
    } else
      fprintf(stderr, "softdrop: sweep interrupted by signal %d: %ld of %ld rows written%s%s\n",
              (int)interrupted, nrows, ns, output ? " to " : "", output ? part : "");
    rc = 128 + (int)interrupted;
    goto out;
  }
  if (output) {
    errno = 0;
    int bad = ferror(out) | (fflush(out) != 0) | (fsync(fileno(out)) != 0);
    bad |= fclose(out) != 0;
    out = stdout;
    if (bad || cli_check_target("--output", output, msg, sizeof msg) || cli_temp_rename(&part, output) != 0) {
      if (bad || errno)
        snprintf(msg, sizeof msg, "--output: cannot write '%s': %s", output, strerror(errno ? errno : EIO));
      fprintf(stderr, "softdrop: %s (the finished rows are in %s)\n", msg, part);
      goto out;
    }
  }
  rc = EXIT_OK;
  if (ntol || nfail) {
    fprintf(stderr, "softdrop: warning: %d scene(s) did not reach --tol, %d failed (status column)\n", ntol, nfail);
    rc = EXIT_TOL;
  }
out:
  if (out != stdout)
    fclose(out);
  free(part);
  free(vals);
  free(o);
  return rc;
}
