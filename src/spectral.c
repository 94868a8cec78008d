/* spectral.c: the paper's Fourier method, as the independent reference
 * (doc/model.md, Reference method), and point values of the inverse transform
 * by oscillatory quadrature.
 *
 * Per unit sin(theta) the transform of the deflection is
 *     F(q) = (3 S / 2) fhat(q) / (|q| (1 + k |q|)),  k = 3 S G / 2,
 *     fhat(q) = 2 (exp(-A^2 q^2 / 2) cos q - sin(q)/q).
 * On a periodic grid of half-period L and spacing dx (x = 1 a grid point),
 * one complex-to-real FFT of F + i q F gives h + h' at once: h is even and
 * h' odd, so they are the even and odd parts of the output (doc/model.md).
 *
 * Far field: the non-analytic terms -a2 |q| and a4 |q|^3 of the small-q
 * expansion of F are the algebraic tail of h (1/x^2, 1/x^4), whose
 * periodic images dominate the error of the plain method ((max(1,k)/L)^2).
 * With far_field on, two Lorentzians c1/(x^2+b^2) + c2/(x^2+4b^2), whose
 * transforms pi c/b exp(-b|q|) carry the same two terms, are subtracted in
 * q and added back exactly in x: the images then cost about L^-6.
 *
 * A = 0: the slope jumps by -c at x = 1 and grid extrema of h' converge to
 * the Gibbs overshoot; the grid value at x = 1 converges (first order) to
 * the mean of the two sides, and the exact jump gives each side.
 * A > 0: slope extrema by Brent's method on a degree-15 interpolant of the
 * grid values of h' round the grid extremum.
 *
 * A layer of thickness T on a rigid base (scene thickness finite,
 * doc/model.md): the symbol 3/(2|q|) times R(|q| T) (layer.c), so
 *     F(q) = (3 S / 2) fhat(q) R / (|q| (1 + k |q| R)),  R = R(|q| T).
 * F is then even and analytic at q = 0 (R ~ (2/3) (qT)^3), h decays
 * exponentially, and two cases:
 *  - the layer on the grid: F with R sampled, no far field to subtract
 *    (far_field off whatever the caller asks), the period from the decay
 *    length l = max(1, T, (2 k T^3/3)^(1/4)) (layer_length);
 *  - a thick layer split off the grid (T >= 10 and a period shorter than
 *    the layer's decay needs, layer_period): the grid is the half-space's, far
 *    field and all, and what the layer changes, D = IFT[F - F_half],
 *    confined to q T < 40, is added at the points read by quadrature
 *    (layer_shift): h(0), h(1) and the slopes before the Neumann condition
 *    (at the half-space's extrema: D'' = O(D/T^2) moves them to second
 *    order only).  The energies are the grid's (D' is O(D/T^2)).
 * For large q, R -> 1 exponentially: the contact line's structure, the
 * spacing's error and its estimate are the half-space's once q_N T is
 * large (dx <= T/4 keeps q_N T >= 4 pi).
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <sys/mman.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_expint.h>
#include "softdrop.h"
#include "internal.h"
#include "dynload.h"

/* F(q) per unit sin(theta), q > 0; T the layer's thickness (INFINITY:
 * the half-space, R = 1) */
static double fh_over_q2(double q, double A);
static double transform(double q, double S, double k, double A, double T)
{
  /* below 1e-4 the series fhat = -(A^2 + 2/3) q^2 + O(q^4), which keeps its
   * digits; a layer (whose integrand QAG met rounding in, S = 100, T =
   * 0.01) takes the power series of fh/q^2 below q = 1/2 */
  double fh = isfinite(T) ? q * q * fh_over_q2(q, A)
            : q < 1e-4 ? -(A * A + 2.0 / 3.0) * q * q
                       : 2.0 * (exp(-0.5 * A * A * q * q) * cos(q) - sin(q) / q);
  double R = sd_layer_factor(q, T);
  return 1.5 * S * fh * R / (q * (1.0 + k * q * R));
}

/* the length over which the heights decay on a layer: the larger of T
 * (below it a thick layer keeps the half-space's 1/x^2 tail) and the
 * film's elastocapillary length (2 k T^3 / 3)^(1/4) (where k |q| R = 1 in
 * the thin-film limit), at least the drop's 1.  Measured: the images fall
 * like exp(-L / (0.7 l)) (T = 1, 100 at S = 1, c = 0.1) */
static double layer_length(double k, double T)
{
  return fmax(1.0, fmax(T, pow(2.0 * k * T * T * T / 3.0, 0.25)));
}

/* the period that holds a layer's decay for tol: the images fall like
 * exp(-L / (0.7 l)), and the (L/2, L/4) grids of the estimate must see
 * the decay too */
static double layer_period(double k, double T, double tol)
{
  return ldexp(1.0, (int)ceil(log2(1.0 + layer_length(k, T) * (log(1.0 / tol) + 4.0))));
}

/* a thick layer split off the grid: T >= 10 and a period shorter than
 * the one its decay needs */
static int layer_below_grid(const sd_scene *sc, double L)
{
  double T = sc->thickness, k = 1.5 * sc->softness / sc->gamma_ratio;
  return isfinite(T) && T >= 10.0 && L < layer_period(k, T, sc->tol);
}

/* the thickness the grid's samples see: INFINITY (the half-space) when the
 * layer is split off the grid */
static double grid_thickness(const sd_scene *sc, double L)
{
  return layer_below_grid(sc, L) ? INFINITY : sc->thickness;
}

/* the two Lorentzians carrying the |q| and |q|^3 terms */
struct far_model { double c1, c2, b1, b2; };

static void far_model_set(struct far_model *fm, double S, double k, double A)
{
  double a2 = A * A + 2.0 / 3.0;
  double a4 = 0.25 * A * A * A * A + 0.5 * A * A + 1.0 / 15.0;
  /* F = (3S/2) (-a2 |q| + a2 k q^2 + (a4 - a2 k^2) |q|^3 + ...);
   * model: sum pi c/b exp(-b|q|) = sum pi c (1/b - |q| + b q^2/2 - b^2 |q|^3/6) */
  double s1 = 1.5 * S * a2 / M_PI;
  double s3 = -9.0 * S * (a4 - a2 * k * k) / M_PI;
  fm->b1 = k > 1.0 ? k : 1.0;
  fm->b2 = 2.0 * fm->b1;
  fm->c2 = (s3 / (fm->b1 * fm->b1) - s1) / 3.0;
  fm->c1 = s1 - fm->c2;
}

static void far_model_x(const struct far_model *fm, double x, double *h, double *dh)
{
  double d1 = x * x + fm->b1 * fm->b1, d2 = x * x + fm->b2 * fm->b2;
  *h = fm->c1 / d1 + fm->c2 / d2;
  *dh = -2.0 * x * (fm->c1 / (d1 * d1) + fm->c2 / (d2 * d2));
}

double sd_fft_memory(size_t n)
{
  /* one in-place buffer of n + 2 doubles, rounded up to 2 MB pages */
  return 8.0 * (n + 2) + 2097152.0 + 4096.0;
}

double sd_memory_available(void)
{
  long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || size <= 0)
    return 1e9;
  return 0.7 * (double)pages * (double)size;
}

static double point_value(double S, double k, double A, double T, double x,
                          int slope, int *status);

/* grid spacing and half-period for tol (1/dx and L powers of 2) */
void sd_fft_grid_for_tol(const sd_scene *sc, int far_field, size_t *n, double *L)
{
  double tol = sc->tol, k = 1.5 * sc->softness / sc->gamma_ratio, A = sc->width;
  double T = sc->thickness, big = k > 1.0 ? k : 1.0;
  double Lmin;
  if (far_field)
    Lmin = 16.0 * big * pow(1e-8 / tol, 1.0 / 6.0); /* images ~ (k/L)^6 */
  else /* images cost about (pi S / 12 h1) / L^2 relative: S over the drop scale */
    Lmin = sqrt(10.0 * big / tol);
  if (isfinite(T)) {
    /* the layer on the grid, or, when its period is more than 8 times
     * the half-space's, that grid with a thick layer split off (at
     * loose tol the half-space's period is the less accurate: S = 1,
     * A = 1e-2, tol 1e-4, T = 10 missed tol split at L = 64 and not on
     * the layer's 256) */
    double Ll = layer_period(k, T, tol), Lh = ldexp(1.0, (int)ceil(log2(Lmin)));
    Lmin = far_field && Ll > 8.0 * Lh && layer_below_grid(sc, Lh) ? Lh : Ll;
  }
  double dx;
  if (A > 0.0) {
    dx = M_PI * A / sqrt(2.0 * log(1e4 / tol));
  } else {
    /* first order in dx at the slope jump: the non-oscillating part
     * (3S/2)/(q (1 + k q)) of F(q) cos q leaves h(1) short by its integral
     * beyond q_N, (3S/2pi) ln(1 + dx/(pi k)), which the estimate counts
     * about twice; dx keeps twice that below 0.4 tol relative to h(1) (one QAWF
     * point value) */
    double S = sc->softness, h1 = 0.0;
    int pst = SD_SUCCESS;
    if (S > 0.0) {
      gsl_error_handler_t *old = gsl_set_error_handler_off();
      h1 = fabs(point_value(S, k, 0.0, T, 1.0, 0, &pst));
      gsl_set_error_handler(old);
    }
    if (!pst && isfinite(h1) && h1 > 0.0)
      dx = M_PI * k * expm1(0.4 * tol * h1 * M_PI / (3.0 * S));
    else
      dx = 0.1 * tol;
  }
  /* the Laplace-pressure step leaves a kink in h' at x = 1 whose spectrum
   * falls like q^-2: its truncation costs about c dx^2 in the slopes */
  if (dx > 0.3 * sqrt(tol)) dx = 0.3 * sqrt(tol);
  if (dx > 0.05) dx = 0.05;
  /* a layer: q_N T >= 4 pi, where R(q_N T) = 1 to 1e-8 */
  if (isfinite(T) && dx > 0.25 * T) dx = 0.25 * T;
  double inv = ldexp(1.0, (int)ceil(log2(1.0 / dx)));
  double Lp = ldexp(1.0, (int)ceil(log2(Lmin)));
  *L = Lp;
  double nn = 2.0 * Lp * inv;
  *n = nn > 9e18 ? (size_t)9e18 : (size_t)nn;
}

/* The grid: one buffer of n + 2 doubles, transformed in place.  After
 * grid_solve, buf[j] holds h_j and buf[n - j] holds h'_j (0 < j < n/2) on
 * x_j = j dx, far field added back; h' is 0 at j = 0 and j = n/2. */
struct grid_values { size_t n; double L, dx; double *buf; };

static double grid_h(const struct grid_values *g, size_t j) { return g->buf[j]; }
static double grid_dh(const struct grid_values *g, size_t j)
{
  return j == 0 || j >= g->n / 2 ? 0.0 : g->buf[g->n - j];
}

/* threads for the fill and the transform: the OpenMP team, one when
 * already inside a parallel region */
static int fft_threads(void)
{
#ifdef _OPENMP
  return omp_in_parallel() ? 1 : omp_get_max_threads();
#else
  return 1;
#endif
}

/* one buffer on 2 MB boundaries, advised to transparent huge pages (a grid
 * of 2^23 points faults 32 pages instead of 16384) */
static double *grid_buffer(size_t n, size_t *bytes)
{
  const size_t hp = (size_t)1 << 21;
  if (n > (SIZE_MAX - hp) / sizeof(double) - 2)
    return NULL;
  size_t b = ((n + 2) * sizeof(double) + hp - 1) / hp * hp;
  void *p = NULL;
  if (posix_memalign(&p, hp, b))
    return NULL;
#ifdef MADV_HUGEPAGE
  madvise(p, b, MADV_HUGEPAGE);
#endif
  *bytes = b;
  return p;
}

/* samples of F per block: cos q, sin q, exp(-A^2 q^2/2) and exp(-b1 q) by
 * recurrences within a block, each block seeded by libm (relative drift
 * about B eps) */
#define FILL_BLOCK 64

/* The samples q = m dq walked by recurrences (a rotation for cos q and
 * sin q, ratios for exp(-a q^2) and exp(-b1 q)), re-seeded from libm at
 * the start of every block of the grid's loops (grid_fill and
 * estimate_sums below) */
struct q_steps { double dq, a, b1, cd, sd, w, e1d; };
struct q_walk { double cq, sq, g, r, e1; };

static void q_steps_set(struct q_steps *st, double L, double A, double b1)
{
  st->dq = M_PI / L;
  st->a = 0.5 * A * A;
  st->b1 = b1;
  st->cd = cos(st->dq);
  st->sd = sin(st->dq);
  st->w = exp(-2.0 * st->a * st->dq * st->dq);
  st->e1d = exp(-b1 * st->dq);
}

static void q_walk_seed(struct q_walk *qw, const struct q_steps *st, size_t m0)
{
  double q0 = m0 * st->dq;
  qw->cq = cos(q0);
  qw->sq = sin(q0);
  qw->g = exp(-st->a * q0 * q0);
  qw->r = exp(-st->a * st->dq * st->dq * (2.0 * m0 + 1.0));
  qw->e1 = exp(-st->b1 * q0);
}

static inline void q_walk_step(struct q_walk *qw, const struct q_steps *st)
{
  double ct = qw->cq * st->cd - qw->sq * st->sd;
  qw->sq = qw->sq * st->cd + qw->cq * st->sd;
  qw->cq = ct;
  qw->g *= qw->r;
  qw->r *= st->w;
  qw->e1 *= st->e1d;
}

/* the transform's input: F - far model (and q times it) for m <= n/2 */
static void grid_fill(fftw_complex *in, size_t n, double L, double S, double k,
                      double A, double T, int far_field, const struct far_model *fm,
                      int threads)
{
  size_t half = n / 2, nb = (half + FILL_BLOCK) / FILL_BLOCK;
  struct q_steps st;
  q_steps_set(&st, L, A, fm->b1);
  double dq = st.dq, a2 = A * A + 2.0 / 3.0;
  double f1 = far_field ? M_PI * fm->c1 / fm->b1 : 0.0, f2 = far_field ? M_PI * fm->c2 / fm->b2 : 0.0;
  double pref = 3.0 * S;
  int layer = isfinite(T);
  (void)threads;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (size_t ib = 0; ib < nb; ib++) {
    size_t m0 = ib * FILL_BLOCK, m1 = m0 + FILL_BLOCK > half + 1 ? half + 1 : m0 + FILL_BLOCK;
    struct q_walk qw;
    q_walk_seed(&qw, &st, m0);
    for (size_t m = m0; m < m1; m++) {
      double q = m * dq, F;
      /* below 1e-4 the series fhat/2 = -(A^2 + 2/3) q^2/2, which keeps its digits */
      double fh = q < 1e-4 ? -0.5 * a2 * q * q : qw.g * qw.cq - qw.sq / q;
      double R = layer ? sd_layer_symbol(q * T) : 1.0;
      F = m == 0 ? 0.0 : pref * fh * R / (q * (1.0 + k * q * R));
      F -= f1 * qw.e1 + f2 * qw.e1 * qw.e1;
      in[m][0] = F;
      in[m][1] = q * F;
      q_walk_step(&qw, &st);
    }
  }
  in[half][1] = 0.0;
}

/* h1 and h1' on the grid x_j = j dx, j <= n/2 (grid_values above) */
static int grid_solve(const sd_scene *sc, size_t n, double L, int far_field,
                      struct grid_values *gv)
{
  double S = sc->softness, k = 1.5 * S / sc->gamma_ratio, A = sc->width;
  size_t bytes = 0;
  double *buf = grid_buffer(n, &bytes);
  if (!buf)
    return SD_ENOMEM;
  fftw_complex *in = (fftw_complex *)buf;
  /* the 64-bit interface: n may exceed INT_MAX */
  fftw_iodim64 dim = {(ptrdiff_t)n, 1, 1};
  fftw_plan plan = NULL;
  int threads = fft_threads();
  const sd_fftw_api *fw = sd_fftw(); /* FFTW, loaded on first use */
  if (!fw) {
    free(buf);
    return SD_ENOLIB;
  }
  /* FFTW's planner is not thread-safe: plans are made and destroyed one at
   * a time, whoever the threads (the execution itself is safe).  Estimate
   * plans: most of their cost is FFTW's twiddle tables, which measuring
   * would not save. */
  if (n <= (size_t)PTRDIFF_MAX) {
#pragma omp critical (sd_fftw_planner)
    {
      /* FFTW's threads where libfftw3_omp loaded */
      int mt = fw->init_threads && fw->init_threads();
      if (mt)
        fw->plan_with_nthreads(threads);
      plan = fw->plan_guru64_dft_c2r(1, &dim, 0, NULL, in, buf, FFTW_ESTIMATE);
      if (mt)
        fw->plan_with_nthreads(1);
    }
  }
  if (!plan) {
    free(buf);
    return SD_ENOMEM;
  }
  struct far_model fm;
  far_model_set(&fm, S, k, A);
  grid_fill(in, n, L, S, k, A, grid_thickness(sc, L), far_field, &fm, threads);
  fw->execute(plan);
#pragma omp critical (sd_fftw_planner)
  fw->destroy_plan(plan);
  size_t half = n / 2;
  double dx = 2.0 * L / n, norm = 1.0 / (4.0 * L);
  /* h_j to buf[j], h'_j to buf[n - j] */
  (void)threads;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (size_t j = 1; j < half; j++) {
    double u = buf[j], v = buf[n - j], hm = 0.0, dhm = 0.0;
    if (far_field)
      far_model_x(&fm, j * dx, &hm, &dhm);
    buf[j] = (u + v) * norm + hm;
    buf[n - j] = (u - v) * norm + dhm;
  }
  double h0m = 0.0, hLm = 0.0, dum;
  if (far_field) {
    far_model_x(&fm, 0.0, &h0m, &dum);
    far_model_x(&fm, L, &hLm, &dum);
  }
  buf[0] = 2.0 * buf[0] * norm + h0m;
  buf[half] = 2.0 * buf[half] * norm + hLm;
  gv->n = n;
  gv->L = L;
  gv->dx = dx;
  gv->buf = buf;
  return SD_SUCCESS;
}

/* degree-15 Lagrange interpolant of the grid slope round index j0 */
struct interp { const struct grid_values *gv; size_t j0; double sign; };

static double interp_slope(double x, void *vp)
{
  struct interp *ip = vp;
  const struct grid_values *g = ip->gv;
  const int w = 8;
  long lo = (long)ip->j0 - w + 1;
  if (lo < 0) lo = 0;
  if ((size_t)(lo + 2 * w) > g->n / 2) lo = (long)(g->n / 2) - 2 * w;
  double s = 0.0;
  for (int a = 0; a < 2 * w; a++) {
    double xa = (lo + a) * g->dx, la = 1.0;
    for (int b = 0; b < 2 * w; b++)
      if (b != a)
        la *= (x - (lo + b) * g->dx) / (xa - (lo + b) * g->dx);
    s += la * grid_dh(g, lo + a);
  }
  return -ip->sign * s;
}

/* the extremum of the interpolated slope round grid point j0 (sign +1:
 * the maximum) in *out, where in *xout.  When the grid neighbours do not
 * bracket a minimum of -sign h' (a tie, or j0 at the end of the grid) the
 * extremum over [x_{j0-1}, x_{j0+1}] is the best of the three points.
 * GSL's error handler is off while the minimizer runs, and the caller's
 * restored on every return. */
static int refine_extremum(const struct grid_values *g, size_t j0, double sign,
                           double *out, double *xout)
{
  struct interp ip = {g, j0, sign};
  gsl_function F = {interp_slope, &ip};
  double a = (j0 - 1.0) * g->dx, b = (j0 + 1.0) * g->dx, x = j0 * g->dx;
  double best = interp_slope(x, &ip), xb = x;
  double fa = interp_slope(a, &ip), fb = interp_slope(b, &ip);
  int status = SD_SUCCESS;
  gsl_error_handler_t *saved = gsl_set_error_handler_off();
  if (!(best < fa && best < fb)) {
    if (fa < best) { best = fa; xb = a; }
    if (fb < best) { best = fb; xb = b; }
  } else {
    gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (!m) {
      status = SD_ENOMEM;
    } else if (gsl_min_fminimizer_set_with_values(m, &F, x, best, a, fa, b, fb) == GSL_SUCCESS) {
      for (int it = 0; it < 100; it++) {
        if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) {
          status = SD_EMAXITER;
          break;
        }
        double lo = gsl_min_fminimizer_x_lower(m), hi = gsl_min_fminimizer_x_upper(m);
        if (gsl_min_test_interval(lo, hi, 1e-6 * g->dx, 0.0) == GSL_SUCCESS)
          break;
      }
      double v = gsl_min_fminimizer_f_minimum(m);
      if (v < best) {
        best = v;
        xb = gsl_min_fminimizer_x_minimum(m);
      }
    } else {
      status = SD_EMAXITER;
    }
    gsl_min_fminimizer_free(m);
  }
  gsl_set_error_handler(saved);
  *out = -sign * best;
  *xout = xb;
  return isfinite(best) ? status : SD_ENAN;
}

/* a grid the method can use: n a multiple of 4 (the estimate reads the
 * band above n/4), at least 64, and a positive period */
static int grid_ok(size_t n, double L, sd_result *r)
{
  if (n >= 64 && n % 4 == 0 && isfinite(L) && L > 0.0)
    return SD_SUCCESS;
  snprintf(r->message, sizeof r->message,
           "--grid N must be a multiple of 4 and at least 64 and --period L positive, got N = %zu, L = %g",
           n, L);
  return SD_EINVAL;
}

/* what the estimate needs of a grid solve: the slopes and heights per unit
 * sin(theta) and where the slope extrema are */
struct grid_read { double mw, md, xw, xd, h0, h1; };

/* one grid: the numbers of sd_result that the Fourier method gives */
int sd_fft_solve_grid(const sd_scene *sc, size_t n, double L, int far_field,
                    sd_result *r)
{
  return sd_fft_solve_grid_slopes(sc, n, L, far_field, 0, r);
}

/* grid_extrema = 1 (A = 0 only): the paper's reading, the extrema of h' on
 * the grid, which converge to the Gibbs overshoot; kept for comparison */
static int grid_slopes(const sd_scene *sc, size_t n, double L,
                       int far_field, int grid_extrema, sd_result *r,
                       struct grid_read *rd, sd_profile **prof);

int sd_fft_solve_grid_slopes(const sd_scene *sc, size_t n, double L,
                             int far_field, int grid_extrema, sd_result *r)
{
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  sd_result_reset(r);
  int st = grid_ok(n, L, r);
  /* a layer on the grid has no algebraic far field */
  far_field = far_field && isinf(grid_thickness(sc, L));
  if (!st)
    st = grid_slopes(sc, n, L, far_field, grid_extrema, r, NULL, NULL);
  gsl_set_error_handler(old);
  return st;
}

static double layer_shift(double S, double k, double A, double T, double x,
                          int slope, int *status);

static int grid_profile(const sd_scene *sc, const struct grid_values *g,
                        double theta, double h1, sd_profile **prof);

static int grid_slopes(const sd_scene *sc, size_t n, double L,
                       int far_field, int grid_extrema, sd_result *r,
                       struct grid_read *rd, sd_profile **prof)
{
  double t0 = sd_clock();
  struct grid_values g = {0, 0, 0, NULL};
  r->stage = "FFT of the transform on the grid";
  int st = grid_solve(sc, n, L, far_field, &g);
  if (st)
    return st;
  r->stage = "Neumann condition for theta";
  size_t i1 = (size_t)llround(1.0 / g.dx), half = n / 2;
  if (i1 + 8 >= half) { /* x = 1 not inside the grid, with room for the search */
    free(g.buf);
    return SD_EINVAL;
  }
  double c = sc->gamma_ratio, mw, md, xw = 1.0, xd = 1.0;
  if (sc->width == 0.0 && grid_extrema) {
    size_t jw = 0, jd = i1;
    for (size_t j = 0; j <= i1; j++)
      if (grid_dh(&g, j) > grid_dh(&g, jw)) jw = j;
    for (size_t j = i1; j < half; j++)
      if (grid_dh(&g, j) < grid_dh(&g, jd)) jd = j;
    mw = grid_dh(&g, jw);
    md = grid_dh(&g, jd);
    xw = jw * g.dx;
    xd = jd * g.dx;
  } else if (sc->width == 0.0) {
    double mean = grid_dh(&g, i1);
    mw = mean + 0.5 * c;
    md = mean - 0.5 * c;
  } else {
    size_t jw = 0, jd = i1;
    for (size_t j = 0; j <= i1; j++)
      if (grid_dh(&g, j) > grid_dh(&g, jw)) jw = j;
    size_t jend = half - 8;
    for (size_t j = i1; j < jend; j++)
      if (grid_dh(&g, j) < grid_dh(&g, jd)) jd = j;
    st = refine_extremum(&g, jw, 1.0, &mw, &xw);
    if (!st)
      st = refine_extremum(&g, jd, -1.0, &md, &xd);
  }
  double dh0 = 0.0, dh1 = 0.0;
  if (!st && layer_below_grid(sc, L)) {
    /* what the layer changes below the grid's first mode, by quadrature */
    double S = sc->softness, k = 1.5 * S / c, A = sc->width, T = sc->thickness;
    r->stage = "quadrature of the layer below the grid's first mode";
    mw += layer_shift(S, k, A, T, xw, 1, &st);
    md += layer_shift(S, k, A, T, xd, 1, &st);
    dh0 = layer_shift(S, k, A, T, 0.0, 0, &st);
    dh1 = layer_shift(S, k, A, T, 1.0, 0, &st);
    if (!st)
      r->stage = "Neumann condition for theta";
  }
  if (!st)
    st = sd_theta_solve(c, mw, md, &r->theta);
  if (!st) {
    double s = sin(r->theta);
    r->theta_sl = atan(s * mw);
    r->theta_sv = -atan(s * md);
    r->theta_s = M_PI - r->theta_sl - r->theta_sv;
    r->epsilon = 0.5 * (r->theta_sl - r->theta_sv);
    r->h0 = s * (grid_h(&g, 0) + dh0);
    r->h1 = s * (grid_h(&g, i1) + dh1);
    if (rd) {
      struct grid_read v = {mw, md, xw, xd, grid_h(&g, 0) + dh0, grid_h(&g, i1) + dh1};
      *rd = v;
    }
    /* energies on the grid: F_el = -2 Int_0^L P h', P = h'/c + F */
    double el = 0.0, fs = 0.0, ar = 0.0, A = sc->width, dx = g.dx;
    int threads = fft_threads();
    (void)threads;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : el, fs, ar)
    for (size_t j = 0; j <= half; j++) {
      double u = j * dx - 1.0, wj = (j == 0 || j == half) ? 0.5 * dx : dx;
      double dh1 = grid_dh(&g, j), dh = s * dh1;
      double P = dh1 / c + sd_line_force_cumulative(u, A);
      el -= wj * s * P * dh;
      fs += wj * dh * dh / (sqrt(1.0 + dh * dh) + 1.0);
      if (j <= i1)
        ar += (j == i1 ? 0.5 * dx : wj) * (1.0 + u) * dh;
    }
    r->F_el = el;
    r->F_S = 2.0 * fs / c;
    r->F_gamma = 2.0 * r->theta / s;
    r->area = (r->theta - s * cos(r->theta)) / (s * s) + 2.0 * ar;
    r->unknowns = r->nodes = n;
    r->nonzeros = 0;
    r->stage = NULL;
    r->rcond = 1.0;
    r->ferr = 0.0;
    r->u_wet = r->u_dry = 0.0;
    r->seconds_assembly = r->seconds_factor = 0.0;
    if (prof) {
      r->stage = "profile from the grid";
      st = grid_profile(sc, &g, r->theta, r->h1, prof);
      if (!st)
        r->stage = NULL;
    }
  }
  free(g.buf);
  r->seconds = sd_clock() - t0;
  return st;
}

/* ---- the profile from the grid (A > 0).  The grid's values are those of
 * a trigonometric polynomial, the transform's series cut at q_N = pi/dx,
 * and it is read between the grid points by the Kaiser-windowed sinc over
 * 2 W points, the grid extended by its symmetries (h even, h' odd about
 * x = 0 and about x = L).  The transform above 0.85 q_N is below tol on
 * the automatic grid (the Gaussian: A q_N = 7.4 at tol 1e-8), and the
 * window's stop band, beta = 0.15 pi W, leaves about e^-beta of what is
 * below it.  What is not band-limited is the Laplace pressure's step at
 * x = 1, where h'' jumps by -c: the grid's slope there misses the
 * series' rest beyond q_N (first order in dx, kink_rest), and the kink
 * itself, -(c/2)|x - 1| in h' and -(c/4)(x - 1)|x - 1| in h (confined
 * to a few dx by kink_part), is taken off the samples before the
 * interpolation and added back after it. */
#define SINC_W 96

/* the grid value at index j of any sign: h (slope 0) or h' (slope 1) */
static double grid_ext(const struct grid_values *g, long j, int slope)
{
  long half = (long)(g->n / 2), per = 2 * half;
  double sg = 1.0;
  j %= per;
  if (j < 0) j += per;
  if (j > half) { j = per - j; sg = -1.0; }
  return slope ? sg * grid_dh(g, (size_t)j) : grid_h(g, (size_t)j);
}

/* what the grid's slope misses at x of the series beyond q_N, to leading
 * order: the kink gives F's tail -3S sin q / (q^2 (1 + k q)), whose rest
 * (1/pi) Int_qN^inf -q F sin(qx) dq has the non-oscillating part
 * (3S / 2pi) [I(x - 1) - I(x + 1)], I(t) = Int_qN^inf cos(qt) / (q (1 +
 * k q)) dq, in sine and cosine integrals; I(0) = ln(1 + 1/(k q_N)), about
 * c dx / pi^2 (1.5e-7 at S = 1, c = 0.1, dx = 2^-16).  At the grid
 * points beyond x = 1 it falls like 1/j^2 (the oscillating part vanishes
 * there); the Gaussian's and the layer's tails (R = 1 at q_N T >= 4 pi)
 * are below it. */
static double kink_rest_i(double t, double k, double qN)
{
  double b = 1.0 / k, at = fabs(t);
  if (at * qN < 1e-8)
    return log1p(b / qN);
  double z = (qN + b) * at;
  return -gsl_sf_Ci(qN * at) + cos(b * at) * gsl_sf_Ci(z) - sin(b * at) * (0.5 * M_PI - gsl_sf_Si(z));
}

struct kink { double S, k, c, qN, w; };

/* the kink at x = 1 of h (slope 0) or h', per unit sin(theta), confined
 * by 1/(1 + z^8), z = (x - 1)/w, w = 16 dx: flat to O(z^8) at the kink
 * (a Gaussian's O(z^2) left a kink of the third derivative that cost
 * 1e-9 of h' at A = 1e-5) and without the growth far out */
static double kink_part(const struct kink *kp, double x, int slope)
{
  double t = x - 1.0, z = t / kp->w, z2 = z * z, z4 = z2 * z2, e = 1.0 / (1.0 + z4 * z4);
  return (slope ? -0.5 * kp->c * fabs(t) : -0.25 * kp->c * t * fabs(t)) * e;
}

/* a sample with the rest beyond q_N added (slopes) and the kink taken off */
static double grid_smooth(const struct grid_values *g, const struct kink *kp, long j, int slope)
{
  double x = j * g->dx, v = grid_ext(g, j, slope) - kink_part(kp, x, slope);
  if (slope)
    v += 1.5 * kp->S / M_PI * (kink_rest_i(x - 1.0, kp->k, kp->qN) - kink_rest_i(x + 1.0, kp->k, kp->qN));
  return v;
}

static double grid_sinc(const struct grid_values *g, const struct kink *kp, double x, int slope)
{
  double t = x / g->dx, beta = 0.15 * M_PI * SINC_W;
  long j0 = (long)floor(t);
  if (t == (double)j0)
    return grid_smooth(g, kp, j0, slope) + kink_part(kp, x, slope);
  double sum = 0.0, i0b = gsl_sf_bessel_I0_scaled(beta);
  double sp = sin(M_PI * (t - j0)); /* sin(pi (t - j)) = (-1)^(j - j0) sp */
  for (long j = j0 - SINC_W + 1; j <= j0 + SINC_W; j++) {
    double d = t - j, z = d / SINC_W, r = sqrt(fmax(0.0, 1.0 - z * z));
    double w = gsl_sf_bessel_I0_scaled(beta * r) * exp(beta * (r - 1.0)) / i0b;
    double sn = ((j - j0) & 1) ? -sp : sp;
    sum += grid_smooth(g, kp, j, slope) * w * sn / (M_PI * d);
  }
  return sum + kink_part(kp, x, slope);
}

/* the profile's points out to the grid's end (x <= L), h and h' read from
 * the grid (sin(theta) times them), a thick layer's change split off the
 * grid added by quadrature at each */
static int grid_profile(const sd_scene *sc, const struct grid_values *g,
                        double theta, double h1, sd_profile **prof)
{
  double S = sc->softness, c = sc->gamma_ratio, k = 1.5 * S / c, A = sc->width, T = sc->thickness;
  *prof = NULL;
  if (!(A > 0.0))
    return SD_ENOTIMPL;
  sd_profile *p = sd_profile_points(A, k, g->L - 1.0, theta, h1);
  if (!p)
    return SD_ENOMEM;
  int st = SD_SUCCESS, split = layer_below_grid(sc, g->L);
  double s = sin(theta);
  struct kink kp = {S, k, c, M_PI / g->dx, 16.0 * g->dx};
  for (size_t i = 0; i < p->n && !st; i++) {
    double x = p->x[i], h = grid_sinc(g, &kp, x, 0), dh = grid_sinc(g, &kp, x, 1);
    if (split) {
      h += layer_shift(S, k, A, T, x, 0, &st);
      dh += layer_shift(S, k, A, T, x, 1, &st);
    }
    p->h[i] = s * h;
    p->dh[i] = s * dh;
  }
  if (st) {
    sd_profile_free(p);
    return st;
  }
  *prof = p;
  return SD_SUCCESS;
}

/* ---- the error estimate, from sums over the fine grid's own samples at
 * the four points read (h at x = 0 and 1, h' at the two extrema):
 *  - periodic images: the (n/2, L/2) grid samples every other q of the
 *    fine one, so its difference from the fine grid at a point is the
 *    alternating sum (1/2L) sum' (-1)^m F_m w(q_m x); the images fall like
 *    L^-6 (corrected) or L^-2 (plain), which would divide it by 63 or 3:
 *    by 32 or 2, for a margin (measured 64 to 67 where L^-6 holds), or
 *    by the factor measured from the (n/4, L/4) grid's sum (weights
 *    4 [m = 0 mod 4] - 1) where that is smaller;
 *  - spacing: the fine grid's values are the transform's series cut at
 *    q_N = pi/dx, and the (n/2, L) grid drops the band n/4 < m <= n/2.
 *    The terms that decay slowest are first order: at x = 1 the products
 *    cos^2 q and sin^2 q leave a non-oscillating part of F w of envelope
 *    1/(q (1 + k q)), whose series beyond q_N is as large as the band
 *    (k q_N >> 1) or larger, by the ratio tau of the envelope's two
 *    integrals (tau = 1 + 1/(k q_N) + ..., 3.0 at k q_N = 0.2).  The
 *    Gaussian part (exp(-A^2 q^2/2) cos q) takes the band times
 *    rho = exp(-3 (A q_N)^2/8), the Gaussian's fall over the band, which
 *    is 1 at A = 0, where that part is as algebraic as the rest (rho times
 *    the band bounds a 1/q^2 envelope's tail for every A q_N); the rest
 *    (the Laplace pressure, the far-field model) its band.  Both times
 *    2 tau: the band alone equals a first-order error, with no margin. */
struct est_sums { double img[4], img4[4], dg[4], dp[4]; };

#define EST_BLOCK 256

static void estimate_sums(size_t n, double L, double S, double k, double A,
                          double T, int far_field, const struct far_model *fm,
                          const double *xs, struct est_sums *es, int threads)
{
  size_t half = n / 2, nb = (half + EST_BLOCK) / EST_BLOCK, quarter = n / 4;
  struct q_steps st;
  q_steps_set(&st, L, A, fm->b1);
  double dq = st.dq, a2 = A * A + 2.0 / 3.0;
  double f1 = far_field ? M_PI * fm->c1 / fm->b1 : 0.0, f2 = far_field ? M_PI * fm->c2 / fm->b2 : 0.0;
  double pref = 3.0 * S, cx[4], sx[4];
  int layer = isfinite(T);
  for (int p = 0; p < 4; p++) {
    cx[p] = cos(dq * xs[p]);
    sx[p] = sin(dq * xs[p]);
  }
  double *part = malloc(nb * 16 * sizeof(double));
  if (!part) {
    for (int p = 0; p < 4; p++)
      es->img[p] = es->img4[p] = es->dg[p] = es->dp[p] = INFINITY;
    return;
  }
  (void)threads;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (size_t ib = 0; ib < nb; ib++) {
    size_t m0 = ib * EST_BLOCK, m1 = m0 + EST_BLOCK > half + 1 ? half + 1 : m0 + EST_BLOCK;
    double q0 = m0 * dq;
    struct q_walk qw;
    q_walk_seed(&qw, &st, m0);
    double cp[4], sp[4], acc[16] = {0};
    for (int p = 0; p < 4; p++) {
      cp[p] = cos(q0 * xs[p]);
      sp[p] = sin(q0 * xs[p]);
    }
    for (size_t m = m0; m < m1; m++) {
      double q = m * dq, FG = 0.0, FP = 0.0;
      if (m > 0) {
        double R = layer ? sd_layer_symbol(q * T) : 1.0;
        double den = R / (q * (1.0 + k * q * R));
        if (q < 1e-4)
          FP = -0.5 * pref * a2 * q * q * den;
        else {
          FG = pref * qw.g * qw.cq * den;
          FP = -pref * qw.sq / q * den;
        }
      }
      FP -= f1 * qw.e1 + f2 * qw.e1 * qw.e1;
      double wt = (m == 0 || m == half) ? 1.0 : 2.0, wb = (m == quarter || m == half) ? 1.0 : 2.0;
      double sg = (m & 1) ? -wt : wt, s4 = (m & 3) ? -wt : 3.0 * wt;
      int band = m >= quarter;
      for (int p = 0; p < 4; p++) {
        double v = p < 2 ? cp[p] : -q * sp[p];
        acc[p] += sg * (FG + FP) * v;
        acc[12 + p] += s4 * (FG + FP) * v;
        if (band) {
          acc[4 + p] += wb * FG * v;
          acc[8 + p] += wb * FP * v;
        }
        double ct = cp[p] * cx[p] - sp[p] * sx[p];
        sp[p] = sp[p] * cx[p] + cp[p] * sx[p];
        cp[p] = ct;
      }
      q_walk_step(&qw, &st);
    }
    memcpy(part + 16 * ib, acc, sizeof acc);
  }
  double tot[16] = {0};
  for (size_t ib = 0; ib < nb; ib++) /* in order: the same sums whatever the threads */
    for (int i = 0; i < 16; i++)
      tot[i] += part[16 * ib + i];
  free(part);
  double norm = 1.0 / (2.0 * L);
  for (int p = 0; p < 4; p++) {
    es->img[p] = tot[p] * norm;
    es->img4[p] = tot[12 + p] * norm;
    es->dg[p] = tot[4 + p] * norm;
    es->dp[p] = tot[8 + p] * norm;
  }
}

static int fft_scene(const sd_scene *sc, int far_field, size_t n, double L,
                     sd_result *r, sd_profile **prof);

int sd_fft_solve_scene(const sd_scene *sc, int far_field, size_t n, double L,
                       sd_result *r)
{
  return sd_fft_solve_scene_profile(sc, far_field, n, L, r, NULL);
}

int sd_fft_solve_scene_profile(const sd_scene *sc, int far_field, size_t n,
                               double L, sd_result *r, sd_profile **prof)
{
  if (prof)
    *prof = NULL;
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  sd_result_reset(r);
  sd_scene s = *sc;
  s.method = SD_METHOD_FFT;
  int st = sd_scene_validate(&s, r);
  if (!st)
    st = grid_ok(n, L, r);
  /* a layer on the grid has no algebraic far field */
  far_field = far_field && isinf(grid_thickness(sc, L));
  if (!st)
    st = fft_scene(sc, far_field, n, L, r, prof);
  sd_result_describe(sc, st, r);
  gsl_set_error_handler(old);
  return st;
}

static int fft_scene(const sd_scene *sc, int far_field, size_t n, double L,
                     sd_result *r, sd_profile **prof)
{
  double t0 = sd_clock();
  if (sc->softness == 0.0) {
    r->theta = 0.5 * M_PI;
    r->theta_sl = r->theta_sv = r->epsilon = 0.0;
    r->theta_s = M_PI;
    r->h0 = r->h1 = r->F_el = r->F_S = 0.0;
    r->F_gamma = M_PI;
    r->area = 0.5 * M_PI;
    r->error_estimate = r->ferr = 0.0;
    r->rcond = 1.0;
    r->u_wet = r->u_dry = 0.0;
    r->seconds = sd_clock() - t0;
    if (prof && !(*prof = sd_profile_points(sc->width, 0.0, L - 1.0, r->theta, 0.0)))
      return SD_ENOMEM;
    return SD_SUCCESS;
  }
  struct grid_read rd;
  int st = grid_slopes(sc, n, L, far_field, 0, r, &rd, prof);
  if (st)
    return st;
  double S = sc->softness, c = sc->gamma_ratio, k = 1.5 * S / c, A = sc->width;
  struct far_model fm;
  far_model_set(&fm, S, k, A);
  double xs[4] = {0.0, 1.0, rd.xw, rd.xd};
  struct est_sums es;
  double Tg = grid_thickness(sc, L);
  estimate_sums(n, L, S, k, A, Tg, far_field, &fm, xs, &es, fft_threads());
  /* a layer's images fall exponentially in L: the cap of the subtracted
   * far field's L^-6 serves as a bound */
  double pL = far_field || isfinite(Tg) ? 32.0 : 2.0, qN = M_PI * n / (2.0 * L);
  double rho = A > 0.0 ? fmin(1.0, exp(-0.375 * A * A * qN * qN)) : 1.0;
  /* the algebraic tail's ratio to its band for the envelope 1/(q (1 + k q))
   * of the first-order terms: int_qN^inf / int_qN/2^qN, z = k qN */
  double z = k * qN, tau = log1p(1.0 / z) / log1p(1.0 / (z + 1.0));
  double e[4];
  for (int p = 0; p < 4; p++) {
    /* images: the factor R per halving of L from the (n/4, L/4) grid as
     * well (every fourth sample), d2/d1 = R + 1 if geometric; before the
     * asymptotic L^-6 (L not far above k) R is smaller, and no evidence of
     * convergence (R < 2) leaves the two differences themselves */
    double d1 = fabs(es.img[p]), d2 = fabs(es.img4[p]), R = d1 > 0.0 ? d2 / d1 - 1.0 : pL + 1.0;
    double ei = R >= 2.0 ? d1 / fmin(R - 1.0, pL) : d1 + d2;
    e[p] = ei + 2.0 * tau * (rho * fabs(es.dg[p]) + fabs(es.dp[p]));
  }
  /* the bounds through the Neumann condition: every sign of the slopes'
   * errors, the heights' away from zero */
  double est = 0.0;
  int layer = isfinite(sc->thickness);
  for (int sw = -1; sw <= 1; sw += 2)
    for (int sdr = -1; sdr <= 1; sdr += 2) {
      sd_result q = *r;
      double mw = rd.mw + sw * e[2], md = rd.md + sdr * e[3];
      if (sd_theta_solve(c, mw, md, &q.theta)) {
        est = INFINITY;
        continue;
      }
      double s = sin(q.theta);
      q.theta_sl = atan(s * mw);
      q.theta_sv = -atan(s * md);
      q.epsilon = 0.5 * (q.theta_sl - q.theta_sv);
      q.h0 = layer ? r->h0 : s * (rd.h0 + copysign(e[0], rd.h0));
      q.h1 = s * (rd.h1 + copysign(e[1], rd.h1));
      est = fmax(est, sd_result_distance(r, &q, INFINITY));
    }
  /* a layer: h(0) -> 0 as T -> 0 (a thin film does not answer the uniform
   * pressure), so its error counts relative to the larger height */
  if (layer)
    est = fmax(est, e[0] / fmax(fabs(rd.h0), fabs(rd.h1)));
  /* a period not well above k = 3S/(2c) (a layer: its decay length)
   * samples nothing of the solid's softness scale: the images are then of
   * the size of h itself */
  double scale = isfinite(Tg) ? layer_length(k, Tg) : fmax(1.0, k);
  if (L < 2.0 * scale)
    est = fmax(est, 1.0);
  r->error_estimate = isfinite(est) ? fmax(est, 1e-15) : INFINITY;
  r->seconds = sd_clock() - t0;
  return r->error_estimate <= sc->tol ? SD_SUCCESS : SD_ETOL;
}
/* ---- point values by oscillatory quadrature (GSL QAWF)
 *
 * For k >= 1 (soft solids) the transform is split as the heights' of the
 * solver are (lens.c): F = c fh/q^2 - c eps fh/(q^2 (q + eps)), eps = 1/k,
 * the floating lens in closed form and only its elastic correction, O(eps),
 * integrated; whole, the integrand's terms O(S) cancel down to h(1) ~ c eps
 * ln k and QAWF lost the point values from k ~ 1e4 on.
 *
 * A layer (T finite): the same split, F = c fh/q^2 - c fh/(q^2 (1 + k q R)),
 * exact for every R (R = 1 is the half-space's form above); taken where
 * the film is soft at the drop's scale, k R(T) >= 1 (else the correction
 * would cancel the lens down to the film's small heights).  hs, the
 * heights' scale S min(1, R(T)), sets the quadratures' absolute
 * tolerances (a thin film's heights are about S T^3). */
struct pv { double S, k, A, T, hs, x; int slope, soft; };

/* fh(q)/q^2 = 2 (exp(-a q^2) cos q - sin(q)/q)/q^2, a = A^2/2, by its
 * power series below q = 1/2 (the difference cancels q^2 there) */
static double fh_over_q2(double q, double A)
{
  double a = 0.5 * A * A;
  if (q >= 0.5)
    return 2.0 * (exp(-a * q * q) * cos(q) - sin(q) / q) / (q * q);
  /* coefficient of q^2n: sum_j (-a)^j/j! (-1)^(n-j)/(2(n-j))! - (-1)^n/(2n+1)! */
  double q2 = q * q, pw = 1.0, sum = 0.0;
  for (int n = 1; n < 16; n++) {
    double cn = 0.0, ej = 1.0;
    for (int j = 0; j <= n; j++) {
      int m = n - j;
      double cm = 1.0;
      for (int i = 1; i <= 2 * m; i++)
        cm /= i;
      cn += ej * (m % 2 ? -cm : cm);
      ej *= -a / (j + 1.0);
    }
    double sn = 1.0;
    for (int i = 1; i <= 2 * n + 1; i++)
      sn /= i;
    cn -= n % 2 ? -sn : sn;
    sum += cn * pw;
    pw *= q2;
  }
  return 2.0 * sum;
}

/* what a layer changes, D = (1/pi) Int (F - F_half) cos(qx) dq (or the
 * slope's -q sin(qx)), F - F_half = (3S/2) fh (R - 1) / (q (1 + k q R)
 * (1 + k q)) = (3S/2) q (fh/q^2) (R - 1) / (...), no cancellation; R - 1
 * below 1e-30 beyond q T = 40.  Pieces at q T = 1, 5, 10, 20. */
static void quad_status(int st, double e, double S, int *status);
struct shift { double S, k, A, T, x; int slope; };
static double shift_f(double q, void *vp)
{
  struct shift *p = vp;
  double R = sd_layer_symbol(q * p->T);
  double G = 1.5 * p->S * q * fh_over_q2(q, p->A) * (R - 1.0) /
             ((1.0 + p->k * q * R) * (1.0 + p->k * q));
  return p->slope ? -q * G * sin(q * p->x) : G * cos(q * p->x);
}

static double layer_shift(double S, double k, double A, double T, double x,
                          int slope, int *status)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(500);
  if (!w) {
    if (!*status) *status = SD_ENOMEM;
    return NAN;
  }
  struct shift p = {S, k, A, T, x, slope};
  gsl_function F = {shift_f, &p};
  double pts[6] = {0.0, 1.0 / T, 5.0 / T, 10.0 / T, 20.0 / T, 40.0 / T}, r = 0.0, e = INFINITY;
  int st = gsl_integration_qagp(&F, pts, 6, 1e-17 * S, 1e-13, 500, w, &r, &e);
  quad_status(st, e, S, status);
  gsl_integration_workspace_free(w);
  return r / M_PI;
}

/* the whole integrand on [0, q0]: F(q) cos(qx) or -q F(q) sin(qx); for a
 * soft solid the correction's -c eps fh/(q^2 (q + eps)) */
static double pv_full(double q, void *vp)
{
  struct pv *p = vp;
  double F;
  if (p->soft && isfinite(p->T)) {
    double c = 1.5 * p->S / p->k;
    F = -c * fh_over_q2(q, p->A) / (1.0 + p->k * q * sd_layer_symbol(q * p->T));
  } else if (p->soft) {
    double eps = 1.0 / p->k, c = 1.5 * p->S / p->k;
    F = -c * eps * fh_over_q2(q, p->A) / (q + eps);
  } else {
    F = transform(q, p->S, p->k, p->A, p->T);
  }
  return p->slope ? -q * F * sin(q * p->x) : F * cos(q * p->x);
}

/* the lens c fh/q^2 in real space (per unit sin theta): c (x^2 - 1)/2 on
 * the drop, smoothed by the Gaussian, ierfc(z) = exp(-z^2)/sqrt(pi) - z
 * erfc(z), s = sqrt(2) A; or its slope (x = 1, A = 0: the mean of the two
 * sides, c/2) */
static double pv_lens(double c, double A, double x, int slope)
{
  if (A == 0.0) {
    if (slope)
      return x < 1.0 ? c * x : (x == 1.0 ? 0.5 * c : 0.0);
    return x < 1.0 ? 0.5 * c * (x * x - 1.0) : 0.0;
  }
  double s = M_SQRT2 * A, z1 = fabs(x - 1.0) / s, z2 = (x + 1.0) / s;
  if (slope) {
    double sg = x > 1.0 ? 1.0 : (x < 1.0 ? -1.0 : 0.0);
    return (x < 1.0 ? c * x : 0.0) + 0.5 * c * (sg * erfc(z1) + erfc(z2));
  }
  double i1 = exp(-z1 * z1) / sqrt(M_PI) - z1 * erfc(z1);
  double i2 = exp(-z2 * z2) / sqrt(M_PI) - z2 * erfc(z2);
  return (x < 1.0 ? 0.5 * c * (x * x - 1.0) : 0.0) - 0.5 * c * s * (i1 + i2);
}

/* pieces of the product on [q0, inf), each a smooth amplitude times one
 * trigonometric weight: F(q) cos(qx) = amp_g [cos(q(1+x)) + cos(q(1-x))]/2
 *   - amp_s [sin(q(1+x)) + sin(q(1-x))]/2,  amp_g = (3S/2) 2 e^{-A^2q^2/2}/(q(1+kq)),
 * amp_s = (3S/2) 2/(q^2 (1+kq)); with q sin(qx) for the slope */
struct amp { double S, k, A, T, hs, cs; int which, slope, soft; };
static double amp_f(double q, void *vp)
{
  struct amp *a = vp;
  /* soft: the correction, -c eps 2 (...)/(q^2 (q + eps)), c eps = 3S/(2k^2);
   * on a layer -c 2 (...)/(q^2 (1 + k q R)) */
  double base;
  if (isfinite(a->T)) {
    double R = sd_layer_symbol(q * a->T);
    base = a->soft ? -3.0 * a->S / (a->k * q * q * (1.0 + a->k * q * R))
                   : 3.0 * a->S * R / (q * (1.0 + a->k * q * R));
  } else {
    base = a->soft ? -3.0 * a->S / (a->k * a->k * q * q * (q + 1.0 / a->k))
                   : 3.0 * a->S / (q * (1.0 + a->k * q));
  }
  double v = a->which == 0 ? base * exp(-0.5 * a->A * a->A * q * q) : base / q;
  return a->slope ? q * v : v;
}

/* a quadrature that reports failure with an error estimate above 1e-8 S
 * (the scale of h1) fails the point value */
static void quad_status(int st, double e, double S, int *status)
{
  if (st && !(fabs(e) <= 1e-8 * S) && !*status)
    *status = st == GSL_ENOMEM ? SD_ENOMEM : SD_ETOL;
}

static double qawf_term(struct amp *a, double omega, int sine, double q0,
                        gsl_integration_workspace *w, gsl_integration_workspace *cw,
                        gsl_integration_qawo_table **tab, int *status)
{
  gsl_function F = {amp_f, a};
  double r = 0.0, e = INFINITY; /* a call that stops before it estimates leaves e alone */
  if (omega == 0.0) {
    if (sine)
      return 0.0;
    if (a->A > 0.0 && a->which == 0) {
      /* the Gaussian cut-off near q = 1/A is too narrow for QAGIU's map:
       * break the range there, nothing is left beyond 40/A */
      double pts[8];
      size_t np = 0;
      pts[np++] = q0;
      double b[5] = {0.1, 1.0, 3.0, 10.0, 40.0};
      for (int i = 0; i < 5; i++)
        if (b[i] / a->A > q0)
          pts[np++] = b[i] / a->A;
      if (np == 1)
        pts[np++] = 40.0 / a->A + q0;
      quad_status(gsl_integration_qagp(&F, pts, np, 0.0, 1e-13, 2000, w, &r, &e), e,
                  a->soft ? a->cs : a->hs, status);
      return r;
    }
    quad_status(gsl_integration_qagiu(&F, q0, 0.0, 1e-13, 2000, w, &r, &e), e,
                a->soft ? a->cs : a->hs, status);
    return r;
  }
  if (*tab)
    gsl_integration_qawo_table_set(*tab, omega, 1.0, sine ? GSL_INTEG_SINE : GSL_INTEG_COSINE);
  else
    *tab = gsl_integration_qawo_table_alloc(omega, 1.0, sine ? GSL_INTEG_SINE : GSL_INTEG_COSINE, 60);
  if (!*tab) {
    *status = SD_ENOMEM;
    return NAN;
  }
  /* the scale of the integrand: 1 (a layer too: R -> 1 on the tail), or
   * c eps = 3S/(2k^2) for the correction (a layer: over R(T)) */
  double scale = a->soft ? a->cs : 1.0;
  if (a->A >= 1e-4 && a->which == 0) {
    /* the Gaussian leaves nothing beyond q = 40/A: QAWF's later cycles
     * were exactly zero there, which broke its extrapolation (GSL_EROUND
     * with an infinite error, at A = 1e-3); QAWO on the finite range
     * instead, while that range is short (for A = 1e-9 QAWO lost digits
     * over its 4e10 and QAWF converges long before the cut) */
    gsl_integration_qawo_table_set_length(*tab, 40.0 / a->A);
    quad_status(gsl_integration_qawo(&F, q0, 1e-15 * scale, 1e-13, 2000, w, *tab, &r, &e), e,
                a->soft ? scale : a->hs, status);
    return r;
  }
  quad_status(gsl_integration_qawf(&F, q0, 1e-15 * scale, 2000, w, cw, *tab, &r, &e), e,
              a->soft ? scale : a->hs, status);
  return r;
}

/* a layer's breakpoints q T = 0.5 .. 20 inside (0, q0) merged into the
 * sorted pts[0..np) (np >= 1, pts[0] = 0), then q0; the count */
static size_t layer_points(double T, double q0, double *pts, size_t np)
{
  static const double u[6] = {0.5, 1.0, 2.0, 5.0, 10.0, 20.0};
  for (int i = 0; isfinite(T) && i < 6; i++) {
    double b = u[i] / T;
    if (!(b < q0))
      break;
    size_t j = np;
    while (j > 0 && pts[j - 1] > b) {
      pts[j] = pts[j - 1];
      j--;
    }
    if (pts[j - 1] == b) {
      for (; j < np; j++) /* already there: close the gap */
        pts[j] = pts[j + 1];
      continue;
    }
    pts[j] = b;
    np++;
  }
  pts[np++] = q0;
  return np;
}

/* (1/pi) Int_0^inf F(q) cos(qx) dq, or the slope (x = 1: the mean of the
 * two sides when A = 0) */
static double point_value(double S, double k, double A, double T, double x,
                          int slope, int *status)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
  gsl_integration_workspace *cw = gsl_integration_workspace_alloc(2000);
  gsl_integration_qawo_table *tab = NULL;
  if (!w || !cw) {
    gsl_integration_workspace_free(w);
    gsl_integration_workspace_free(cw);
    *status = SD_ENOMEM;
    return NAN;
  }
  double q0 = 2.0 * M_PI, r = 0.0, e = INFINITY;
  /* R(T): the layer's factor at the drop's scale q = 1 (1: the half-space) */
  double RT = sd_layer_factor(1.0, T);
  int soft = k * RT >= 1.0;
  double hs = S * fmin(1.0, RT), cs = 1.5 * S / (k * k);
  if (isfinite(T))
    cs /= RT;
  struct pv p = {S, k, A, T, hs, x, slope, soft};
  gsl_function Ff = {pv_full, &p};
  double total;
  if (soft) {
    /* the correction varies on the scale eps = 1/k near q = 0: dyadic
     * pieces from eps up to q0 */
    double pts[80];
    size_t np = 0;
    pts[np++] = 0.0;
    for (double b = 1.0 / k; b < q0 && np < 70; b *= 2.0)
      pts[np++] = b;
    np = layer_points(T, q0, pts, np);
    double scale = cs; /* c eps, the correction's size */
    e = INFINITY; /* a call that fails before it estimates leaves e alone */
    quad_status(gsl_integration_qagp(&Ff, pts, np, 1e-16 * scale, 1e-13, 2000, w, &r, &e), e,
                scale, status);
    total = r + M_PI * pv_lens(1.5 * S / k, A, x, slope);
  } else {
    /* tolerances it can reach: asked 1e-16 absolute and 1e-14 relative it
     * returned GSL_EROUND without an error estimate, and the status then
     * hung on whatever the estimate's variable held */
    e = INFINITY;
    if (isfinite(T)) {
      /* QAG on each piece (QAGP's extrapolation met rounding at S = 100,
       * T = 0.01 and reported it without an estimate) */
      double pts[16] = {0.0};
      size_t np = layer_points(T, q0, pts, 1);
      for (size_t i = 0; i + 1 < np; i++) {
        double ri = 0.0;
        e = INFINITY;
        quad_status(gsl_integration_qag(&Ff, pts[i], pts[i + 1], 1e-15 * hs, 1e-13, 2000,
                                        GSL_INTEG_GAUSS61, w, &ri, &e), e, hs, status);
        r += ri;
      }
    } else {
      quad_status(gsl_integration_qag(&Ff, 0.0, q0, 1e-15 * hs, 1e-13, 2000, GSL_INTEG_GAUSS61, w, &r, &e),
                  e, hs, status);
    }
    total = r;
  }
  double om[2] = {1.0 + x, fabs(1.0 - x)};
  double sg1 = (1.0 - x) < 0.0 ? -1.0 : 1.0;
  for (int t = 0; t < 2; t++) {
    double o = om[t], s1 = t == 0 ? 1.0 : sg1;
    struct amp ag = {S, k, A, T, hs, cs, 0, slope, soft}, as = {S, k, A, T, hs, cs, 1, slope, soft};
    if (!slope) {
      total += 0.5 * qawf_term(&ag, o, 0, q0, w, cw, &tab, status);
      total -= 0.5 * s1 * qawf_term(&as, o, 1, q0, w, cw, &tab, status);
    } else {
      /* -q F sin(qx): sin(qx) cos(q) = [sin(q(x+1)) + sin(q(x-1))]/2,
       * sin(qx) sin(q) = [cos(q(x-1)) - cos(q(x+1))]/2 */
      double sx = t == 0 ? 1.0 : -sg1; /* sin(q(x-1)) = -sgn(1-x) sin(q|1-x|) */
      total -= 0.5 * sx * qawf_term(&ag, o, 1, q0, w, cw, &tab, status);
      total += 0.5 * (t == 0 ? -1.0 : 1.0) * qawf_term(&as, o, 0, q0, w, cw, &tab, status);
    }
  }
  if (tab)
    gsl_integration_qawo_table_free(tab);
  gsl_integration_workspace_free(w);
  gsl_integration_workspace_free(cw);
  return total / M_PI;
}

int sd_fourier_point_values(const sd_scene *sc, double *h0, double *h1,
                            double *m_wet, double *m_dry)
{
  double S = sc->softness, k = 1.5 * S / sc->gamma_ratio, A = sc->width;
  *h0 = *h1 = *m_wet = *m_dry = NAN;
  char msg[SD_MESSAGE_MAX];
  if (sd_scene_check(sc, msg, sizeof msg))
    return SD_EINVAL;
  if (sc->geometry != SD_GEOMETRY_2D || sc->young_deg != 90.0 || S == 0.0)
    return SD_EINVAL; /* the transform of the 2D drop, one solid tension, S > 0 */
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  int status = SD_SUCCESS;
  double T = sc->thickness;
  *h0 = point_value(S, k, A, T, 0.0, 0, &status);
  *h1 = point_value(S, k, A, T, 1.0, 0, &status);
  if (A == 0.0) {
    double mean = point_value(S, k, A, T, 1.0, 1, &status);
    *m_wet = mean + 0.5 * sc->gamma_ratio;
    *m_dry = mean - 0.5 * sc->gamma_ratio;
  }
  /* A > 0: slope extrema need the profile, not a point value (NaN) */
  gsl_set_error_handler(old);
  if (status)
    return status;
  return isfinite(*h0) && isfinite(*h1) ? SD_SUCCESS : SD_ENAN;
}

