/* output.c: what `softdrop solve` prints (INTERFACE.md keys) and the
 * profile table, written to a temporary file and renamed into place so
 * that no partial file is ever left under the requested name. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"

#define DEG (180.0 / M_PI)

static const char *geometry_name(sd_geometry g) { return g == SD_GEOMETRY_AXI ? "axi" : "2d"; }
static const char *method_name(sd_method m) { return m == SD_METHOD_FFT ? "fft" : "bie"; }

/* the keys of one solve (INTERFACE.md) in one place: JSON objects, sweep
 * tables and their header all read this list */
#define NFIELDS 25
static const char *field_keys[NFIELDS] = {
  "geometry", "softness", "gamma_ratio", "width", "tol", "method", "assembly",
  "theta", "theta_sl", "theta_sv", "theta_s", "epsilon", "h0", "h1", "F_el",
  "F_S", "F_gamma", "area", "unknowns", "seconds", "error_estimate", "rcond",
  "seconds_assembly", "seconds_factor", "status"};

static void field_values(const cli_options *o, const sd_result *r, const char *status,
                         char v[NFIELDS][40], int *is_text)
{
  const sd_scene *s = &o->scene;
  const char *asm_used = s->method == SD_METHOD_FFT ? "none" :
                         (s->assembly == SD_ASSEMBLY_SPARSE ? "sparse" : "dense");
  const char *text[] = {geometry_name(s->geometry), method_name(s->method), asm_used, status};
  int ti[] = {0, 5, 6, 24};
  double num[NFIELDS] = {0, s->softness, s->gamma_ratio, s->width, s->tol, 0, 0,
    r->theta * DEG, r->theta_sl * DEG, r->theta_sv * DEG, r->theta_s * DEG,
    r->epsilon * DEG, r->h0, r->h1, r->F_el, r->F_S, r->F_gamma, r->area,
    (double)r->unknowns, r->seconds, r->error_estimate, r->rcond,
    r->seconds_assembly, r->seconds_factor, 0};
  for (int i = 0; i < NFIELDS; i++)
    is_text[i] = 0;
  for (int t = 0; t < 4; t++) {
    is_text[ti[t]] = 1;
    snprintf(v[ti[t]], 40, "%s", text[t]);
  }
  for (int i = 0; i < NFIELDS; i++) {
    if (is_text[i])
      continue;
    if (i == 18)
      snprintf(v[i], 40, "%zu", r->unknowns);
    else if (i == 19 || i >= 20)
      snprintf(v[i], 40, "%.3g", num[i]);
    else
      snprintf(v[i], 40, "%.17g", num[i]);
  }
}

void cli_print_header(FILE *out, int table)
{
  if (table == TABLE_JSONL)
    return;
  for (int i = 0; i < NFIELDS; i++)
    fprintf(out, "%s%s", i ? (table == TABLE_CSV ? "," : "\t") : "", field_keys[i]);
  fprintf(out, "\n");
}

/* one row; status NULL for solve (no status key), else ok, tol or failed;
 * a failed row carries the inputs only, never a NaN */
void cli_print_row(FILE *out, const cli_options *o, const sd_result *r, int table,
                   const char *status)
{
  char v[NFIELDS][40];
  int is_text[NFIELDS];
  field_values(o, r, status ? status : "", v, is_text);
  int n = status ? NFIELDS : NFIELDS - 1, failed = status && !strcmp(status, "failed");
  if (table == TABLE_JSONL)
    fprintf(out, "{");
  for (int i = 0; i < n; i++) {
    int empty = failed && i >= 7 && i < NFIELDS - 1;
    if (table == TABLE_JSONL) {
      if (empty) continue;
      fprintf(out, "%s\"%s\": ", i ? ", " : "", field_keys[i]);
      fprintf(out, is_text[i] ? "\"%s\"" : "%s", v[i]);
    } else {
      fprintf(out, "%s%s", i ? (table == TABLE_CSV ? "," : "\t") : "", empty ? "" : v[i]);
    }
  }
  fprintf(out, table == TABLE_JSONL ? "}\n" : "\n");
}

void cli_print_result(FILE *out, const cli_options *o, const sd_result *r)
{
  const sd_scene *s = &o->scene;
  /* auto resolves to dense until the sparse path exists; fft assembles none */
  const char *asm_used = s->method == SD_METHOD_FFT ? "none" :
                         (s->assembly == SD_ASSEMBLY_SPARSE ? "sparse" : "dense");
  if (o->format == FORMAT_JSON) {
    cli_print_row(out, o, r, TABLE_JSONL, NULL);
    return;
  }
  fprintf(out, "# softdrop solve: geometry %s, S = %g, c = %g, A = %g, tol = %g, method %s, assembly %s\n",
          geometry_name(s->geometry), s->softness, s->gamma_ratio, s->width, s->tol,
          method_name(s->method), asm_used);
  fprintf(out, "theta           %.12f deg   macroscopic (apparent) contact angle\n", r->theta * DEG);
  fprintf(out, "theta_sl        %.12f deg   wet solid angle from the horizontal\n", r->theta_sl * DEG);
  fprintf(out, "theta_sv        %.12f deg   dry solid angle from the horizontal\n", r->theta_sv * DEG);
  fprintf(out, "theta_s         %.12f deg   solid opening angle\n", r->theta_s * DEG);
  fprintf(out, "epsilon         %.12f deg   rotation of the contact-line geometry\n", r->epsilon * DEG);
  fprintf(out, "h0              %.12e     central deflection h(0), units of R\n", r->h0);
  fprintf(out, "h1              %.12e     contact-line elevation h(1), units of R\n", r->h1);
  fprintf(out, "F_el            %.12e     elastic energy, units of gamma R\n", r->F_el);
  fprintf(out, "F_S             %.12e     solid surface energy (excess)\n", r->F_S);
  fprintf(out, "F_gamma         %.12e     liquid arc length energy\n", r->F_gamma);
  fprintf(out, "area            %.12e     drop area, units of R^2\n", r->area);
  fprintf(out, "unknowns        %zu\n", r->unknowns);
  fprintf(out, "seconds         %.4f\n", r->seconds);
  fprintf(out, "error_estimate  %.2e\n", r->error_estimate);
  fprintf(out, "rcond           %.2e\n", r->rcond);
}

int cli_write_profile(const char *path, const cli_options *o, const sd_result *r,
                      const sd_profile *p, char *err, size_t errlen)
{
  size_t len = strlen(path);
  char *tmp = malloc(len + 16);
  if (!tmp) {
    snprintf(err, errlen, "--profile: out of memory");
    return -1;
  }
  snprintf(tmp, len + 16, "%s.tmpXXXXXX", path);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    snprintf(err, errlen, "--profile: cannot create a file next to '%s': %s", path, strerror(errno));
    free(tmp);
    return -1;
  }
  FILE *f = fdopen(fd, "w");
  if (!f) {
    close(fd);
    unlink(tmp);
    snprintf(err, errlen, "--profile: cannot write '%s': %s", path, strerror(errno));
    free(tmp);
    return -1;
  }
  const sd_scene *s = &o->scene;
  fprintf(f, "# softdrop profile: geometry 2d, softness %.17g, gamma_ratio %.17g, width %.17g, tol %.3g\n",
          s->softness, s->gamma_ratio, s->width, s->tol);
  fprintf(f, "# theta %.17g deg, h1 %.17g\n", r->theta * DEG, r->h1);
  fprintf(f, "# columns: x  h(x)  h'(x)  H(x) (liquid arc, wet side |x| <= 1; '-' outside)\n");
  fprintf(f, "# at x = 1 with A = 0 the slope jumps; h' there is the mean of the two sides\n");
  for (size_t i = 0; i < p->n; i++) {
    if (p->wet[i])
      fprintf(f, "%.17g\t%.17g\t%.17g\t%.17g\n", p->x[i], p->h[i], p->dh[i], p->H[i]);
    else
      fprintf(f, "%.17g\t%.17g\t%.17g\t-\n", p->x[i], p->h[i], p->dh[i]);
  }
  int bad = ferror(f);
  bad |= fflush(f) != 0;
  bad |= fsync(fileno(f)) != 0;
  bad |= fclose(f) != 0;
  if (bad || rename(tmp, path) != 0) {
    snprintf(err, errlen, "--profile: cannot write '%s': %s", path, strerror(errno ? errno : EIO));
    unlink(tmp);
    free(tmp);
    return -1;
  }
  free(tmp);
  return 0;
}
