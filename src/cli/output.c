/* output.c: what `softdrop solve` prints (doc/interface.md keys) and the
 * profile table, written to a temporary file and renamed into place so
 * that no partial file is ever left under the requested name. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"

#define DEG (180.0 / M_PI)

static const char *geometry_name(sd_geometry g) { return g == SD_GEOMETRY_AXI ? "axi" : "2d"; }
static const char *method_name(sd_method m) { return m == SD_METHOD_FFT ? "fft" : "bie"; }

/* the keys of one solve (doc/interface.md) in one place: JSON objects, sweep
 * tables and their header all read this list.  MAXF bounds the longest
 * list (10 inputs with --thickness, 29 outputs with --nonlinear and --fixed-volume, status);
 * add() refuses to write past it, and test_output checks every combination */
#define MAXF 48
struct fields {
  int n, ninputs; /* ninputs: the scene echoes come first */
  const char *key[MAXF];
  char val[MAXF][40];
  int text[MAXF];
};

static void add(struct fields *f, const char *k, int text, const char *fmt, double v,
                const char *s)
{
  if (f->n >= MAXF)
    return;
  f->key[f->n] = k;
  if (text)
    snprintf(f->val[f->n], sizeof f->val[0], "%s", s);
  else
    snprintf(f->val[f->n], sizeof f->val[0], fmt, v);
  f->text[f->n++] = text;
}
static void add_text(struct fields *f, const char *k, const char *v) { add(f, k, 1, NULL, 0.0, v); }
static void add_num(struct fields *f, const char *k, const char *fmt, double v) { add(f, k, 0, fmt, v, NULL); }

/* the assembly echoed, one of doc/interface.md's dense, sparse, auto: the one
 * the library reports it used (sd_result's assembly); the Fourier method
 * and the rigid solid assemble no system, and echo --assembly as given */
static int assembles(const sd_scene *s) { return s->method != SD_METHOD_FFT && s->softness != 0.0; }
const char *cli_assembly_used(const sd_scene *s, const sd_result *r)
{
  sd_assembly a = r && r->assembly != SD_ASSEMBLY_AUTO ? r->assembly : s->assembly;
  return a == SD_ASSEMBLY_DENSE ? "dense" : a == SD_ASSEMBLY_SPARSE ? "sparse" : "auto";
}

/* status NULL: no status key (solve) */
static void collect(const cli_options *o, const sd_result *r, const char *status,
                    struct fields *f)
{
  const sd_scene *s = &o->scene;
  const char *asm_used = cli_assembly_used(s, r);
  const char *g = "%.17g", *e = "%.3g";
  f->n = 0;
  add_text(f, "geometry", geometry_name(s->geometry));
  add_num(f, "softness", g, s->softness);
  add_num(f, "gamma_ratio", g, s->gamma_ratio);
  add_num(f, "width", g, s->width);
  add_num(f, "tol", g, s->tol);
  add_text(f, "method", method_name(s->method));
  add_text(f, "assembly", asm_used);
  add_num(f, "young", g, s->young_deg);
  add_num(f, "nonlinear", "%.0f", (double)s->nonlinear);
  if (isfinite(s->thickness)) /* a layer on a rigid base (absent: the half-space) */
    add_num(f, "thickness", g, s->thickness);
  f->ninputs = f->n; /* the inputs end here */
  add_num(f, "theta", g, r->theta * DEG);
  add_num(f, "theta_sl", g, r->theta_sl * DEG);
  add_num(f, "theta_sv", g, r->theta_sv * DEG);
  add_num(f, "theta_s", g, r->theta_s * DEG);
  add_num(f, "epsilon", g, r->epsilon * DEG);
  add_num(f, "h0", g, r->h0);
  add_num(f, "h1", g, r->h1);
  add_num(f, "F_el", g, r->F_el);
  add_num(f, "F_S", g, r->F_S);
  add_num(f, "F_gamma", g, r->F_gamma);
  if (s->geometry == SD_GEOMETRY_AXI)
    add_num(f, "volume", g, r->volume);
  else
    add_num(f, "area", g, r->area);
  add_num(f, "unknowns", "%.0f", (double)r->unknowns);
  add_num(f, "seconds", e, r->seconds);
  add_num(f, "error_estimate", e, r->error_estimate);
  add_num(f, "rcond", e, r->rcond);
  add_num(f, "nonzeros", "%.0f", (double)r->nonzeros);
  add_num(f, "seconds_assembly", e, r->seconds_assembly);
  add_num(f, "seconds_factor", e, r->seconds_factor);
  if (s->nonlinear) {
    add_num(f, "newton_iterations", "%.0f", (double)r->newton_iterations);
    add_num(f, "newton_total", "%.0f", (double)r->newton_total);
  }
  if (s->fixed_volume) {
    add_num(f, "R_over_R0", g, r->R_over_R0);
    add_num(f, "dF_el", g, r->dF_el);
    add_num(f, "dF_S", g, r->dF_S);
    add_num(f, "dF_gamma", g, r->dF_gamma);
    add_num(f, "dF_total", g, r->dF_total);
  }
  add_num(f, "ferr", e, r->ferr);
  add_num(f, "nodes", "%.0f", (double)r->nodes);
  if (status)
    add_text(f, "status", status);
}

void cli_print_header(FILE *out, const cli_options *o, int table)
{
  if (table == TABLE_JSONL)
    return;
  struct fields f;
  sd_result r;
  memset(&r, 0, sizeof r);
  collect(o, &r, "", &f);
  for (int i = 0; i < f.n; i++)
    fprintf(out, "%s%s", i ? (table == TABLE_CSV ? "," : "\t") : "", f.key[i]);
  fprintf(out, "\n");
}

/* one row; a failed row carries the inputs and status only, never a NaN */
void cli_print_row(FILE *out, const cli_options *o, const sd_result *r, int table,
                   const char *status)
{
  struct fields f;
  collect(o, r, status, &f);
  int failed = status && !strcmp(status, "failed");
  if (table == TABLE_JSONL)
    fprintf(out, "{");
  int first = 1;
  for (int i = 0; i < f.n; i++) {
    int empty = failed && i >= f.ninputs && strcmp(f.key[i], "status");
    if (table == TABLE_JSONL) {
      if (empty) continue;
      fprintf(out, "%s\"%s\": ", first ? "" : ", ", f.key[i]);
      fprintf(out, f.text[i] ? "\"%s\"" : "%s", f.val[i]);
      first = 0;
    } else {
      fprintf(out, "%s%s", i ? (table == TABLE_CSV ? "," : "\t") : "", empty ? "" : f.val[i]);
    }
  }
  fprintf(out, table == TABLE_JSONL ? "}\n" : "\n");
}

void cli_print_result(FILE *out, const cli_options *o, const sd_result *r)
{
  const sd_scene *s = &o->scene;
  const char *asm_used = cli_assembly_used(s, r);
  if (o->format == FORMAT_JSON) {
    cli_print_row(out, o, r, TABLE_JSONL, NULL);
    return;
  }
  fprintf(out, "# softdrop solve: geometry %s, S = %g, c = %g, A = %g, tol = %g, method %s, assembly %s%s\n",
          geometry_name(s->geometry), s->softness, s->gamma_ratio, s->width, s->tol,
          method_name(s->method), asm_used, assembles(s) ? "" : " (no system assembled)");
  if (isfinite(s->thickness))
    fprintf(out, "# layer of thickness T = %g on a rigid base\n", s->thickness);
  fprintf(out, "theta           %.12f deg   macroscopic (apparent) contact angle\n", r->theta * DEG);
  fprintf(out, "theta_sl        %.12f deg   wet solid angle from the horizontal\n", r->theta_sl * DEG);
  fprintf(out, "theta_sv        %.12f deg   dry solid angle from the horizontal\n", r->theta_sv * DEG);
  fprintf(out, "theta_s         %.12f deg   solid opening angle\n", r->theta_s * DEG);
  fprintf(out, "epsilon         %.12f deg   rotation of the contact-line geometry\n", r->epsilon * DEG);
  fprintf(out, "h0              %.12e     central deflection h(0), units of R\n", r->h0);
  fprintf(out, "h1              %.12e     contact-line elevation h(1), units of R\n", r->h1);
  int axi = s->geometry == SD_GEOMETRY_AXI;
  fprintf(out, "F_el            %.12e     elastic energy, units of gamma %s\n", r->F_el, axi ? "R^2" : "R");
  fprintf(out, "F_S             %.12e     solid surface energy (excess)\n", r->F_S);
  fprintf(out, "F_gamma         %.12e     liquid %s energy\n", r->F_gamma, axi ? "cap area" : "arc length");
  if (axi)
    fprintf(out, "volume          %.12e     drop volume, units of R^3\n", r->volume);
  else
    fprintf(out, "area            %.12e     drop area, units of R^2\n", r->area);
  if (r->nodes > r->unknowns)
    fprintf(out, "unknowns        %zu     of the factored system (%zu mesh nodes, levels compressed)\n",
            r->unknowns, r->nodes);
  else
    fprintf(out, "unknowns        %zu\n", r->unknowns);
  fprintf(out, "seconds         %.4f\n", r->seconds);
  fprintf(out, "error_estimate  %.2e\n", r->error_estimate);
  fprintf(out, "rcond           %.2e\n", r->rcond);
  fprintf(out, "ferr            %.2e\n", r->ferr);
  fprintf(out, "nonzeros        %zu\n", r->nonzeros);
  if (s->nonlinear)
    fprintf(out, "newton          %d steps from the linear solution, %d over the theta iteration\n",
            r->newton_iterations, r->newton_total);
  if (s->fixed_volume) {
    fprintf(out, "R_over_R0       %.12f       %s\n", r->R_over_R0,
            s->geometry == SD_GEOMETRY_AXI ? "radius over that of the hemisphere of equal volume"
                                           : "half-width over that of the rigid drop of equal area");
    fprintf(out, "dF_el           %.12e     energies in units gamma R0 (R0^2 axi), relative to the rigid drop\n", r->dF_el);
    fprintf(out, "dF_S            %.12e\n", r->dF_S);
    fprintf(out, "dF_gamma        %.12e\n", r->dF_gamma);
    fprintf(out, "dF_total        %.12e\n", r->dF_total);
  }
}

/* ---- files.  softdrop writes regular files only: a target that exists
 * must be a regular file (not a directory, device, pipe or symbolic link,
 * which a rename would replace by a file), and everything is checked
 * before the work starts.  The data go to a temporary file created
 * exclusively in the target's directory (a short name, so that any legal
 * target name works), with the permissions the umask gives a new file,
 * and are renamed into place when complete. */

int cli_check_target(const char *opt, const char *path, char *err, size_t len)
{
  size_t n = strlen(path);
  if (n == 0) {
    snprintf(err, len, "%s needs a file name", opt);
    return EXIT_INPUT;
  }
  if (path[n - 1] == '/') {
    snprintf(err, len, "%s '%s' names a directory, not a file", opt, path);
    return EXIT_INPUT;
  }
  struct stat st;
  if (lstat(path, &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      snprintf(err, len, "%s '%s' is a symbolic link: give the file it points to (softdrop does not replace a link by a file)", opt, path);
      return EXIT_INPUT;
    }
    if (!S_ISREG(st.st_mode)) {
      snprintf(err, len, "%s '%s' is %s, not a regular file", opt, path,
               S_ISDIR(st.st_mode) ? "a directory" : "a device, pipe or socket");
      return EXIT_INPUT;
    }
  } else if (errno != ENOENT) {
    snprintf(err, len, "%s '%s': %s", opt, path, strerror(errno));
    return EXIT_INPUT;
  }
  return 0;
}

/* ---- signals.  A temporary file is registered here from its creation to
 * its rename or removal, with the signals below blocked around each step,
 * so that a signal that ends the process removes it first (SIGINT and
 * SIGTERM too, unless a sweep has taken them for its orderly stop).
 * SIGXFSZ (a file-size limit, ulimit -f) is ignored: write() then fails
 * with EFBIG and the ordinary error path reports it and cleans up.  A
 * signal other than SIGINT and SIGTERM that was ignored when softdrop
 * started (nohup) stays ignored; SIGINT and SIGTERM are caught always, as
 * before (a shell starts a background job with SIGINT ignored). */
static const int fatal_signals[] = {SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGALRM, SIGUSR1, SIGUSR2};
#define NFATAL (sizeof fatal_signals / sizeof fatal_signals[0])
/* the registered names, copied (a handler in another thread never reads
 * memory that was freed) */
#define NPENDING 4
static char pending[NPENDING][4096];
static volatile sig_atomic_t pending_used[NPENDING];

static void on_fatal_signal(int sig)
{
  for (size_t i = 0; i < NPENDING; i++)
    if (pending_used[i])
      unlink(pending[i]);
  signal(sig, SIG_DFL);
  raise(sig);
}

void cli_signals_init(void)
{
  signal(SIGXFSZ, SIG_IGN);
  for (size_t i = 0; i < NFATAL; i++) {
    struct sigaction old, sa;
    int sig = fatal_signals[i];
    if (sig != SIGINT && sig != SIGTERM && sigaction(sig, NULL, &old) == 0 &&
        old.sa_handler == SIG_IGN)
      continue;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t j = 0; j < NFATAL; j++)
      sigaddset(&sa.sa_mask, fatal_signals[j]);
    sigaction(fatal_signals[i], &sa, NULL);
  }
}

void cli_signals_block(sigset_t *old)
{
  sigset_t set;
  sigemptyset(&set);
  for (size_t i = 0; i < NFATAL; i++)
    sigaddset(&set, fatal_signals[i]);
  sigprocmask(SIG_BLOCK, &set, old);
}

void cli_signals_restore(const sigset_t *old) { sigprocmask(SIG_SETMASK, old, NULL); }

/* with the signals blocked: path removed on a fatal signal, or no longer */
static void pending_add(const char *path)
{
  if (strlen(path) >= sizeof pending[0])
    return; /* longer than any name open() takes */
  for (size_t i = 0; i < NPENDING; i++)
    if (!pending_used[i]) {
      strcpy(pending[i], path);
      pending_used[i] = 1;
      return;
    }
}
static void pending_drop(const char *path)
{
  for (size_t i = 0; i < NPENDING; i++)
    if (pending_used[i] && !strcmp(pending[i], path))
      pending_used[i] = 0;
}

int cli_temp_rename(char **tmp, const char *path)
{
  sigset_t old;
  cli_signals_block(&old);
  int rc = rename(*tmp, path);
  int e = errno;
  if (rc == 0) {
    pending_drop(*tmp);
    free(*tmp);
    *tmp = NULL;
  }
  cli_signals_restore(&old);
  errno = e;
  return rc;
}

void cli_temp_remove(char **tmp)
{
  if (!*tmp)
    return;
  sigset_t old;
  cli_signals_block(&old);
  unlink(*tmp);
  pending_drop(*tmp);
  cli_signals_restore(&old);
  free(*tmp);
  *tmp = NULL;
}

/* the permissions of a new file under the current umask */
static mode_t new_file_mode(void)
{
  mode_t m = umask(022);
  umask(m);
  return 0666 & ~m;
}

/* a temporary file in the directory of path, created exclusively */
static int temp_next_to(const char *path, char **tmp_out)
{
  const char *slash = strrchr(path, '/');
  size_t dl = slash ? (size_t)(slash - path) + 1 : 0;
  char *tmp = malloc(dl + 32);
  if (!tmp) {
    errno = ENOMEM;
    return -1;
  }
  memcpy(tmp, path, dl);
  strcpy(tmp + dl, ".softdrop-XXXXXX");
  sigset_t old;
  cli_signals_block(&old);
  int fd = mkstemp(tmp);
  if (fd >= 0)
    pending_add(tmp);
  cli_signals_restore(&old);
  if (fd < 0) {
    int e = errno;
    free(tmp);
    errno = e;
    return -1;
  }
  if (fchmod(fd, new_file_mode()) != 0) {
    int e = errno;
    close(fd);
    cli_temp_remove(&tmp);
    errno = e;
    return -1;
  }
  *tmp_out = tmp;
  return fd;
}

int cli_outfile_open(cli_outfile *of, const char *opt, const char *path, char *err, size_t len)
{
  memset(of, 0, sizeof *of);
  of->fd = -1;
  if (cli_check_target(opt, path, err, len))
    return EXIT_INPUT;
  int fd = temp_next_to(path, &of->tmp);
  if (fd < 0) {
    snprintf(err, len, "%s: cannot create a file next to '%s': %s", opt, path, strerror(errno));
    return EXIT_INPUT;
  }
  of->fd = fd;
  of->path = path;
  of->opt = opt;
  return 0;
}

void cli_outfile_discard(cli_outfile *of)
{
  if (of->fd >= 0)
    close(of->fd);
  cli_temp_remove(&of->tmp);
  of->fd = -1;
}

/* FILE.partial for the rows of a sweep, created exclusively: whatever is
 * there already is refused, a regular file too (another sweep may be
 * writing it: replacing it lost that sweep's rows while it reported
 * success), so that a second sweep on one --output stops before any work;
 * a name too long for the suffix falls back to a temporary name in the
 * same directory.  *part is malloc'ed. */
int cli_partial_open(const char *output, char **part, char *err, size_t len)
{
  *part = NULL;
  size_t n = strlen(output);
  char *p = malloc(n + 16);
  if (!p) {
    snprintf(err, len, "--output: out of memory");
    return -1;
  }
  snprintf(p, n + 16, "%s.partial", output);
  int fd = open(p, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd >= 0) {
    *part = p;
    return fd;
  }
  if (errno == ENAMETOOLONG) {
    free(p);
    fd = temp_next_to(output, &p);
    if (fd < 0) {
      snprintf(err, len, "--output: cannot create a file next to '%s': %s", output, strerror(errno));
      return -1;
    }
    *part = p;
    return fd;
  }
  struct stat st;
  if (errno == EEXIST && lstat(p, &st) == 0 && S_ISREG(st.st_mode))
    snprintf(err, len, "--output: '%s' exists: another sweep is writing it, or an interrupted one left it (remove it to start again)", p);
  else if (errno == EEXIST)
    snprintf(err, len, "--output: '%s' exists and is not a regular file (softdrop does not write through it)", p);
  else
    snprintf(err, len, "--output: cannot create '%s': %s", p, strerror(errno));
  free(p);
  return -1;
}

static int finite_profile(const sd_profile *p)
{
  for (size_t i = 0; i < p->n; i++)
    if (!isfinite(p->x[i]) || !isfinite(p->h[i]) || !isfinite(p->dh[i]) ||
        (p->wet[i] && !isfinite(p->H[i])))
      return 0;
  return 1;
}

int cli_write_profile(cli_outfile *of, const cli_options *o, const sd_result *r,
                      const sd_profile *p, char *err, size_t errlen)
{
  const char *path = of->path;
  if (!finite_profile(p)) {
    snprintf(err, errlen, "--profile: the profile holds a value that is not a number; '%s' not written", path);
    cli_outfile_discard(of);
    return -1;
  }
  FILE *f = fdopen(of->fd, "w");
  if (!f) {
    snprintf(err, errlen, "--profile: cannot write '%s': %s", path, strerror(errno));
    cli_outfile_discard(of);
    return -1;
  }
  of->fd = -1; /* f owns it now */
  const sd_scene *s = &o->scene;
  fprintf(f, "# softdrop profile: geometry %s, softness %.17g, gamma_ratio %.17g, width %.17g, tol %.3g%s%s\n",
          geometry_name(s->geometry), s->softness, s->gamma_ratio, s->width, s->tol,
          s->young_deg != 90.0 ? ", young" : "", s->nonlinear ? ", nonlinear" : "");
  if (s->young_deg != 90.0)
    fprintf(f, "# young %.17g deg\n", s->young_deg);
  if (isfinite(s->thickness))
    fprintf(f, "# layer of thickness %.17g on a rigid base\n", s->thickness);
  if (s->method == SD_METHOD_FFT)
    fprintf(f, "# method fft: h, h' read from the grid (windowed sinc), out to its half-period\n");
  if (s->fixed_volume)
    fprintf(f, "# fixed volume: R/R0 = %.17g; softness and width above are per R0, lengths below in units of R\n",
            r->R_over_R0);
  fprintf(f, "# theta %.17g deg, h1 %.17g\n", r->theta * DEG, r->h1);
  fprintf(f, "# columns: %s  h  h'  H (liquid arc, wet side %s <= 1; '-' outside)\n",
          s->geometry == SD_GEOMETRY_AXI ? "r" : "x", s->geometry == SD_GEOMETRY_AXI ? "r" : "|x|");
  fprintf(f, "# at x = 1 with A = 0 the slope jumps; h' there is the mean of the two sides\n");
  for (size_t i = 0; i < p->n; i++) {
    if (p->wet[i])
      fprintf(f, "%.17g\t%.17g\t%.17g\t%.17g\n", p->x[i], p->h[i], p->dh[i], p->H[i]);
    else
      fprintf(f, "%.17g\t%.17g\t%.17g\t-\n", p->x[i], p->h[i], p->dh[i]);
  }
  errno = 0;
  int bad = ferror(f);
  bad |= fflush(f) != 0;
  bad |= fsync(fileno(f)) != 0;
  bad |= fclose(f) != 0;
  /* the target is checked again: it may have changed during the solve */
  if (bad || cli_check_target("--profile", path, err, errlen) || cli_temp_rename(&of->tmp, path) != 0) {
    if (bad || errno)
      snprintf(err, errlen, "--profile: cannot write '%s': %s", path, strerror(errno ? errno : EIO));
    cli_outfile_discard(of);
    return -1;
  }
  return 0;
}
