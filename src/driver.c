/* driver.c: one scene from inputs to reported numbers.
 *
 * Because h is proportional to sin(theta) in the linear model, one
 * factorization per mesh gives p1 = p / sin(theta); theta then follows
 * from the scalar Neumann condition (angles.c) at no further solve.  The
 * numbers reported are those of a solve of order n; the error estimate
 * is their difference from the solve of order n + 2 on the same
 * breakpoints, which bounds the lower order closely (order_estimate).
 */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

/* S = 0: the flat solid, the drop at Young's angle (the limit S/A -> 0
 * of the soft solid; with A = 0 that limit keeps a Neumann cusp of
 * O(c^2), doc/model.md) */
static void rigid_result(const sd_scene *scene, sd_result *r)
{
  int axi = scene->geometry == SD_GEOMETRY_AXI;
  double size;
  r->stage = NULL;
  sd_rigid_drop(scene, &r->theta, &r->F_gamma, &size);
  r->theta_sl = r->theta_sv = r->epsilon = 0.0;
  r->theta_s = M_PI;
  r->h0 = r->h1 = 0.0;
  r->F_el = r->F_S = 0.0;
  r->area = axi ? NAN : size;
  r->volume = axi ? size : NAN;
  r->unknowns = 0;
  r->error_estimate = 0.0;
  r->rcond = 1.0;
  r->ferr = 0.0;
  r->u_wet = r->u_dry = 0.0;
}

/* theta, the solid angles and the heights read from a solved traction;
 * with near, the slopes' extrema are looked for where res has them
 * (sd_contact_slopes_near) */
static int read_outputs(const sd_scene *scene, const sd_solution *sol,
                        sd_result *res, sd_kernel_workspace *ws, int near)
{
  double mw, md;
  res->stage = "contact-line slopes";
  int status = near ? sd_contact_slopes_near(sol, &mw, &res->u_wet, &md, &res->u_dry)
                    : sd_contact_slopes(sol, &mw, &res->u_wet, &md, &res->u_dry);
  if (status)
    return status;
  if (!scene->nonlinear) {
    res->stage = "Neumann condition for theta";
    status = sd_theta_solve_tensions(sol->G_wet, sol->G_dry, mw, md, &res->theta);
    if (status)
      return status;
  }
  double s = sin(res->theta);
  /* linear: tan of the solid angle = slope; nonlinear: G sin = the tension force */
  res->theta_sl = scene->nonlinear ? asin(s * mw) : atan(s * mw);
  res->theta_sv = scene->nonlinear ? -asin(s * md) : -atan(s * md);
  res->theta_s = M_PI - res->theta_sl - res->theta_sv;
  res->epsilon = 0.5 * (res->theta_sl - res->theta_sv);
  res->h0 = s * sd_solution_height(sol, -1.0, ws);
  res->h1 = s * sd_solution_height(sol, 0.0, ws);
  return SD_SUCCESS;
}

/* What the rounding of the linear solve costs the reported numbers: the
 * same numbers read from the traction without the last correction of its
 * iterative refinement (sd_dense_solve, sd_sparse_solve), compared with the
 * reported ones.  The residuals are accumulated in extended precision, so
 * the correction measures the rounding error of the iterate before it; the
 * reported traction is at least as good.  A traction whose numbers cannot
 * be read back counts as wrong in every digit (1). */
double sd_rounding_error(const sd_scene *scene, sd_solution *sol,
                         const sd_result *res)
{
  if (scene->nonlinear || scene->softness == 0.0)
    return 0.0; /* Newton's converged step stands for it; rigid: no solve */
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(sol->mesh->order);
  if (!ws)
    return 1.0;
  const sd_mesh *mesh = sol->mesh;
  size_t N = mesh->n;
  double alpha = sol->sing.alpha;
  sd_result r0 = *res;
  for (size_t j = 0; j < N; j++)
    sol->p[j] -= sol->last_correction[j];
  sol->sing.alpha -= sol->last_correction[N]; /* zero unless alpha is an unknown */
  sd_solution_running_ends(sol);
  int status = read_outputs(scene, sol, &r0, ws, 1);
  for (size_t j = 0; j < N; j++)
    sol->p[j] += sol->last_correction[j];
  sol->sing.alpha = alpha;
  sd_solution_running_ends(sol);
  sd_kernel_workspace_free(ws);
  double e = status ? 1.0 : sd_result_distance(res, &r0, scene->thickness);
  return isfinite(e) ? e : 1.0;
}

int sd_solve_on_mesh(const sd_scene *scene, const sd_mesh *mesh,
                     sd_result *res, sd_solution **sol_out,
                     sd_system_workspace *sws)
{
  double t0 = sd_clock();
  if (sol_out)
    *sol_out = NULL;
  sd_result_reset(res);
  if (scene->softness == 0.0) {
    rigid_result(scene, res);
    res->seconds = sd_clock() - t0;
    return SD_SUCCESS;
  }
  sd_solution *sol = sd_solution_alloc(mesh);
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(mesh->order);
  sd_stats stats; /* where the linear solve's time went */
  sd_stats_reset(&stats);
  int status = SD_ENOMEM;
  res->stage = "allocation";
  if (!sol || !ws)
    goto done;
  if (scene->nonlinear) {
    sd_newton_report rep;
    res->stage = "Newton iteration of the nonlinear model inside the theta iteration";
    status = sd_solve_nonlinear(scene, sol, sws, &res->theta, &rep, &stats);
    if (status)
      goto done;
    res->newton_iterations = rep.iterations;
    res->newton_total = rep.total;
  } else {
    res->stage = "assembly and LU solve of the traction";
    status = sd_solve_linear(scene, sol, sws, &stats);
    if (status)
      goto done;
  }
  status = read_outputs(scene, sol, res, ws, 0);
  if (status)
    goto done;
  res->ferr = 0.0; /* sd_rounding_error, for the solve that is reported */
  res->stage = "energies";
  status = sd_energies(sol, res->theta, res);
  if (status)
    goto done;
  res->stage = "heights h(0), h(1)";
  res->unknowns = sol->unknowns;
  res->nodes = mesh->n;
  res->rcond = sol->rcond;
  res->nonzeros = sol->nonzeros;
  res->assembly = sol->assembly;
  res->seconds_assembly = stats.seconds[SD_STAT_ASSEMBLY];
  res->seconds_factor = stats.seconds[SD_STAT_FACTOR];
  /* every reported number finite, or the solve failed (a Young's angle of
   * 1e-6 deg gave theta = 0 and F_gamma = 0/0, printed as -nan, exit 0) */
  int axi = scene->geometry == SD_GEOMETRY_AXI;
  if (!isfinite(res->h0) || !isfinite(res->h1) || !isfinite(res->theta) ||
      !isfinite(res->theta_sl) || !isfinite(res->theta_sv) || !isfinite(res->F_el) ||
      !isfinite(res->F_S) || !isfinite(res->F_gamma) ||
      !isfinite(axi ? res->volume : res->area) || !(res->theta > 0.0))
    status = SD_ENAN;
  if (!status)
    res->stage = NULL;
done:
  sd_kernel_workspace_free(ws);
  if (sol_out && status == SD_SUCCESS)
    *sol_out = sol;
  else
    sd_solution_free(sol);
  res->seconds = sd_clock() - t0;
  return status;
}

/* the compared quantities (doc/interface.md, error_estimate): h0 and h1
 * relatively, the angles absolutely in radians */
#define NQ 6
static void quantities(const sd_result *r, double *q)
{
  q[0] = r->h0; q[1] = r->h1; q[2] = r->theta;
  q[3] = r->theta_sl; q[4] = r->theta_sv; q[5] = r->epsilon;
}

/* (a layer: h(0) relative to the larger height, since a thin film's h(0)
 * vanishes exponentially, doc/model.md) */
static double qdiff(const double *a, const double *b, int i, int layer)
{
  double d = fabs(a[i] - b[i]);
  if (i < 2) {
    double s = fmax(fabs(a[i]), fabs(b[i]));
    if (i == 0 && layer)
      s = fmax(s, fmax(fabs(a[1]), fabs(b[1])));
    return s > 0.0 ? d / s : d;
  }
  return d;
}

/* largest difference among h0, h1 and the angles */
double sd_result_distance(const sd_result *a, const sd_result *b, double thickness)
{
  double qa[NQ], qb[NQ], e = 0.0;
  quantities(a, qa);
  quantities(b, qb);
  for (int i = 0; i < NQ; i++) {
    double d = qdiff(qa, qb, i, !isinf(thickness));
    if (d > e || isnan(d))
      e = d;
  }
  return e;
}

/* Error of a solve of order n: its difference from the solve of order
 * n + 2 on the same breakpoints, the solve that is reported being the
 * lower one.  Against the references (bench/coverage) the errors fall by
 * erratic factors of 6 to 90 per two orders (S = 0.1, c = 0.1, A = 1e-6:
 * 2.7e-8, 3e-9, 3.3e-11, 2.4e-12, 4.2e-13 at orders 12 to 20), so the
 * difference bounds the lower order closely and the higher one only
 * loosely (10 to 1000 times): reporting the higher order with this
 * estimate left it more than ten times above the true error in 146 of the
 * 217 scenes with a true error above 1e-13 at tol 1e-8.  Geometric
 * extrapolation from a third order was optimistic in 81 of them. */
static double order_difference(const sd_scene *scene, const sd_result *reported,
                               const sd_result *check)
{
  /* rounding: a few ulps of the O(1) running force, amplified by ln L */
  return fmax(sd_result_distance(reported, check, scene->thickness), 1e-15);
}

/* k = 3 S G_wet / 2, the wet side's softness against its tension */
static double wet_k(const sd_scene *scene)
{
  double Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  return 1.5 * scene->softness * Gw;
}

/* a soft solid (k >= 1) on a layer, where no lens is split off the
 * traction */
static int soft_layer(const sd_scene *scene)
{
  return !isinf(scene->thickness) && wet_k(scene) >= 1.0;
}

/* The estimate of the reported solve from its order difference d (and the
 * truncation and pressure-step bounds that the order does not change).
 * Over the 1260 2D scenes of bench/coverage the true error of the
 * reported order was 0.69 to 30 times below d with A > 0 (median 0.9),
 * so 1.5 d.  With A = 0 the grading at the contact line, which the order
 * does not change, sets part of the error: down to 0.33 d at tol 1e-10,
 * so 3 d.  Below, a ten-thousandth of min(tol, 1e-8): what mesh.c leaves
 * a priori to the truncation of the line (L = 60/sqrt(tol) max(1, k)) and
 * to the grading toward the pressure step (down to sqrt(tol)/2), both
 * kept at their tol 1e-8 values for looser tolerances (with tol itself
 * there, the floor stood up to 4900 times above the true error at --tol
 * 1e-2). */
static double order_estimate(const sd_scene *scene, const sd_result *reported,
                             const sd_result *check)
{
  double factor = scene->width == 0.0 ? 3.0 : 1.5;
  /* a soft solid on a layer (3 S G_wet / 2 >= 1, no lens split off there):
   * the true error reached 2.1 times 1.5 d (S = 300, A = 1e-3, T = 1e-4 at
   * --tol 1e-2; 1.4 .. 1.5 at S = 100 .. 1000, T = 1e-4 .. 3e-4), the
   * panels hundreds of T long amplifying what the order difference
   * sees (doc/model.md); 5 d left one scene at 1.04 times its estimate
   * (S = 100, T = 1e-4 at 1e-8, exit 1): 6 d.  Those panels are cut to
   * 150 T now (mesh.c), and h(1) of S = 1e4, T = 1e-3 is still 2.1 d
   * at --tol 1e-10: the 6 stays */
  if (soft_layer(scene))
    factor = fmax(factor, 6.0);
  double e = order_difference(scene, reported, check) * factor;
  /* (A = 0: the first panel's grading, mesh.c's inner, leaves about 1e-10
   * of h(0) on stiff solids at every tol from 1e-6 to 1e-10, which the
   * order difference alone missed at loose tolerances, 2.7e-11 against
   * 1.04e-10 for c = 0.1 .. 1, S = 1e-10 .. 1e-3, bench/accuracy: so each
   * check is graded two levels deeper there too, sd_solve_bie_keep) */
  return fmax(e, 1e-4 * fmin(scene->tol, 1e-8));
}

/* how many times the orders may move up by two when the check says the
 * reported order misses tol */
#define ORDER_RETRIES 2
/* on a soft layer up to the rules' range: the whole traction is solved
 * there and its error falls with the order well beyond two steps (c =
 * 0.1, A = 1e-3, --tol 1e-8, S = 1e8: the estimate 6.1e-7 after two at
 * T = 1e3, 1.2e-9 after three; 1.7e-5 and 6.5e-9 at T = 10) */
#define LAYER_ORDER_RETRIES 6
/* k from which a soft thin film's cut is checked on pieces twice as long:
 * between k = 1.5e8 (S = 1e7, c = 0.1: true errors within 1.9 times the
 * order difference) and 1.5e9 (S = 1e8: 6.2 times) */
#define FILM_CHECK_K 3e8
/* and on films no thicker than this: at S = 1e8 the true error was 0.9 to
 * 1.0 times the order difference at T = 0.1 and 1, 6.2 times at 1e-2 (and
 * at T = 10 pieces of 3000 T, twice 150 T, were no check: 3.4e-4 for a
 * true 7.9e-10) */
#define FILM_CHECK_T 0.03

/* the mesh of order par's + up (A = 0: also graded up levels deeper at
 * the contact line, so that each check's difference sees the first
 * panel's error, which the order does not change), a thin film's pieces
 * film times as long */
static sd_mesh *order_mesh(const sd_scene *scene, const sd_mesh_params *par, int up,
                           double film)
{
  sd_mesh_params p = *par;
  p.order += up;
  p.min_order += up;
  if (scene->width == 0.0)
    p.inner *= ldexp(1.0, -up);
  p.film_panel *= film;
  return sd_mesh_alloc(scene, &p);
}

/* the real-space method at fixed R on a scene already checked
 * (solve.c: sd_solve_scene_keep) */
int sd_solve_bie_keep(const sd_scene *scene, sd_result *res,
                      sd_solution **sol_out, sd_mesh **mesh_out)
{
  return sd_solve_bie_cached(scene, res, sol_out, mesh_out, NULL);
}

int sd_solve_bie_cached(const sd_scene *scene, sd_result *res,
                        sd_solution **sol_out, sd_mesh **mesh_out,
                        struct sd_assembly_cache *cache)
{
  double t0 = sd_clock();
  *sol_out = NULL;
  *mesh_out = NULL;
  if (scene->softness == 0.0) {
    rigid_result(scene, res);
    res->seconds = sd_clock() - t0;
    return SD_SUCCESS;
  }
  /* the reported solve and its check, two orders apart on the same
   * breakpoints; while the check says the reported order misses tol, the
   * check becomes the reported solve and the next order its check (the
   * order the tolerance sets is measured, mesh.c, but scenes whose
   * numbers are small against the terms they come from need more: axi
   * S = 1e5, c = 0.5, A = 1e-6, where h(1) is 1.5e-7 of h(0)).  A retry
   * that does not lower the estimate is undone: past the rounding floor
   * the differences no longer fall (axi --nonlinear S = 1e4, A = 1e-3 at
   * tol 1e-12: 9e-12, 2.9e-12, then 7.8e-11) */
  sd_mesh *mesh[2] = {NULL, NULL}, *prev_mesh = NULL;
  int up[2] = {0, 0}, prev_up = 0; /* the meshes' orders above par's */
  sd_result r[2], prev_r;
  sd_solution *sols[2] = {NULL, NULL}, *sol = NULL, *prev_sol = NULL;
  sd_system_workspace *sws = NULL;
  double prev_e = INFINITY;
  int status = SD_ENOMEM;
  sd_mesh_params par;
  sd_mesh_params_for_tol(scene->tol, &par);
  par.order -= 2;
  par.min_order -= 2;
  for (int i = 0, step = 0;; step++) {
    /* i: the slot to fill (both at the start, then the check's) */
    status = SD_ENOMEM;
    for (int j = i; j < 2; j++) {
      up[j] = 2 * (j + step);
      if (!(mesh[j] = order_mesh(scene, &par, up[j], 1.0)))
        goto done;
    }
    /* one workspace, for the larger system (its pages faulted in once) */
    size_t need = sd_system_size(scene, mesh[1]);
    if (!sws || sws->nmax < need) {
      sd_system_workspace_free(sws);
      if (!(sws = sd_system_workspace_alloc(need)))
        goto done;
      sws->cache = cache;
    }
    for (; i < 2; i++) {
      r[i].stage = NULL;
      status = sd_solve_on_mesh(scene, mesh[i], &r[i], &sols[i], sws);
      if (status) {
        res->stage = r[i].stage;
        goto done;
      }
    }
    double e = order_estimate(scene, &r[0], &r[1]);
    if (prev_sol && !(e < prev_e)) {
      /* back to the previous pair: its check is this reported solve */
      sd_solution_free(sols[1]);
      sd_mesh_free(mesh[1]);
      sols[1] = sols[0];
      mesh[1] = mesh[0];
      r[1] = r[0];
      sols[0] = prev_sol;
      mesh[0] = prev_mesh;
      r[0] = prev_r;
      up[1] = up[0];
      up[0] = prev_up;
      prev_sol = NULL;
      prev_mesh = NULL;
      break;
    }
    sd_solution_free(prev_sol);
    sd_mesh_free(prev_mesh);
    prev_sol = NULL;
    prev_mesh = NULL;
    /* the next check's order, whose far panels take up to half as many
     * points again (mesh.c), must stay within the rules' range */
    int next = par.order + 2 * (step + 2);
    int retries = soft_layer(scene) ? LAYER_ORDER_RETRIES : ORDER_RETRIES;
    if (e <= scene->tol || step == retries || next + next / 2 > SD_MAX_ORDER)
      break;
    /* the check becomes the reported solve */
    prev_sol = sols[0];
    prev_mesh = mesh[0];
    prev_r = r[0];
    prev_up = up[0];
    prev_e = e;
    sols[0] = sols[1];
    mesh[0] = mesh[1];
    r[0] = r[1];
    up[0] = up[1];
    sols[1] = NULL;
    mesh[1] = NULL;
    i = 1;
  }
  sol = sols[0];
  sols[0] = NULL;
  *res = r[0];
  res->error_estimate = order_estimate(scene, &r[0], &r[1]);
  if (scene->young_deg != 90.0) {
    /* unequal tensions: the grading depth, not the order, sets the error
     * (it falls like depth^0.6): a solve 1000 times shallower bounds it, its
     * difference being some 60 times the error of the reported one; a tenth
     * of it is kept as the estimate, with a margin of six */
    sd_mesh_params par;
    sd_mesh_params_for_tol(scene->tol, &par);
    par.young_inner *= 1e3;
    sd_mesh *ms = sd_mesh_alloc(scene, &par);
    sd_result rs;
    status = ms ? sd_solve_on_mesh(scene, ms, &rs, NULL, NULL) : SD_ENOMEM;
    sd_mesh_free(ms);
    if (status)
      goto done;
    double e = 0.1 * sd_result_distance(&r[0], &rs, scene->thickness);
    if (e > res->error_estimate)
      res->error_estimate = e;
  }
  if (soft_layer(scene) && wet_k(scene) >= FILM_CHECK_K &&
      scene->thickness <= FILM_CHECK_T) {
    /* a thin film's pieces near its ridge (mesh.c, film_panel): their
     * length leaves an error that the order difference does not see (c =
     * 0.1, A = 1e-3, --tol 1e-8, S = 1e8, T = 1e-2: h(1) 7.6e-8 off QAWF,
     * 6.2 times the difference; 2.9e-8 on pieces half as long; at S = 1e5
     * .. 1e7 the true error stayed within 1.9 times it).  The reported
     * order on pieces twice as long bounds it (1.4e-6 there): its
     * difference is kept when larger (none where nothing was cut) */
    sd_mesh *mc = order_mesh(scene, &par, up[0], 2.0);
    sd_result rc;
    status = mc ? SD_SUCCESS : SD_ENOMEM;
    if (mc && mc->npanels != mesh[0]->npanels)
      status = sd_solve_on_mesh(scene, mc, &rc, NULL, NULL);
    if (!status && mc->npanels != mesh[0]->npanels)
      res->error_estimate = fmax(res->error_estimate, sd_result_distance(&r[0], &rc, scene->thickness));
    sd_mesh_free(mc);
    if (status)
      goto done;
  }
  res->ferr = sd_rounding_error(scene, sol, res);
  /* the rounding of the linear solve (sd_rounding_error): above tol, the
   * tolerance is out of reach for this system in double precision,
   * whatever the mesh */
  if (res->ferr > res->error_estimate)
    res->error_estimate = res->ferr;
  if (!(res->error_estimate <= scene->tol))
    status = SD_ETOL;
done:
  sd_system_workspace_free(sws);
  sd_solution_free(prev_sol);
  sd_mesh_free(prev_mesh);
  sd_solution_free(sols[0]);
  sd_solution_free(sols[1]);
  sd_mesh_free(mesh[1]);
  if (sol) {
    *sol_out = sol;
    *mesh_out = mesh[0];
  } else {
    sd_mesh_free(mesh[0]);
  }
  res->seconds = sd_clock() - t0;
  return status;
}
