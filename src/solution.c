/* solution.c: what is read from the traction p1 = p / sin(theta).
 *
 * The slope h1' = c (P1 - F) exactly (doc/model.md), so slopes need no
 * kernel at all; heights by the log kernel at the requested points only,
 * h1(x) = S (3 / 2 pi) Int_0^inf p1(y) (ln 1/|x-y| + ln 1/|x+y|) dy; and
 * the extreme solid slopes on either side of the contact line, which
 * define theta_SL and theta_SV.
 */
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include "softdrop.h"
#include "internal.h"

double sd_solution_forcing(const sd_solution *sol, double u)
{
  return sol->geometry == SD_GEOMETRY_AXI ? sd_line_force_cumulative_axi(u, sol->width)
                                          : sd_line_force_cumulative(u, sol->width);
}

/* P(x) = Int_0^x p (2D) or Q(r) = Int_0^r p s ds (axisymmetric) */
double sd_solution_running(const sd_solution *sol, size_t j, double u,
                           sd_kernel_workspace *ws, double *r)
{
  const sd_mesh *m = sol->mesh;
  sd_kernel_running_weights(m, j, u, r, ws);
  double s = sol->P[j];
  size_t n = m->prule[j]->order;
  int axi = sol->geometry == SD_GEOMETRY_AXI;
  for (size_t q = 0; q < n; q++)
    s += r[q] * sol->p[m->start[j] + q] * (axi ? 1.0 + m->u[m->start[j] + q] : 1.0);
  return s + sd_solution_singular_running(sol, u) + sd_lens_running(&sol->lens, u);
}

/* h'/sin(theta) from v = (P - F)/G (per unit sin theta): v itself in the
 * linear model; with --nonlinear G phi(h') = sin(theta) G v, phi(h') = h'/sqrt(1+h'^2) */
double sd_solution_slope_map(const sd_solution *sol, double v)
{
  if (!sol->nonlinear)
    return v;
  double s = sol->sin_theta, a = s * v;
  return a / sqrt((1.0 - a) * (1.0 + a)) / s;
}

/* alpha times the running integral of the split-off singular traction */
double sd_solution_singular_running(const sd_solution *sol, double u)
{
  if (sol->sing.alpha == 0.0)
    return 0.0;
  return sol->sing.alpha * (sol->geometry == SD_GEOMETRY_AXI
                                ? sd_singular_running_axi(&sol->sing, u)
                                : sd_singular_running(&sol->sing, u));
}

double sd_solution_slope(const sd_solution *sol, double u)
{
  const sd_mesh *m = sol->mesh;
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(m->order);
  double *r = malloc(m->order * sizeof(double));
  double v = NAN;
  if (ws && r) {
    size_t j = sd_mesh_find_panel(m, u);
    /* G h1' = P - F, or G r h1' = Q - F axisymmetric (h1' = 0 on the axis) */
    double den = sol->geometry == SD_GEOMETRY_AXI ? 1.0 + u : 1.0;
    v = (u < 0.0 ? 1.0 / sol->G_wet : 1.0 / sol->G_dry) *
        (sd_solution_running(sol, j, u, ws, r) - sd_solution_forcing(sol, u)) / den;
    if (den == 0.0)
      v = 0.0;
    v = sd_solution_slope_map(sol, v);
  }
  free(r);
  sd_kernel_workspace_free(ws);
  return v;
}

static double height_potential(const sd_solution *sol, double u,
                               sd_kernel_workspace *ws);
#define SD_FAR_MATCH 1e4 /* where the 2D far field fixes the heights' constant */

double sd_solution_height(const sd_solution *sol, double u,
                          sd_kernel_workspace *ws)
{
  return height_potential(sol, u, ws) - sol->height_offset;
}

/* For k >> 1 the finite Hilbert transform on [0, L] has a near-null mode
 * whose log potential is nearly constant on the mesh: only the O(1)
 * running integral pins it against the O(k) kernel, so the heights come
 * out with a nearly constant error of about eps k ln L times the
 * traction's scale (1.6e-14, or 7e-7 relative, in h(1) at S = 1e6,
 * c = 0.1).  The slopes, from the running integrals, keep their digits, and
 * h(inf) = 0: so h(1) = h(x_m) - Int_1^x_m h', with the far field h(x_m)
 * in closed form (lens.c), and the constant is what the potential at x = 1
 * differs from that.  (Read at one far point instead, x = L/20, the
 * constant kept 1/35 .. 1/160 of its error: the potential's error is not
 * exactly constant.)
 *
 * The far field is that of the linear equation with the dry tension G_d
 * everywhere and the source f + n' (2D) or f + (r n)'/r (axisymmetric),
 * where n = T - G_d h1' is what the tension force T = P - F ((Q - F)/r)
 * has beyond G_d h1': (G_w - G_d) h1' under the drop for unequal tensions,
 * G (phi(h') - h')/sin(theta) with --nonlinear, zero otherwise.  Its
 * transform adds 2 q^2 M1 - q^4 M3 / 3 (2D, M_j = Int_0^inf x^j n) or
 * q^2 M2 / 2 - q^4 M4 / 16 (axisymmetric) to fh(q), that is to the two
 * multipoles of the far field.  (Without it, --young 60 at S = 1e4 moved
 * h(1) by 1.6 % from x_m = 1e3 to 1e5.) */
void sd_solution_far_offset_at(sd_solution *sol, double x_match)
{
  sol->height_offset = 0.0;
  /* below k = 300 the constant is smaller than what fixing it costs (measured at c = 1, tol 1e-10: h(1) 1e-13 relative
   * without it at k = 1.5 .. 150, 6e-13 with it at k = 1.5; from k = 1500
   * on 1.2e-13 with it against 1.9e-12 without) */
  if (!sol->lens.on || 1.5 * sol->softness * sol->G_dry < SD_LENS_OFFSET_K)
    return;
  int axi = sol->geometry == SD_GEOMETRY_AXI;
  sd_kernel_workspace *ws = sd_kernel_workspace_alloc(sol->mesh->order);
  if (!ws) {
    sol->height_offset = NAN; /* the heights come out NaN: SD_ENAN */
    return;
  }
  /* h(1) = h(x_m) - Int_1^x_m h', the far field at x_m ~ 1e4 (two
   * multipoles: 1e-16 h there) and the slopes, which keep their digits;
   * the constant is what the potential at x = 1 differs from it */
  const sd_mesh *m = sol->mesh;
  int moments = sol->nonlinear || sol->G_wet != sol->G_dry;
  double r[SD_MAX_ORDER], integral = 0.0, um = 0.0, mlo = 0.0, mhi = 0.0;
  for (size_t j = 0; j < m->npanels; j++) {
    if (m->ua[j] < 0.0 && !moments)
      continue;
    const sd_rule *rule = m->prule[j];
    double mid = 0.5 * (m->ua[j] + m->ub[j]), half = 0.5 * (m->ub[j] - m->ua[j]);
    double G = m->ub[j] <= 0.0 ? sol->G_wet : sol->G_dry;
    for (size_t q = 0; q < rule->order; q++) {
      double u = mid + half * rule->t[q], x = 1.0 + u;
      double T = (sd_solution_running(sol, j, u, ws, r) - sd_solution_forcing(sol, u)) /
                 (axi ? x : 1.0);
      double slope = sd_solution_slope_map(sol, T / G);
      if (u >= 0.0)
        integral += half * rule->w[q] * slope;
      if (moments) {
        double n = T - sol->G_dry * slope, x2 = x * x, xn = axi ? x2 * n : x * n;
        mlo += half * rule->w[q] * xn;
        mhi += half * rule->w[q] * xn * x2;
      }
    }
    um = m->ub[j];
    if (um >= x_match - 1.0)
      break;
  }
  double dphi0 = axi ? 0.5 * mlo : 2.0 * mlo, dphi1 = axi ? -mhi / 16.0 : -mhi / 3.0;
  sol->height_offset = height_potential(sol, 0.0, ws) -
                       (sd_lens_far_height(&sol->lens, um, dphi0, dphi1) - integral);
  sd_kernel_workspace_free(ws);
}

void sd_solution_far_offset(sd_solution *sol)
{
  sd_solution_far_offset_at(sol, SD_FAR_MATCH);
}

/* On a layer: h1 = S Int p1(y) (g_T(x - y) + g_T(x + y)) dy, g_T the
 * layer's whole Green's function (layer_panel.c), the panels beyond its
 * reach from u and from its image dropped, and the split-off singular
 * part's (no lens there: assemble.c).  NaN if a workspace cannot be had. */
static double layer_height(const sd_solution *sol, double u, sd_kernel_workspace *ws)
{
  const sd_mesh *m = sol->mesh;
  double T = sol->thickness, Z[2] = {u, -2.0 - u};
  double reach = sd_layer_reach(T, 1.5 * sol->softness * fmax(sol->G_wet, sol->G_dry));
  double wg[SD_MAX_ORDER], s = 0.0;
  sd_layer_panel *lw = sd_layer_panel_alloc();
  if (!lw)
    return NAN;
  for (size_t j = 0; j < m->npanels; j++)
    for (int side = 0; side < 2; side++) {
      if (sd_layer_panel_gap(m, j, Z[side]) > reach)
        continue;
      if (sd_layer_panel_weights(m, j, Z[side], T, wg, NULL, ws, lw)) {
        sd_layer_panel_free(lw);
        return NAN;
      }
      for (size_t q = 0; q < m->prule[j]->order; q++)
        s += wg[q] * sol->p[m->start[j] + q];
    }
  if (sol->sing.alpha != 0.0) {
    /* the split-off traction: the half-space's potential in closed form
     * and the remainder's by quadrature (NaN if that fails: SD_ENAN) */
    double v = NAN;
    if (sd_layer_singular(&sol->sing, u, T, &v, NULL, lw) != SD_SUCCESS)
      v = NAN;
    s += sol->sing.alpha * (1.5 / M_PI * sd_singular_potential(&sol->sing, u) + v);
  }
  sd_layer_panel_free(lw);
  return sol->softness * s;
}

static double height_potential(const sd_solution *sol, double u,
                               sd_kernel_workspace *ws)
{
  const sd_mesh *m = sol->mesh;
  double l[SD_MAX_ORDER], limg[SD_MAX_ORDER];
  double s = 0.0, Ximg = -2.0 - u;
  if (sol->geometry == SD_GEOMETRY_AXI) {
    /* a layer: G_T = G + D_T (layer_ring.c), nothing from panels 50 T off */
    sd_layer_ring_panel *rw = isinf(sol->thickness) ? NULL : sd_layer_ring_panel_alloc();
    if (!isinf(sol->thickness) && !rw)
      return NAN;
    for (size_t j = 0; j < m->npanels; j++) {
      double wD[SD_MAX_ORDER];
      int vanish = 0;
      if (rw && sd_layer_ring_panel_weights(m, j, u, sol->thickness, wD, NULL, &vanish, rw)) {
        sd_layer_ring_panel_free(rw);
        return NAN;
      }
      if (vanish)
        continue;
      sd_ring_panel_weights(m, j, u, NULL, l, ws);
      for (size_t q = 0; q < m->prule[j]->order; q++)
        s += (l[q] + (rw ? wD[q] : 0.0)) * sol->p[m->start[j] + q];
    }
    if (sol->sing.alpha != 0.0) {
      double G = NAN, DT = 0.0;
      gsl_error_handler_t *old = sd_gsl_quiet_begin();
      gsl_integration_workspace *qw = gsl_integration_workspace_alloc(1000);
      /* a failed quadrature makes the height NaN (the callers' SD_ENAN);
       * a layer adds the change's transform (G_T = G + D_T) */
      if (qw && sd_singular_transforms_axi(&sol->sing, u, &G, NULL, qw) != SD_SUCCESS)
        G = NAN;
      if (rw && sd_layer_ring_singular(&sol->sing, u, sol->thickness, &DT, NULL, rw) != SD_SUCCESS)
        G = NAN;
      gsl_integration_workspace_free(qw);
      sd_gsl_quiet_end(old);
      s += sol->sing.alpha * (G + DT);
    }
    sd_layer_ring_panel_free(rw);
    return sol->softness * s + sd_lens_height(&sol->lens, u);
  }
  if (!isinf(sol->thickness))
    return layer_height(sol, u, ws);
  for (size_t j = 0; j < m->npanels; j++) {
    sd_kernel_panel_weights(m, j, u, NULL, l, ws);
    sd_kernel_panel_weights(m, j, Ximg, NULL, limg, ws);
    size_t n = m->prule[j]->order;
    for (size_t q = 0; q < n; q++)
      s -= (l[q] + limg[q]) * sol->p[m->start[j] + q];
  }
  if (sol->sing.alpha != 0.0)
    s += sol->sing.alpha * sd_singular_potential(&sol->sing, u);
  return sol->softness * 1.5 / M_PI * s + sd_lens_height(&sol->lens, u);
}

/* G h1'' = p1 - f in 2D, G h1'' = p1 - f - (Q - F)/r^2 axisymmetric:
 * the zeros are the slope extrema.  On one panel, from its traction's
 * Legendre series (and, axisymmetric, that of p r for Q): O(n) a point */
struct curv_params {
  const sd_solution *sol;
  size_t panel;
  sd_panel_series sp, sq; /* p, and p r (axisymmetric; 2D: unused) */
};

/* P (2D) or Q (axisymmetric) at u on the panel, less F: G h1' (times r);
 * scan: the series by the scans' faster evaluation (sd_panel_series_scan,
 * 2D) */
static double panel_running(const struct curv_params *cp, double u, double *p, int scan)
{
  const sd_solution *sol = cp->sol;
  int axi = sol->geometry == SD_GEOMETRY_AXI;
  double run;
  double pv = scan && !axi ? sd_panel_series_scan(&cp->sp, u, &run)
                           : sd_panel_series_eval(&cp->sp, u, axi ? NULL : &run);
  if (axi)
    sd_panel_series_eval(&cp->sq, u, &run);
  if (p)
    *p = pv;
  return sol->P[cp->panel] + run + sd_solution_singular_running(sol, u) +
         sd_lens_running(&sol->lens, u) - sd_solution_forcing(sol, u);
}

/* 2D: G h1'' from the traction p1 at u */
static double plane_curvature(const sd_solution *sol, double u, double p)
{
  return p + sd_lens_traction(&sol->lens, u) - sd_line_force(u, sol->width);
}

static double curvature(double u, void *vp)
{
  struct curv_params *cp = vp;
  const sd_solution *sol = cp->sol;
  const sd_mesh *m = sol->mesh;
  double p;
  if (sol->geometry != SD_GEOMETRY_AXI)
    return plane_curvature(sol, u, sd_panel_series_eval(&cp->sp, u, NULL));
  double x = 1.0 + u;
  if (sol->lens.on) {
    /* the lens's traction (elliptic integrals) is not at hand: the slope's
     * central difference, whose sign and zero are the curvature's */
    double d = 1e-6 * (m->ub[cp->panel] - m->ua[cp->panel]), v[2];
    for (int i = 0; i < 2; i++) {
      double ui = u + (i ? d : -d);
      v[i] = panel_running(cp, ui, NULL, 0) / (1.0 + ui);
    }
    return (v[1] - v[0]) / (2.0 * d);
  }
  double QF = panel_running(cp, u, &p, 0);
  return p - sd_line_force_axi(u, sol->width) - QF / (x * x);
}

/* at a sample of the scan: P - F (Q - F) and the curvature together, in
 * 2D from one evaluation of the series (the scans' faster one: a sample
 * that gives the extremum is evaluated again with sd_panel_series_eval) */
static double slope_curvature(struct curv_params *cp, double u, double *curv)
{
  const sd_solution *sol = cp->sol;
  if (sol->geometry == SD_GEOMETRY_AXI) {
    *curv = curvature(u, cp);
    return panel_running(cp, u, NULL, 0);
  }
  double p, run = panel_running(cp, u, &p, 1);
  *curv = plane_curvature(sol, u, p);
  return run;
}

/* the series of panel j (axisymmetric: of p r as well) */
static void curv_set_panel(struct curv_params *cp, size_t j)
{
  const sd_solution *sol = cp->sol;
  const sd_mesh *m = sol->mesh;
  size_t o = m->start[j], n = m->prule[j]->order;
  cp->panel = j;
  sd_panel_series_set(m, j, sol->p + o, &cp->sp);
  if (sol->geometry == SD_GEOMETRY_AXI) {
    double pr[SD_MAX_ORDER];
    for (size_t q = 0; q < n; q++)
      pr[q] = sol->p[o + q] * (1.0 + m->u[o + q]);
    sd_panel_series_set(m, j, pr, &cp->sq);
  }
}

/* search one side for the extreme slope: sign = +1 for the maximum; with
 * near (not NULL) only the panel that holds *near and its neighbours */
static int extreme_slope(const sd_solution *sol, int wet, double *best,
                         double *ubest, const double *near)
{
  const sd_mesh *m = sol->mesh;
  int axi = sol->geometry == SD_GEOMETRY_AXI;
  double c = wet ? 1.0 / sol->G_wet : 1.0 / sol->G_dry; /* h1' = (P - F) / G */
  double sign = wet ? 1.0 : -1.0;
  *best = -INFINITY;
  *ubest = 0.0;
  gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!rs)
    return SD_ENOMEM;
  struct curv_params cp;
  cp.sol = sol;
  gsl_function F = {curvature, &cp};
  const int ns = 4 * (int)m->order;
  size_t jnear = near ? sd_mesh_find_panel(m, *near) : 0;
  size_t jsample = 0; /* the panel of the best value when a sample gave it */
  int from_sample = 0;
  for (size_t j = 0; j < m->npanels; j++) {
    if (wet ? m->ub[j] > 0.0 : m->ua[j] < 0.0)
      continue;
    if (near && (j + 1 < jnear || j > jnear + 1))
      continue;
    curv_set_panel(&cp, j);
    double a = m->ua[j], b = m->ub[j];
    double uprev = a, gprev = 0.0;
    for (int s = 0; s <= ns; s++) {
      double us = s == ns ? b : a + (b - a) * s / ns;
      double gs, run = slope_curvature(&cp, us, &gs);
      if (axi && 1.0 + us == 0.0)
        gs = 0.0; /* on the axis the curvature's Q/r^2 is 0/0: no sign there */
      /* on the axis (r = 0) the slope is zero by symmetry: G r h1' = Q - F
       * is 0/0 there, and its rounding gave +-inf (A = 0.1) */
      double val = axi && 1.0 + us == 0.0 ? 0.0 : sign * c * run / (axi ? 1.0 + us : 1.0);
      if (val > *best) {
        *best = val;
        *ubest = us;
        from_sample = 1;
        jsample = j;
      }
      if (s == 0) {
        gprev = gs;
        continue;
      }
      /* a maximum of sign*h1' where sign*h1'' goes from + to - */
      if (sign * gprev > 0.0 && sign * gs < 0.0) {
        /* (a bracket whose ends the curvature cannot take is skipped: its
         * root would be the solver's garbage) */
        if (gsl_root_fsolver_set(rs, &F, uprev, us) != GSL_SUCCESS) {
          uprev = us;
          gprev = gs;
          continue;
        }
        double root = 0.5 * (uprev + us);
        for (int it = 0; it < 100; it++) {
          gsl_root_fsolver_iterate(rs);
          root = gsl_root_fsolver_root(rs);
          double lo = gsl_root_fsolver_x_lower(rs), hi = gsl_root_fsolver_x_upper(rs);
          if (gsl_root_test_interval(lo, hi, 0.0, 1e-15) == GSL_SUCCESS)
            break;
        }
        double v = sign * c * panel_running(&cp, root, NULL, 0) / (axi ? 1.0 + root : 1.0);
        if (v > *best) {
          *best = v;
          *ubest = root;
          from_sample = 0;
        }
      }
      uprev = us;
      gprev = gs;
    }
  }
  gsl_root_fsolver_free(rs);
  if (from_sample && !axi) {
    /* (2D samples came from the scans' evaluation) */
    curv_set_panel(&cp, jsample);
    *best = sign * c * panel_running(&cp, *ubest, NULL, 0);
  }
  *best *= sign;
  return isfinite(*best) ? SD_SUCCESS : SD_ENAN;
}

static int contact_slopes(const sd_solution *sol, double *m_wet, double *u_wet,
                          double *m_dry, double *u_dry, int near)
{
  const sd_mesh *m = sol->mesh;
  if (sol->width == 0.0) {
    /* one-sided limits at the contact line: F(1-) = -1, F(1+) = 0 */
    size_t j = 0; /* the last wet panel ends at the contact line */
    while (j + 1 < m->npanels && m->ub[j] < 0.0)
      j++;
    double P1 = sol->P[j + 1] + sd_solution_singular_running(sol, 0.0) +
                sd_lens_running(&sol->lens, 0.0);
    *m_wet = (P1 + 1.0) / sol->G_wet;
    *m_dry = P1 / sol->G_dry;
    *u_wet = *u_dry = 0.0;
    return isfinite(P1) ? SD_SUCCESS : SD_ENAN;
  }
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  double nw = near ? *u_wet : 0.0, nd = near ? *u_dry : 0.0;
  int status = extreme_slope(sol, 1, m_wet, u_wet, near ? &nw : NULL);
  if (!status)
    status = extreme_slope(sol, 0, m_dry, u_dry, near ? &nd : NULL);
  sd_gsl_quiet_end(old);
  return status;
}

int sd_contact_slopes(const sd_solution *sol, double *m_wet, double *u_wet,
                      double *m_dry, double *u_dry)
{
  return contact_slopes(sol, m_wet, u_wet, m_dry, u_dry, 0);
}

/* The same near where they were (*u_wet, *u_dry on entry), for a traction
 * that differs from the one they were found on by its rounding only: the
 * maximum of a function moves by at most the largest change of its
 * values, and the local maximum on the panel of the old one by no more */
int sd_contact_slopes_near(const sd_solution *sol, double *m_wet, double *u_wet,
                           double *m_dry, double *u_dry)
{
  return contact_slopes(sol, m_wet, u_wet, m_dry, u_dry, 1);
}
