/* solve.c: the entry points that take a whole scene.  Each validates the
 * scene (sd_scene_check, sd_scene_supported), sets every field of the
 * result, dispatches on the scene's method and fixed_volume, writes a
 * one-line message for anything but success, and runs with GSL's error
 * handler off, restoring the caller's on return.  And the threading
 * control, sd_set_threads. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "softdrop.h"
#include "internal.h"
#include "assemble.h"
#include "dynload.h"
#ifdef _OPENMP
#include <omp.h>
#endif

/* the one threading layer (softdrop.h): OpenMP's count for the calling
 * thread, BLAS on one thread */
int sd_set_threads(int n)
{
  if (n < 0 || n > SD_THREADS_MAX)
    return SD_EINVAL;
#ifdef _OPENMP
  /* an OpenMP build of OpenBLAS sets the caller's OpenMP count in
   * openblas_set_num_threads: BLAS first, then the caller's count */
  int keep = omp_get_max_threads();
#endif
  /* OpenBLAS's count and the end of its pool (dynload.c): now if it is
   * loaded, else when it is */
  sd_dynload_blas_one_thread();
#ifdef _OPENMP
  omp_set_num_threads(n > 0 ? n : keep);
#endif
  return SD_SUCCESS;
}

/* --method fft on the automatic grid, far field subtracted (with prof
 * not NULL its profile too) */
static int solve_fft_auto(const sd_scene *scene, sd_result *r, sd_profile **prof)
{
  size_t n;
  double L;
  sd_fft_grid_for_tol(scene, 1, &n, &L);
  double need = 1.5 * sd_fft_memory(n) + 16.0 * (n / 2 + 1), have = sd_memory_available();
  if (need > have) {
    snprintf(r->message, sizeof r->message,
             "--method fft: the grid needs N = 2^%.0f points (%.3g GB) for --tol %g, more than the %.3g GB free here",
             log2((double)n), need / 1e9, scene->tol, have / 1e9);
    r->stage = "allocation";
    return SD_ENOMEM;
  }
  return sd_fft_solve_scene_profile(scene, 1, n, L, r, prof);
}

struct sd_workspace {
  sd_assembly_cache *cache;
};

sd_workspace *sd_workspace_alloc(void)
{
  sd_workspace *w = calloc(1, sizeof *w);
  if (w && !(w->cache = sd_assembly_cache_alloc())) {
    free(w);
    return NULL;
  }
  return w;
}

void sd_workspace_free(sd_workspace *w)
{
  if (!w)
    return;
  sd_assembly_cache_free(w->cache);
  free(w);
}

static int solve_any(const sd_scene *scene, sd_result *r, sd_solution **sol,
                     sd_mesh **mesh, sd_workspace *w)
{
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  sd_result_reset(r);
  int st = sd_scene_validate(scene, r);
  if (st) {
  } else if (scene->method == SD_METHOD_FFT && sol) {
    st = SD_ENOTIMPL;
    snprintf(r->message, sizeof r->message,
             "--method fft keeps no solution on a mesh (a profile is written by --method bie only)");
  } else if (scene->method == SD_METHOD_FFT) {
    st = solve_fft_auto(scene, r, NULL);
  } else if (scene->fixed_volume) {
    st = sol ? sd_solve_fixed_volume_keep(scene, r, sol, mesh)
             : sd_solve_fixed_volume(scene, r);
  } else if (sol) {
    st = sd_solve_bie_keep(scene, r, sol, mesh);
  } else {
    sd_solution *s = NULL;
    sd_mesh *m = NULL;
    st = sd_solve_bie_cached(scene, r, &s, &m, w ? w->cache : NULL);
    sd_solution_free(s);
    sd_mesh_free(m);
  }
  sd_result_describe(scene, st, r);
  sd_gsl_quiet_end(old);
  return st;
}

int sd_solve_scene(const sd_scene *scene, sd_result *result)
{
  return solve_any(scene, result, NULL, NULL, NULL);
}

int sd_solve_scene_ws(const sd_scene *scene, sd_result *result, sd_workspace *w)
{
  return solve_any(scene, result, NULL, NULL, w);
}

int sd_solve_scene_keep(const sd_scene *scene, sd_result *result,
                        sd_solution **sol, sd_mesh **mesh)
{
  *sol = NULL;
  *mesh = NULL;
  return solve_any(scene, result, sol, mesh, NULL);
}

void sd_free(void *p)
{
  free(p);
}

const char *sd_version(void)
{
  return PACKAGE_VERSION;
}

int sd_solve_profile(const sd_scene *scene, sd_result *result, size_t *n,
                     double **x, double **h, double **hp, double **H)
{
  *n = 0;
  *x = *h = *hp = *H = NULL;
  sd_profile *p = NULL;
  int st;
  if (scene->method == SD_METHOD_FFT) {
    /* the Fourier method's profile, read from its grid */
    gsl_error_handler_t *old = sd_gsl_quiet_begin();
    sd_result_reset(result);
    st = sd_scene_validate(scene, result);
    if (!st && scene->width == 0.0) {
      st = SD_ENOTIMPL;
      snprintf(result->message, sizeof result->message,
               "--profile with --method fft needs --width > 0 (the slope's jump at A = 0 is not read from the grid)");
    }
    if (!st)
      st = solve_fft_auto(scene, result, &p);
    sd_result_describe(scene, st, result);
    sd_gsl_quiet_end(old);
    if (st != SD_SUCCESS && st != SD_ETOL) {
      sd_profile_free(p);
      return st;
    }
  } else {
    sd_solution *sol = NULL;
    sd_mesh *mesh = NULL;
    st = sd_solve_scene_keep(scene, result, &sol, &mesh);
    if (st != SD_SUCCESS && st != SD_ETOL) {
      sd_solution_free(sol);
      sd_mesh_free(mesh);
      return st;
    }
    /* sol is NULL for the rigid solid: a flat profile (as the command line's) */
    p = sd_profile_alloc(sol, result->theta, result->h1);
    sd_solution_free(sol);
    sd_mesh_free(mesh);
  }
  double *a[4] = { NULL, NULL, NULL, NULL };
  for (int k = 0; p && k < 4; k++)
    a[k] = malloc(p->n * sizeof(double));
  if (!p || !a[0] || !a[1] || !a[2] || !a[3]) {
    for (int k = 0; k < 4; k++)
      free(a[k]);
    sd_profile_free(p);
    snprintf(result->message, sizeof result->message, "profile: out of memory");
    return SD_ENOMEM;
  }
  for (size_t i = 0; i < p->n; i++) {
    a[0][i] = p->x[i];
    a[1][i] = p->h[i];
    a[2][i] = p->dh[i];
    a[3][i] = p->wet[i] ? p->H[i] : NAN;
  }
  *n = p->n;
  *x = a[0];
  *h = a[1];
  *hp = a[2];
  *H = a[3];
  sd_profile_free(p);
  return st;
}

/* the scene field a sweep varies, by the command line's option name */
static double *sweep_field(sd_scene *s, const char *name)
{
  if (!strcmp(name, "softness")) return &s->softness;
  if (!strcmp(name, "gamma-ratio") || !strcmp(name, "gamma_ratio")) return &s->gamma_ratio;
  if (!strcmp(name, "width")) return &s->width;
  if (!strcmp(name, "tol")) return &s->tol;
  if (!strcmp(name, "young")) return &s->young_deg;
  if (!strcmp(name, "thickness")) return &s->thickness;
  return NULL;
}

int sd_sweep(const sd_scene *base, const char *name, size_t n,
             const double *values, sd_result *results, int *status)
{
  sd_scene s = *base;
  double *field = name ? sweep_field(&s, name) : NULL;
  int first = SD_SUCCESS;
  sd_workspace *w = sd_workspace_alloc(); /* NULL: solved without one */
  for (size_t i = 0; i < n; i++) {
    int st;
    if (!field) {
      sd_result_reset(&results[i]);
      snprintf(results[i].message, sizeof results[i].message,
               "--vary must be one of softness, gamma-ratio, width, tol, young, thickness; got '%s'",
               name ? name : "(null)");
      st = SD_EINVAL;
    } else {
      *field = values[i];
      st = sd_solve_scene_ws(&s, &results[i], w);
    }
    if (status)
      status[i] = st;
    if (st != SD_SUCCESS && first == SD_SUCCESS)
      first = st;
  }
  sd_workspace_free(w);
  return n == 0 && !field ? SD_EINVAL : first;
}
