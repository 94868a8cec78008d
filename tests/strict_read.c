/* strict_read.c: a strict reader of everything softdrop writes, for the
 * tests (no Python on CI).
 *
 *   strict_read json|jsonl|tsv|csv|profile FILE [KEY...]
 *
 * json: one JSON object (and a newline); jsonl: one object a line; tsv,
 * csv: a header of keys, then rows of the same column count; profile: '#'
 * lines, then rows "x h h' H" with H a number or '-'.  Keys must be keys
 * of softdrop solve (no duplicates); geometry (2d, axi), method (bie,
 * fft), assembly (dense, sparse, auto: doc/interface.md's set) and status (ok,
 * tol, failed) hold strings from their sets, every other key a finite
 * number in JSON's grammar (not quoted), nonlinear 0 or 1.  A table cell may be empty only in a failed row,
 * and only outside the scene inputs.  Each KEY given must be present.
 * Prints one line, "ok: ..." or what is wrong and where; exit 0 or 1. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const num_keys[] = {
  "softness", "gamma_ratio", "width", "tol", "young", "nonlinear", "theta", "theta_sl",
  "theta_sv", "theta_s", "epsilon", "h0", "h1", "F_el", "F_S", "F_gamma", "area", "volume",
  "unknowns", "seconds", "error_estimate", "rcond", "nonzeros", "seconds_assembly",
  "seconds_factor", "newton_iterations", "newton_total", "R_over_R0", "dF_el", "dF_S",
  "dF_gamma", "dF_total", "ferr", "nodes", "thickness", NULL};
/* the scene inputs: never empty, even in a failed row */
static const char *const input_keys[] = {
  "geometry", "softness", "gamma_ratio", "width", "tol", "method", "assembly", "young",
  "nonlinear", "thickness", NULL};
static const char *const geometry_set[] = {"2d", "axi", NULL};
static const char *const method_set[] = {"bie", "fft", NULL};
/* doc/interface.md: --assembly dense|sparse|auto, and the echo is one of them */
static const char *const assembly_set[] = {"dense", "sparse", "auto", NULL};
/* numbers from a set: the echo of a flag */
static const char *const flag_set[] = {"0", "1", NULL};
static const char *const status_set[] = {"ok", "tol", "failed", NULL};

static int in(const char *const *set, const char *s)
{
  for (int i = 0; set[i]; i++)
    if (!strcmp(set[i], s))
      return 1;
  return 0;
}

/* the set of strings a key takes, or NULL for a number; -1: unknown key */
static int key_kind(const char *k, const char *const **set)
{
  *set = NULL;
  if (!strcmp(k, "geometry")) *set = geometry_set;
  else if (!strcmp(k, "method")) *set = method_set;
  else if (!strcmp(k, "assembly")) *set = assembly_set;
  else if (!strcmp(k, "status")) *set = status_set;
  else if (!in(num_keys, k)) return -1;
  return 0;
}

static char where[256];
static int fail(const char *fmt, const char *a, const char *b)
{
  printf("FAIL: %s: ", where);
  printf(fmt, a, b);
  printf("\n");
  return 1;
}

/* JSON's number grammar, whole string, finite */
static int json_number(const char *s, size_t n)
{
  size_t i = 0;
  if (i < n && s[i] == '-') i++;
  if (i >= n) return 0;
  if (s[i] == '0') i++;
  else if (isdigit((unsigned char)s[i])) while (i < n && isdigit((unsigned char)s[i])) i++;
  else return 0;
  if (i < n && s[i] == '.') {
    i++;
    if (i >= n || !isdigit((unsigned char)s[i])) return 0;
    while (i < n && isdigit((unsigned char)s[i])) i++;
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    if (i >= n || !isdigit((unsigned char)s[i])) return 0;
    while (i < n && isdigit((unsigned char)s[i])) i++;
  }
  if (i != n) return 0;
  char buf[64];
  if (n >= sizeof buf) return 0;
  memcpy(buf, s, n);
  buf[n] = '\0';
  return isfinite(strtod(buf, NULL));
}

#define MAXK 64
struct row { int n; char key[MAXK][32]; char val[MAXK][64]; int text[MAXK]; };

static int check_value(const char *k, const char *v, int text, int failed_row)
{
  const char *const *set;
  if (key_kind(k, &set) < 0)
    return fail("unknown key '%s'%s", k, "");
  if (!*v && !text) {
    if (failed_row && !in(input_keys, k))
      return 0;
    return fail("empty value for '%s'%s", k, "");
  }
  if (set) {
    if (!in(set, v))
      return fail("'%s' holds '%s', not one of its strings", k, v);
    return 0;
  }
  if (text)
    return fail("'%s' is a number but written as the string \"%s\"", k, v);
  if (!json_number(v, strlen(v)))
    return fail("'%s' holds '%s', not a finite number", k, v);
  if (!strcmp(k, "nonlinear") && !in(flag_set, v))
    return fail("'%s' holds '%s', not 0 or 1", k, v);
  return 0;
}

static int check_row(struct row *r, char **req, int nreq, int check_text)
{
  int failed_row = 0;
  for (int i = 0; i < r->n; i++) {
    for (int j = 0; j < i; j++)
      if (!strcmp(r->key[i], r->key[j]))
        return fail("duplicate key '%s'%s", r->key[i], "");
    if (!strcmp(r->key[i], "status") && !strcmp(r->val[i], "failed"))
      failed_row = 1;
  }
  for (int i = 0; i < r->n; i++) {
    const char *const *set;
    if (key_kind(r->key[i], &set) < 0)
      return fail("unknown key '%s'%s", r->key[i], "");
    /* tables carry no quotes: the kind comes from the key */
    int text = check_text ? r->text[i] : set != NULL;
    if (check_value(r->key[i], r->val[i], text, failed_row))
      return 1;
  }
  for (int q = 0; q < nreq; q++) {
    int found = 0;
    for (int i = 0; i < r->n; i++)
      if (!strcmp(r->key[i], req[q]) && (r->val[i][0] || !failed_row))
        found = 1;
    if (!found && !failed_row)
      return fail("key '%s' missing%s", req[q], "");
  }
  return 0;
}

/* one JSON object from s; *end after it */
static int parse_object(const char *s, const char **end, struct row *r)
{
  const char *p = s;
  r->n = 0;
  if (*p++ != '{')
    return fail("expected '{'%s%s", "", "");
  if (*p == '}') { *end = p + 1; return 0; }
  for (;;) {
    if (*p++ != '"')
      return fail("expected a quoted key near '%.20s'%s", p - 1, "");
    const char *k = p;
    while (*p && *p != '"' && *p != '\\') p++;
    if (*p != '"' || p - k >= 32)
      return fail("bad key near '%.20s'%s", k, "");
    if (r->n == MAXK)
      return fail("too many keys%s%s", "", "");
    memcpy(r->key[r->n], k, p - k);
    r->key[r->n][p - k] = '\0';
    p++;
    if (*p++ != ':' || *p++ != ' ')
      return fail("expected ': ' after '%s'%s", r->key[r->n], "");
    const char *v = p;
    int text = *p == '"';
    if (text) {
      v = ++p;
      while (*p && *p != '"') {
        if ((unsigned char)*p < 0x20 || (unsigned char)*p >= 0x7f || *p == '\\')
          return fail("control or non-ASCII byte in the string of '%s'%s", r->key[r->n], "");
        p++;
      }
      if (*p != '"')
        return fail("unterminated string for '%s'%s", r->key[r->n], "");
    } else {
      while (*p && *p != ',' && *p != '}') p++;
    }
    if (p - v >= 64)
      return fail("value of '%s' too long%s", r->key[r->n], "");
    memcpy(r->val[r->n], v, p - v);
    r->val[r->n][p - v] = '\0';
    if (!text && !r->val[r->n][0])
      return fail("missing value for '%s'%s", r->key[r->n], "");
    r->text[r->n++] = text;
    if (text) p++;
    if (*p == '}') { *end = p + 1; return 0; }
    if (*p++ != ',' || *p++ != ' ')
      return fail("expected ', ' or '}' after '%s'%s", r->key[r->n - 1], "");
  }
}

static char *slurp(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap + 1);
  size_t k;
  while (b && (k = fread(b + n, 1, cap - n, f)) > 0) {
    n += k;
    if (n == cap) {
      char *nb = realloc(b, 2 * cap + 1);
      if (!nb) { free(b); b = NULL; break; }
      b = nb;
      cap *= 2;
    }
  }
  fclose(f);
  if (!b) return NULL;
  b[n] = '\0';
  if (strlen(b) != n) { free(b); return NULL; } /* a NUL byte */
  *len = n;
  return b;
}

int main(int argc, char **argv)
{
  if (argc < 3) {
    fprintf(stderr, "usage: strict_read json|jsonl|tsv|csv|profile FILE [KEY...]\n");
    return 2;
  }
  const char *mode = argv[1], *path = argv[2];
  char **req = argv + 3;
  int nreq = argc - 3;
  size_t len;
  char *buf = slurp(path, &len);
  snprintf(where, sizeof where, "%s", path);
  if (!buf)
    return fail("cannot read the file, or it holds a NUL byte%s%s", "", "");
  if (len == 0 || buf[len - 1] != '\n')
    return fail("empty, or the last line has no newline%s%s", "", "");
  static struct row r;
  long rows = 0;
  if (!strcmp(mode, "json") || !strcmp(mode, "jsonl")) {
    const char *p = buf;
    int line = 0;
    while (*p) {
      line++;
      snprintf(where, sizeof where, "%s:%d", path, line);
      const char *end = p;
      if (parse_object(p, &end, &r) || check_row(&r, req, nreq, 1))
        return 1;
      if (*end != '\n')
        return fail("text after the object: '%.20s'%s", end, "");
      p = end + 1;
      rows++;
    }
    if (!strcmp(mode, "json") && rows != 1)
      return fail("expected one object%s%s", "", "");
    printf("ok: %s: %ld object(s), %d keys in the last\n", path, rows, r.n);
    free(buf);
    return 0;
  }
  if (!strcmp(mode, "tsv") || !strcmp(mode, "csv")) {
    char sep = mode[0] == 't' ? '\t' : ',';
    char *save, *line = strtok_r(buf, "\n", &save);
    static char hdr[MAXK][32];
    int nh = 0, lineno = 1;
    snprintf(where, sizeof where, "%s:1", path);
    for (char *c = line, *s = line;; c++) {
      if (*c == sep || !*c) {
        if (nh == MAXK || c - s >= 32 || c == s)
          return fail("bad header field%s%s", "", "");
        memcpy(hdr[nh], s, c - s);
        hdr[nh++][c - s] = '\0';
        if (!*c) break;
        s = c + 1;
      }
    }
    while ((line = strtok_r(NULL, "\n", &save))) {
      lineno++;
      snprintf(where, sizeof where, "%s:%d", path, lineno);
      r.n = 0;
      for (char *c = line, *s = line;; c++) {
        if (*c == sep || !*c) {
          if (r.n == nh)
            return fail("more columns than the header's%s%s", "", "");
          if (c - s >= 64)
            return fail("cell too long%s%s", "", "");
          snprintf(r.key[r.n], 32, "%s", hdr[r.n]);
          memcpy(r.val[r.n], s, c - s);
          r.val[r.n][c - s] = '\0';
          if (strchr(r.val[r.n], '"'))
            return fail("quote in column '%s'%s", hdr[r.n], "");
          r.text[r.n++] = 0;
          if (!*c) break;
          s = c + 1;
        }
      }
      if (r.n != nh) {
        char a[32], b[32];
        snprintf(a, sizeof a, "%d", r.n);
        snprintf(b, sizeof b, "%d", nh);
        return fail("%s columns, the header has %s", a, b);
      }
      if (check_row(&r, req, nreq, 0))
        return 1;
      rows++;
    }
    snprintf(where, sizeof where, "%s", path);
    struct row h;
    h.n = nh;
    for (int i = 0; i < nh; i++) { snprintf(h.key[i], 32, "%s", hdr[i]); }
    for (int q = 0; q < nreq; q++) {
      int found = 0;
      for (int i = 0; i < nh; i++) found |= !strcmp(hdr[i], req[q]);
      if (!found) return fail("column '%s' missing%s", req[q], "");
    }
    printf("ok: %s: %ld row(s) of %d columns\n", path, rows, nh);
    free(buf);
    return 0;
  }
  if (!strcmp(mode, "profile")) {
    char *save, *line = strtok_r(buf, "\n", &save);
    int lineno = 0;
    for (; line; line = strtok_r(NULL, "\n", &save)) {
      lineno++;
      snprintf(where, sizeof where, "%s:%d", path, lineno);
      if (line[0] == '#') {
        if (rows)
          return fail("a comment after the data%s%s", "", "");
        continue;
      }
      int nc = 0;
      char *s2, *tok = strtok_r(line, "\t", &s2);
      for (; tok; tok = strtok_r(NULL, "\t", &s2)) {
        nc++;
        char *e;
        if (nc == 4 && !strcmp(tok, "-"))
          continue;
        double v = strtod(tok, &e);
        if (*e || e == tok || !isfinite(v))
          return fail("'%s' is not a finite number%s", tok, "");
      }
      if (nc != 4)
        return fail("expected 4 tab-separated columns%s%s", "", "");
      rows++;
    }
    if (!rows)
      return fail("no data lines%s%s", "", "");
    printf("ok: %s: %ld profile rows\n", path, rows);
    free(buf);
    return 0;
  }
  fprintf(stderr, "strict_read: unknown mode '%s'\n", mode);
  return 2;
}
