/* hankel.c: the Hankel-transform solution of the axisymmetric drop
 * (doc/model.md, Axisymmetric drop), the reference the real-space solver is
 * checked against, by oscillatory quadrature of the Bessel integrals:
 *
 *   h1(r)  = S Int_0^inf (e J0(k) - 2 J1(k)/k) 3 J0(k r) / (2 + 3 S G k) dk,
 *   h1'(r) = -S Int_0^inf (e J0(k) - 2 J1(k)/k) 3 k J1(k r) / (2 + 3 S G k) dk,
 *
 * e = exp(-A^2 k^2 / 2), at r = 0 and r = 1.  On [0, K0] the integrand is
 * summed with GSL's adaptive Gauss-Kronrod rule period by period; beyond K0
 * every Bessel function takes its Hankel asymptotic form
 * J_n(x) = sqrt(2/(pi x)) Re[(P_n + i Q_n) e^{i (x - (n/2 + 1/4) pi)}]
 * (Abramowitz & Stegun 9.2.5, 9.2.9-10, six terms, below 1e-17 for
 * x >= K0 = 200 pi), so that the tail splits into a non-oscillatory part
 * (QAGIU) and cos / sin parts of frequency 1 or 2 (QAWF).  At r = 1 the
 * Fourier integral of h1' gives the mean of the two one-sided slopes when
 * A = 0; the jump is -1/G exactly (G r h1' = Q - F, F jumps by 1).
 *
 * A layer of thickness T on a rigid base (scene thickness finite,
 * doc/model.md): the symbol 3/(2k) times R(kT) (sd_layer_factor), so
 * that 3 S / (2 + 3 S G k) becomes 3 S R / (2 + 3 S R G k), S R in the
 * place of S (R = 1 exactly for the half-space: its numbers to the bit).
 * What the half-space's treatment rests on still holds: R -> 1
 * exponentially at large k (the Hankel-asymptotic tail, QAWF, the
 * Gaussian's pieces), and near k = 0 the response R ~ (2/3)(kT)^3 only
 * makes the integrand smaller.  The tail's pieces run out to 40/T as
 * well as 40/A (R - 1 below 1e-30 beyond), so that no rule on a mapped
 * infinite range has to find the layer's scale; the lens's split holds
 * for every R (1/(G k) - 2/(G k (2 + 3 S R G k)) is the response), and
 * is taken where the film is soft at the drop's scale, 3 S G R(T) / 2 >= 1;
 * the absolute tolerances scale with the heights, S min(1, R(T / l)),
 * l = min(1, (S G T^3)^(1/4)) (hk_scene).
 */
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include "softdrop.h"
#include "internal.h"

#define K0 (200.0 * M_PI)

/* a term c a(k) J_n1(k) J_n2(k) with n2 = -1 for a single Bessel function;
 * a(k) = 3 S / (2 + 3 S G k) (squared when the scene asks for the energy)
 * times e (gauss: 1, or 2 for e^2) times k^power */
typedef struct { double c; int gauss, power, n1, n2; } term;

typedef struct {
  double S, G, A, T; /* T: the layer's thickness, INFINITY for the half-space */
  const term *t;
  int nt;
  int part;    /* tail: 0 non-oscillatory, 1 cosine, 2 sine */
  int squared; /* the response squared: 1 the elastic energy, 2 the
                * solid's (times R once more: |h'|^2 has R^2, F_el R) */
  int soft;    /* the elastic correction to the lens only (see soft_lens) */
  int outer;   /* soft, small k: the terms are ft(k) times 1, J0(k) or -k J1(k) */
  double scale; /* of the integral, for the absolute tolerances */
} hk;

/* For k_el = 3 S G / 2 >= 1 the response 3S/(2 + 3 S G k) splits into the
 * floating lens 1/(G k), whose profile is a closed form (axisymmetric
 * G (h'' + h'/r) = -f: h = c Int_r^inf F(s)/s ds), and the correction
 * -2 / (G k (2 + 3 S G k)), O(1/k_el), which alone is integrated: whole,
 * the integral cancelled the lens's O(c) down to h(1) ~ c^2/S (1e-5
 * relative at S = 1e6).  Near k = 0 the traction transform ft = e J0 -
 * 2 J1/k ~ -k^2/8 cancels, so there it comes from its series. */
static double amplitude(const hk *h, const term *t, double k)
{
  double R = sd_layer_factor(k, h->T), SR = h->S * R;
  double a = h->soft ? -t->c * 2.0 / (h->G * k * (2.0 + 3.0 * SR * h->G * k))
                     : t->c * 3.0 * SR / (2.0 + 3.0 * SR * h->G * k);
  if (h->squared)
    a *= 2.0 / (2.0 + 3.0 * SR * h->G * k);
  if (h->squared == 2)
    a *= R;
  if (t->gauss)
    a *= exp(-0.5 * t->gauss * h->A * h->A * k * k);
  if (t->power == 1) a *= k;
  if (t->power == -1) a /= k;
  if (t->power == -2) a /= k * k;
  return a;
}

static double bessel_j(int n, double k)
{
  return n == 0 ? gsl_sf_bessel_J0(k) : gsl_sf_bessel_J1(k);
}

/* e J0(k) - 2 J1(k)/k for small k: (e - 1) J0 + sum_{m>=1} (-1)^m m
 * (k/2)^2m / ((m!)^2 (m+1)) */
static double ft_small(double k, double A)
{
  double q = 0.25 * k * k, t = 1.0, s = 0.0;
  for (int m = 1; m < 20; m++) {
    t *= -q / ((double)m * m);
    s += t * m / (m + 1.0);
  }
  return expm1(-0.5 * A * A * k * k) * gsl_sf_bessel_J0(k) + s;
}

static double head(double k, void *vp)
{
  const hk *h = vp;
  if (h->soft && k < 0.1) {
    double g = h->outer == 0 ? 1.0 : (h->outer == 1 ? gsl_sf_bessel_J0(k) : -k * gsl_sf_bessel_J1(k));
    term one = {1.0, 0, 0, 0, -1};
    return amplitude(h, &one, k) * g * ft_small(k, h->A);
  }
  double s = 0.0;
  for (int i = 0; i < h->nt; i++) {
    const term *t = &h->t[i];
    double b = bessel_j(t->n1, k);
    if (t->n2 >= 0)
      b *= bessel_j(t->n2, k);
    s += amplitude(h, t, k) * b;
  }
  return s;
}

/* P_n + i Q_n of the Hankel expansion, six terms */
static double complex pq(int n, double x)
{
  double mu = 4.0 * n * n, z = 8.0 * x;
  double P = 0.0, Q = 0.0, term_ = 1.0;
  for (int j = 0; j < 12; j++) {
    /* term_j = prod_{i<j} (mu - (2i+1)^2) / (j! z^j) */
    if (j % 2 == 0)
      P += ((j / 2) % 2 ? -1.0 : 1.0) * term_;
    else
      Q += (((j - 1) / 2) % 2 ? -1.0 : 1.0) * term_;
    term_ *= (mu - (2.0 * j + 1.0) * (2.0 * j + 1.0)) / ((j + 1.0) * z);
  }
  return P + I * Q;
}

static double tail(double k, void *vp)
{
  const hk *h = vp;
  double s = 0.0;
  for (int i = 0; i < h->nt; i++) {
    const term *t = &h->t[i];
    double a = amplitude(h, t, k);
    double complex c1 = pq(t->n1, k);
    double ph1 = (0.5 * t->n1 + 0.25) * M_PI;
    double complex osc; /* coefficient of e^{i w k} */
    double steady = 0.0;
    if (t->n2 < 0) {
      a *= sqrt(2.0 / (M_PI * k));
      osc = c1 * cexp(-I * ph1);
    } else {
      double complex c2 = pq(t->n2, k);
      double ph2 = (0.5 * t->n2 + 0.25) * M_PI;
      a *= 1.0 / (M_PI * k);
      steady = creal(c1 * conj(c2) * cexp(-I * (ph1 - ph2)));
      osc = c1 * c2 * cexp(-I * (ph1 + ph2));
    }
    /* Re[osc e^{i w k}] = Re(osc) cos(w k) - Im(osc) sin(w k) */
    if (h->part == 0) s += a * steady;
    else if (h->part == 1) s += a * creal(osc);
    else s -= a * cimag(osc);
  }
  return s;
}

static int integrate(hk *h, int omega, double *value)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  gsl_integration_workspace *cw = gsl_integration_workspace_alloc(1000);
  gsl_integration_qawo_table *tc = gsl_integration_qawo_table_alloc(omega, 1.0, GSL_INTEG_COSINE, 60);
  gsl_integration_qawo_table *ts = gsl_integration_qawo_table_alloc(omega, 1.0, GSL_INTEG_SINE, 60);
  int status = SD_ENOMEM;
  if (!w || !cw || !tc || !ts)
    goto done;
  double eps = 1e-16 * h->scale, sum = 0.0, r, e;
  gsl_function F = {head, h};
  status = SD_SUCCESS;
  for (int n = 0; n < 200; n++) {
    if (gsl_integration_qag(&F, n * M_PI, (n + 1) * M_PI, eps, 1e-14, 1000,
                            GSL_INTEG_GAUSS61, w, &r, &e) && e > 1e-12 * h->scale)
      status = SD_ETOL;
    sum += r;
  }
  gsl_function T = {tail, h};
  /* with A > 0 the Gaussian cut-off near k = 1/A lies far out in the tail:
   * up to K1 = 40/A the tail is integrated on pieces growing by 4 (QAG for
   * the steady part, QAWO for the oscillating ones), so that no adaptive
   * rule has to find the cut-off on a mapped infinite range */
  double a = K0, K1 = h->A > 0.0 ? 40.0 / h->A : K0;
  if (isfinite(h->T) && 40.0 / h->T > K1)
    K1 = 40.0 / h->T;
  for (double b; a < K1; a = b) {
    b = fmin(4.0 * a, K1);
    h->part = 0;
    if (gsl_integration_qag(&T, a, b, eps, 1e-13, 1000, GSL_INTEG_GAUSS61, w, &r, &e) && e > 1e-12 * h->scale)
      status = SD_ETOL;
    sum += r;
    for (int part = 1; part <= 2; part++) {
      gsl_integration_qawo_table *t = part == 1 ? tc : ts;
      gsl_integration_qawo_table_set_length(t, b - a);
      h->part = part;
      if (gsl_integration_qawo(&T, a, eps, 1e-13, 1000, w, t, &r, &e) && e > 1e-12 * h->scale)
        status = SD_ETOL;
      sum += r;
    }
  }
  h->part = 0;
  if (gsl_integration_qagiu(&T, a, eps, 1e-13, 1000, w, &r, &e) && e > 1e-12 * h->scale)
    status = SD_ETOL;
  sum += r;
  h->part = 1;
  if (gsl_integration_qawf(&T, a, eps, 1000, w, cw, tc, &r, &e) && e > 1e-12 * h->scale)
    status = SD_ETOL;
  sum += r;
  h->part = 2;
  if (gsl_integration_qawf(&T, a, eps, 1000, w, cw, ts, &r, &e) && e > 1e-12 * h->scale)
    status = SD_ETOL;
  sum += r;
  *value = sum;
done:
  gsl_integration_workspace_free(w);
  gsl_integration_workspace_free(cw);
  if (tc) gsl_integration_qawo_table_free(tc);
  if (ts) gsl_integration_qawo_table_free(ts);
  return status;
}

/* the scene's numbers for the transform; one solid tension only */
static int hk_scene(const sd_scene *scene, int squared, hk *h)
{
  double G_wet, G_dry;
  sd_scene_tensions(scene, &G_wet, &G_dry);
  if (G_wet != G_dry || scene->softness <= 0.0)
    return SD_EINVAL;
  double T = scene->thickness, RT = sd_layer_factor(1.0, T);
  if (!(T > 0.0))
    return SD_EINVAL;
  /* the heights' scale: S, or on a thin layer S R(T / l), l the smaller
   * of 1 and the film's length (S G T^3)^(1/4) (S R(T) alone was below a
   * film's heights by 1e2 at S = 1, T = 0.03, and its tolerances out of
   * reach) */
  double lT = pow(scene->softness * G_wet * T * T * T, 0.25);
  double hs = scene->softness * fmin(1.0, sd_layer_factor(1.0 / fmin(1.0, lT), T));
  *h = (hk){scene->softness, G_wet, scene->width, T, NULL, 0, 0, squared, 0, 0, hs};
  if (!squared && 1.5 * scene->softness * G_wet * RT >= 1.0) {
    h->soft = 1;
    h->scale = 1.0 / (1.5 * scene->softness * G_wet * G_wet * RT);
  }
  return SD_SUCCESS;
}

static double lens_integrand(double u, void *vp)
{
  const double *A = vp;
  return sd_line_force_cumulative_axi(u, *A) / (1.0 + u);
}

/* the lens per unit c: Int_r^inf F(s)/s ds at r = 0 and r = 1 (F = 0
 * beyond the ring's reach), by QAG on pieces split at the ring */
static int soft_lens(double A, double *l0, double *l1, gsl_integration_workspace *w)
{
  if (A == 0.0) {
    *l0 = -0.5;
    *l1 = 0.0;
    return SD_SUCCESS;
  }
  gsl_function F = {lens_integrand, &A};
  double reach = 12.0 * A, lo = fmax(-1.0, -reach), pts[3] = {lo, 0.0, reach}, r, e, part[2];
  int status = SD_SUCCESS;
  for (int i = 0; i < 2; i++) {
    if (gsl_integration_qag(&F, pts[i], pts[i + 1], 0.0, 1e-13, 1000, GSL_INTEG_GAUSS61, w, &r, &e))
      status = SD_ETOL;
    part[i] = r;
  }
  *l1 = part[1];
  /* below the ring's reach F = -s^2: Int_0^(1+lo) -s ds */
  *l0 = part[0] + part[1] - 0.5 * (1.0 + lo) * (1.0 + lo);
  return status;
}

int sd_hankel_point_values(const sd_scene *scene, double *h0, double *h1,
                           double *m_wet, double *m_dry)
{
  hk h;
  if (hk_scene(scene, 0, &h))
    return SD_EINVAL;
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  int gauss = scene->width > 0.0;
  /* the traction transform e J0(k) - 2 J1(k)/k times the response */
  const term t0[] = {{1.0, gauss, 0, 0, -1}, {-2.0, 0, -1, 1, -1}};
  const term t1[] = {{1.0, gauss, 0, 0, 0}, {-2.0, 0, -1, 1, 0}};
  const term t2[] = {{-1.0, gauss, 1, 0, 1}, {2.0, 0, 0, 1, 1}};
  int status = SD_SUCCESS, st;
  h.t = t0; h.nt = 2; h.outer = 0;
  if ((st = integrate(&h, 1, h0))) status = st;
  h.t = t1; h.outer = 1;
  if ((st = integrate(&h, 2, h1))) status = st;
  double mean = 0.0;
  h.t = t2; h.outer = 2;
  if ((st = integrate(&h, 2, &mean))) status = st;
  if (h.soft) {
    /* the lens: heights and the slope -c F(1) (A = 0: c/2 between the sides) */
    double l0 = 0.0, l1 = 0.0;
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    if (!w || (st = soft_lens(scene->width, &l0, &l1, w)))
      status = w ? st : SD_ENOMEM;
    gsl_integration_workspace_free(w);
    *h0 += l0 / h.G;
    *h1 += l1 / h.G;
    mean += (scene->width > 0.0 ? -sd_line_force_cumulative_axi(0.0, scene->width) : 0.5) / h.G;
  }
  /* one-sided slopes (A = 0) or the slope at r = 1 itself (A > 0) */
  double half_jump = scene->width > 0.0 ? 0.0 : 0.5 / h.G;
  *m_wet = mean + half_jump;
  *m_dry = mean - half_jump;
  sd_gsl_quiet_end(old);
  return status;
}

/* Per unit sin^2(theta), by Parseval's relation of the Hankel transform:
 *   F_el = pi Int p h r dr = pi Int 6 S ft^2 / (2 + 3 S G k)^2 dk,
 *   F_S (quadratic) = pi G Int |h'|^2 r dr = pi G (3 S / 2) Int k 6 S ft^2 / (2 + 3 S G k)^2 dk,
 * ft = e J0(k) - 2 J1(k)/k */
int sd_hankel_energies(const sd_scene *scene, double *F_el1, double *F_S1)
{
  hk h;
  if (hk_scene(scene, 1, &h))
    return SD_EINVAL;
  /* F_S's integrand has R^2, F_el's R (Parseval: |H|^2 k^3 and
   * |H|^2 k / (S K_T), H the transform of h) */
  gsl_error_handler_t *old = sd_gsl_quiet_begin();
  int g = scene->width > 0.0;
  /* ft^2 = e^2 J0^2 - 4 e J0 J1 / k + 4 J1^2 / k^2, and k ft^2 */
  const term te[] = {{1.0, 2 * g, 0, 0, 0}, {-4.0, g, -1, 0, 1}, {4.0, 0, -2, 1, 1}};
  const term ts[] = {{1.0, 2 * g, 1, 0, 0}, {-4.0, g, 0, 0, 1}, {4.0, 0, -1, 1, 1}};
  double ve = 0.0, vs = 0.0;
  h.t = te;
  h.nt = 3;
  int status = integrate(&h, 2, &ve), st;
  h.t = ts;
  h.squared = 2;
  if ((st = integrate(&h, 2, &vs)))
    status = st;
  *F_el1 = M_PI * ve;
  *F_S1 = M_PI * h.G * 1.5 * h.S * vs;
  sd_gsl_quiet_end(old);
  return status;
}
