/* lens.c: the floating lens split off the traction of a soft solid.
 *
 * For k = 3 S G / 2 >> 1 the solid is nearly a membrane: the drop sits as
 * a floating lens, G h'' = -f, and the traction p = f + G h'' is only its
 * elastic correction, O(1/k).  Heights read as the log potential
 * S (3/2pi) Int ln(1/|x-y|) p then cancel terms O(c) down to h(1) ~ c^2
 * ln(S)/S (doc/model.md, the soft limit): every digit of the traction's
 * rounding counts k times there.  So the lens of the Dirac line forces is
 * taken out in closed form (per unit sin theta, c_w = 1/G on the wet side):
 *
 *     l(x)   = (c_w/2) (x^2 - 1) 1{|x| < 1}               the lens,
 *     p0(x)  = (2/(3S)) Hilb[l'](x) = coef (x lam - 2),     its traction,
 *     P0(x)  = Int_0^x p0 = (coef/2) ((x^2 - 1) lam - 2x),
 *     lam    = ln |(x+1)/(x-1)|,   coef = 2 c_w / (3 pi S) = 1/(pi k_w),
 *
 * with S (3/2pi) Int ln(1/|x-y|) p0 = l exactly (both decay, and their
 * slopes agree: -(3S/2) Hilb[p0] = -c_w F0), and k Hilb[p0] = F0, the
 * running force of the Dirac line forces (zero outside the drop, so this
 * holds for unequal tensions too).  The solve then looks for p - p0, whose
 * right-hand side is -P0 (F = F0): every term of it and of the heights is
 * of the size of the answer, and p0 carries the log singularity of the
 * traction at the contact line that singular.c splits off otherwise.  For
 * k < 1 the lens is not the leading part (h ~ S there) and the split is
 * off.
 *
 * For A > 0 the lens of the Gaussian line forces differs from the Dirac one
 * by D(x) = -(c_w s/2) (ierfc(|x-1|/s) + ierfc(|x+1|/s)), s = sqrt(2) A,
 * whose Hilbert transforms are fixed functions of t = (x -+ 1)/s:
 *     E(t) = (1/pi) PV Int erfc(|y|) sgn(y) / (t - y) dy
 *          = (4/pi) Int_|t|^inf (F(v) - 1/(2v)) dv,
 *     H(t) = (1/pi) PV Int ierfc(|y|) / (t - y) dy = -Int_0^t E
 *          = -t E(t) - (4/pi) Int_0^t (v F(v) - 1/2) dv,
 * F Dawson's integral (the Hilbert transform of exp(-y^2) is (2/sqrt(pi))
 * F), so p0 += coef (pi/2) (E((x-1)/s) + E((x+1)/s)) and P0 -= coef (pi s/2)
 * (H((x-1)/s) + H((x+1)/s)).  E carries (2/pi) ln|t|, which takes back the
 * log of the Dirac p0: what is left at the contact line is the u ln|u| of
 * the pressure step, which the true traction has too.
 */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_dawson.h>
#include <gsl/gsl_sf_ellint.h>
#include <gsl/gsl_sf_erf.h>
#include <gsl/gsl_sf_expint.h>
#include "softdrop.h"
#include "internal.h"

/* x lam - 2 and (x^2 - 1) lam - 2x at x = 1 + u >= 0; beyond x = 2 by their
 * series in t = 1/x (both cancel there):
 *   x lam - 2 = 2 sum t^2n / (2n+1),
 *   (x^2 - 1) lam - 2x = -4 sum t^(2n-1) / ((2n-1)(2n+1)),  n >= 1 */
static void lens_parts(double u, double *a, double *b)
{
  double x = 1.0 + u;
  if (x > 2.0) {
    double t = 1.0 / x, t2 = t * t, pw = t2, sa = 0.0, sb = 0.0;
    for (int n = 1; n < 60; n++) { /* pw = t^2n */
      sa += pw / (2.0 * n + 1.0);
      sb += pw / ((2.0 * n - 1.0) * (2.0 * n + 1.0));
      pw *= t2;
      if (pw < 1e-18 * sa)
        break;
    }
    sb *= x; /* t^(2n-1) = x t^2n */
    *a = 2.0 * sa;
    *b = -4.0 * sb;
    return;
  }
  double lam = u == 0.0 ? INFINITY : log((2.0 + u) / fabs(u));
  *a = x * lam - 2.0;
  *b = u == 0.0 ? -2.0 : u * (2.0 + u) * lam - 2.0 * x;
}

#define LENS_FAR_T 20.0

/* ---- the Gaussian's part (A > 0): E and H of the header, from the
 * integrals of Dawson's integral F on unit pieces up to v = 20, each the
 * integral of a 24-point Chebyshev interpolant (the nearest singularity, the
 * pole 1/(2v) at 0, lies beyond the Bernstein ellipse of radius 5.8 of
 * [1, 2]: its error is below 1e-18 of the piece), and the asymptotic series
 * of F, sum (2n-1)!! / (2^(n+1) v^(2n+1)), n >= 0, beyond (its terms fall
 * below 1e-17 before they turn) */

static double dawson_less_pole(double v, void *p)
{
  (void)p;
  return gsl_sf_dawson(v) - 0.5 / v;
}

static double dawson_moment(double v, void *p)
{
  (void)p;
  return v * gsl_sf_dawson(v) - 0.5;
}

static double dawson_fn(double v, void *p)
{
  (void)p;
  return gsl_sf_dawson(v);
}

/* Int_t^inf (F - 1/(2v)) and Int_t^inf (v F - 1/2) for t >= 20 */
static void dawson_tails(double t, double *pole, double *moment)
{
  double t2 = t * t, term = 1.0, sp = 0.0, sm = 0.0, pw = 1.0;
  for (int n = 1; n < 30; n++) {
    term *= (2.0 * n - 1.0) / 2.0; /* (2n-1)!! / 2^n */
    pw *= t2;
    double dp = 0.5 * term / (2.0 * n * pw);
    sp += dp;
    sm += 0.5 * term * t / ((2.0 * n - 1.0) * pw);
    if (dp < 1e-17 * sp) /* the terms fall, so the moment's too, by t */
      break;
  }
  *pole = sp;
  *moment = sm;
}

/* Int_n^v f = A(x)/2, x = 2 (v - n) - 1, from the Chebyshev series b of A
 * (Clenshaw) */
static double cheb_integral(const double *b, double x)
{
  double b1 = 0.0, b2 = 0.0;
  for (int j = SD_LENS_CHEB; j >= 1; j--) {
    double t = 2.0 * x * b1 - b2 + b[j];
    b2 = b1;
    b1 = t;
  }
  return 0.5 * (x * b1 - b2 + b[0]);
}

/* Int_v^(n+1) and Int_n^v of a piece's series */
static double cheb_upper(const double *b, double v, int n)
{
  return cheb_integral(b, 1.0) - cheb_integral(b, 2.0 * (v - n) - 1.0);
}

/* R(t) = E(t) - (2/pi) ln t and E(t), t > 0 (R is finite at 0); below t =
 * 20 from the unit pieces' series and their sums beyond */
static void hat_E(const sd_lens *lens, double t, double *R, double *E)
{
  double pole, mom;
  if (t >= LENS_FAR_T) {
    dawson_tails(t, &pole, &mom);
    *E = 4.0 / M_PI * pole;
    *R = *E - 2.0 / M_PI * log(t);
  } else if (t >= 1.0) {
    int n = (int)t;
    *E = 4.0 / M_PI * (cheb_upper(lens->ipole[n], t, n) + lens->far[n + 1]);
    *R = *E - 2.0 / M_PI * log(t);
  } else { /* Int_t^1 (F - 1/(2v)) = Int_t^1 F + (ln t)/2 */
    *R = 4.0 / M_PI * (cheb_upper(lens->ifn, t, 0) + lens->pole_1);
    *E = t > 0.0 ? *R + 2.0 / M_PI * log(t) : -INFINITY;
  }
}

/* H(t), odd; beyond t = 5 from the tail, Int_0^inf (v F - 1/2) being 0 */
static double hat_H(const sd_lens *lens, double t)
{
  if (t == 0.0)
    return 0.0;
  double a = fabs(t), R, E, pole, mom, h;
  hat_E(lens, a, &R, &E);
  if (a < 5.0) {
    int n = (int)a;
    h = -a * E - 4.0 / M_PI * (lens->mom[n] + cheb_integral(lens->imom[n], 2.0 * (a - n) - 1.0));
  } else if (a < LENS_FAR_T) {
    int n = (int)a;
    h = -a * E + 4.0 / M_PI * (cheb_upper(lens->imom[n], a, n) + lens->mom[n + 1]);
  } else {
    dawson_tails(a, &pole, &mom);
    h = -a * E + 4.0 / M_PI * mom;
  }
  return t < 0.0 ? -h : h;
}

/* the series b of A(x) = 2 Int_n^v f, x = 2 (v - n) - 1, A(-1) = 0, from f
 * at the SD_LENS_CHEB Chebyshev points (cs: their cosines) */
static void cheb_piece(double (*f)(double, void *), int n, const double *cs, double *b)
{
  enum { M = SD_LENS_CHEB };
  double fx[M], c[M + 2];
  for (int k = 0; k < M; k++)
    fx[k] = f(n + 0.5 * (1.0 + cs[k * M + 1]), NULL); /* T_1(x_k) = x_k */
  for (int j = 0; j < M; j++) {
    double s = 0.0;
    for (int k = 0; k < M; k++)
      s += fx[k] * cs[k * M + j];
    c[j] = 2.0 / M * s; /* f = c_0/2 + sum c_j T_j */
  }
  c[M] = c[M + 1] = 0.0;
  double b0 = 0.0;
  for (int j = 1; j <= M; j++) {
    b[j] = (c[j - 1] - c[j + 1]) / (2.0 * j);
    b0 -= (j & 1) ? -b[j] : b[j]; /* T_j(-1) = (-1)^j */
  }
  b[0] = b0;
}

/* the series and sums of internal.h's sd_lens, once per lens */
static void lens_tables(sd_lens *lens)
{
  enum { M = SD_LENS_CHEB };
  double cs[M * M], pole, mom;
  for (int k = 0; k < M; k++)
    for (int j = 0; j < M; j++)
      cs[k * M + j] = cos(M_PI * j * (k + 0.5) / M);
  cheb_piece(dawson_fn, 0, cs, lens->ifn);
  for (int n = 0; n < 20; n++) {
    if (n >= 1)
      cheb_piece(dawson_less_pole, n, cs, lens->ipole[n]);
    else
      for (int j = 0; j <= M; j++)
        lens->ipole[0][j] = 0.0; /* unused: below t = 1, ifn */
    cheb_piece(dawson_moment, n, cs, lens->imom[n]);
  }
  dawson_tails(LENS_FAR_T, &pole, &mom);
  int nf = (int)LENS_FAR_T;
  lens->far[nf] = pole;
  lens->mom[nf] = mom;
  for (int n = nf - 1; n >= 1; n--)
    lens->far[n] = lens->far[n + 1] + cheb_integral(lens->ipole[n], 1.0);
  for (int n = nf - 1; n >= 5; n--)
    lens->mom[n] = lens->mom[n + 1] + cheb_integral(lens->imom[n], 1.0);
  lens->mom[0] = 0.0;
  for (int n = 1; n < 5; n++)
    lens->mom[n] = lens->mom[n - 1] + cheb_integral(lens->imom[n - 1], 1.0);
  lens->far[0] = 0.0; /* unused: below t = 1, pole_1 */
  /* Int_1^inf (F - 1/(2v)), the constant of E below t = 1 */
  lens->pole_1 = lens->far[1];
}

void sd_lens_set(sd_lens *lens, const sd_scene *scene, double x_trunc)
{
  lens->x_trunc = x_trunc;
  lens->failed = 0;
  double Gw, Gd;
  sd_scene_tensions(scene, &Gw, &Gd);
  double S = scene->softness;
  lens->axi = scene->geometry == SD_GEOMETRY_AXI;
  /* axisymmetric, A > 0: the Dirac lens with its log taken back (system.c),
   * from k = 300 on (below, the traction's rounding costs less than the
   * split: at k = 1.5, A = 1e-2 it left 2e-9 in h(1) against 1e-12), and
   * not with --nonlinear (whose Newton rows take the lens apart, nonlinear.c,
   * but not that fixed log) */
  /* (a layer's lens would need the layer's transforms of it: not split
   * off there) */
  lens->on = S > 0.0 && 1.5 * S * Gw >= SD_LENS_MIN_K && isinf(scene->thickness) &&
             (!lens->axi || scene->width == 0.0 ||
              (1.5 * S * Gw >= SD_LENS_OFFSET_K && !scene->nonlinear));
  lens->c_wet = 1.0 / Gw;
  lens->c_dry = 1.0 / Gd;
  lens->width = scene->width;
  lens->coef = lens->on ? 2.0 / (3.0 * M_PI * S * Gw) : 0.0;
  lens->S = S;
  /* p0 = coef (2/3 + A^2) / x^2 far out (the tail cut at the mesh's end) */
  lens->tail = 1.0 + 1.5 * scene->width * scene->width;
  lens->gl = NULL;
  lens->pole_1 = 0.0;
  if (lens->on && lens->axi) {
    /* the 20-point rule of the far field's Struve function */
    lens->gl = gsl_integration_glfixed_table_alloc(20);
    if (!lens->gl) {
      lens->on = 0; /* the solve reports SD_ENOMEM */
      lens->failed = 1;
      return;
    }
  }
  if (lens->on && scene->width > 0.0 && !lens->axi)
    lens_tables(lens);
}

void sd_lens_free(sd_lens *lens)
{
  if (lens->gl)
    gsl_integration_glfixed_table_free(lens->gl);
  lens->gl = NULL;
}

/* Int_z^inf erfc, z >= 0 (its size, not its digits, matters beyond z = 3) */
static double ierfc(double z)
{
  return z > 27.0 ? 0.0 : exp(-z * z) / sqrt(M_PI) - z * gsl_sf_erfc(z);
}

/* ---- the axisymmetric lens (A = 0): the same l(r) = (c_w/2)(r^2 - 1) on
 * r < 1, whose traction has the Hankel transform -(2 c_w/(3S)) J2(q)/q, so
 * that (Weber-Schafheitlin) Q0 = Int_0^r p0 s ds
 *   = -(c_w r^2 / (3S)) 2F1(3/2, -1/2; 2; r^2)          r < 1,
 *   = -(c_w / (12 S r)) 2F1(3/2, 1/2; 3; 1/r^2)         r > 1,
 * and by Euler's integral in complete elliptic integrals of parameter m:
 *   2F1(3/2, -1/2; 2; m) = 4 ((2m - 1) E + (1 - m) K) / (3 pi m),
 *   2F1(3/2, 1/2; 3; m)  = 16 ((2 - m) E - 2 (1 - m) K) / (3 pi m^2),
 * their power series below m = 0.1 (both cancel there).  The ring
 * potential of p0 is l (checked against the solved traction: Q agrees with
 * Q0 to O(1/k), 3e-6 at S = 1e4, c = 0.1). */
/* K(m) and E(m); near m = 1 (where sqrt(m) rounds to 1 and GSL refuses)
 * from the logarithmic expansions in m1 = 1 - m (A & S 17.3.34, 17.3.36),
 * good to m1^3 ln(1/m1) */
static void elliptic(double m, double one_m, double *K, double *E)
{
  if (one_m < 1e-6) {
    double L = log(4.0 / sqrt(one_m));
    *K = L + 0.25 * one_m * (L - 1.0) + 9.0 / 64.0 * one_m * one_m * (L - 7.0 / 6.0);
    *E = 1.0 + 0.5 * one_m * (L - 0.5) + 3.0 / 16.0 * one_m * one_m * (L - 13.0 / 12.0);
    return;
  }
  double k = sqrt(m);
  *K = gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE);
  *E = gsl_sf_ellint_Ecomp(k, GSL_PREC_DOUBLE);
}

static double hyper_a(double m, double one_m)
{
  if (m < 0.1) { /* (3/2)_n (-1/2)_n / ((2)_n n!) m^n */
    double t = 1.0, s = 1.0;
    for (int n = 0; n < 40; n++) {
      t *= (1.5 + n) * (-0.5 + n) / ((2.0 + n) * (1.0 + n)) * m;
      s += t;
      if (fabs(t) < 1e-18) break;
    }
    return s;
  }
  double K, E;
  elliptic(m, one_m, &K, &E);
  return 4.0 * ((2.0 * m - 1.0) * E + one_m * K) / (3.0 * M_PI * m);
}

static double hyper_b(double m, double one_m)
{
  if (m < 0.1) { /* (3/2)_n (1/2)_n / ((3)_n n!) m^n */
    double t = 1.0, s = 1.0;
    for (int n = 0; n < 40; n++) {
      t *= (1.5 + n) * (0.5 + n) / ((3.0 + n) * (1.0 + n)) * m;
      s += t;
      if (t < 1e-18) break;
    }
    return s;
  }
  double K, E;
  elliptic(m, one_m, &K, &E);
  return 16.0 * ((2.0 - m) * E - 2.0 * one_m * K) / (3.0 * M_PI * m * m);
}

static double axi_running(const sd_lens *lens, double u)
{
  double r = 1.0 + u, cs = lens->c_wet / lens->S;
  if (u == 0.0)
    return -4.0 * cs / (9.0 * M_PI);
  if (u < 0.0)
    return -cs * r * r / 3.0 * hyper_a(r * r, -u * (2.0 + u));
  return -cs / (12.0 * r) * hyper_b(1.0 / (r * r), u * (2.0 + u) / (r * r));
}

double sd_lens_running(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  if (lens->axi)
    return axi_running(lens, u);
  double a, b;
  lens_parts(u, &a, &b);
  double P = 0.5 * lens->coef * b;
  if (lens->width > 0.0) {
    double s = M_SQRT2 * lens->width;
    P -= lens->coef * 0.5 * M_PI * s * (hat_H(lens, u / s) + hat_H(lens, (2.0 + u) / s));
  }
  return P;
}

/* p0 at x = 1 + u: coef (x lam - 2), plus the Gaussian's part for A > 0,
 * whose log is taken against the Dirac one by hand near the contact line */
double sd_lens_traction(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  double x = 1.0 + u;
  if (lens->width == 0.0 || fabs(u) > 1.0) {
    double a, b;
    lens_parts(u, &a, &b);
    double p = lens->coef * a;
    if (lens->width > 0.0) {
      double s = M_SQRT2 * lens->width, R1, E1, R2, E2;
      hat_E(lens, fabs(u) / s, &R1, &E1);
      hat_E(lens, (2.0 + u) / s, &R2, &E2);
      p += lens->coef * 0.5 * M_PI * (E1 + E2);
    }
    return p;
  }
  double s = M_SQRT2 * lens->width, R1, E1, R2, E2;
  hat_E(lens, fabs(u) / s, &R1, &E1);
  hat_E(lens, (2.0 + u) / s, &R2, &E2);
  double ulog = u == 0.0 ? 0.0 : u * log(fabs(u));
  return lens->coef * (x * log(2.0 + u) - ulog - log(s) - 2.0 + 0.5 * M_PI * (R1 + E2));
}

/* The mesh ends at x = L and the traction is taken as zero beyond, as
 * before the split, so the lens traction is cut there too: p0 1{x < L}.
 * Beyond L, p0 = coef (2/(3x^2) + O(x^-4)), whose potential and Hilbert
 * transform at x < L (z = x/L, both images) are, to O(L^-2) relative,
 *   S (3/2pi) Int_L^inf p0 (ln 1/|x-y| + ln 1/(x+y)) dy
 *       = -(S coef / (pi L)) (2 ln L + 2 + J(z)),
 *   J(z) = Int_0^1 ln(1 - z^2 s^2) ds = ((1+z) ln(1+z) - (1-z) ln(1-z))/z - 2,
 *   Hilb[p0 1{|y| > L}](x) = (2x/pi) Int_L^inf p0 / (x^2 - y^2) dy
 *       = -(4 coef / (3 pi L^2)) (atanh(z)/z - 1) / z.
 * Left uncut, the tail's force -P0(L) ~ 1/(k L) shifted every height by
 * about S P0(L) ln L (1e-6 relative at S = 100, c = 0.1). */
double sd_lens_height(const sd_lens *lens, double u)
{
  if (!lens->on)
    return 0.0;
  if (lens->axi) /* the cut tail's potential is O(k / L^2) relative: nil */
    return u < 0.0 ? 0.5 * lens->c_wet * u * (2.0 + u) : 0.0;
  double L = lens->x_trunc, z = (1.0 + u) / L;
  /* (1 - z) ln(1 - z) -> 0 at the mesh's end itself (profiles go there) */
  double one_z = z < 1.0 ? (1.0 - z) * log1p(-z) : 0.0;
  double J = z < 1e-4 ? -z * z / 3.0 : ((1.0 + z) * log1p(z) - one_z) / z - 2.0;
  double cut = -lens->S * lens->coef * lens->tail / (M_PI * L) * (2.0 * log(L) + 2.0 + J);
  double l = u < 0.0 ? 0.5 * lens->c_wet * u * (2.0 + u) : 0.0;
  if (lens->width > 0.0) {
    double s = M_SQRT2 * lens->width;
    l -= 0.5 * lens->c_wet * s * (ierfc(fabs(u) / s) + ierfc((2.0 + u) / s));
  }
  return l - cut;
}

double sd_lens_tail_hilbert(const sd_lens *lens, double u)
{
  if (!lens->on || lens->axi)
    return 0.0;
  double L = lens->x_trunc, z = (1.0 + u) / L, z2 = z * z;
  /* (atanh(z)/z - 1)/z, odd in x like every Hilbert transform of an even
   * function */
  if (z >= 1.0)
    return 0.0; /* collocation nodes lie inside the mesh */
  double g = z < 1e-3 ? z / 3.0 + z * z2 / 5.0 + z * z2 * z2 / 7.0 : (atanh(z) / z - 1.0) / z;
  return -4.0 * lens->coef * lens->tail / (3.0 * M_PI * L * L) * g;
}

/* the kernel part of a row with k acting on the lens, k Hilb[p0] =
 * (k / k_w) F, F the running line force (uncut: the 2D cut tail is
 * sd_lens_tail_hilbert) */
double sd_lens_kernel(const sd_lens *lens, double u, double k)
{
  if (!lens->on)
    return 0.0;
  return k * M_PI * lens->coef *
         (lens->axi ? sd_line_force_cumulative_axi(u, 0.0)
                    : sd_line_force_cumulative(u, lens->width));
}

/* what the lens takes off the right-hand side of a row with k:
 * P0 + k Hilb[p0] = P0 + (k / k_w) F */
double sd_lens_forcing(const sd_lens *lens, double u, double k)
{
  if (!lens->on)
    return 0.0;
  return sd_lens_running(lens, u) + sd_lens_kernel(lens, u, k);
}

/* The far field of the whole solution, per unit sin theta, for x >> 1 (the
 * drop seen from afar; solution.c reads it at x = 1e4 to fix the heights'
 * constant).  The transform of the correction to the lens (zero outside)
 * is -fh(q)/(G q^2 (1 + k q)); with fh(q)/q^2 = phi0 + phi1 q^2 + ... the
 * first two terms leave an error O(1/x^4) of h there.
 *  2D: fh = 2 (exp(-A^2 q^2/2) cos q - sin(q)/q), phi0 = -(2/3)(1 + 3a),
 *      phi1 = a^2 + a + 1/15, a = A^2/2, and with the auxiliary function g
 *      of the sine and cosine integrals (A & S 5.2.7), z = eps x, eps = 1/k:
 *      h1 = (c/pi) (phi1 (eps/x^2 - eps^3 g(z)) - phi0 eps g(z));
 *  axisymmetric: fh = exp(-a q^2) J0(q) - 2 J1(q)/q, phi0 = -(a + 1/8),
 *      phi1 = a^2/2 + a/4 + 1/96,
 *      h1 = c (-phi0 I + phi1 (1/(k r^3) - I/k^2)), I = Int q J0(qr)/(1+kq)
 *      = (1/k^2) (1/z - (pi/2) (H0(z) - Y0(z))), z = r/k (A & S 12.1, the
 *      Struve function; for r >> k, I -> k/r^3: h1 = 3 S/(16 r^3)). */

/* g(z) = Int_0^inf cos(t)/(t + z) dt */
static double aux_g(double z)
{
  if (z >= 50.0) { /* asymptotic series, cut at its smallest term */
    double z2 = 1.0 / (z * z), t = 1.0, s = 1.0;
    for (int n = 1; n < 40; n++) {
      double nt = -t * (2.0 * n) * (2.0 * n + 1.0) * z2;
      if (fabs(nt) > fabs(t))
        break;
      t = nt;
      s += t;
    }
    return s * z2;
  }
  return -gsl_sf_Ci(z) * cos(z) - (gsl_sf_Si(z) - M_PI / 2) * sin(z);
}

/* 1/z - (pi/2)(H0(z) - Y0(z)), z > 0: for z <= 8 the power series of H0
 * and GSL's Y0; beyond, from (pi/2)(H0 - Y0) = Int_0^inf exp(-zt)/sqrt(1+t^2)
 * dt as (1/z) Int exp(-s) (1 - 1/sqrt(1 + w)), w = (s/z)^2, written
 * without cancellation (20-point Gauss-Legendre, the lens's table, on
 * octaves up to s = 64) */
/* exp(-s) (1 - 1/sqrt(1 + w)), w = (s/z)^2, without cancellation */
static double struve_integrand(double s, void *vp)
{
  double z = *(const double *)vp, w = (s / z) * (s / z), r = sqrt(1.0 + w);
  return exp(-s) * w / (r * (1.0 + r));
}

static double struve_far(double z, const gsl_integration_glfixed_table *tab)
{
  if (z <= 8.0) {
    double z2 = z * z, t = z, h0 = 0.0;
    for (int n = 0; n < 80; n++) { /* t = (-1)^n z^(2n+1) / ((2n+1)!!)^2 */
      h0 += t;
      t *= -z2 / ((2.0 * n + 3.0) * (2.0 * n + 3.0));
      if (fabs(t) < 1e-18 * fabs(h0))
        break;
    }
    return 1.0 / z - (h0 - 0.5 * M_PI * gsl_sf_bessel_Y0(z));
  }
  gsl_function F = {struve_integrand, &z};
  double sum = 0.0;
  for (double a = 0.0, b = 1.0; a < 64.0; a = b, b *= 2.0)
    sum += gsl_integration_glfixed(&F, a, b, tab);
  return sum / z;
}

double sd_lens_far_height(const sd_lens *lens, double u, double dphi0, double dphi1)
{
  if (lens->axi) {
    double r = 1.0 + u, k = 1.5 * lens->S / lens->c_dry, z = r / k;
    double I = struve_far(z, lens->gl) / (k * k), a = 0.5 * lens->width * lens->width;
    double phi0 = -(a + 0.125) + dphi0, phi1 = 0.5 * a * a + 0.25 * a + 1.0 / 96.0 + dphi1;
    return lens->c_dry * (-phi0 * I + phi1 * (1.0 / (k * r * r * r) - I / (k * k)));
  }
  double eps = 2.0 * lens->c_dry / (3.0 * lens->S), x = 1.0 + u, z = eps * x;
  double a = 0.5 * lens->width * lens->width, g = aux_g(z);
  double phi0 = -(2.0 / 3.0) * (1.0 + 3.0 * a) + dphi0, phi1 = a * a + a + 1.0 / 15.0 + dphi1;
  return lens->c_dry / M_PI * (phi1 * (eps / (x * x) - eps * eps * eps * g) - phi0 * eps * g);
}
