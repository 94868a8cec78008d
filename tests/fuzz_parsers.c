/* fuzz_parsers.c: a libFuzzer target for the three readers of untrusted
 * text: scene files, the command-line options, and the profile files of
 * validate --against.  The first byte picks the reader.  Built with clang
 * -fsanitize=fuzzer,address,undefined in .ci/run (bounded time); with
 * -DFUZZ_REGRESSION_MAIN it replays the files given (tests/fuzz_corpus, a
 * found input becomes a file there) in make check. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

static void defaults(cli_options *o)
{
  memset(o, 0, sizeof *o);
  sd_scene_set_default(&o->scene);
  o->format = FORMAT_TEXT;
  o->fft_far_field = "subtract";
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
      if (cli_read_scene_stream(&o, f, "fuzz") == 0)
        sd_scene_check(&o.scene, msg, sizeof msg);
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
  if (cli_parse_solve(argc, argv, 1, &o, &help) == 0 && !help)
    sd_scene_check(&o.scene, msg, sizeof msg);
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
