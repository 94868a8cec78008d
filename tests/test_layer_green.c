/* test_layer_green.c: the finite layer's Green's function in real space
 * (layer.c; doc/model.md, Finite layer on a rigid base, in real space),
 * g_1(xi) = -(3/2pi) ln xi + sigma(xi), against sources that share nothing
 * with its Chebyshev table:
 *  - sigma and sigma' against GSL's adaptive quadrature (QAG near 0, QAWO
 *    with the cosine or sine weight beyond) of the defining transform,
 *    the log part in closed form through E1(1), at xi from 0 to 100;
 *  - the large-xi form against the sum of residues at the complex zeros of
 *    cosh 2s + 2s^2 + 1, found here by Newton's method: the nearest,
 *    s = i y0 with cos y0 = y0, sets the decay rate;
 *  - the moments Int xi^2m g_1 = (-1)^m (2m)! a_2m / 2 (m = 0, 1, 2), a_2m
 *    the Taylor coefficients of the symbol K_1(q) = (3/2q) R(q) from the
 *    series of sinh and cosh (in particular Int g_1 = 0);
 *  - g_T at T = 0.5 against one FFT of K_T on a period of 100 T (the
 *    half-space's part summed in closed form, -(3/2pi) ln|2 sin(pi x/L)|,
 *    the layer's exponentially convergent part by FFTW's DCT), and the
 *    remainder r_T and its slope against the same series summed directly;
 *  - the thin-film limit: the height under a Gaussian load of unit width,
 *    h(0)/T^3 -> 1 with the error -5.4 T^2 (from a_4; rate 2 in T), and
 *    the next term a_6 15 T^4 too;
 *  - the ring kernel's change D_T (axisymmetric) with ring.c's G: a ring of
 *    radius R0 >> T tends to the line's g_T at order 1 in T/R0 (2 once
 *    extrapolated), and the Hankel moments Int G_T r dr = 0, Int G_T r^3 dr
 *    = -4 s T^3.
 * The fast ring kernel (layer_ring.c), from the layer's point load
 * gamma(xi) = -(3/4pi) Int_0^inf (1 - R(u)) J0(u xi) du:
 *  - gamma and gamma' against GSL's QAG of the defining integral (J0 and J1
 *    by GSL) at xi from 0 to 40, and the point kernel gamma + (3/4pi)/xi
 *    against its pole term k0 K0(y0 xi), k0 from the residue at s = i y0;
 *  - D_T and dD_T/dr against the slow quadrature over J0 J0 (layer.c) at
 *    points with (r + s)/T up to 120, T = 1e-3 .. 10, the diagonal r = s and
 *    d = r - s from 1e-12 T to 50 T, both sides of the method's seams;
 *  - the line limit at R0 up to 1e7 T (order 1 in T/R0) and the Hankel
 *    moments Int G_T r dr = 0, Int G_T r^3 dr = -4 s T^3 at T = 0.05 .. 5;
 *  - the panel weights against GSL's QAGP of a polynomial of the panel's
 *    degree times the point kernel (the slow one where it is affordable,
 *    (r + s)/T < 100; the fast one, checked above, elsewhere), on panels short,
 *    long, near, far, holding the target and touching the axis.
 * Timing of the solver's calls printed. */
#include <complex.h>
#include <stdlib.h>
#include <time.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_expint.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_errno.h>
#include <fftw3.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define K32PI (1.5 / M_PI)

/* 1 - R(s) without cancellation: (e^-2s + 2s^2 + 2s + 1)/(cosh 2s + 2s^2 + 1),
 * numerator and denominator times 2 e^-2s for s > 1 */
static double one_minus_r(double s)
{
  double p = 2.0 * s * s + 2.0 * s + 1.0, d = 2.0 * s * s + 1.0;
  if (s <= 1.0)
    return (exp(-2.0 * s) + p) / (cosh(2.0 * s) + d);
  double e = exp(-2.0 * s);
  return 2.0 * e * (e + p) / (1.0 + e * e + 2.0 * e * d);
}

static gsl_integration_workspace *ws;
static gsl_integration_qawo_table *qawo;

typedef struct { double xi; } par;

/* (e^-s - (1 - R) cos(s xi)) / s on [0, 1] */
static double head_integrand(double s, void *p)
{
  double xi = ((par *)p)->xi;
  return (exp(-s) - one_minus_r(s) * cos(s * xi)) / s;
}

static double tail_over_s(double s, void *p)
{
  (void)p;
  return one_minus_r(s) / s;
}

static double plain_one_minus_r(double s, void *p)
{
  (void)p;
  return one_minus_r(s);
}

/* Int_a^b f(s) cos or sin(s xi) ds by QAWO (b - a = 39: 1 - R < 1e-30 beyond s = 40) */
static double oscillatory(double (*f)(double, void *), double a, double xi, int sine)
{
  gsl_function F = {f, NULL};
  double r, e;
  if (xi == 0.0) {
    if (sine)
      return 0.0;
    gsl_integration_qag(&F, a, a + 39.0, 1e-16, 1e-14, 1000, GSL_INTEG_GAUSS61, ws, &r, &e);
    return r;
  }
  gsl_integration_qawo_table_set(qawo, xi, 39.0, sine ? GSL_INTEG_SINE : GSL_INTEG_COSINE);
  gsl_integration_qawo(&F, a, 1e-16, 1e-14, 1000, ws, qawo, &r, &e);
  return r;
}

/* sigma(xi) = (3/2pi) Int_0^inf (e^-s - (1 - R(s)) cos(s xi)) / s ds, from
 * Int_0^inf (cos(s xi) - e^-s)/s ds = -ln xi; split at s = 1, where
 * Int_1^inf e^-s/s = E1(1) */
static double sigma_quad(double xi)
{
  par p = {xi};
  gsl_function F = {head_integrand, &p};
  double head, e;
  gsl_integration_qag(&F, 0.0, 1.0, 1e-16, 1e-14, 1000, GSL_INTEG_GAUSS61, ws, &head, &e);
  return K32PI * (head + gsl_sf_expint_E1(1.0) - oscillatory(tail_over_s, 1.0, xi, 0));
}

/* sigma'(xi) = (3/2pi) Int_0^inf (1 - R(s)) sin(s xi) ds */
static double dsigma_quad(double xi)
{
  return K32PI * oscillatory(plain_one_minus_r, 0.0, xi, 1);
}

static void check_quadrature(void)
{
  double xs[] = {0.0, 1e-6, 1e-3, 0.1, 0.5, 1.0, 1.5, 1.999, 2.0, 2.001, 2.5, 3.0, 3.999, 4.0,
                 5.0, 6.5, 7.999, 8.0, 11.0, 15.99, 16.0, 16.01, 20.0, 30.0, 50.0, 100.0};
  double worst = 0.0, worst_d = 0.0;
  for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
    double xi = xs[i], s = sd_layer_sigma(xi), ref = sigma_quad(xi);
    check_close(s, ref, 0.0, 1e-13, "sigma(%g) against QAG + QAWO of the transform", xi);
    worst = fmax(worst, fabs(s - ref));
    if (xi > 0.0) {
      double d = sd_layer_sigma_slope(xi), dref = dsigma_quad(xi);
      check_close(d, dref, 0.0, 1e-13, "sigma'(%g) against QAWO of the sine transform", xi);
      worst_d = fmax(worst_d, fabs(d - dref));
    } else
      check_close(sd_layer_sigma_slope(0.0), 0.0, 0.0, 0.0, "sigma'(0) = 0 (sigma even)");
  }
  printf("# largest difference from quadrature: sigma %.1e, sigma' %.1e\n", worst, worst_d);
  /* the test's 1 - R against the library's symbol, where both are exact
   * (1 - R not small) */
  double us[] = {0.1, 0.7, 1.0, 1.3, 3.0};
  for (int i = 0; i < 5; i++)
    check_close(one_minus_r(us[i]), 1.0 - sd_layer_symbol(us[i]), 1e-14, 1e-16,
                "the test's 1 - R(%g) against 1 - sd_layer_symbol", us[i]);
}

/* the even and odd symmetry, and the seams of the table (xi = 2, 4, 8,
 * 16): both sides agree */
static void check_seams(void)
{
  double seams[] = {2.0, 4.0, 8.0, 16.0};
  for (int i = 0; i < 4; i++) {
    double lo = nextafter(seams[i], 0.0), hi = seams[i];
    check_close(sd_layer_sigma(lo), sd_layer_sigma(hi), 0.0, 2e-15, "sigma continuous at xi = %g", hi);
    check_close(sd_layer_sigma_slope(lo), sd_layer_sigma_slope(hi), 0.0, 2e-15,
                "sigma' continuous at xi = %g", hi);
  }
  check_sanity(sd_layer_sigma(-1.3) == sd_layer_sigma(1.3) &&
               sd_layer_sigma_slope(-1.3) == -sd_layer_sigma_slope(1.3) &&
               sd_layer_remainder_slope(-0.7, 0.2) == -sd_layer_remainder_slope(0.7, 0.2),
               "sigma even, sigma' and r_T' odd");
  check_sanity(sd_layer_remainder(0.3, INFINITY) == 0.0 && sd_layer_remainder_slope(0.3, INFINITY) == 0.0 &&
               isnan(sd_layer_remainder(0.3, 0.0)) && isnan(sd_layer_remainder_slope(0.3, -1.0)) &&
               isnan(sd_layer_sigma(NAN)) && isnan(sd_layer_remainder(NAN, 1.0)),
               "no remainder on the half-space; NaN for T <= 0 and NaN x");
}

/* the poles of K_1 in the upper half plane: zeros of D(s) = cosh 2s + 2s^2 + 1 */
#define NPOLES 9
static double complex pole[NPOLES];

static double complex newton_zero(double complex s)
{
  for (int it = 0; it < 100; it++) {
    double complex d = ccosh(2.0 * s) + 2.0 * s * s + 1.0, dd = 2.0 * csinh(2.0 * s) + 4.0 * s;
    double complex step = d / dd;
    s -= step;
    if (cabs(step) < 1e-16 * cabs(s))
      break;
  }
  return s;
}

/* g_1(xi) = (1/2pi) Int K_1(s) e^{i s xi} ds = i sum Res over the upper
 * half plane; K_1 = (3/2) (sinh 2s - 2s) / (s D(s)); a pole off the
 * imaginary axis and its mirror -conj(s) give -2 Im Res */
static double green_residues(double xi, int npoles)
{
  double g = 0.0;
  for (int n = 0; n < npoles; n++) {
    double complex s = pole[n];
    double complex res = 1.5 * (csinh(2.0 * s) - 2.0 * s) / (s * (2.0 * csinh(2.0 * s) + 4.0 * s)) *
                         cexp(I * s * xi);
    g += n == 0 ? creal(I * res) : -2.0 * cimag(res);
  }
  return g;
}

static void check_residues(void)
{
  /* starting guesses: the first from cos y = y, the next from the
   * asymptotics cosh s ~ +-i s: Im s about pi apart, Re s about ln(2 Im s) */
  double complex guess = 0.74 * I;
  for (int n = 0; n < NPOLES; n++) {
    pole[n] = newton_zero(guess);
    double b = n == 0 ? 2.49 : cimag(pole[n]) + M_PI;
    guess = log(2.0 * b) + b * I;
  }
  /* none missed in between: the residue sum below meets the quadrature's
   * table to 1e-17 at xi = 2, where a missing pole would weigh e^-2 Im s */
  int distinct = 1;
  for (int n = 1; n < NPOLES; n++)
    printf("# pole %d: %.10f + %.10f i\n", n, creal(pole[n]), cimag(pole[n]));
  for (int n = 1; n < NPOLES; n++)
    distinct = distinct && cimag(pole[n]) > cimag(pole[n - 1]) + 1.5 && creal(pole[n]) > 1.0;
  check_true(distinct, "%d distinct zeros of cosh 2s + 2s^2 + 1 (Im s = %.4f, %.4f, %.4f, ..., %.4f)",
             NPOLES, cimag(pole[0]), cimag(pole[1]), cimag(pole[2]), cimag(pole[NPOLES - 1]));
  /* the nearest is on the imaginary axis, s = i y0, cos y0 = y0 (D(iy) =
   * 2 (cos^2 y - y^2)); y0 by the fixed point of cos */
  double y = 0.7;
  for (int it = 0; it < 200; it++)
    y = cos(y);
  check_close(cimag(pole[0]), y, 1e-15, 0.0, "the nearest pole i y0: cos y0 = y0");
  check_close(creal(pole[0]), 0.0, 0.0, 1e-15, "the nearest pole is on the imaginary axis");
  double xs[] = {2.0, 2.5, 3.0, 4.0, 6.0, 8.0, 12.0, 15.99, 16.0, 20.0, 30.0, 45.0};
  for (size_t i = 0; i < sizeof xs / sizeof *xs; i++)
    check_close(sd_layer_green(xs[i]), green_residues(xs[i], NPOLES), 1e-12, 2e-16,
                "g_1(%g) against the sum of %d residues", xs[i], NPOLES);
  /* the decay rate, read off the function itself where the Chebyshev
   * table (not the pole term of xi > 16) gives it: the next poles add
   * exp(-(2.487 - 0.739) xi) < 1e-8 relative from xi = 11 on */
  double rate = log(sd_layer_green(12.0) / sd_layer_green(13.0));
  check_close(rate, y, 1e-8, 0.0, "decay rate -d ln|g_1|/dxi between xi = 12 and 13 (the table) is y0");
  printf("# g_1 ~ %.10f exp(-%.10f xi): the layer's Green's function decays over T/%.6f\n",
         green_residues(0.0, 1), y, y);
}

/* Taylor coefficients a_0, a_2, ..., a_{2 (n-1)} of K_1(q) = (3/2) (sinh 2q - 2q) / (q D(q)) */
static void symbol_series(double *a, int n)
{
  double num[16], den[16], f = 1.0;
  /* (sinh 2q - 2q)/q = sum_{m>=1} 2^(2m+1) q^(2m) / (2m+1)!,
   * D = cosh 2q + 2q^2 + 1 = 2 + 4 q^2 + sum_{m>=2} 4^m q^(2m) / (2m)! */
  for (int m = 0; m < n; m++) {
    if (m > 0)
      f *= 4.0 / ((2.0 * m - 1.0) * (2.0 * m)); /* 4^m / (2m)! */
    num[m] = m == 0 ? 0.0 : 2.0 * f / (2.0 * m + 1.0);
    den[m] = m == 0 ? 2.0 : m == 1 ? 4.0 : f;
  }
  for (int m = 0; m < n; m++) {
    double v = 1.5 * num[m];
    for (int j = 0; j < m; j++)
      v -= a[j] * den[m - j];
    a[m] = v / den[0];
  }
}

typedef struct { int n; } mom;

static double moment_far(double xi, void *p)
{
  return pow(xi, ((mom *)p)->n) * sd_layer_green(xi);
}

static double moment_near(double xi, void *p)
{
  return pow(xi, ((mom *)p)->n) * sd_layer_sigma(xi);
}

static void check_moments(void)
{
  double a[5];
  symbol_series(a, 5);
  check_close(a[1], 1.0, 1e-15, 0.0, "K_1 = q^2 + ... (the thin film's T^3 q^2)");
  check_close(a[2], -1.8, 1e-15, 0.0, "K_1's q^4 coefficient -9/5");
  double fact = 1.0;
  for (int m = 0; m <= 2; m++) {
    mom p = {2 * m};
    if (m > 0)
      fact *= (2.0 * m - 1.0) * (2.0 * m);
    gsl_function Fn = {moment_near, &p}, Ff = {moment_far, &p};
    double near, far, e;
    gsl_integration_qag(&Fn, 0.0, 2.0, 1e-16, 1e-15, 1000, GSL_INTEG_GAUSS61, ws, &near, &e);
    gsl_integration_qag(&Ff, 2.0, 80.0, 1e-16, 1e-15, 1000, GSL_INTEG_GAUSS61, ws, &far, &e);
    /* Int_0^2 xi^n ln xi = 2^(n+1)/(n+1) (ln 2 - 1/(n+1)) */
    double n1 = 2.0 * m + 1.0, logpart = pow(2.0, n1) / n1 * (M_LN2 - 1.0 / n1);
    double value = near - K32PI * logpart + far;
    double ref = (m % 2 ? -1.0 : 1.0) * fact * a[m] / 2.0;
    /* the table's 1e-17 weighted by xi^4 out to 16: about 1e-12 in the fourth */
    check_close(value, ref, m == 2 ? 2e-13 : 1e-13, 1e-15, "Int_0^inf xi^%d g_1 = %s(%d)! a_%d / 2 from R's series", 2 * m,
                m % 2 ? "-" : "", 2 * m, 2 * m);
  }
}

/* the Fourier series of K_T on the period L: g_per(x) and g_per'(x) */
static void fourier_green(double x, double T, double L, double *g, double *dg)
{
  double sum = 0.0, dsum = 0.0;
  for (int k = 1; k <= 2000; k++) {
    double q = 2.0 * M_PI * k / L, w = 1.5 / q * one_minus_r(q * T);
    if (w < 1e-30)
      break;
    sum += w * cos(q * x);
    dsum -= w * q * sin(q * x);
  }
  *g = -K32PI * log(fabs(2.0 * sin(M_PI * x / L))) - 2.0 / L * sum;
  *dg = -K32PI * M_PI / L / tan(M_PI * x / L) - 2.0 / L * dsum;
}

/* g_T on the grid x_j = j L/N of one period by one FFT (FFTW's DCT-I of
 * the layer's exponentially decaying part, the half-space's part in closed
 * form): the largest difference from the table over 0 < x <= 10 (beyond,
 * the periodic images, below 1e-16 there, are added to the table's side) */
static double fft_green_error(double T, double L, int N)
{
  int n = N / 2 + 1;
  double *in = fftw_malloc(sizeof(double) * n), *out = fftw_malloc(sizeof(double) * n);
  fftw_plan plan = fftw_plan_r2r_1d(n, in, out, FFTW_REDFT00, FFTW_ESTIMATE);
  /* out_j = in_0 + (-1)^j in_{n-1} + 2 sum_{k=1}^{n-2} in_k cos(pi j k/(n-1)) */
  in[0] = 0.0;
  for (int k = 1; k < n; k++) {
    double q = 2.0 * M_PI * k / L, w = 1.5 / q * one_minus_r(q * T);
    in[k] = k < n - 1 ? 0.5 * w : w;
  }
  fftw_execute(plan);
  double worst = 0.0;
  for (int j = 1; j < n && j * L / N <= 10.0; j++) {
    double x = j * L / N;
    double g = -K32PI * log(fabs(2.0 * sin(M_PI * x / L))) - 2.0 / L * out[j];
    double mine = sd_layer_green(x / T) + sd_layer_green((L - x) / T) + sd_layer_green((L + x) / T);
    worst = fmax(worst, fabs(mine - g));
  }
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return worst;
}

static void check_fourier(void)
{
  double T = 0.5, L = 100.0 * T;
  int N = 8192; /* q up to 514: 1 - R(qT) < 1e-100 beyond */
  check_close(fft_green_error(T, L, N), 0.0, 0.0, 1e-13,
              "g_T, T = %g, against one FFT of K_T on %d points of a period %g (largest over 0 < x <= 10)",
              T, N, L);
  double xs[] = {1e-6, 0.01, 0.1, 0.5, 0.99, 1.0, 1.7, 3.0, 5.0, 9.0};
  for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
    double x = xs[i], g, dg;
    fourier_green(x, T, L, &g, &dg);
    check_close(sd_layer_remainder(x, T), g + K32PI * log(x), 0.0, 1e-13,
                "r_T(%g) = g_T + (3/2pi) ln x, T = %g, against the Fourier series", x, T);
    if (x >= 0.01) /* below, the series' (3/2pi)/x cancels its digits */
      check_close(sd_layer_remainder_slope(x, T), dg + K32PI / x, 0.0, 1e-13,
                  "r_T'(%g) = g_T' + (3/2pi)/x, T = %g, against the Fourier series", x, T);
  }
}

/* the thin-film limit: h(0) = Int g_T(y) f(y) dy for f = exp(-y^2/2),
 * = 2 T Int_0^inf g_1(u) f(T u) du */
typedef struct { double T; } film;

static double film_integrand(double u, void *p)
{
  double T = ((film *)p)->T;
  return sd_layer_green(u) * exp(-0.5 * T * T * u * u);
}

static double film_height(double T)
{
  film p = {T};
  gsl_function F = {film_integrand, &p};
  double near, far, e;
  gsl_integration_qags(&F, 0.0, 2.0, 1e-16, 1e-14, 1000, ws, &near, &e);
  gsl_integration_qag(&F, 2.0, 80.0, 1e-16, 1e-14, 1000, GSL_INTEG_GAUSS61, ws, &far, &e);
  return 2.0 * T * (near + far);
}

static void check_thin_film(void)
{
  /* K_T = T^3 sum a_2m (qT)^(2m-2) q^2: h(0)/T^3 = sum_m a_2m (2m-1)!! T^(2m-2)
   * for the Gaussian (f^(2m)(0) = (-1)^m (2m-1)!!): 1 - 5.4 T^2 + ... */
  double a[5];
  symbol_series(a, 5);
  double Ts[] = {0.1, 0.05, 0.025, 0.0125}, prev = 0.0;
  for (int i = 0; i < 4; i++) {
    double T = Ts[i], ratio = film_height(T) / (T * T * T);
    double two = 1.0 + 3.0 * a[2] * T * T, three = two + 15.0 * a[3] * pow(T, 4.0);
    double next = 105.0 * fabs(a[4]) * pow(T, 6.0);
    check_close(ratio, three, 0.0, 2.0 * next + 1e-11,
                "thin film T = %g: h(0)/T^3 against 1 + 3 a_4 T^2 + 15 a_6 T^4 (next term %.1e)", T, next);
    double err = ratio - 1.0;
    if (i > 0) {
      double order = log2(prev / err);
      check_close(order, 2.0, 0.0, i == 1 ? 0.15 : 0.05,
                  "thin film: h(0)/T^3 - 1 falls at order 2 in T (T = %g -> %g: %.3f)", Ts[i - 1], T, order);
    }
    printf("# T = %g: h(0)/T^3 = %.12f, (h(0)/T^3 - 1)/T^2 = %.6f (limit 3 a_4 = %.1f)\n", T, ratio,
           err / (T * T), 3.0 * a[2]);
    prev = err;
  }
}

/* ---- the ring kernel on a layer: G_T = G (ring.c) + D_T (layer.c) */
static sd_layer_ring *ring;

static double ring_total(double r, double s, double T, double *dG)
{
  double G, g, D, dD;
  sd_ring_kernel(r, s, r - s, &G, &g);
  sd_layer_ring_remainder(ring, r, s, T, &D, &dD);
  if (dG)
    *dG = g + dD;
  return G + D;
}

typedef struct { double s, T; int n; } ring_par;

static double ring_moment_integrand(double r, void *p)
{
  ring_par *rp = p;
  return pow(r, rp->n) * ring_total(r, rp->s, rp->T, NULL);
}

static void check_ring(void)
{
  /* a ring of large radius R0 is locally a line: G_T(R0 + x, R0) -> g_T(x),
   * the 2D Green's function of the table, with an error O(T/R0) */
  double T = 0.5, x = 0.4, prev = 0.0, prevd = 0.0;
  double R0s[] = {12.5, 25.0, 50.0}, rich[3];
  for (int i = 0; i < 3; i++) {
    double R0 = R0s[i], dG, G = ring_total(R0 + x, R0, T, &dG);
    double err = G - sd_layer_green(x / T), errd = dG - sd_layer_sigma_slope(x / T) / T + K32PI / x;
    printf("# ring of radius %g T, x = %g T: G_T - g_T = %.3e, slope %.3e\n", R0 / T, x / T, err, errd);
    if (i > 0) {
      check_close(prev / err, 2.0, 0.1, 0.0, "ring kernel on a layer -> the line's g_T at order 1 in T/R0 (%g -> %g)",
                  R0s[i - 1] / T, R0 / T);
      check_close(prevd / errd, 2.0, 0.1, 0.0, "its slope -> the line's g_T' at order 1 in T/R0 (%g -> %g)",
                  R0s[i - 1] / T, R0 / T);
    }
    rich[i] = i > 0 ? 2.0 * err - prev : 0.0; /* Richardson: O((T/R0)^2) left */
    prev = err;
    prevd = errd;
  }
  check_close(rich[1] / rich[2], 4.0, 0.15, 0.0,
              "the line limit extrapolated (2 e(2 R0) - e(R0)) falls at order 2: the limit is g_T itself");
  /* the moments of the ring's heights from the Hankel transform,
   * Int_0^inf G_T(r, s) J0(kr) r dr = s J0(ks) K_T(k), K_T = T^3 k^2 + ...:
   * Int G_T r dr = 0, Int G_T r^3 dr = -4 s T^3 (normalization of D_T
   * against ring.c's G) */
  double s = 1.0, Tm = 0.2, refs[2] = {0.0, -4.0 * s * Tm * Tm * Tm};
  for (int m = 0; m < 2; m++) {
    ring_par p = {s, Tm, 1 + 2 * m};
    gsl_function F = {ring_moment_integrand, &p};
    double in, out, e1, e2;
    gsl_integration_qags(&F, 0.0, s, 1e-13, 1e-11, 1000, ws, &in, &e1);
    gsl_integration_qags(&F, s, s + 40.0 * Tm, 1e-13, 1e-11, 1000, ws, &out, &e2);
    check_close(in + out, refs[m], 1e-8, 1e-10, "Int_0^inf G_T(r, %g) r^%d dr at T = %g from the Hankel transform",
                s, 1 + 2 * m, Tm);
  }
  /* symmetry: G_T(r, s)/s = G_T(s, r)/r, as D_T's integrand */
  double a, b;
  sd_layer_ring_remainder(ring, 0.3, 1.1, 0.4, &a, NULL);
  sd_layer_ring_remainder(ring, 1.1, 0.3, 0.4, &b, NULL);
  check_sanity(fabs(a / 1.1 - b / 0.3) < 1e-15, "D_T(r, s)/s symmetric");
  check_sanity(sd_layer_ring_remainder(ring, 1.0, 1.0, 0.0, &a, NULL) == SD_EINVAL &&
               sd_layer_ring_remainder(ring, -1.0, 1.0, 1.0, &a, NULL) == SD_EINVAL &&
               sd_layer_ring_remainder(ring, 1.0, 1.0, INFINITY, &a, &b) == SD_SUCCESS && a == 0.0 && b == 0.0,
               "D_T: SD_EINVAL for T <= 0 or r < 0, 0 on the half-space");
}

/* ---- the layer's point load and the fast ring kernel (layer_ring.c) */
static sd_layer_ring_panel *fast;

typedef struct { double xi; int slope; } point_par;

static double point_integrand(double u, void *p)
{
  point_par *pp = p;
  return pp->slope ? one_minus_r(u) * u * gsl_sf_bessel_J1(u * pp->xi)
                   : one_minus_r(u) * gsl_sf_bessel_J0(u * pp->xi);
}

static void check_point(void)
{
  double xs[] = {0.0, 1e-3, 0.3, 1.0, 1.7, 2.0, 2.5, 3.9, 4.1, 6.0, 8.0, 11.0, 15.9, 16.1, 24.0, 40.0};
  double worst = 0.0, worstd = 0.0;
  for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
    point_par p = {xs[i], 0};
    gsl_function F = {point_integrand, &p};
    double v, dv, e;
    /* 1 - R < 1e-30 beyond u = 40 */
    gsl_integration_qag(&F, 0.0, 40.0, 1e-17, 1e-14, 1000, GSL_INTEG_GAUSS61, ws, &v, &e);
    p.slope = 1;
    gsl_integration_qag(&F, 0.0, 40.0, 1e-17, 1e-14, 1000, GSL_INTEG_GAUSS61, ws, &dv, &e);
    worst = fmax(worst, fabs(sd_layer_point(xs[i]) + 0.75 / M_PI * v));
    worstd = fmax(worstd, fabs(sd_layer_point_slope(xs[i]) - 0.75 / M_PI * dv));
  }
  check_close(worst, 0.0, 0.0, 2e-16, "gamma(xi) against QAG of -(3/4pi) Int (1 - R) J0(u xi), xi = 0 .. 40 (largest difference)");
  check_close(worstd, 0.0, 0.0, 2e-16, "gamma'(xi) against QAG of (3/4pi) Int (1 - R) u J1(u xi) (largest difference)");
  check_sanity(sd_layer_point(-1.3) == sd_layer_point(1.3) && sd_layer_point_slope(-1.3) == -sd_layer_point_slope(1.3) &&
               isnan(sd_layer_point(NAN)), "gamma even, gamma' odd, NaN for NaN");
  /* the pole s = i y0 of R (cos y0 = y0): the point kernel p = gamma +
   * (3/4pi)/xi -> k0 K0(y0 xi), k0 = (3/4pi) 2 Res_{i y0} R / i
   * = -(3/4pi) (1 - sin y0)/(1 + sin y0); the next poles (imaginary part
   * 2.487) leave e^-(2.487 - y0) xi of it */
  double y = 0.74;
  for (int it = 0; it < 50; it++)
    y -= (cos(y) - y) / (-sin(y) - 1.0);
  double k0 = -0.75 / M_PI * (1.0 - sin(y)) / (1.0 + sin(y));
  for (int i = 0; i < 2; i++) {
    double xi = i ? 15.0 : 11.0, p = sd_layer_point(xi) + 0.75 / M_PI / xi;
    double dp = sd_layer_point_slope(xi) - 0.75 / M_PI / (xi * xi);
    double rel = 10.0 * exp(-(2.4869 - y) * xi);
    check_close(p, k0 * gsl_sf_bessel_K0(y * xi), rel, 0.0, "point kernel at xi = %g: the pole's k0 K0(y0 xi)", xi);
    /* the next poles' share of the slope is larger by |s_1| / y0 = 4.2 */
    check_close(dp, -k0 * y * gsl_sf_bessel_K1(y * xi), 5.0 * rel, 0.0, "its slope at xi = %g: -k0 y0 K1(y0 xi)", xi);
  }
}

static double fast_total(double r, double s, double T, double *dG)
{
  double G, g, D, dD;
  sd_ring_kernel(r, s, r - s, &G, &g);
  sd_layer_ring_point(fast, r, s, r - s, T, &D, &dD);
  if (dG)
    *dG = g + dD;
  return G + D;
}

static double fast_moment_integrand(double r, void *p)
{
  ring_par *rp = p;
  return pow(r, rp->n) * fast_total(r, rp->s, rp->T, NULL);
}

static void check_ring_fast(void)
{
  /* against the slow quadrature: errors relative to max(|G|, |G_T|), and
   * for the slope to max(|dG/dr|, |dG_T/dr|, max(|G|, |G_T|)/(r + s)) */
  double Ts[] = {1e-3, 10.0};
  double offs[] = {0.0, 1e-12, 1e-8, 1e-5, 0.3, 1.0, 1.9, 2.1, 5.0, 20.0, 49.0, 51.0, -1e-3, -2.0, -10.0};
  int count = 0;
  for (int it = 0; it < 2; it++) {
    double T = Ts[it], worst = 0.0, worstd = 0.0;
    for (int i = 0; i < 12; i++) {
      /* r/T from 0 to 50, and r of order 1 */
      double r = i < 10 ? T * (i == 0 ? 0.0 : 0.02 * pow(1.8, i - 1) * (i + 1)) : (i == 10 ? 0.4 : 1.0);
      for (size_t k = 0; k < sizeof offs / sizeof *offs; k++) {
        double d = offs[k] * T, s = r - d;
        if (s <= 0.0 || (r + s) / T > 120.0)
          continue;
        double D, dD, D0, dD0, G = 0.0, dG = 0.0;
        sd_layer_ring_point(fast, r, s, d, T, &D, &dD);
        sd_layer_ring_remainder(ring, r, s, T, &D0, &dD0);
        if (d != 0.0)
          sd_ring_kernel(r, s, d, &G, &dG);
        double sc = fmax(fabs(G), fabs(G + D0)), scd;
        if (d == 0.0) /* G infinite: D_T itself */
          sc = fabs(D0), scd = fmax(fabs(dD0), sc / (r + s));
        else
          scd = fmax(fmax(fabs(dG), fabs(dG + dD0)), sc / (r + s));
        worst = fmax(worst, fabs(D - D0) / sc);
        worstd = fmax(worstd, fabs(dD - dD0) / scd);
        count++;
      }
    }
    check_close(worst, 0.0, 0.0, 1e-13, "fast D_T against the J0 J0 quadrature at T = %g (largest error relative to max(|G|, |G_T|))", T);
    check_close(worstd, 0.0, 0.0, 1e-13, "fast dD_T/dr against the quadrature at T = %g (relative to the slopes' scale)", T);
  }
  printf("# %d points compared\n", count);
  /* r s >> T^2 (the arcs and the closed form): r = 1 at T = 2e-3, where
   * the slow quadrature takes about 0.1 s a point */
  double worst = 0.0, worstd = 0.0, dT[] = {0.0, 0.5, 1.9, 2.5, 10.0, -45.0};
  for (int k = 0; k < 6; k++) {
    double Tb = 2e-3, r = 1.0, d = dT[k] * Tb, s = r - d, D, dD, D0, dD0, G = 0.0, dG = 0.0;
    sd_layer_ring_point(fast, r, s, d, Tb, &D, &dD);
    sd_layer_ring_remainder(ring, r, s, Tb, &D0, &dD0);
    if (d != 0.0)
      sd_ring_kernel(r, s, d, &G, &dG);
    double sc = d == 0.0 ? fabs(D0) : fmax(fabs(G), fabs(G + D0));
    double scd = fmax(fmax(fabs(dG), fabs(dG + dD0)), sc / (r + s));
    worst = fmax(worst, fabs(D - D0) / sc);
    worstd = fmax(worstd, fabs(dD - dD0) / scd);
  }
  /* the slow sum of 80000 oscillating terms is good to about 1e-13 here
   * (the fast values move by 1e-15 with twice the Gauss points) */
  check_close(worst, 0.0, 0.0, 2e-13, "fast D_T against the quadrature at r = 1, T = 2e-3, |r - s| = 0 .. 45 T");
  check_close(worstd, 0.0, 0.0, 2e-13, "fast dD_T/dr against the quadrature at r = 1, T = 2e-3");
  /* the line limit at large R0/T: G_T(R0 + x, R0) - g_T(x) = c T/R0 +
   * O((T/R0)^2): (R0/T) times the difference the same at R0 = 1e5, 1e6
   * and 1e7 T (r - s = x given exactly) */
  double T = 1e-4, x = 0.6 * T, prev = 0.0, prevd = 0.0, G, dG, D, dD;
  for (int i = 0; i < 3; i++) {
    double R0 = T * 1e5 * pow(10.0, i), q = R0 / T;
    sd_ring_kernel(R0 + x, R0, x, &G, &dG);
    sd_layer_ring_point(fast, R0 + x, R0, x, T, &D, &dD);
    double err = q * (G + D - sd_layer_green(x / T));
    double errd = q * T * (dG + dD - sd_layer_sigma_slope(x / T) / T + K32PI / x);
    if (i > 0) {
      check_close(err, prev, 3e-4, 0.0, "fast ring kernel -> the line's g_T: (R0/T) (G_T - g_T) at R0 = %g T as at %g T", q, q / 10.0);
      check_close(errd, prevd, 3e-4, 0.0, "its slope: (R0/T) T (G_T' - g_T') at R0 = %g T as at %g T", q, q / 10.0);
    }
    prev = err;
    prevd = errd;
  }
  /* the far zone: G_T vanishes beyond 50 T, D_T = -G to all digits */
  sd_ring_kernel(1.0, 0.9, 0.1, &G, &dG);
  sd_layer_ring_point(fast, 1.0, 0.9, 0.1, 1e-3, &D, &dD);
  check_sanity(D == -G && dD == -dG, "D_T = -G exactly at |r - s| = 100 T");
  check_sanity(sd_layer_ring_point(fast, 1.0, 1.0, 0.0, 0.0, &D, NULL) == SD_EINVAL &&
               sd_layer_ring_point(fast, -1.0, 1.0, -2.0, 1.0, &D, NULL) == SD_EINVAL &&
               sd_layer_ring_point(fast, 1.0, 1.0, 0.0, INFINITY, &D, &dD) == SD_SUCCESS && D == 0.0 && dD == 0.0,
               "fast D_T: SD_EINVAL for T <= 0 or r < 0, 0 on the half-space");
  /* r, s up to 1e7, T down to 1e-4: finite, and the slope of the seam
   * between the methods (strip half-width 0.9) continuous */
  int finite = 1;
  for (int i = 0; i < 8; i++)
    for (int k = 0; k < 8; k++) {
      double r = pow(10.0, i) - 0.5, s = pow(10.0, k) - 0.5 + 1e-4 * k;
      sd_layer_ring_point(fast, r, s, r - s, 1e-4, &D, &dD);
      finite = finite && isfinite(D) && isfinite(dD);
    }
  check_true(finite, "fast D_T finite for r, s from 0.5 to 1e7 at T = 1e-4");
  /* the Hankel moments with the fast kernel */
  for (int it = 0; it < 4; it++) {
    double Tms[] = {0.05, 0.2, 1.0, 5.0}, Tm = Tms[it], s = 1.0;
    double refs[2] = {0.0, -4.0 * s * Tm * Tm * Tm};
    for (int m = 0; m < 2; m++) {
      ring_par p = {s, Tm, 1 + 2 * m};
      gsl_function F = {fast_moment_integrand, &p};
      double in, out, far, e;
      gsl_integration_qags(&F, 0.0, s, 1e-14, 1e-13, 1000, ws, &in, &e);
      gsl_integration_qags(&F, s, 2.0 * s, 1e-14, 1e-13, 1000, ws, &out, &e);
      gsl_integration_qag(&F, 2.0 * s, 2.0 * s + 60.0 * Tm, 1e-14, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &far, &e);
      /* the inner and outer parts cancel: relative to their size */
      check_close(in + out + far, refs[m], 0.0, 1e-11 * (fabs(in) + fabs(out) + fabs(far)),
                  "fast: Int_0^inf G_T(r, %g) r^%d dr at T = %g from the Hankel transform", s, 1 + 2 * m, Tm);
    }
  }
}

/* ---- panel weights against adaptive quadrature */
typedef struct {
  const sd_mesh *mesh;
  size_t j;
  double X, T;
  int slope, slow;
  const double *c;
} panel_par;

static double panel_integrand(double u, void *v)
{
  panel_par *p = v;
  const sd_rule *rule = p->mesh->prule[p->j];
  double L[SD_MAX_ORDER], half = 0.5 * (p->mesh->ub[p->j] - p->mesh->ua[p->j]);
  double mid = 0.5 * (p->mesh->ub[p->j] + p->mesh->ua[p->j]), poly = 0.0, D, dD;
  sd_rule_lagrange(rule, (u - mid) / half, L);
  for (size_t m = 0; m < rule->order; m++)
    poly += p->c[m] * L[m];
  if (p->slow)
    sd_layer_ring_remainder(ring, 1.0 + p->X, 1.0 + u, p->T, &D, &dD);
  else
    sd_layer_ring_point(fast, 1.0 + p->X, 1.0 + u, p->X - u, p->T, &D, &dD);
  return poly * (p->slope ? dD : D);
}

static void check_panels(void)
{
  double ua[] = {-1.0, -0.9, -0.2, -0.01, -1e-3, 0.0, 1e-3, 0.05, 1.0, 5.0};
  double ub[] = {-0.9, -0.2, -0.01, -1e-3, 0.0, 1e-3, 0.05, 1.0, 5.0, 40.0};
  int order[10] = {16, 16, 20, 16, 14, 14, 16, 24, 16, 16};
  sd_mesh *mesh = sd_mesh_alloc_panels(10, ua, ub, order);
  double Ts[] = {1e-3, 1.0, 100.0}, Xs[] = {-1.0, -0.95, -0.5, -5e-4, 0.0, 3e-4, 0.02, 0.7, 3.0};
  double c[SD_MAX_ORDER], wD[SD_MAX_ORDER], wdD[SD_MAX_ORDER];
  for (int m = 0; m < SD_MAX_ORDER; m++)
    c[m] = cos(1.3 * m + 0.4);
  for (int it = 0; it < 3; it++) {
    double T = Ts[it], worst = 0.0, worstd = 0.0;
    int nvanish = 0, bad = 0;
    for (int ix = 0; ix < 9; ix++)
      for (size_t j = 0; j < 10; j++) {
        double X = Xs[ix];
        int vanish, n = order[j];
        bad |= sd_layer_ring_panel_weights(mesh, j, X, T, wD, wdD, &vanish, fast) != SD_SUCCESS;
        nvanish += vanish;
        double a = 0.0, b = 0.0, sa = 0.0, sb = 0.0;
        for (int m = 0; m < n; m++) {
          a += wD[m] * c[m], b += wdD[m] * c[m];
          sa += fabs(wD[m] * c[m]), sb += fabs(wdD[m] * c[m]);
        }
        /* the slow point where it is affordable ((r + s)/T < 100; at T = 1
     * for every third target) */
        panel_par p = {mesh, j, X, T, 0, (2.0 + X + ub[j]) / T < 100.0 && (T > 10.0 || ix % 3 == 1), c};
        gsl_function F = {panel_integrand, &p};
        double pts[3] = {ua[j], X, ub[j]}, r0, r1, e;
        size_t np = X > ua[j] && X < ub[j] ? 3 : 2;
        if (np == 2)
          pts[1] = ub[j];
        gsl_integration_qagp(&F, pts, np, 1e-16, 1e-14, 1000, ws, &r0, &e);
        p.slope = 1;
        gsl_integration_qagp(&F, pts, np, 1e-16, 1e-14, 1000, ws, &r1, &e);
        /* relative to the sum of the terms' sizes (a row's scale) */
        worst = fmax(worst, fabs(a - r0) / fmax(sa, 1e-300));
        if (X > -1.0) /* on the axis dD/dr = 0: both are rounding */
          worstd = fmax(worstd, fabs(b - r1) / sb);
      }
    check_true(!bad, "panel weights at T = %g: every call SD_SUCCESS", T);
    check_close(worst, 0.0, 0.0, 1e-13, "panel weights of D_T at T = %g against QAGP (%d of 90 panel-targets beyond 50 T)",
                T, nvanish);
    check_close(worstd, 0.0, 0.0, 3e-13, "panel weights of dD_T/dr at T = %g against QAGP", T);
  }
  int vanish;
  check_sanity(sd_layer_ring_panel_weights(mesh, 3, 0.0, 0.0, wD, wdD, &vanish, fast) == SD_EINVAL &&
               sd_layer_ring_panel_weights(mesh, 3, -1.5, 1.0, wD, wdD, &vanish, fast) == SD_EINVAL,
               "panel weights: SD_EINVAL for T <= 0 or X < -1");
  sd_mesh_free(mesh);
}

/* us a point (D_T and its slope) at T, r of order 1, s over [0.02, 2] and
 * within 50 T of r = 1; ms a row of panel weights on the solver's mesh */
static void time_fast(double T, double *checksum)
{
  struct timespec t0, t1;
  double D, dD;
  enum { N = 20000 };
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (int i = 0; i < N; i++) {
    double r = 1.0 + 0.4 * sin(i), s = 0.02 + 1.98 * (i % 1000) / 1000.0;
    sd_layer_ring_point(fast, r, s, r - s, T, &D, &dD);
    *checksum += D + dD;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double tp = ((t1.tv_sec - t0.tv_sec) * 1e6 + (t1.tv_nsec - t0.tv_nsec) * 1e-3) / N;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (int i = 0; i < N; i++) {
    double s = 1.0 + 50.0 * T * ((i % 1000) - 500) / 500.0;
    sd_layer_ring_point(fast, 1.0, s, 1.0 - s, T, &D, &dD);
    *checksum += D + dD;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double tn = ((t1.tv_sec - t0.tv_sec) * 1e6 + (t1.tv_nsec - t0.tv_nsec) * 1e-3) / N;
  /* the solver's mesh of an axisymmetric scene (S = 1e-2, c = 0.1,
   * A = 1e-3, tol 1e-8), every 8th node a target */
  sd_scene sc;
  sd_scene_set_default(&sc);
  sc.geometry = SD_GEOMETRY_AXI;
  sc.softness = 1e-2;
  sc.gamma_ratio = 0.1;
  sc.width = 1e-3;
  sc.tol = 1e-8;
  sd_mesh_params par;
  sd_mesh_params_for_tol(sc.tol, &par);
  sd_mesh *mesh = sd_mesh_alloc(&sc, &par);
  double wD[SD_MAX_ORDER], wdD[SD_MAX_ORDER];
  size_t rows = 0;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (size_t i = 0; i < mesh->n; i += 8, rows++)
    for (size_t j = 0; j < mesh->npanels; j++) {
      sd_layer_ring_panel_weights(mesh, j, mesh->u[i], T, wD, wdD, NULL, fast);
      *checksum += wD[0] + wdD[0];
    }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double trow = ((t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) * 1e-6) / rows;
  printf("# fast ring kernel at T = %g: %.2f us a point (r ~ 1, s in [0.02, 2]), %.2f us within 50 T; "
         "a row of panel weights (%zu nodes, %zu panels) %.2f ms\n", T, tp, tn, mesh->n, mesh->npanels, trow);
  sd_mesh_free(mesh);
}

/* ns a call of r_T (slope 0) or r_T' (slope 1), xi = x/T spread over
 * 0 .. 27 (every interval), the best of three passes */
static double time_ring(double *checksum)
{
  struct timespec t0, t1;
  double D, dD;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (int i = 0; i < 100; i++) {
    sd_layer_ring_remainder(ring, 1.0 + 1e-3 * i, 1.0, 0.5, &D, &dD);
    *checksum += D + dD;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  return ((t1.tv_sec - t0.tv_sec) * 1e6 + (t1.tv_nsec - t0.tv_nsec) * 1e-3) / 100;
}

static double time_calls(int slope, double *checksum)
{
  enum { N = 1000000 };
  double T = 0.37, best = INFINITY;
  for (int pass = 0; pass < 3; pass++) {
    struct timespec t0, t1;
    double sum = 0.0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < N; i++) {
      double x = 1e-5 * i;
      sum += slope ? sd_layer_remainder_slope(x, T) : sd_layer_remainder(x, T);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    best = fmin(best, ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / N);
    *checksum += sum;
  }
  return best;
}

int main(void)
{
  gsl_set_error_handler_off();
  ws = gsl_integration_workspace_alloc(1000);
  qawo = gsl_integration_qawo_table_alloc(1.0, 39.0, GSL_INTEG_COSINE, 30);
  check_quadrature();
  check_seams();
  check_residues();
  check_moments();
  check_fourier();
  check_thin_film();
  ring = sd_layer_ring_alloc();
  check_ring();
  fast = sd_layer_ring_panel_alloc();
  check_point();
  check_ring_fast();
  check_panels();
  double sum = 0.0, t = time_calls(0, &sum), ts = time_calls(1, &sum);
  double tr = time_ring(&sum);
  printf("# one call: r_T %.1f ns, r_T' %.1f ns; D_T and D_T' at r + s = 4 T %.0f us (checksum %g)\n", t, ts, tr, sum);
  time_fast(1e-3, &sum);
  time_fast(1e-1, &sum);
  time_fast(10.0, &sum);
  sd_layer_ring_panel_free(fast);
  sd_layer_ring_free(ring);
  gsl_integration_qawo_table_free(qawo);
  gsl_integration_workspace_free(ws);
  return check_summary();
}
