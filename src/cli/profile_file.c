/* profile_file.c: reading a user's profile table (validate --against):
 * columns x h [h'], '#' comments, blank lines, any spacing or commas; the
 * same number of columns on every data line.  A fourth column (softdrop's
 * own profiles: the liquid arc H, '-' outside the drop) is read and ignored.
 * A malformed line is refused with its number and what was expected. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

void cli_profile_free(cli_profile *p)
{
  free(p->x);
  free(p->h);
  free(p->dh);
  p->x = p->h = p->dh = NULL;
  p->n = 0;
}

int cli_read_profile(FILE *f, const char *name, cli_profile *p, char *err, size_t len)
{
  size_t cap = 256;
  p->n = 0;
  p->has_slope = -1;
  p->x = malloc(cap * sizeof(double));
  p->h = malloc(cap * sizeof(double));
  p->dh = malloc(cap * sizeof(double));
  if (!p->x || !p->h || !p->dh) {
    snprintf(err, len, "--against: out of memory");
    cli_profile_free(p);
    return EXIT_INPUT;
  }
  char line[4096];
  int lineno = 0, ncols = -1;
  int got;
  while ((got = cli_read_line(f, line, sizeof line)) != 0) {
    lineno++;
    if (got == -2) {
      snprintf(err, len, "--against %s:%d: NUL byte in the line (a profile file is text: columns x h [h'])", name, lineno);
      cli_profile_free(p);
      return EXIT_INPUT;
    }
    if (got < 0) {
      snprintf(err, len, "--against %s:%d: line longer than %zu characters", name, lineno, sizeof line - 2);
      cli_profile_free(p);
      return EXIT_INPUT;
    }
    line[strcspn(line, "\r\n")] = '\0';
    char *hash = strchr(line, '#');
    if (hash) *hash = '\0';
    char *q = line, *end;
    double v[3];
    int nv = 0;
    for (;;) {
      while (*q == ' ' || *q == '\t' || *q == ',') q++;
      if (!*q) break;
      if (nv == 4) { nv = 5; break; }
      if (nv == 3) {
        /* the ignored fourth column: a number or a lone '-' */
        char *e4 = q;
        if (*q == '-' && (q[1] == '\0' || q[1] == ' ' || q[1] == '\t' || q[1] == ',')) {
          e4 = q + 1;
        } else {
          double v4 = strtod(q, &e4);
          if (e4 == q || e4 != q + cli_decimal_len(q) || !isfinite(v4)) {
            snprintf(err, len, "--against %s:%d: expected a number or '-' in column 4, got '%.40s'", name, lineno, q);
            cli_profile_free(p);
            return EXIT_INPUT;
          }
        }
        nv = 4;
        q = e4;
        continue;
      }
      errno = 0;
      v[nv] = strtod(q, &end);
      /* plain decimal only (no hexadecimal), ended by a separator */
      if (end == q || end != q + cli_decimal_len(q) || !isfinite(v[nv]) ||
          (errno == ERANGE && fabs(v[nv]) > 1.0) ||
          (*end && *end != ' ' && *end != '\t' && *end != ',')) {
        snprintf(err, len, "--against %s:%d: expected numbers 'x h [h']', got '%.40s'", name, lineno, q);
        cli_profile_free(p);
        return EXIT_INPUT;
      }
      nv++;
      q = end;
    }
    if (nv == 0)
      continue;
    if (nv < 2 || nv > 4 || (ncols >= 0 && nv != ncols)) {
      snprintf(err, len, "--against %s:%d: expected %s columns (x h [h'] [H]), got %d", name, lineno,
               ncols == 4 ? "4" : (ncols == 3 ? "3" : (ncols == 2 ? "2" : "2 to 4")), nv > 4 ? 5 : nv);
      cli_profile_free(p);
      return EXIT_INPUT;
    }
    ncols = nv;
    p->has_slope = nv >= 3;
    if (p->n == cap) {
      cap *= 2;
      double *nx = realloc(p->x, cap * sizeof(double));
      if (nx) p->x = nx;
      double *nh = realloc(p->h, cap * sizeof(double));
      if (nh) p->h = nh;
      double *nd = realloc(p->dh, cap * sizeof(double));
      if (nd) p->dh = nd;
      if (!nx || !nh || !nd) {
        snprintf(err, len, "--against: out of memory");
        cli_profile_free(p);
        return EXIT_INPUT;
      }
    }
    p->x[p->n] = fabs(v[0]); /* the profile is even */
    p->h[p->n] = v[1];
    p->dh[p->n] = nv >= 3 ? v[2] : 0.0;
    p->n++;
  }
  if (p->n == 0) {
    snprintf(err, len, "--against %s: no data lines (expected columns x h [h'])", name);
    cli_profile_free(p);
    return EXIT_INPUT;
  }
  return 0;
}
