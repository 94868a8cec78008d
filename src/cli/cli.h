/* cli.h: the command-line layer of softdrop: option tables, scene files,
 * output formats.  No numerics here; everything physical is in libsoftdrop. */
#ifndef SD_CLI_H
#define SD_CLI_H
#include <stdio.h>
#include "softdrop.h"

enum { EXIT_OK = 0, EXIT_TOL = 1, EXIT_INPUT = 2 };

typedef enum { FORMAT_TEXT, FORMAT_JSON } out_format;
enum { TABLE_TSV, TABLE_CSV, TABLE_JSONL };

typedef struct {
  sd_scene scene;
  const char *profile; /* NULL: none */
  out_format format;
  const char *fft_far_field;
  long grid;
  double period;
  char err[1024]; /* one-line message for exit 2 */
} cli_options;

/* parse argv[first..argc) for the solve options; returns 0, or EXIT_INPUT
 * with opts->err set; *help set when --help was given */
int cli_parse_solve(int argc, char **argv, int first, cli_options *opts,
                    int *help);
/* apply one key = value pair (a long option without dashes) */
int cli_apply(cli_options *opts, const char *key, const char *value,
              const char *where);
int cli_read_scene_file(cli_options *opts, const char *path);

void cli_print_result(FILE *out, const cli_options *o, const sd_result *r);
void cli_print_header(FILE *out, const cli_options *o, int table);
void cli_print_row(FILE *out, const cli_options *o, const sd_result *r, int table,
                   const char *status);
/* write the profile table atomically (temporary file, then rename) */
int cli_write_profile(const char *path, const cli_options *o,
                      const sd_result *r, const sd_profile *prof, char *err,
                      size_t errlen);
void cli_usage(FILE *out, const char *command);
/* options the library does not implement yet: message and 1 */
int cli_not_yet(const cli_options *o, char *err, size_t len);
/* the FFT grid for the scene, refused (EXIT_INPUT, message) when it does
 * not fit in memory */
int cli_fft_grid(const cli_options *o, size_t *n, double *L, char *err, size_t len);
/* a user's profile (validate --against) */
typedef struct { size_t n; int has_slope; double *x, *h, *dh; } cli_profile;
int cli_read_profile(FILE *f, const char *name, cli_profile *p, char *err, size_t len);
void cli_profile_free(cli_profile *p);
/* scene files: from a path, or from an open stream named name */
int cli_read_scene_stream(cli_options *opts, FILE *f, const char *name);
int cli_validate(int argc, char **argv, int first);
int cli_bench(int argc, char **argv, int first);
int cli_sweep(int argc, char **argv, int first);
/* defaults, options, --help and range checks shared by the commands: when
 * *done is set, return the value (the error or help is printed) */
int cli_setup(int argc, char **argv, int first, const char *command,
              cli_options *o, int *done);
#endif
