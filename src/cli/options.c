/* options.c: command-line options and scene files of `softdrop solve`
 * (doc/interface.md).  Every value is checked whole: a number must parse to
 * its last character and be finite; the library then checks the ranges. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"

/* the length of the longest prefix of s in the grammar of a plain decimal
 * number: [+-] digits [. [digits]] | [+-] . digits, then [eE [+-] digits];
 * no spaces, no hexadecimal (0x1p-3), no inf or nan.  0: none */
size_t cli_decimal_len(const char *s)
{
  size_t i = 0, d = 0;
  if (s[i] == '+' || s[i] == '-')
    i++;
  while (s[i] >= '0' && s[i] <= '9')
    i++, d++;
  if (s[i] == '.') {
    i++;
    while (s[i] >= '0' && s[i] <= '9')
      i++, d++;
  }
  if (!d)
    return 0;
  if (s[i] == 'e' || s[i] == 'E') {
    size_t j = i + 1;
    if (s[j] == '+' || s[j] == '-')
      j++;
    if (s[j] >= '0' && s[j] <= '9') {
      while (s[j] >= '0' && s[j] <= '9')
        j++;
      i = j;
    }
  }
  return i;
}

/* a number written whole in plain decimal (cli_decimal_len), finite.
 * strtod sets ERANGE on underflow too: a subnormal or a value that rounds
 * to zero is still a number; overflow is refused */
int cli_parse_number(const char *s, double *v)
{
  if (!s || !*s || cli_decimal_len(s) != strlen(s))
    return -1;
  char *end;
  errno = 0;
  double x = strtod(s, &end);
  if (end == s || *end != '\0' || !isfinite(x) || (errno == ERANGE && fabs(x) > 1.0))
    return -1;
  *v = x;
  return 0;
}

/* an input file (--scene, --against): a regular file only.  Opened without
 * blocking (a FIFO would wait for a writer for ever), checked with fstat,
 * then read as usual.  NULL with err set (naming opt) when refused. */
FILE *cli_open_input(const char *opt, const char *path, const char *what, char *err, size_t len)
{
  if (!path || !*path) {
    snprintf(err, len, "%s needs a file name", opt);
    return NULL;
  }
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    snprintf(err, len, "%s: cannot open '%s': %s", opt, path, strerror(errno));
    return NULL;
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    snprintf(err, len, "%s: cannot open '%s': %s", opt, path, strerror(errno));
    close(fd);
    return NULL;
  }
  if (!S_ISREG(st.st_mode)) {
    snprintf(err, len, "%s '%s' is %s: a %s must be a regular file", opt, path,
             S_ISDIR(st.st_mode) ? "a directory" : "a device, pipe or socket", what);
    close(fd);
    return NULL;
  }
  int fl = fcntl(fd, F_GETFL);
  FILE *f = fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) < 0 ? NULL : fdopen(fd, "r");
  if (!f) {
    snprintf(err, len, "%s: cannot read '%s': %s", opt, path, strerror(errno ? errno : EIO));
    close(fd);
  }
  return f;
}

/* one line of a text file into buf (NUL-terminated, the newline kept):
 * 1, or 0 at the end of the file; -1 when the line does not fit in cap - 1
 * bytes, -2 when it holds a NUL byte (the rest of the line is consumed) */
int cli_read_line(FILE *f, char *buf, size_t cap)
{
  size_t n = 0;
  int c, nul = 0;
  while ((c = getc(f)) != EOF) {
    if (c == '\0')
      nul = 1;
    else if (n + 1 < cap)
      buf[n++] = (char)c;
    else {
      buf[n] = '\0';
      return nul ? -2 : -1;
    }
    if (c == '\n')
      break;
  }
  buf[n] = '\0';
  if (nul)
    return -2;
  return n > 0 || c != EOF ? 1 : 0;
}
#define parse_number cli_parse_number

static const char *const known_keys[] = {
  "softness", "gamma-ratio", "width", "tol", "young", "period", "grid", "geometry",
  "method", "assembly", "compression", "fft-far-field", "format", "profile",
  "nonlinear", "fixed-volume", "scene", "threads", "thickness", NULL};
/* its index in known_keys + 1, or 0 */
static int known_key(const char *k)
{
  for (int i = 0; known_keys[i]; i++)
    if (!strcmp(k, known_keys[i]))
      return i + 1;
  return 0;
}

int cli_given(const cli_options *o, const char *key)
{
  int k = known_key(key);
  return k && (o->given >> (k - 1) & 1u);
}

/* remember where a key was last set (NULL: the command line) */
static void note_source(cli_options *o, const char *key, const char *where)
{
  int i;
  for (i = 0; i < o->nfile; i++)
    if (!strcmp(o->from_file[i].key, key))
      break;
  if (!where) {
    if (i < o->nfile)
      o->from_file[i] = o->from_file[--o->nfile];
    return;
  }
  if (i == o->nfile) {
    if (o->nfile == (int)(sizeof o->from_file / sizeof o->from_file[0]) ||
        strlen(key) >= sizeof o->from_file[0].key)
      return;
    o->nfile++;
  }
  snprintf(o->from_file[i].key, sizeof o->from_file[i].key, "%s", key);
  snprintf(o->from_file[i].where, sizeof o->from_file[i].where, "%s", where);
}

/* what a key takes, for the message on an empty value */
static const char *allowed(const char *k)
{
  static const char *const tab[][2] = {
    {"softness", "0 or [1e-12, 1e8]"}, {"gamma-ratio", "[1e-3, 1]"},
    {"width", "0 or [1e-12, 0.1]"}, {"tol", "[1e-12, 1e-2]"}, {"young", "(0, 180) degrees"},
    {"period", "> 0"}, {"grid", "a whole number in [16, 4e9]"}, {"geometry", "2d or axi"},
    {"method", "bie or fft"}, {"assembly", "dense, sparse or auto"},
    {"compression", "auto or off"}, {"fft-far-field", "subtract or none"},
    {"format", "text or json"}, {"nonlinear", "true or false"},
    {"fixed-volume", "true or false"}, {"threads", "a whole number in [1, 1024]"},
    {"thickness", "[1e-4, 1e3]"}};
  for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++)
    if (!strcmp(k, tab[i][0]))
      return tab[i][1];
  return NULL;
}

static int apply(cli_options *o, const char *key, const char *value,
                 const char *where);
int cli_apply(cli_options *o, const char *key, const char *value,
              const char *where)
{
  int rc = apply(o, key, value, where);
  if (!rc)
    note_source(o, key, where);
  return rc;
}

#define BAD(...)                                          \
  do {                                                    \
    snprintf(o->err, sizeof o->err, __VA_ARGS__);         \
    return EXIT_INPUT;                                    \
  } while (0)

static int apply(cli_options *o, const char *key, const char *value,
                 const char *where)
{
  double v;
  const char *w = where ? where : "";
  const char *sep = where ? ": " : "";
  /* an empty value is an error for every key (a scene file's "nonlinear ="
   * once turned the option on); a flag on the command line has no value */
  if (value && !*value && allowed(key)) {
    if (!where && (!strcmp(key, "nonlinear") || !strcmp(key, "fixed-volume")))
      BAD("--%s takes no value (in a scene file: %s = true or false), got '--%s='", key, key, key);
    BAD("%s%s%s%s has an empty value (it takes %s)", w, sep, where ? "key " : "--", key, allowed(key));
  }
  if (!strcmp(key, "nonlinear") || !strcmp(key, "fixed-volume")) {
    int on;
    if (!value || !strcmp(value, "true") || !strcmp(value, "1") || !strcmp(value, "yes"))
      on = 1;
    else if (!strcmp(value, "false") || !strcmp(value, "0") || !strcmp(value, "no"))
      on = 0;
    else
      BAD("%s%s--%s takes no value (in a scene file: true or false), got '%s'", w, sep, key, value);
    if (key[0] == 'n')
      o->scene.nonlinear = on;
    else
      o->scene.fixed_volume = on;
    return 0;
  }
  if (!value)
    BAD("%s%s--%s needs a value", w, sep, key);
  struct { const char *name; double *dst; const char *range; } nums[] = {
    {"softness", &o->scene.softness, "0 or [1e-12, 1e8]"},
    {"gamma-ratio", &o->scene.gamma_ratio, "[1e-3, 1]"},
    {"width", &o->scene.width, "0 or [1e-12, 0.1]"},
    {"tol", &o->scene.tol, "[1e-12, 1e-2]"},
    {"young", &o->scene.young_deg, "(0, 180) degrees"},
    {"thickness", &o->scene.thickness, "[1e-4, 1e3]"},
    {"period", &o->period, "> 0"},
  };
  for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++)
    if (!strcmp(key, nums[i].name)) {
      if (parse_number(value, &v))
        BAD("%s%s--%s must be a finite number in %s, got '%s'", w, sep, key, nums[i].range, value);
      if (nums[i].dst == &o->period && !(v > 0.0))
        BAD("%s%s--period must be > 0 (the half-period of the FFT grid), got %.17g", w, sep, v);
      *nums[i].dst = v;
      return 0;
    }
  if (!strcmp(key, "grid")) {
    if (parse_number(value, &v) || v < 16 || v > 4e9 || v != floor(v))
      BAD("%s%s--grid must be a whole number in [16, 4e9], got '%s'", w, sep, value);
    o->grid = (long)v;
    return 0;
  }
  if (!strcmp(key, "geometry")) {
    if (!strcmp(value, "2d")) o->scene.geometry = SD_GEOMETRY_2D;
    else if (!strcmp(value, "axi")) o->scene.geometry = SD_GEOMETRY_AXI;
    else BAD("%s%s--geometry must be 2d or axi, got '%s'", w, sep, value);
    return 0;
  }
  if (!strcmp(key, "method")) {
    if (!strcmp(value, "bie")) o->scene.method = SD_METHOD_BIE;
    else if (!strcmp(value, "fft")) o->scene.method = SD_METHOD_FFT;
    else BAD("%s%s--method must be bie or fft, got '%s'", w, sep, value);
    return 0;
  }
  if (!strcmp(key, "assembly")) {
    if (!strcmp(value, "dense")) o->scene.assembly = SD_ASSEMBLY_DENSE;
    else if (!strcmp(value, "sparse")) o->scene.assembly = SD_ASSEMBLY_SPARSE;
    else if (!strcmp(value, "auto")) o->scene.assembly = SD_ASSEMBLY_AUTO;
    else BAD("%s%s--assembly must be dense, sparse or auto, got '%s'", w, sep, value);
    return 0;
  }
  if (!strcmp(key, "compression")) {
    if (!strcmp(value, "auto")) o->scene.compression = SD_COMPRESSION_AUTO;
    else if (!strcmp(value, "off")) o->scene.compression = SD_COMPRESSION_OFF;
    else BAD("%s%s--compression must be auto or off, got '%s'", w, sep, value);
    return 0;
  }
  if (!strcmp(key, "fft-far-field")) {
    if (strcmp(value, "subtract") && strcmp(value, "none"))
      BAD("%s%s--fft-far-field must be subtract or none, got '%s'", w, sep, value);
    o->fft_far_field = !strcmp(value, "none") ? "none" : "subtract";
    o->ff_given = 1;
    return 0;
  }
  if (!strcmp(key, "format")) {
    if (!strcmp(value, "text")) o->format = FORMAT_TEXT;
    else if (!strcmp(value, "json")) o->format = FORMAT_JSON;
    else BAD("%s%s--format must be text or json, got '%s'", w, sep, value);
    return 0;
  }
  if (!strcmp(key, "threads")) {
    if (where)
      BAD("%s%sthreads is not a scene key (give --threads on the command line)", w, sep);
    if (parse_number(value, &v) || v < 1 || v > SD_THREADS_MAX || v != floor(v))
      BAD("--threads must be a whole number in [1, %d], got '%s'", SD_THREADS_MAX, value);
    o->threads = (int)v;
    return 0;
  }
  if (!strcmp(key, "profile")) {
    if (where)
      BAD("%s%sprofile is not a scene key (give --profile on the command line)", w, sep);
    if (!*value)
      BAD("--profile needs a file name");
    o->profile = value;
    return 0;
  }
  BAD("%s%sunknown option --%s (see softdrop solve --help)", w, sep, key);
}

static char *trim(char *s)
{
  while (*s == ' ' || *s == '\t')
    s++;
  char *e = s + strlen(s);
  while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\n' || e[-1] == '\r'))
    *--e = '\0';
  return s;
}

int cli_read_scene_file(cli_options *o, const char *path)
{
  FILE *f = cli_open_input("--scene", path, "scene file", o->err, sizeof o->err);
  if (!f)
    return EXIT_INPUT;
  int rc = cli_read_scene_stream(o, f, path);
  if (!rc && ferror(f)) {
    fclose(f);
    BAD("--scene: cannot read '%s': %s", path, strerror(errno ? errno : EIO));
  }
  fclose(f);
  return rc;
}

int cli_read_scene_stream(cli_options *o, FILE *f, const char *path)
{
  char line[1024], where[512];
  char seen[32][32];
  int nseen = 0, lineno = 0, rc = 0, got;
  while ((got = cli_read_line(f, line, sizeof line)) != 0) {
    lineno++;
    snprintf(where, sizeof where, "%s:%d", path, lineno);
    if (got == -2) {
      snprintf(o->err, sizeof o->err, "%s: NUL byte in the line (a scene file is text: key = value lines)", where);
      rc = EXIT_INPUT;
      break;
    }
    if (got < 0) {
      snprintf(o->err, sizeof o->err, "%s: line longer than %zu characters", where, sizeof line - 2);
      rc = EXIT_INPUT;
      break;
    }
    char *hash = strchr(line, '#');
    if (hash)
      *hash = '\0';
    char *s = trim(line);
    if (!*s)
      continue;
    char *eq = strchr(s, '=');
    if (!eq) {
      snprintf(o->err, sizeof o->err, "%s: expected 'key = value', got '%s'", where, s);
      rc = EXIT_INPUT;
      break;
    }
    *eq = '\0';
    char *key = trim(s), *val = trim(eq + 1);
    if (!strcmp(key, "scene")) {
      snprintf(o->err, sizeof o->err, "%s: scene files do not nest", where);
      rc = EXIT_INPUT;
      break;
    }
    for (int i = 0; i < nseen; i++)
      if (!strcmp(seen[i], key)) {
        snprintf(o->err, sizeof o->err, "%s: duplicate key '%s'", where, key);
        rc = EXIT_INPUT;
      }
    if (rc)
      break;
    if (nseen < 32 && strlen(key) < 32)
      strcpy(seen[nseen++], key);
    if ((rc = cli_apply(o, key, val, where)))
      break;
  }
  return rc;
}

int cli_parse_solve(int argc, char **argv, int first, cli_options *o, int *help)
{
  *help = 0;
  /* a scene file first, so that the command line wins */
  for (int i = first; i < argc; i++) {
    if (!strcmp(argv[i], "--scene") || !strncmp(argv[i], "--scene=", 8)) {
      const char *path = argv[i][7] == '=' ? argv[i] + 8 : (i + 1 < argc ? argv[i + 1] : NULL);
      if (!path)
        BAD("--scene needs a file name");
      int rc = cli_read_scene_file(o, path);
      if (rc)
        return rc;
    }
  }
  for (int i = first; i < argc; i++) {
    char *a = argv[i];
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      *help = 1;
      return 0;
    }
    if (strncmp(a, "--", 2) || !a[2])
      BAD("unexpected argument '%s' (options start with --; see softdrop solve --help)", a);
    char key[64];
    const char *val = NULL;
    const char *eq = strchr(a + 2, '=');
    size_t len = eq ? (size_t)(eq - (a + 2)) : strlen(a + 2);
    if (len >= sizeof key)
      BAD("unknown option '%.40s...'", a);
    memcpy(key, a + 2, len);
    key[len] = '\0';
    int kk = known_key(key);
    if (!kk)
      BAD("unknown option --%s (see softdrop --help)", key);
    o->given |= 1u << (kk - 1);
    int flag = !strcmp(key, "nonlinear") || !strcmp(key, "fixed-volume");
    if (eq)
      val = eq + 1;
    else if (!flag) {
      if (i + 1 >= argc)
        BAD("--%s needs a value", key);
      val = argv[++i];
    }
    if (!strcmp(key, "scene"))
      continue;
    int rc = cli_apply(o, key, val, NULL);
    if (rc)
      return rc;
  }
  return 0;
}

int cli_setup(int argc, char **argv, int first, const char *command,
              cli_options *o, int *done)
{
  memset(o, 0, sizeof *o);
  sd_scene_set_default(&o->scene);
  o->format = FORMAT_TEXT;
  o->fft_far_field = "subtract";
  *done = 0;
  int help;
  if (cli_parse_solve(argc, argv, first, o, &help)) {
    fprintf(stderr, "softdrop: %s\n", o->err);
    *done = 1;
    return EXIT_INPUT;
  }
  if (help) {
    cli_usage(stdout, command);
    *done = 1;
    return EXIT_OK;
  }
  /* what only solve writes: refused elsewhere, not ignored */
  const char *only_solve = NULL;
  if (command && strcmp(command, "solve") && o->format == FORMAT_JSON)
    only_solve = !strcmp(command, "sweep") ? "--format json is for solve (a sweep's table: --table jsonl)"
                                           : "--format json is for solve";
  else if (command && (!strcmp(command, "validate") || !strcmp(command, "bench")) && o->profile)
    only_solve = "--profile is for solve";
  if (only_solve) {
    if (!strcmp(command, "sweep"))
      fprintf(stderr, "softdrop: %s\n", only_solve);
    else
      fprintf(stderr, "softdrop: %s; %s writes text only\n", only_solve, command);
    *done = 1;
    return EXIT_INPUT;
  }
  char msg[1024];
  if (cli_check_scene(o, command, msg, sizeof msg)) {
    fprintf(stderr, "softdrop: %s\n", msg);
    *done = 1;
    return EXIT_INPUT;
  }
  /* the one threading layer: OpenMP's count (--threads, else OpenMP's
   * default), the BLAS on one thread */
  sd_set_threads(o->threads);
  return 0;
}

int cli_check_scene(const cli_options *o, const char *command, char *err, size_t len)
{
  char msg[1024];
  const sd_scene *s = &o->scene;
  int both = command && (!strcmp(command, "validate") || !strcmp(command, "bench"));
  if (command && !strcmp(command, "bench") && isfinite(s->thickness)) {
    snprintf(err, len, "--thickness is not available with bench in this version (its table is the half-space's; bench/layer measures the layer)");
    return EXIT_INPUT;
  }
  if (sd_scene_check(s, msg, sizeof msg) || cli_not_yet(o, msg, sizeof msg)) {
    /* a key set in a scene file: name its line */
    char key[24];
    size_t k = 0;
    if (msg[0] == '-' && msg[1] == '-')
      while (k + 1 < sizeof key && msg[k + 2] && msg[k + 2] != ' ') {
        key[k] = msg[k + 2];
        k++;
      }
    key[k] = '\0';
    for (int i = 0; i < o->nfile; i++)
      if (k && !strcmp(o->from_file[i].key, key)) {
        snprintf(err, len, "%s: %s", o->from_file[i].where, msg);
        return EXIT_INPUT;
      }
    snprintf(err, len, "%s", msg);
    return EXIT_INPUT;
  }
  if (!both && s->method == SD_METHOD_BIE) {
    const char *opt = o->grid > 0 ? "--grid" : o->period > 0.0 ? "--period" :
                      o->ff_given ? "--fft-far-field" : NULL;
    if (opt) {
      snprintf(err, len, "%s applies to --method fft only (the real-space method chooses its own mesh)", opt);
      return EXIT_INPUT;
    }
  }
  return 0;
}
