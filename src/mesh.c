/* mesh.c: panels graded from the scene's own length scales.
 *
 * The scales are the force width A, the elastocapillary length
 * k = 3 S G / 2 and the drop size 1 (doc/model.md).  Panels are uniform over a
 * core of a few A round the contact line (A > 0), graded inside toward the
 * step of the Laplace pressure when A is large, or start from a smallest
 * panel far below k (A = 0, where the traction has a log singularity),
 * then grow geometrically with the distance from the contact line: to x = 0
 * on the wet side, and to the truncation extent * max(1, k) on the dry
 * side, more coarsely once the far field is smooth and small.  Breakpoints
 * are stored as offsets from the contact line (absolute x loses the small
 * panels to rounding).
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"

#define MAX_BREAKS 4096
#define FILM_PANEL 150.0 /* a thin film's pieces, in units of T (below, film_reach) */

void sd_mesh_params_for_tol(double tol, sd_mesh_params *p)
{
  double t = tol < 1e-14 ? 1e-14 : tol;
  /* measured against the closed forms (README, accuracy table): the
   * heights, small differences of O(1) running forces amplified by ln L,
   * set the order; the angles converge much sooner.  This is the order of
   * the check: the reported solve is two orders lower (driver.c).  Not
   * below 16 (14 reported): lower orders converged erratically (S = 1,
   * A = 1e-5: an order-10 error of 4e-4 at tol 1e-4; S = 100: 0.11) */
  p->order = t < 3e-11 ? 24 : (t < 3e-9 ? 20 : (t < 1e-7 ? 18 : 16));
  p->ratio = 2.0;
  p->far_ratio = t < 3e-9 ? 2.0 : 3.0;
  /* A = 0: the first panel, over min(k, 1).  Measured over c in {0.01,
   * 0.1, 1} and S in {1e-10 .. 1e2} against the closed form: 1e-2 keeps
   * every true error below tol and exits 1 no more often than 1e-3 down to
   * tol 1e-10, with 5 to 7 % fewer unknowns (2160 -> 2020 at S = 1e-10);
   * at 1e-12 it exits 1 on 10 scenes instead of 4, and 1e-1 on 7 instead
   * of 1 at 1e-8 */
  p->inner = t < 3e-11 ? 1e-3 : 1e-2;
  /* unequal tensions (A > 0): the jump of k at the contact line leaves an
   * error that falls only like (depth)^0.6 of the grading (measured, S = 1e-4
   * and 1, theta_Y = 60: 4.6e-5, 7e-7, 1.2e-8 at depths 1e-3, 1e-6, 1e-9 of
   * the core panel): grade to (tol / 1e-2)^2 */
  p->young_inner = pow(t / 1e-2, 2.0);
  if (p->young_inner > 1e-3) p->young_inner = 1e-3;
  if (p->young_inner < 1e-14) p->young_inner = 1e-14;
  /* per-panel orders are supported, but lowering the order of the small
   * panels near the contact line cost height digits far beyond what their
   * weight predicts (S = 1, A = 1e-9: 1e-12 -> 1e-10 with 8 points there),
   * so every panel keeps the full order for now */
  p->min_order = p->order;
  /* truncation of the line: the error falls like (max(1,k)/L)^2, up to
   * 0.35 (max(1,k)/L)^2 relative in h (measured: S = 1e-3, c = 0.1,
   * A = 1e-2; 4.5e-3 at S = 1, c = 1): 60/sqrt(tol) keeps it ten
   * thousand times below tol, and below 1e-12 for every tol >= 1e-8.  The
   * order-difference estimate does not see it, so it is bounded here a
   * priori, and the estimate's floor (driver.c) is that bound */
  p->extent = 60.0 / sqrt(t < 1e-8 ? t : 1e-8);
  /* the pressure step at the contact line leaves a u ln|u| term in p whose
   * error on a panel of size d is about 1e-4 d^2 (measured at A = 1e-2,
   * c = 1), and it does not fall with the order, so the estimate cannot see
   * it: grade the force core toward it down to sqrt(tol)/2 (4e4 times
   * below tol, under the estimate's floor; for tol >= 1e-8 to 5e-5) */
  p->step_panel = 0.5 * sqrt(t < 1e-8 ? t : 1e-8);
  /* a layer: its traction decays exponentially beyond the drop; the line
   * ends where that has brought it to a ten-thousandth of tol, with half
   * as much again in reserve (layer_extent) */
  p->layer_decays = 1.5 * log(1e4 / t);
  p->film_panel = FILM_PANEL;
}

/* a soft solid's panels between x = 30 and 10 k, where what the solve
 * looks for weighs like (30/x)^2 (panel_order): ratio 3 (S = 1e8, A =
 * 1e-5: 585 unknowns instead of 657 at --tol 1e-8, 813 instead of 915 at
 * 1e-10, h(1) unchanged to 16 digits; S = 1e4: within 1.4e-11 of its
 * --tol 1e-11 value, estimate 2.2e-11) */
#define SOFT_RATIO 3.0

/* where a soft solid's middle panels begin (x = 30, with the far field
 * at 10 k beyond 300), or INFINITY on a stiffer solid: panel_order and
 * the breakpoints read it from here */
static double soft_start(double far)
{
  return far > 300.0 ? 30.0 : INFINITY;
}
/* distances from the contact line, increasing, first = 0, last = dmax */
static size_t graded_distances(double core, size_t ncore, double step_panel,
                               double first,
                               double ratio, double dsoft, double dmid, double far_ratio,
                               double dmax, double *d)
{
  size_t nb = 0;
  d[nb++] = 0.0;
  double cur = 0.0;
  if (ncore > 0) {
    /* the step of the Laplace pressure at the contact line leaves a
     * u ln|u| term in p: grade the first core panel toward it */
    int levels = 0;
    while (levels < 60 && ldexp(core / ncore, -levels) > step_panel)
      levels++;
    for (int l = levels; l > 0; l--) {
      cur = core / ncore * ldexp(1.0, -l);
      d[nb++] = cur;
    }
    for (size_t i = 1; i <= ncore && cur < dmax; i++) {
      cur = core * (double)i / (double)ncore;
      if (cur > dmax) cur = dmax;
      d[nb++] = cur;
    }
  } else {
    cur = first < dmax ? first : dmax;
    d[nb++] = cur;
  }
  while (cur < dmax && nb < MAX_BREAKS - 1) {
    double r = cur < dmid ? (cur >= dsoft ? SOFT_RATIO : ratio) : far_ratio;
    double next = cur * r;
    if (next * (1.0 + 0.5 * (r - 1.0)) >= dmax)
      next = dmax; /* do not leave a sliver */
    d[nb++] = next;
    cur = next;
  }
  return nb;
}

/* the Gauss nodes and weights of every panel */
static void place_nodes(sd_mesh *m)
{
  for (size_t j = 0; j < m->npanels; j++) {
    const sd_rule *r = m->prule[j];
    double half = 0.5 * (m->ub[j] - m->ua[j]), mid = 0.5 * (m->ub[j] + m->ua[j]);
    for (size_t q = 0; q < r->order; q++) {
      m->u[m->start[j] + q] = mid + half * r->t[q];
      m->w[m->start[j] + q] = half * r->w[q];
    }
  }
}

sd_mesh *sd_mesh_alloc_panels(size_t np, const double *ua, const double *ub,
                              const int *order)
{
  return sd_mesh_alloc_like(NULL, np, ua, ub, order);
}

/* with a donor, its rules serve (the donor must outlive the mesh) */
sd_mesh *sd_mesh_alloc_like(const sd_mesh *donor, size_t np, const double *ua,
                            const double *ub, const int *order)
{
  sd_mesh *m = calloc(1, sizeof *m);
  if (!m)
    return NULL;
  m->npanels = np;
  m->ua = malloc(np * sizeof(double));
  m->ub = malloc(np * sizeof(double));
  m->start = malloc((np + 1) * sizeof(size_t));
  m->prule = malloc(np * sizeof(sd_rule *));
  if (!m->ua || !m->ub || !m->start || !m->prule) {
    sd_mesh_free(m);
    return NULL;
  }
  size_t n = 0, maxo = 0;
  for (size_t j = 0; j < np; j++) {
    int o = order[j];
    if (o < 2 || o > SD_MAX_ORDER || !(ub[j] > ua[j])) {
      sd_mesh_free(m);
      return NULL;
    }
    if (donor && !m->rules[o] && donor->rules[o]) {
      m->rules[o] = donor->rules[o];
      m->borrowed |= 1ull << o;
    }
    if (!m->rules[o] && !(m->rules[o] = sd_rule_alloc(o))) {
      sd_mesh_free(m);
      return NULL;
    }
    m->ua[j] = ua[j];
    m->ub[j] = ub[j];
    m->prule[j] = m->rules[o];
    m->start[j] = n;
    n += o;
    if ((size_t)o > maxo)
      maxo = o;
  }
  m->start[np] = n;
  m->n = n;
  m->order = maxo;
  m->u = malloc(n * sizeof(double));
  m->w = malloc(n * sizeof(double));
  if (!m->u || !m->w) {
    sd_mesh_free(m);
    return NULL;
  }
  place_nodes(m);
  return m;
}

/* new ends for the same panels and orders (the compression's small meshes,
 * moved from level to level without building their rules again) */
int sd_mesh_set_panels(sd_mesh *m, const double *ua, const double *ub)
{
  for (size_t j = 0; j < m->npanels; j++) {
    if (!(ub[j] > ua[j]))
      return SD_EINVAL;
    m->ua[j] = ua[j];
    m->ub[j] = ub[j];
  }
  place_nodes(m);
  return SD_SUCCESS;
}

/* Points a panel needs.  Its error enters the answer in proportion to its
 * weight: the length of a panel between the force core and the scale
 * where p is O(1) over min(k, 1) (the traction there is at most the
 * log-singular ~ 1/k), and the square of the far-field scale over its
 * distance beyond 10 max(1, k) (the traction decays like x^-4).  On a
 * panel [d, r d] graded toward the contact line the Gauss error falls by
 * rho = b + sqrt(b^2 - 1), b = (r + 1)/(r - 1), per point: 3 + sqrt 8 at
 * ratio 2, for which the full order is set, but only 2 + sqrt 3 at the
 * ratio 3 of the far field (where it had cost 1.2e-9 in h(1) at A = 0.1,
 * tol 1e-8, and an estimate 12 times that).  So a far panel takes the
 * points that bring w rho^-n to the error 5.83^-order of a full panel.
 * (The near ones keep the full order: the compression needs one order on
 * the graded chain and its mirror.) */
static int panel_order(const sd_mesh_params *par, double d0, double d1,
                       double near, double far)
{
  double w = 1.0;
  int lo = par->min_order;
  if (d1 < near)
    w = d1 / near;
  else if (d0 > far)
    w = (far / d0) * (far / d0);
  else if (d0 >= soft_start(far)) {
    /* a soft solid between the drop and the elastocapillary length: the
     * lens is split off (lens.c), and what the solve looks for there
     * weighs like (30/x)^2 in the heights; down to half the order (A =
     * 1e-5: S = 1e8 in 960 unknowns instead of 1180 at --tol 1e-10, 728
     * instead of 932 at 1e-8, h(1) unchanged to 15 digits; from x = 10
     * on, S = 100 lost digits (estimate 4e-11 at 1e-10); a third power, or
     * a quarter of the order, cost 2e-11 .. 2e-8 at S = 1e4) */
    double s0 = soft_start(far);
    w = (s0 / d0) * (s0 / d0);
    lo = par->order / 2;
  }
  double rho2 = 3.0 + sqrt(8.0), rho = rho2;
  if ((d0 >= far || d0 >= soft_start(far)) && d1 > 2.0 * d0 * (1.0 + 1e-12)) {
    double b = (d1 + d0) / (d1 - d0);
    rho = b + sqrt(b * b - 1.0);
  }
  double n = (par->order * log(rho2) - log(1.0 / w)) / log(rho);
  int o = (int)ceil(n - 1e-9);
  if (o > par->order + par->order / 2)
    o = par->order + par->order / 2;
  return o < lo ? lo : o;
}

/* The dry side's extent on a layer, whose traction decays exponentially
 * beyond the drop (doc/model.md): over T / y0 (the layer's own kernel,
 * cos y0 = y0), or over sqrt 2 l_T, l_T = (S G T^3)^(1/4) (the thin film's
 * ridge, its roots 1 + l_T^4 q^4 = 0), whichever is longer; the line is
 * cut where that decay has brought the traction to tol times 1e-4 (times
 * 1.5), beyond the force's core */
static double layer_extent(const sd_scene *scene, const sd_mesh_params *par)
{
  double T = scene->thickness, Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  double G = fmax(Gw, Gd); /* the larger of G -+ cos(theta_Y)/2 */
  double lt = pow(scene->softness * G * T * T * T, 0.25);
  double decay = fmax(T / 0.7390851332151607, M_SQRT2 * lt);
  return par->layer_decays * decay + 12.0 * scene->width;
}

/* A 2D thin film under a soft solid (3 S G_wet / 2 >= 1): panels no
 * longer than FILM_PANEL layer thicknesses where the film's ridge has not
 * yet decayed, FILM_RIDGE lengths sqrt 2 l_T from the contact line (its
 * roots 1 + l_T^4 q^4 = 0; e^-24 = 4e-11 of the ridge).  On panels many T
 * long there the fine system keeps nearly singular modes, and the error
 * along them came out in the slopes beyond the order difference (S = 1, c = 0.1,
 * A = 1e-3, T = 1e-3: the angles 1.6e-10 off the Fourier method at --tol
 * 1e-10, estimate 6.7e-10; cut to 150 T within that reach: 5.8e-12,
 * estimate 4e-11; 256 T and 320 T had not been enough, 160 T was, at T =
 * 1e-3 and 1e-4, and panels starting 18 and 26 decay lengths out
 * mattered, at 36 and 51 not: doc/model.md).  At most FILM_PIECES
 * pieces a side: where FILM_RIDGE lengths would need more, the reach
 * shrinks first, down to FILM_RIDGE_MIN lengths, then the pieces grow
 * longer.  (With at most 10 pieces, longer ones beyond, the softest
 * solids kept panels a thousand T long: at c = 0.1, A = 1e-3, --tol
 * 1e-8, T = 1e-3, S = 1e6 stopped at the estimate 2.6e-4, 2.5e-4 off the
 * Fourier method in h(1), and S = 1e8, T = 0.1 at 2.6e-3; cut to 150 T
 * they reach 4.1e-8 and 1.3e-8, with h(1) the same to 1e-11 whether the
 * cut panels reach 24, 12 or 6 lengths: 2970, 1452 and 858 unknowns at
 * S = 1e6, T = 1e-3.)  The driver's estimate on soft layers keeps the
 * rest honest */
#define FILM_RIDGE 24.0
#define FILM_RIDGE_MIN 6.0
#define FILM_PIECES 120.0

/* the reach of a 2D film's ridge from the contact line, 0 when no panel
 * needs cutting (the half-space, the axisymmetric drop, or panels already
 * short there) */
static double film_reach(const sd_scene *scene)
{
  double T = scene->thickness, Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  if (isinf(T) || scene->geometry != SD_GEOMETRY_2D || 1.5 * scene->softness * Gw < 1.0)
    return 0.0;
  double lt = pow(scene->softness * fmax(Gw, Gd) * T * T * T, 0.25);
  return FILM_RIDGE * M_SQRT2 * lt;
}

/* distances d[0 .. nb-1] with every interval that starts within reach cut
 * into equal pieces no longer than cap; where that would make more than
 * FILM_PIECES pieces, reach shrinks to the start of the interval that
 * overflows them, not below reach_min, and beyond that the pieces grow
 * (their total length over FILM_PIECES); the first cut breakpoint in
 * *first_cut (INFINITY without one).  The new list's length */
static size_t cut_to_film(const double *d, size_t nb, double reach, double reach_min,
                          double cap, double *out, double *first_cut)
{
  size_t n = 0;
  double total = 0.0;
  for (size_t i = 0; i + 1 < nb && d[i] < reach; i++) {
    double len = d[i + 1] - d[i];
    if (len <= cap)
      continue;
    if (d[i] >= reach_min && total + len > FILM_PIECES * cap) {
      reach = d[i];
      break;
    }
    total += len;
  }
  if (total > FILM_PIECES * cap)
    cap = total / FILM_PIECES;
  *first_cut = INFINITY;
  out[n++] = d[0];
  for (size_t i = 0; i + 1 < nb; i++) {
    double len = d[i + 1] - d[i];
    size_t q = 1;
    if (d[i] < reach && len > cap) {
      q = (size_t)ceil(len / cap);
      if (q > MAX_BREAKS / 4)
        q = MAX_BREAKS / 4;
      if (d[i] < *first_cut)
        *first_cut = d[i];
    }
    for (size_t p = 1; p < q && n < MAX_BREAKS - 1; p++)
      out[n++] = d[i] + len * (double)p / (double)q;
    if (n < MAX_BREAKS)
      out[n++] = d[i + 1];
  }
  return n;
}

sd_mesh *sd_mesh_alloc(const sd_scene *scene, const sd_mesh_params *par)
{
  double S = scene->softness, G = 1.0 / scene->gamma_ratio, A = scene->width;
  double k = 1.5 * S * G;
  double big = k > 1.0 ? k : 1.0;
  double dmax = par->extent * big;
  if (!isinf(scene->thickness))
    dmax = fmin(dmax, layer_extent(scene, par));
  double *dl = malloc(MAX_BREAKS * sizeof(double));
  double *dr = malloc(MAX_BREAKS * sizeof(double));
  double *ua = malloc(2 * MAX_BREAKS * sizeof(double));
  double *ub = malloc(2 * MAX_BREAKS * sizeof(double));
  int *ord = malloc(2 * MAX_BREAKS * sizeof(int));
  sd_mesh *m = NULL;
  if (!dl || !dr || !ua || !ub || !ord)
    goto done;
  size_t nl, nr;
  double core = 0.0;
  /* (a layer has no lens split off: no soft middle panels) */
  double dsoft = isinf(scene->thickness) ? soft_start(10.0 * big) : INFINITY;
  if (A > 0.0) {
    core = 8.0 * A;
    size_t ncore = 3;
    double step = par->step_panel;
    /* on a stiff solid the tension smooths the pressure step's log in the
     * slope over the elastocapillary length k only: theta_SL is the top of
     * that spike at the contact line, so the grading follows k too, as
     * for A = 0 (S = 1e-7, c = 1, A = 0.1: theta_SL 0.3 % apart between
     * --tol 1e-10 and 1e-12, graded to sqrt(tol) only) */
    if (par->inner * k < step)
      step = par->inner * k;
    /* unequal tensions: k jumps at the contact line and p has a power-law
     * singularity there, graded like the Dirac case */
    if (scene->young_deg != 90.0) {
      double deep = par->young_inner * core / ncore;
      if (deep < step)
        step = deep;
    }
    nl = graded_distances(core, ncore, step, 0, par->ratio, INFINITY, 2.0,
                          par->ratio, 1.0, dl);
    nr = graded_distances(core, ncore, step, 0, par->ratio, dsoft,
                          10.0 * big, par->far_ratio, dmax, dr);
  } else {
    double inner = k < 1.0 ? k : 1.0;
    double first = par->inner * inner;
    if (first > par->step_panel)
      first = par->step_panel; /* the pressure step, as for A > 0 */
    /* unequal tensions, or the nonlinear jump: the log coefficient is solved
     * for and the smooth part keeps weaker singularities; graded deeper, as
     * for unequal tensions with A > 0 */
    if ((scene->young_deg != 90.0 || scene->nonlinear) && par->young_inner * inner < first)
      first = par->young_inner * inner;
    nl = graded_distances(0, 0, 0, first, par->ratio, INFINITY, 2.0, par->ratio, 1.0, dl);
    nr = graded_distances(0, 0, 0, first, par->ratio, dsoft, 10.0 * big,
                          par->far_ratio, dmax, dr);
  }
  double first_cut = INFINITY, reach = film_reach(scene);
  if (reach > 0.0) {
    double cap = par->film_panel * scene->thickness, cut_l, cut_r;
    double reach_min = reach * (FILM_RIDGE_MIN / FILM_RIDGE);
    /* (both sides cut alike: the graded levels stay mirrored) */
    nl = cut_to_film(dl, nl, reach, reach_min, cap, ua, &cut_l);
    for (size_t i = 0; i < nl; i++)
      dl[i] = ua[i];
    nr = cut_to_film(dr, nr, reach, reach_min, cap, ua, &cut_r);
    for (size_t i = 0; i < nr; i++)
      dr[i] = ua[i];
    first_cut = fmin(cut_l, cut_r);
  }
  double near = k < 1.0 ? k : 1.0, far = 10.0 * big;
  size_t np = 0;
  for (size_t i = nl - 1; i > 0; i--, np++) { /* wet side, from x = 0 inward */
    ua[np] = -dl[i];
    ub[np] = -dl[i - 1];
    ord[np] = dl[i] <= core ? par->order : panel_order(par, dl[i - 1], dl[i], near, far);
  }
  for (size_t i = 0; i + 1 < nr; i++, np++) {
    ua[np] = dr[i];
    ub[np] = dr[i + 1];
    ord[np] = dr[i + 1] <= core ? par->order : panel_order(par, dr[i], dr[i + 1], near, far);
  }
  m = sd_mesh_alloc_panels(np, ua, ub, ord);
  if (m && first_cut < 0.5)
    m->levels_end = fmax(first_cut, DBL_MIN); /* (a cut at 0: no levels) */
done:
  free(dl);
  free(dr);
  free(ua);
  free(ub);
  free(ord);
  return m;
}

void sd_mesh_free(sd_mesh *m)
{
  if (!m)
    return;
  free(m->ua);
  free(m->ub);
  free(m->u);
  free(m->w);
  free(m->start);
  free(m->prule);
  for (int o = 0; o <= SD_MAX_ORDER; o++)
    if (!(m->borrowed >> o & 1))
      sd_rule_free(m->rules[o]);
  free(m);
}

size_t sd_mesh_find_panel(const sd_mesh *m, double u)
{
  size_t lo = 0, hi = m->npanels - 1;
  if (u <= m->ua[0])
    return 0;
  if (u >= m->ub[hi])
    return hi;
  while (lo < hi) {
    size_t mid = (lo + hi) / 2;
    if (u < m->ub[mid])
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}
