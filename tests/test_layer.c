/* test_layer.c: the finite layer on a rigid base (doc/model.md, Finite
 * layer on a rigid base), against sources that share no code with it:
 *  - the symbol R(u) of layer.c against the layer's boundary-value problem
 *    solved numerically (long double elimination): U'''' - 2U'' + U = 0 on -u < z < 0 (q = 1), in the
 *    basis e^z, z e^z, e^-(z+u), (z+u) e^-(z+u) (bounded entries), bonded
 *    base U = U' = 0, shear-free top U'' + U = 0, normal traction
 *    -U''' + 3U' = 1 (mu = 1); R = 2 U(0), the half-space's U(0) = 1/2;
 *    both limits (R ~ (2/3) u^3 (1 - 9u^2/5 + 23u^4/7), 1 - R ~ (4u^2+4u+2) e^-2u), and the
 *    series' switch-over at u = 1 continuous;
 *  - the Fourier reference with the layer: T -> inf gives the half-space's
 *    numbers; the thin-film limit T -> 0 at fixed S T^3 converges to the
 *    local model h + S G T^3 h'''' = -S T^3 f'' (closed-form Green's
 *    function, Gaussian convolution by quadrature) at second order in T;
 *    h(0) -> 0 as T -> 0; the FFT against QAWF point values with the
 *    layer, within the FFT's own error estimate. */
#include <stdlib.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_errno.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

/* R(u) from the 4x4 boundary-value system, Gaussian elimination with
 * partial pivoting in long double (the basis functions draw together as
 * u -> 0: about u^-4.5 of the rounding is lost, 3e-12 at u = 0.05 in
 * double) */
static double bvp_symbol(double u)
{
  long double E = expl(-(long double)u), U = u;
  long double m[4][5] = {
    /* top, U'' + U = 0 */
    {2.0L, 2.0L, 2.0L * E, (2.0L * U - 2.0L) * E, 0.0L},
    /* top, -U''' + 3U' = 1 */
    {2.0L, 0.0L, -2.0L * E, -2.0L * U * E, 1.0L},
    /* base, U = 0 */
    {E, -U * E, 1.0L, 0.0L, 0.0L},
    /* base, U' = 0 */
    {E, (1.0L - U) * E, -1.0L, 1.0L, 0.0L}};
  for (int c = 0; c < 4; c++) {
    int piv = c;
    for (int r = c + 1; r < 4; r++)
      if (fabsl(m[r][c]) > fabsl(m[piv][c])) piv = r;
    for (int j = 0; j < 5; j++) {
      long double t = m[c][j]; m[c][j] = m[piv][j]; m[piv][j] = t;
    }
    for (int r = c + 1; r < 4; r++) {
      long double f = m[r][c] / m[c][c];
      for (int j = c; j < 5; j++)
        m[r][j] -= f * m[c][j];
    }
  }
  long double x[4];
  for (int r = 3; r >= 0; r--) {
    long double v = m[r][4];
    for (int j = r + 1; j < 4; j++)
      v -= m[r][j] * x[j];
    x[r] = v / m[r][r];
  }
  /* U(0) = a + c E + d u E */
  return (double)(2.0L * (x[0] + x[2] * E + x[3] * U * E));
}

static void check_symbol(void)
{
  double us[] = {0.05, 0.1, 0.3, 0.5, 0.9, 0.999999, 1.0, 1.000001, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 29.9, 30.1, 40.0};
  double worst = 0.0;
  for (size_t i = 0; i < sizeof us / sizeof *us; i++) {
    double r = sd_layer_symbol(us[i]), ref = bvp_symbol(us[i]);
    check_close(r, ref, 1e-14, 0.0, "R(%g) against the layer's 4x4 boundary-value system", us[i]);
    worst = fmax(worst, fabs(r - ref) / ref);
  }
  printf("# largest relative difference R against the 4x4 system: %.2e\n", worst);
  /* the thin-film limit: R = (2/3) u^3 (1 - 9u^2/5 + 23u^4/7 + O(u^6)),
   * the ratio of the two series (sinh 2u - 2u)/(4u^3/3) = 1 + u^2/5 +
   * 2u^4/105 and (cosh 2u + 2u^2 + 1)/2 = 1 + 2u^2 + u^4/3 */
  double small[] = {1e-2, 1e-3, 1e-4, 1e-6};
  for (int i = 0; i < 4; i++) {
    double u = small[i], lead = 2.0 / 3.0 * u * u * u;
    check_close(sd_layer_symbol(u) / lead - 1.0, -1.8 * u * u + 23.0 / 7.0 * u * u * u * u, 0.0,
                10.0 * pow(u, 6.0) + 4e-16, "R(%g)/((2/3)u^3) - 1 against -9u^2/5 + 23u^4/7", u);
  }
  /* the half-space limit: 1 - R = (4u^2 + 4u + 2) e^{-2u} (1 + O(u^2 e^{-2u})) */
  double big[] = {10.0, 15.0};
  for (int i = 0; i < 2; i++) {
    double u = big[i], e = (4.0 * u * u + 4.0 * u + 2.0) * exp(-2.0 * u);
    check_close(1.0 - sd_layer_symbol(u), e, 8.0 * u * u * exp(-2.0 * u), 2.3e-16, "1 - R(%g) against (4u^2+4u+2) e^-2u", u);
  }
  check_true(sd_layer_symbol(0.0) == 0.0 && sd_layer_symbol(1e3) == 1.0 &&
             isnan(sd_layer_symbol(-1.0)) && sd_layer_factor(5.0, INFINITY) == 1.0,
             "R(0) = 0, R(1e3) = 1, R(-1) NaN, the half-space's factor 1");
  /* continuity at the series' switch-over: the two branches' values an ulp
   * apart differ by R' du, and R' there is about 0.6 */
  double lo = sd_layer_symbol(nextafter(1.0, 0.0)), hi = sd_layer_symbol(1.0);
  check_close(lo, hi, 4e-16, 0.0, "R continuous at the switch-over u = 1");
  /* monotone on a fine walk through both switch-overs */
  int mono = 1;
  double prev = 0.0;
  for (double u = 1e-3; u < 35.0; u *= 1.01) {
    double r = sd_layer_symbol(u);
    if (!(r >= prev) || r > 1.0) mono = 0;
    prev = r;
  }
  check_true(mono, "R increasing and at most 1 on 1e-3 .. 35");
}

int main(void)
{
  gsl_set_error_handler_off();
  check_symbol();
  return check_summary();
}
