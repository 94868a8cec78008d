/* nonlinear.c: the capillary nonlinearity (doc/model.md, Beyond the paper).
 *
 * The solid tension term in its exact form, integrated once like the
 * linear one (doc/model.md, "Unknown p"):
 *     P(x) - sin(theta) F(x) = G(x) phi(h'(x)),   phi(v) = v / sqrt(1 + v^2),
 * axisymmetric Q(r) - sin(theta) F(r) = G r phi(h'(r)); the elastic slope
 * h' = -(3 S/2) Hilb[p] (or S D[p]) stays linear in p: the kernel is not
 * made nonlinear, only the surface tension term is.  With R the running
 * integral rows and K the kernel rows of the linear system (R + K) p1 = F,
 *     N(p) = R p - sin(theta) F - g phi(v) = 0,   v = -K p / g,  g = G (G r),
 * solved by Newton's method, J = R + diag(phi'(v)) K, phi'(v) = (1+v^2)^-3/2,
 * from the linear solution.  The jump of G phi(h') across the contact line
 * is sin(theta): the vertical Neumann condition is exact by construction,
 * and the solid angles are exact, sin(theta_SL) = max (P - sin F)/G on the
 * wet side, sin(theta_SV) = -min on the dry side.  h is no longer
 * proportional to sin(theta), so theta (the exact horizontal condition
 * G_SV cos(theta_SV) - G_SL cos(theta_SL) = cos(theta)) is bracketed by
 * doubling steps from the linear theta and found by Brent's method (GSL), one
 * Newton solve per evaluation, each warm-started from the last.  (A secant
 * iteration from the linear theta overshot in the lens limit, where theta
 * moves by 14 degrees.)  A Newton solve that does not converge, or a
 * slope that would need |sin| >= 1, fails the scene (SD_EMAXITER).
 * Soft solids (k >= 1, lens.c): the unknown is p - sin(theta) p0, p0 the
 * linear lens's traction; the rows took R p0 + K p0 off F, and K p0 goes
 * back inside phi, v = -(K (p - s p0) + s K p0)/g, so that the heights are
 * read from the small part (the far field fixes their constant with the
 * moments of G (phi(h') - h'), solution.c).  Not axisymmetric A > 0, whose
 * lens carries a fixed log (assemble.c).
 * With A = 0 (and between unequal tensions with A > 0 on soft solids,
 * sd_border_alpha) the log coefficient of the split-off singularity (singular.c)
 * is not the linear one, so it joins the unknowns with the continuity of
 * the smooth part at the contact line as its row (as in system.c for
 * unequal tensions).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "softdrop.h"
#include "internal.h"
#include "assemble.h"

typedef struct {
  const sd_scene *scene;
  sd_solution *sol;
  sd_system_workspace *sws;
  size_t N, Nb;   /* nodes; unknowns (N + 1 with alpha, bordered) */
  double *R, *K, *F, *g, *p, *v, *res, *J;
  double *F0, *K0; /* lens on: F less the lens's running part, and its
                    * kernel part, per unit sin(theta) (else F and 0) */
  double *scol;   /* bordered: the singular column, running part then kernel part */
  double *crow;   /* bordered: the continuity row */
  int iterations;                   /* Newton steps of the first solve */
  int total;                        /* over the theta iteration */
  int solves;                       /* Newton solves so far */
  double history[SD_NEWTON_HISTORY]; /* residual norms of the first solve,
                                       * from the scaled linear solution */
  double sin_wet, sin_dry;          /* sin(theta_SL), sin(theta_SV) */
} nl_work;

/* Newton's method for N(p) = 0 at s = sin(theta), p warm on entry;
 * bordered, the unknowns are (p_r, alpha), p = alpha s(x-1) + p_r, and the last
 * row is the continuity of p_r at the contact line */
static int newton(nl_work *w, double s)
{
  size_t N = w->N, Nb = w->Nb;
  int M = (int)Nb, first = w->solves++ == 0, bordered = Nb > N;
  double rc, prev = INFINITY;
  for (int it = 0; it < SD_NEWTON_HISTORY; it++) {
    /* the residual of each row relative to the size of its terms, so that
     * the rounding floor is the same for every S */
    double norm = 0.0, alpha = bordered ? w->p[N] : 0.0;
    for (size_t i = 0; i < N; i++) {
      const double *Ri = w->R + N * i, *Ki = w->K + N * i;
      double rp = 0.0, kp = 0.0, size = s * (fabs(w->F0[i]) + fabs(w->K0[i]));
      for (size_t j = 0; j < N; j++) {
        rp += Ri[j] * w->p[j];
        kp += Ki[j] * w->p[j];
        size += fabs(Ri[j] * w->p[j]) + fabs(Ki[j] * w->p[j]);
      }
      if (bordered) {
        rp += alpha * w->scol[i];
        kp += alpha * w->scol[N + i];
        size += fabs(alpha * w->scol[i]) + fabs(alpha * w->scol[N + i]);
      }
      double v = -(kp + s * w->K0[i]) / w->g[i];
      w->v[i] = v;
      w->res[i] = rp - s * w->F0[i] - w->g[i] * v / sqrt(1.0 + v * v);
      if (size > 0.0 && fabs(w->res[i]) / size > norm)
        norm = fabs(w->res[i]) / size;
    }
    if (bordered) {
      double c = 0.0, size = 0.0;
      for (size_t j = 0; j < N; j++) {
        c += w->crow[j] * w->p[j];
        size += fabs(w->crow[j] * w->p[j]);
      }
      w->res[N] = c;
      if (size > 0.0 && fabs(c) / size > norm)
        norm = fabs(c) / size;
    }
    if (first) {
      w->history[it] = norm;
      w->iterations = it;
    }
    if (!isfinite(norm))
      return SD_ENAN;
    if (norm < 1e-15)
      return SD_SUCCESS;
    /* at the rounding floor: quadratic convergence has stopped paying */
    if (it > 0 && norm < 1e-12 && norm > 0.1 * prev)
      return SD_SUCCESS;
    prev = norm;
    for (size_t i = 0; i < N; i++) {
      double d = 1.0 + w->v[i] * w->v[i], dphi = 1.0 / (d * sqrt(d));
      double *Ji = w->J + Nb * i;
      const double *Ri = w->R + N * i, *Ki = w->K + N * i;
      for (size_t j = 0; j < N; j++)
        Ji[j] = Ri[j] + dphi * Ki[j];
      if (bordered)
        Ji[N] = w->scol[i] + dphi * w->scol[N + i];
      w->res[i] = -w->res[i];
    }
    if (bordered) {
      double *Jn = w->J + Nb * N;
      for (size_t j = 0; j < N; j++)
        Jn[j] = w->crow[j];
      Jn[N] = 0.0;
      w->res[N] = -w->res[N];
    }
    int st = sd_dense_solve(w->J, w->res, M, w->sws, &rc, NULL);
    if (st)
      return st;
    for (size_t j = 0; j < Nb; j++)
      w->p[j] += w->res[j];
    w->total++;
  }
  return SD_EMAXITER;
}

/* the exact horizontal Neumann residual after a Newton solve at theta */
static int residual(nl_work *w, double theta, double *value)
{
  double s = sin(theta);
  int st = newton(w, s);
  if (st)
    return st;
  sd_solution *sol = w->sol;
  for (size_t j = 0; j < w->N; j++)
    sol->p[j] = w->p[j] / s;
  if (w->Nb > w->N)
    sol->sing.alpha = w->p[w->N] / s;
  sol->sin_theta = s;
  sd_solution_running_ends(sol);
  double mw, md, uw, ud;
  st = sd_contact_slopes(sol, &mw, &uw, &md, &ud);
  if (st)
    return st;
  double a = s * mw, b = -s * md; /* sin(theta_SL), sin(theta_SV) */
  if (!(fabs(a) < 1.0 && fabs(b) < 1.0))
    return SD_EMAXITER;
  w->sin_wet = a;
  w->sin_dry = b;
  double ca = sqrt(1.0 - a * a), cb = sqrt(1.0 - b * b);
  /* G_d cos SV - G_w cos SL = (G_d - G_w) cos SV + G_w (cos SV - cos SL) */
  double diff = (a - b) * (a + b) / (ca + cb);
  *value = cos(theta) - (sol->G_dry - sol->G_wet) * cb - sol->G_wet * diff;
  return SD_SUCCESS;
}

/* the residual as a GSL function; a failed solve is kept in status */
struct theta_fn { nl_work *w; int status; };

static double theta_residual(double theta, void *vp)
{
  struct theta_fn *tf = vp;
  double g = 0.0;
  int st = residual(tf->w, theta, &g);
  if (st && tf->status == SD_SUCCESS)
    tf->status = st;
  return st ? 0.0 : g;
}

int sd_solve_nonlinear(const sd_scene *scene, sd_solution *sol,
                       sd_system_workspace *sws, double *theta,
                       sd_newton_report *report, sd_stats *stats)
{
  const sd_mesh *mesh = sol->mesh;
  size_t N = mesh->n;
  /* A = 0: the log coefficient alpha of the split-off singularity depends on
   * the nonlinear jump, so it is an unknown (a bordered system); between
   * unequal tensions with A > 0 on soft solids the jump of k puts a log there
   * too (sd_border_alpha) */
  int bordered = scene->width == 0.0 || sd_border_alpha(scene);
  size_t Nb = N + (bordered ? 1 : 0);
  sd_system_workspace *own = NULL;
  if (!sws || sws->nmax < Nb)
    sws = own = sd_system_workspace_alloc(Nb);
  if (!sws)
    return SD_ENOMEM;
  /* the Jacobian's factorization and OpenBLAS's buffer must fit (memory.c) */
  if (sd_blas_reserve(3.0 * 8.0 * (double)Nb * (double)Nb)) {
    sd_system_workspace_free(own);
    return SD_ENOMEM;
  }
  nl_work w;
  memset(&w, 0, sizeof w);
  w.scene = scene;
  w.sol = sol;
  w.sws = sws;
  w.N = N;
  w.Nb = Nb;
  w.R = malloc(N * N * sizeof(double));
  w.K = malloc(N * N * sizeof(double));
  w.F = malloc(N * sizeof(double));
  w.g = malloc(N * sizeof(double));
  w.p = malloc(Nb * sizeof(double));
  w.v = malloc(N * sizeof(double));
  w.res = malloc(Nb * sizeof(double));
  w.F0 = malloc(N * sizeof(double));
  w.K0 = malloc(N * sizeof(double));
  double *pgood = malloc(Nb * sizeof(double));
  w.J = sws->Amat;
  int status = SD_ENOMEM;
  if (bordered) {
    w.scol = malloc(2 * N * sizeof(double));
    w.crow = calloc(N, sizeof(double));
  }
  if (!w.R || !w.K || !w.F || !w.g || !w.p || !w.v || !w.res || !pgood || !w.F0 || !w.K0 ||
      (bordered && (!w.scol || !w.crow)))
    goto done;
  sd_stats_begin(stats);
  status = sd_assemble_parts(scene, sol, w.R, w.K, w.F, w.scol);
  if (!status && bordered)
    status = sd_continuity_row(mesh, w.crow);
  sd_stats_end(stats, SD_STAT_ASSEMBLY);
  if (status)
    goto done;
  int axi = sol->geometry == SD_GEOMETRY_AXI;
  for (size_t i = 0; i < N; i++) {
    double u = mesh->u[i];
    w.g[i] = (u < 0.0 ? sol->G_wet : sol->G_dry) * (axi ? 1.0 + u : 1.0);
    /* the lens p0 (lens.c) is known: the rows took R p0 + K p0 off F; put
     * K p0 back as its own term, inside phi (tail: the lens cut at L) */
    w.K0[i] = 0.0;
    if (sol->lens.on) {
      double k = 1.5 * scene->softness * (u < 0.0 ? sol->G_wet : sol->G_dry);
      w.K0[i] = sd_lens_kernel(&sol->lens, u, k) - k * sd_lens_tail_hilbert(&sol->lens, u);
    }
    w.F0[i] = w.F[i] + w.K0[i];
  }
  /* the linear solve: the start of Newton and of the theta iteration */
  sd_stats_begin(stats);
  for (size_t i = 0; i < N; i++) {
    for (size_t j = 0; j < N; j++)
      w.J[Nb * i + j] = w.R[N * i + j] + w.K[N * i + j];
    if (bordered)
      w.J[Nb * i + N] = w.scol[i] + w.scol[N + i];
  }
  if (bordered) {
    for (size_t j = 0; j < N; j++)
      w.J[Nb * N + j] = w.crow[j];
    w.J[Nb * N + N] = 0.0;
  }
  memcpy(w.p, w.F, N * sizeof(double));
  if (bordered)
    w.p[N] = 0.0;
  status = sd_dense_solve(w.J, w.p, (int)Nb, sws, &sol->rcond, NULL);
  if (status)
    goto done;
  memcpy(sol->p, w.p, N * sizeof(double));
  if (bordered)
    sol->sing.alpha = w.p[N];
  sol->sin_theta = 1.0;
  sol->nonzeros = Nb * Nb; /* Newton's Jacobian is dense (--assembly is not used) */
  sol->assembly = SD_ASSEMBLY_DENSE;
  sd_solution_running_ends(sol);
  double mw, md, uw, ud, th0;
  sol->nonlinear = 0; /* the slopes of the linear solve */
  status = sd_contact_slopes(sol, &mw, &uw, &md, &ud);
  if (!status)
    status = sd_theta_solve_tensions(sol->G_wet, sol->G_dry, mw, md, &th0);
  sol->nonlinear = 1;
  if (status)
    goto done;
  for (size_t j = 0; j < Nb; j++)
    w.p[j] *= sin(th0);
  /* bracket theta by steps from the linear theta (g > 0: theta too small),
   * halving a step whose Newton solve fails, then Brent's method */
  double ta = th0, fa, tb = th0, fb, step = 2.0 * M_PI / 180.0;
  status = residual(&w, ta, &fa);
  if (status)
    goto done;
  double dir = fa > 0.0 ? 1.0 : -1.0;
  int bracketed = fa == 0.0;
  if (bracketed)
    fb = fa;
  for (int it = 0; it < 60 && !bracketed; it++) {
    tb = ta + dir * step;
    if (tb <= 0.0 || tb >= M_PI) {
      step *= 0.5;
      continue;
    }
    memcpy(pgood, w.p, Nb * sizeof(double));
    status = residual(&w, tb, &fb);
    if (status) {
      /* too far: back to the last good theta and its solution */
      step *= 0.5;
      memcpy(w.p, pgood, Nb * sizeof(double));
      status = residual(&w, ta, &fa);
      if (status)
        goto done;
      continue;
    }
    if (fb * fa <= 0.0) {
      bracketed = 1;
      break;
    }
    ta = tb;
    fa = fb;
    step *= 2.0;
  }
  status = SD_EMAXITER;
  if (!bracketed)
    goto done;
  double root = ta;
  if (fa != 0.0) {
    /* Brent's method (GSL) on the bracket, as for the linear theta */
    struct theta_fn tf = {&w, SD_SUCCESS};
    gsl_function Fn = {theta_residual, &tf};
    gsl_error_handler_t *old = sd_gsl_quiet_begin();
    gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!rs) {
      sd_gsl_quiet_end(old);
      status = SD_ENOMEM;
      goto done;
    }
    if (gsl_root_fsolver_set(rs, &Fn, fmin(ta, tb), fmax(ta, tb)) != GSL_SUCCESS)
      tf.status = SD_EMAXITER;
    /* stopped when two iterates agree: the bracket of Brent's method can
     * stay wide on one side, and each evaluation is a Newton solve */
    double prev = fmax(ta, tb);
    for (int it = 0; it < 100 && tf.status == SD_SUCCESS; it++) {
      gsl_root_fsolver_iterate(rs);
      root = gsl_root_fsolver_root(rs);
      if (gsl_root_test_delta(root, prev, 1e-16, 2e-16) == GSL_SUCCESS ||
          gsl_root_test_interval(gsl_root_fsolver_x_lower(rs), gsl_root_fsolver_x_upper(rs),
                                 1e-16, 2e-16) == GSL_SUCCESS) {
        status = SD_SUCCESS;
        break;
      }
      prev = root;
    }
    gsl_root_fsolver_free(rs);
    sd_gsl_quiet_end(old);
    if (tf.status)
      status = tf.status;
  } else {
    status = SD_SUCCESS;
  }
  if (status == SD_SUCCESS) {
    *theta = root;
    /* leave the solution of the reported theta in sol */
    if (sol->sin_theta != sin(root))
      status = residual(&w, root, &fb);
  }
  sd_stats_end(stats, SD_STAT_FACTOR);
  if (report) {
    report->iterations = w.iterations;
    report->total = w.total;
    for (int i = 0; i < SD_NEWTON_HISTORY; i++)
      report->history[i] = i <= w.iterations ? w.history[i] : 0.0;
  }
done:
  if (!status)
    sd_blas_mapped();
  sd_system_workspace_free(own);
  free(w.R); free(w.K); free(w.F); free(w.g); free(w.p); free(w.v); free(w.res);
  free(w.scol); free(w.crow); free(pgood); free(w.F0); free(w.K0);
  return status;
}
