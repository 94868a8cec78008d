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

void cli_print_result(FILE *out, const cli_options *o, const sd_result *r)
{
  const sd_scene *s = &o->scene;
  /* auto resolves to dense until the sparse path exists; fft assembles none */
  const char *asm_used = s->method == SD_METHOD_FFT ? "none" :
                         (s->assembly == SD_ASSEMBLY_SPARSE ? "sparse" : "dense");
  if (o->format == FORMAT_JSON) {
    fprintf(out, "{\"geometry\": \"%s\", \"softness\": %.17g, \"gamma_ratio\": %.17g, "
            "\"width\": %.17g, \"tol\": %.17g, \"method\": \"%s\", \"assembly\": \"%s\", ",
            geometry_name(s->geometry), s->softness, s->gamma_ratio, s->width, s->tol,
            method_name(s->method), asm_used);
    fprintf(out, "\"theta\": %.17g, \"theta_sl\": %.17g, \"theta_sv\": %.17g, "
            "\"theta_s\": %.17g, \"epsilon\": %.17g, ",
            r->theta * DEG, r->theta_sl * DEG, r->theta_sv * DEG, r->theta_s * DEG,
            r->epsilon * DEG);
    fprintf(out, "\"h0\": %.17g, \"h1\": %.17g, \"F_el\": %.17g, \"F_S\": %.17g, "
            "\"F_gamma\": %.17g, \"area\": %.17g, ",
            r->h0, r->h1, r->F_el, r->F_S, r->F_gamma, r->area);
    fprintf(out, "\"unknowns\": %zu, \"seconds\": %.6g, \"error_estimate\": %.3g, "
            "\"rcond\": %.3g, \"seconds_assembly\": %.3g, \"seconds_factor\": %.3g}\n",
            r->unknowns, r->seconds, r->error_estimate, r->rcond,
            r->seconds_assembly, r->seconds_factor);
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
