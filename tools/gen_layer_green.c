/* gen_layer_green.c: writes src/layer_table.h, the Chebyshev coefficients
 * with which layer.c evaluates the finite layer's real-space Green's
 * function (doc/model.md, Finite layer on a rigid base, in real space).
 * Kept in the tree so that the table can be remade and checked; it is not
 * part of the library.  Build and run from the build directory:
 *     make tools/gen_layer_green && tools/gen_layer_green > ../src/layer_table.h
 *
 * With D(s) = cosh 2s + 2s^2 + 1 = 2 (cosh^2 s + s^2) and
 * 1 - R(s) = (e^-2s + 2s^2 + 2s + 1) / D(s) (no cancellation), in units
 * of the thickness (xi = x/T, g_1 = -(3/2pi) ln xi + sigma):
 *     sigma(xi)  = (3/2pi) [C0 + Int_0^inf (1 - R(s)) 2 sin^2(s xi/2) / s ds],
 *     C0         = Int_0^inf (e^-s - (1 - R(s))) / s ds,
 *     sigma'(xi) = (3/2pi) Int_0^inf (1 - R(s)) sin(s xi) ds,
 * the first from Int_0^inf (cos(s xi) - e^-s)/s ds = -ln xi.  Every
 * integrand but C0's decays like s e^-2s: composite Gauss-Legendre (16 points on
 * panels of 1/16 up to s = 32, where 1 - R < 1e-24; up to s = 64 for C0,
 * whose e^-s decays more slowly) in long double.
 * Four intervals: xi in [0, 2] as series in t = xi^2 (sigma, and
 * sigma'/xi: both even, analytic for |Im xi| < 2, so in t off the cut
 * t <= -4), and [2,4], [4,8], [8,16] for g_1 = sigma - (3/2pi) ln xi and
 * g_1' = sigma' - (3/2pi)/xi, analytic for Re xi > 0 (exponentially small
 * at the far end); every function is O(1) there, and coefficients below
 * 5e-18 are dropped (the long double quadrature leaves about 5e-19 in
 * them).  Beyond xi = 16 layer.c uses the pole of the layer's
 * symbol nearest the real axis, s = i y0, cos y0 = y0: g_1 = c0 exp(-y0 xi)
 * with c0 = -(3/4) (1 - sin y0) / (y0 (1 + sin y0)); the next poles,
 * s = +-1.809 + 2.487 i, add less than 1e-17 there.
 *
 * The axisymmetric point load (layer_ring.c): the layer's change of the
 * half-space's point kernel (3/4pi)/xi,
 *     gamma(xi)  = -(3/4pi) Int_0^inf (1 - R(s)) J0(s xi) ds,
 *     gamma'(xi) =  (3/4pi) Int_0^inf (1 - R(s)) s J1(s xi) ds,
 * by the same panels with glibc's long double Bessel functions (j0l, j1l),
 * tabulated in t = xi^2 on [0, 4] (gamma, and gamma'/xi: even and analytic
 * off the cut t <= -4), and the layer's whole point kernel p = gamma +
 * (3/4pi)/xi and p' on [2,4], [4,8], [8,16].  Beyond 16 layer_ring.c uses
 * the pole s = i y0 again: p = k0 K0(y0 xi), k0 = -(3/4pi) (1 - sin y0) /
 * (1 + sin y0) (half the residue of R J0 at i y0, J0 = Re H0 and H0(i y0
 * xi) = (2/(i pi)) K0(y0 xi); the next poles add below 1e-17).
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>

#define NGAUSS 16
#define SMAX 32.0L
#define NPANEL 512
#define NCHEB 48

static long double gx[NGAUSS], gw[NGAUSS];

/* Gauss-Legendre nodes and weights on [-1, 1] by Newton on P_n */
static void gauss_legendre(void)
{
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 0; i < NGAUSS; i++) {
    long double x = cosl(pi * (i + 0.75L) / (NGAUSS + 0.5L)), dp = 1.0L;
    for (int it = 0; it < 100; it++) {
      long double p0 = 1.0L, p1 = x;
      for (int k = 2; k <= NGAUSS; k++) {
        long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = NGAUSS * (x * p1 - p0) / (x * x - 1.0L);
      long double dx = p1 / dp;
      x -= dx;
      if (fabsl(dx) < 1e-21L)
        break;
    }
    gx[i] = x;
    gw[i] = 2.0L / ((1.0L - x * x) * dp * dp);
  }
}

static long double one_minus_r(long double s)
{
  return (expl(-2.0L * s) + 2.0L * s * s + 2.0L * s + 1.0L) /
         (coshl(2.0L * s) + 2.0L * s * s + 1.0L);
}

/* which: 0 the constant C0 (on [0, 2 SMAX]: its e^-s decays only at half
 * the rate, E1(32) = 4e-16), 1 the sigma integral at xi, 2 the sigma' one,
 * 3 the point load's Int (1 - R) J0(s xi), 4 its Int (1 - R) s J1(s xi) / xi */
static long double integral(int which, long double xi)
{
  long double sum = 0.0L, h = SMAX / NPANEL;
  int npanel = which == 0 ? 2 * NPANEL : NPANEL;
  for (int p = 0; p < npanel; p++)
    for (int i = 0; i < NGAUSS; i++) {
      long double s = h * (p + 0.5L + 0.5L * gx[i]), w = 0.5L * h * gw[i];
      long double f, q = one_minus_r(s);
      if (which == 0)
        f = (expl(-s) - q) / s;
      else if (which == 1) {
        long double sn = sinl(0.5L * s * xi);
        f = q * 2.0L * sn * sn / s;
      } else if (which == 2)
        f = q * sinl(s * xi);
      else if (which == 3)
        f = q * j0l(s * xi);
      else
        f = q * s * j1l(s * xi) / xi;
      sum += w * f;
    }
  return sum;
}

static const long double k3pi = 1.5L / 3.141592653589793238462643383279502884L;
static long double C0;

/* the tabulated functions: kind 0 sigma(sqrt t), 1 sigma'(sqrt t)/sqrt t,
 * 2 g_1(xi), 3 g_1'(xi); the point load's 4 gamma(sqrt t), 5 gamma'(sqrt
 * t)/sqrt t, 6 p(xi) = gamma(xi) + (3/4pi)/xi, 7 p'(xi) */
static long double value(int kind, long double v)
{
  if (kind == 0)
    return k3pi * (C0 + integral(1, sqrtl(v)));
  if (kind == 1)
    return k3pi * integral(2, sqrtl(v)) / sqrtl(v);
  if (kind == 2)
    return k3pi * (C0 + integral(1, v) - logl(v));
  if (kind == 3)
    return k3pi * (integral(2, v) - 1.0L / v);
  /* (3/4pi) = k3pi / 2 */
  if (kind == 4)
    return -0.5L * k3pi * integral(3, sqrtl(v));
  if (kind == 5)
    return 0.5L * k3pi * integral(4, sqrtl(v)); /* already over xi */
  if (kind == 6)
    return 0.5L * k3pi * (1.0L / v - integral(3, v));
  return 0.5L * k3pi * (v * integral(4, v) - 1.0L / (v * v));
}

/* Chebyshev coefficients of kind on [a, b] (c_0 halved: f = sum c_k T_k) */
static int chebyshev(int kind, long double a, long double b, long double *c)
{
  const long double pi = 3.141592653589793238462643383279502884L;
  long double f[NCHEB];
  for (int j = 0; j < NCHEB; j++) {
    long double z = cosl(pi * (j + 0.5L) / NCHEB);
    f[j] = value(kind, 0.5L * (a + b) + 0.5L * (b - a) * z);
  }
  int n = 0;
  for (int k = 0; k < NCHEB; k++) {
    long double sum = 0.0L;
    for (int j = 0; j < NCHEB; j++)
      sum += f[j] * cosl(pi * k * (j + 0.5L) / NCHEB);
    c[k] = 2.0L * sum / NCHEB;
    if (fabsl(c[k]) > 5e-18L) /* the quadrature's noise: about 5e-19 */
      n = k + 1;
  }
  c[0] *= 0.5L;
  return n;
}

static void print_table(const char *name, int kind, long double a, long double b,
                        const char *what)
{
  long double c[NCHEB];
  int n = chebyshev(kind, a, b, c);
  printf("/* %s on [%g, %g]: %d terms */\n", what, (double)a, (double)b, n);
  printf("static const double %s[%d] = {\n", name, n);
  for (int k = 0; k < n; k++)
    printf("  %.20Le%s\n", c[k], k + 1 < n ? "," : "");
  printf("};\n");
}

/* kind and kind + 1 (a function and its slope) on [2, 4], [4, 8], [8, 16] */
static void print_octaves(const char *name, const char *dname, int kind,
                          const char *what, const char *dwhat)
{
  char n[16], dn[16];
  for (int i = 0; i < 3; i++) {
    long double a = 2.0L * (1 << i);
    snprintf(n, sizeof n, "%s_%d", name, 2 << i);
    snprintf(dn, sizeof dn, "%s_%d", dname, 2 << i);
    print_table(n, kind, a, 2.0L * a, what);
    print_table(dn, kind + 1, a, 2.0L * a, dwhat);
  }
}

int main(void)
{
  gauss_legendre();
  C0 = integral(0, 0.0L);
  /* the pole nearest the real axis: cos y0 = y0 */
  long double y = 0.74L;
  for (int it = 0; it < 50; it++)
    y -= (cosl(y) - y) / (-sinl(y) - 1.0L);
  long double c0 = -0.75L * (1.0L - sinl(y)) / (y * (1.0L + sinl(y)));
  printf("/* layer_table.h: generated by tools/gen_layer_green.c (do not edit):\n"
         " * Chebyshev series of the finite layer's real-space Green's function\n"
         " * g_1(xi) = -(3/2pi) ln xi + sigma(xi), xi = x/T (layer.c) */\n");
  printf("#define SD_LAYER_SIGMA0 %.20Le /* sigma(0) */\n", k3pi * C0);
  printf("#define SD_LAYER_Y0 %.20Le /* decay rate: cos y0 = y0 */\n", y);
  printf("#define SD_LAYER_C0 %.20Le /* g_1 -> c0 exp(-y0 xi) */\n", c0);
  print_table("sigma_t", 0, 0.0L, 4.0L, "sigma(xi), t = xi^2,");
  print_table("dsigma_t", 1, 0.0L, 4.0L, "sigma'(xi)/xi, t = xi^2,");
  print_octaves("g", "dg", 2, "g_1(xi)", "g_1'(xi)");
  printf("/* the axisymmetric point load (layer_ring.c) */\n");
  printf("#define SD_LAYER_K0 %.20Le /* p -> k0 K0(y0 xi) */\n",
         -0.5L * k3pi * (1.0L - sinl(y)) / (1.0L + sinl(y)));
  print_table("gamma_t", 4, 0.0L, 4.0L, "gamma(xi), t = xi^2,");
  print_table("dgamma_t", 5, 0.0L, 4.0L, "gamma'(xi)/xi, t = xi^2,");
  print_octaves("p", "dp", 6, "p(xi) = gamma(xi) + (3/4pi)/xi", "p'(xi)");
  return 0;
}
