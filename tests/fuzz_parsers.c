/* fuzz_parsers.c: a libFuzzer target for the three readers of untrusted
 * text: scene files, the command-line options, and the profile files of
 * validate --against; the scenes they accept then drive the output
 * writers (text, JSON, and the three sweep tables with every status, for
 * every --nonlinear/--fixed-volume/--geometry combination) with result
 * numbers taken from the input bytes.  The first byte picks the reader.  Built with clang
 * -fsanitize=fuzzer,address,undefined in .ci/run (bounded time); with
 * -DFUZZ_REGRESSION_MAIN it replays the files given (tests/fuzz_corpus, a
 * found input becomes a file there) in make check. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

#ifndef FUZZ_REGRESSION_MAIN
/* the libFuzzer build links the readers, the writers and scene.c alone:
 * the thread setting cli_setup makes belongs to the library (solve.c) and
 * is a no-op here */
int sd_set_threads(int n)
{
  (void)n;
  return 0;
}
/* and the loader's reason, which scene.c's sd_strerror reads, is dynload.c's */
const char *sd_dynload_error(void);
const char *sd_dynload_error(void)
{
  return NULL;
}
#endif

static void defaults(cli_options *o)
{
  memset(o, 0, sizeof *o);
  sd_scene_set_default(&o->scene);
  o->format = FORMAT_TEXT;
  o->fft_far_field = "subtract";
}

static void drive_writers(const cli_options *o0, const uint8_t *d, size_t n)
{
  sd_result r;
  memset(&r, 0, sizeof r);
  double *v[] = {&r.theta, &r.theta_sl, &r.theta_sv, &r.theta_s, &r.epsilon, &r.h0, &r.h1,
                 &r.F_el, &r.F_S, &r.F_gamma, &r.area, &r.volume, &r.seconds,
                 &r.error_estimate, &r.rcond, &r.ferr, &r.R_over_R0, &r.dF_el, &r.dF_S,
                 &r.dF_gamma, &r.dF_total};
  for (size_t i = 0; i < sizeof v / sizeof v[0] && (i + 1) * 8 <= n; i++)
    memcpy(v[i], d + 8 * i, 8);
  r.unknowns = n;
  r.nodes = 3 * n;
  r.newton_iterations = (int)(n % 7);
  FILE *out = fopen("/dev/null", "w");
  if (!out)
    return;
  static const char *const status[] = {"ok", "tol", "failed"};
  for (int k = 0; k < 8; k++) {
    cli_options o = *o0;
    o.scene.nonlinear = k & 1;
    o.scene.fixed_volume = (k >> 1) & 1;
    o.scene.geometry = (k >> 2) & 1 ? SD_GEOMETRY_AXI : SD_GEOMETRY_2D;
    o.format = FORMAT_TEXT;
    cli_print_result(out, &o, &r);
    o.format = FORMAT_JSON;
    cli_print_result(out, &o, &r);
    for (int t = TABLE_TSV; t <= TABLE_JSONL; t++) {
      cli_print_header(out, &o, t);
      for (int s = 0; s < 3; s++)
        cli_print_row(out, &o, &r, t, status[s]);
    }
  }
  fclose(out);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size < 2)
    return 0;
  int mode = data[0] % 3;
  data++;
  size--;
  cli_options o;
  defaults(&o);
  char msg[1024];
  if (mode == 0 || mode == 2) {
    FILE *f = fmemopen((void *)data, size, "r");
    if (!f)
      return 0;
    if (mode == 0) {
      if (cli_read_scene_stream(&o, f, "fuzz") == 0 && sd_scene_check(&o.scene, msg, sizeof msg) == 0)
        drive_writers(&o, data, size);
    } else {
      cli_profile p;
      if (cli_read_profile(f, "fuzz", &p, msg, sizeof msg) == 0)
        cli_profile_free(&p);
    }
    fclose(f);
    return 0;
  }
  /* options: the bytes split at newlines into at most 63 arguments */
  char *buf = malloc(size + 1);
  if (!buf)
    return 0;
  memcpy(buf, data, size);
  buf[size] = '\0';
  char *argv[64];
  int argc = 0;
  argv[argc++] = "softdrop";
  for (char *s = buf; argc < 63;) {
    argv[argc++] = s;
    char *nl = memchr(s, '\n', buf + size - s);
    if (!nl)
      break;
    *nl = '\0';
    s = nl + 1;
  }
  argv[argc] = NULL;
  int help;
  if (cli_parse_solve(argc, argv, 1, &o, &help) == 0 && !help &&
      sd_scene_check(&o.scene, msg, sizeof msg) == 0)
    drive_writers(&o, data, size);
  free(buf);
  return 0;
}

#ifdef FUZZ_REGRESSION_MAIN
int main(int argc, char **argv)
{
  int passed = 0;
  for (int i = 1; i < argc; i++) {
    FILE *f = fopen(argv[i], "rb");
    if (!f) {
      printf("FAIL: cannot read %s\n", argv[i]);
      printf("%d passed, 1 failed\n", passed);
      return 1;
    }
    static uint8_t buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    LLVMFuzzerTestOneInput(buf, n);
    printf("ok  : %s (%zu bytes) parsed without a fault\n", argv[i], n);
    passed++;
  }
  printf("%d passed, 0 failed\n", passed);
  return 0;
}
#endif
