/* fftbase.c: the yardstick for softdrop's Fourier reference (make bench,
 * README "Speed against error").  A standalone far-field-corrected FFT of
 * the 2D drop, written to be fast and nothing else, sharing no code with
 * src/spectral.c:
 *   - F(q) per unit sin(theta) on the grid q_m = m pi/L, m <= N/2:
 *     F = (3S/2) 2 (exp(-A^2 q^2/2) cos q - sin(q)/q) / (q (1 + k q)),
 *     k = 3S/(2c), minus the two Lorentzians pi c_i/b_i exp(-b_i q) that
 *     carry its -a2 |q| and a4 |q|^3 terms (added back in x);
 *     cos, sin and both exponentials by recurrences re-seeded from libm
 *     every 64 samples, the loop over blocks split between the threads;
 *   - one in-place c2r transform of F + i q F (FFTW, estimate plan, its
 *     OpenMP threads when configure found libfftw3_omp), on one buffer
 *     allocated on 2 MB boundaries and advised to transparent huge pages:
 *     h is the even part of the output, h' the odd part;
 *   - h(1), the slope extrema (A > 0: a degree-15 interpolant round the grid
 *     extremum, golden section; A = 0: h'(1) on the grid plus the exact
 *     jump), theta by the Neumann condition (bisection), theta_SL.
 *
 * usage: bench/fftbase [S [A [log2N [L [threads [c]]]]]] [--check]
 * (defaults 1e-3 1e-5 23 16 2 0.1); prints h1 and theta_SL, timings of
 * the stages in process; --check adds the error against the Gaussian
 * convolution or the closed form (tests/reference.c), not timed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/mman.h>
#include <fftw3.h>
#include "reference.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* the Neumann condition: cos(theta) = G (cos theta_SV - cos theta_SL) */
static double theta_of(double c, double mw, double md)
{
  double lo = 0.0, hi = M_PI;
  for (int it = 0; it < 200 && hi - lo > 1e-16; it++) {
    double t = 0.5 * (lo + hi), s = sin(t), a = s * md, b = s * mw;
    double sa = sqrt(1.0 + a * a), sb = sqrt(1.0 + b * b);
    double r = cos(t) - (b - a) * (b + a) / (sa * sb * (sa + sb)) / c;
    if (r > 0.0) lo = t; else hi = t;
  }
  return 0.5 * (lo + hi);
}

/* h' at x by the degree-15 Lagrange interpolant on 16 grid points from lo */
static double interp(const double *dh, long lo, double dx, double x)
{
  double s = 0.0;
  for (int a = 0; a < 16; a++) {
    double xa = (lo + a) * dx, l = 1.0;
    for (int b = 0; b < 16; b++)
      if (b != a)
        l *= (x - (lo + b) * dx) / (xa - (lo + b) * dx);
    s += l * dh[lo + a];
  }
  return s;
}

/* the extremum (sign +1: maximum) of the interpolant round grid point j */
static double extremum(const double *dh, long j, long jmax, double dx, double sign)
{
  long lo = j - 7;
  if (lo < 0) lo = 0;
  if (lo + 16 > jmax) lo = jmax - 16;
  double a = (j - 1) * dx, b = (j + 1) * dx, g = 0.5 * (sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = sign * interp(dh, lo, dx, x1), f2 = sign * interp(dh, lo, dx, x2);
  while (b - a > 1e-6 * dx) {
    if (f1 > f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = sign * interp(dh, lo, dx, x1); }
    else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = sign * interp(dh, lo, dx, x2); }
  }
  double best = fmax(fmax(f1, f2), sign * dh[j]);
  return sign * best;
}

int main(int argc, char **argv)
{
  double S = 1e-3, A = 1e-5, L = 16.0, c = 0.1;
  int lg = 23, threads = 2, check = 0, na = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--check")) { check = 1; continue; }
    double v = atof(argv[i]);
    switch (na++) {
    case 0: S = v; break;
    case 1: A = v; break;
    case 2: lg = (int)v; break;
    case 3: L = v; break;
    case 4: threads = (int)v; break;
    case 5: c = v; break;
    default: fprintf(stderr, "usage: fftbase [S [A [log2N [L [threads [c]]]]]] [--check]\n"); return 2;
    }
  }
  double t0 = now();
  size_t n = (size_t)1 << lg, half = n / 2;
  double k = 1.5 * S / c, dq = M_PI / L, dx = 2.0 * L / n, a = 0.5 * A * A;
  /* far field: pi c_i/b_i exp(-b_i|q|) with the |q| and |q|^3 terms of F */
  double a2 = A * A + 2.0 / 3.0, a4 = 0.25 * A * A * A * A + 0.5 * A * A + 1.0 / 15.0;
  double s1 = 1.5 * S * a2 / M_PI, s3 = -9.0 * S * (a4 - a2 * k * k) / M_PI;
  double b1 = k > 1.0 ? k : 1.0, b2 = 2.0 * b1;
  double c2 = (s3 / (b1 * b1) - s1) / 3.0, c1 = s1 - c2;
  /* one buffer, n + 2 doubles, huge pages */
  size_t bytes = (n + 2) * sizeof(double), hp = (size_t)1 << 21;
  bytes = (bytes + hp - 1) / hp * hp;
  double *buf = aligned_alloc(hp, bytes);
  if (!buf) { fprintf(stderr, "fftbase: out of memory\n"); return 1; }
  madvise(buf, bytes, MADV_HUGEPAGE);
  fftw_complex *in = (fftw_complex *)buf;
#ifdef HAVE_FFTW3_OMP
  fftw_init_threads();
  fftw_plan_with_nthreads(threads);
#else
  (void)threads;
#endif
  double t1 = now();
  fftw_plan plan = fftw_plan_dft_c2r_1d((int)n, in, buf, FFTW_ESTIMATE);
  double t2 = now();
  /* F(q), blocks of 64 samples seeded from libm */
  const size_t B = 64;
  size_t nb = (half + 1 + B - 1) / B;
  double cd = cos(dq), sd = sin(dq), w = exp(-2.0 * a * dq * dq);
  double e1d = exp(-b1 * dq), pref = 3.0 * S;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (size_t ib = 0; ib < nb; ib++) {
    size_t m0 = ib * B, m1 = m0 + B > half + 1 ? half + 1 : m0 + B;
    double q0 = m0 * dq;
    double cq = cos(q0), sq = sin(q0), g = exp(-a * q0 * q0), r = exp(-a * dq * dq * (2.0 * m0 + 1.0));
    double e1 = exp(-b1 * q0);
    for (size_t m = m0; m < m1; m++) {
      double q = m * dq, F;
      if (m == 0) {
        F = -M_PI * (c1 / b1 + c2 / b2); /* F(0) = 0: the model's mean */
      } else {
        double fh = q < 1e-4 ? -a2 * q * q : g * cq - sq / q;
        double e2 = e1 * e1;
        F = pref * fh / (q * (1.0 + k * q)) - M_PI * (c1 / b1 * e1 + c2 / b2 * e2);
      }
      in[m][0] = F;
      in[m][1] = q * F;
      double ct = cq * cd - sq * sd;
      sq = sq * cd + cq * sd;
      cq = ct;
      g *= r;
      r *= w;
      e1 *= e1d;
    }
  }
  in[half][1] = 0.0;
  double t3 = now();
  fftw_execute(plan);
  double t4 = now();
  /* h and h' on x_j = j dx, j <= N/2: h_j at buf[j], h'_j at buf[n - j] */
  double norm = 1.0 / (4.0 * L);
  double *dh = malloc((half + 1) * sizeof(double));
  size_t i1 = (size_t)llround(1.0 / dx);
  /* the ridge: the extrema lie within a few A of x = 1 (the window also
   * holds the 16 interpolation points) */
  long W = (long)(40.0 * A / dx) + 24;
  long jlo = (long)i1 - W < 1 ? 1 : (long)i1 - W, jhi = (long)i1 + W;
  for (long j = jlo; j <= jhi; j++) {
    double x = j * dx, d1 = x * x + b1 * b1, d2 = x * x + b2 * b2;
    dh[j] = (buf[j] - buf[n - j]) * norm - 2.0 * x * (c1 / (d1 * d1) + c2 / (d2 * d2));
  }
  double mw, md;
  if (A == 0.0) {
    mw = dh[i1] + 0.5 * c;
    md = dh[i1] - 0.5 * c;
  } else {
    long jw = jlo, jd = (long)i1;
    for (long j = jlo; j <= (long)i1; j++) if (dh[j] > dh[jw]) jw = j;
    for (long j = (long)i1; j <= jhi; j++) if (dh[j] < dh[jd]) jd = j;
    mw = extremum(dh, jw, jhi + 1, dx, 1.0);
    md = extremum(dh, jd, jhi + 1, dx, -1.0);
  }
  double th = theta_of(c, mw, md), s = sin(th);
  double h1 = s * ((buf[i1] + buf[n - i1]) * norm + c1 / (1.0 + b1 * b1) + c2 / (1.0 + b2 * b2));
  double h0 = s * (2.0 * buf[0] * norm + c1 / (b1 * b1) + c2 / (b2 * b2));
  double tsl = atan(s * mw);
  double t5 = now();
  printf("fftbase S %g A %g c %g N 2^%d L %g threads %d\n", S, A, c, lg, L, threads);
  printf("h0 %.15e\nh1 %.15e\ntheta %.15e\ntheta_sl %.15e\n", h0, h1, th, tsl);
  printf("seconds alloc %.4f plan %.4f fill %.4f fft %.4f read %.4f total %.4f\n",
         t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4, t5 - t0);
  if (check) {
    struct ref_values v;
    ref_scene(S, c, A, &v);
    printf("error h1 %.2e (relative) theta_sl %.2e rad h0 %.2e (relative)\n",
           fabs(h1 - v.h1) / fabs(v.h1), fabs(tsl - v.theta_sl), fabs(h0 - v.h0) / fabs(v.h0));
  }
  fftw_destroy_plan(plan);
  free(dh);
  free(buf);
  return 0;
}
