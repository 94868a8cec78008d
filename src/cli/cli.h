/* cli.h: the command-line layer of softdrop: option tables, scene files,
 * output formats.  No numerics here; everything physical is in libsoftdrop. */
#ifndef SD_CLI_H
#define SD_CLI_H
#include <signal.h>
#include <stdio.h>
#include "softdrop.h"
#include "internal.h"

enum { EXIT_OK = 0, EXIT_TOL = 1, EXIT_INPUT = 2 };
/* set when a command has already said that the standard output failed:
 * main then adds no second line */
extern int cli_stdout_reported;

typedef enum { FORMAT_TEXT, FORMAT_JSON } out_format;
enum { TABLE_TSV, TABLE_CSV, TABLE_JSONL };

typedef struct {
  sd_scene scene;
  const char *profile; /* NULL: none */
  out_format format;
  const char *fft_far_field;
  int ff_given; /* --fft-far-field was given */
  long grid;
  double period;
  int threads; /* --threads: 0 when not given */
  /* keys last set by a scene file, and where (FILE:LINE), so that a range
   * error names the line */
  struct { char key[24]; char where[232]; } from_file[24];
  int nfile;
  unsigned given; /* the options given on the command line (cli_given) */
  char err[1024]; /* one-line message for exit 2 */
} cli_options;
/* whether option key (without dashes) was given on the command line */
int cli_given(const cli_options *opts, const char *key);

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
/* the assembly that was used, as echoed */
const char *cli_assembly_used(const sd_scene *s, const sd_result *r);
/* output files (output.c): a target is refused unless it is absent or a
 * regular file; the data go to a temporary file in its directory */
typedef struct { const char *opt, *path; char *tmp; int fd; } cli_outfile;
int cli_check_target(const char *opt, const char *path, char *err, size_t len);
int cli_outfile_open(cli_outfile *of, const char *opt, const char *path, char *err, size_t len);
void cli_outfile_discard(cli_outfile *of);
/* signals (output.c): SIGXFSZ ignored, and the signals that end the process
 * remove the temporary files first; block/restore them around a step */
void cli_signals_init(void);
void cli_signals_block(sigset_t *old);
void cli_signals_restore(const sigset_t *old);
/* a temporary file (from cli_outfile_open or cli_partial_open's fallback)
 * renamed to path, or removed; *tmp is freed and set to NULL on success */
int cli_temp_rename(char **tmp, const char *path);
void cli_temp_remove(char **tmp);
/* FILE.partial of a sweep, created exclusively: its descriptor, or -1 */
int cli_partial_open(const char *output, char **part, char *err, size_t len);
/* write the profile table into of (opened before the solve), then rename
 * it into place; on failure the temporary file is removed */
int cli_write_profile(cli_outfile *of, const cli_options *o,
                      const sd_result *r, const sd_profile *prof, char *err,
                      size_t errlen);
void cli_usage(FILE *out, const char *command);
/* options the library does not implement yet: message and 1 */
int cli_not_yet(const cli_options *o, char *err, size_t len);
/* the FFT grid for the scene, refused (EXIT_INPUT, message) when it does
 * not fit in memory */
int cli_fft_grid(const cli_options *o, size_t *n, double *L, char *err, size_t len);
/* every check of one scene, as solve makes them (the library's ranges,
 * the combinations not implemented, options that apply to the other
 * method): 0, or EXIT_INPUT with the message; command "validate" and
 * "bench" run both methods and take the FFT options with either */
int cli_check_scene(const cli_options *o, const char *command, char *err, size_t len);
/* a number written whole in plain decimal (no hexadecimal, no spaces):
 * finite, nothing after it (subnormals accepted) */
int cli_parse_number(const char *s, double *v);
/* the length of the plain decimal number at the start of s (0: none) */
size_t cli_decimal_len(const char *s);
/* an input file (--scene, --against) opened for reading: NULL with the
 * message in err unless it is a regular file (never blocks on a FIFO) */
FILE *cli_open_input(const char *opt, const char *path, const char *what, char *err, size_t len);
/* one line into buf: 1, 0 at the end, -1 too long for cap, -2 a NUL byte */
int cli_read_line(FILE *f, char *buf, size_t cap);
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
