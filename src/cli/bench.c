/* bench.c: `softdrop bench`: speed against error for one scene, the
 * real-space method over --tol and the Fourier method over grid sizes.
 * The error is measured against the real-space solve at --tol 1e-12 (for
 * the real-space rows that is self-convergence; the Fourier rows are an
 * independent comparison).  `make bench` runs the full study against
 * closed-form references (bench/speed.c, bench/accuracy.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include <time.h>

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int cli_bench(int argc, char **argv, int first)
{
  cli_options o;
  int done, rc0 = cli_setup(argc, argv, first, "bench", &o, &done);
  if (done)
    return rc0;
  if (o.scene.softness == 0.0) {
    fprintf(stderr, "softdrop: bench: --softness must be > 0 (the rigid solid needs no solve)\n");
    return EXIT_INPUT;
  }
  sd_scene sc = o.scene;
  sc.method = SD_METHOD_BIE; /* the Fourier rows are run on their own below */
  sc.fixed_volume = 0;
  sd_result ref;
  sc.tol = 1e-12;
  int st = sd_solve_scene(&sc, &ref);
  if (st != SD_SUCCESS && st != SD_ETOL) {
    fprintf(stderr, "softdrop: bench: reference solve failed: %s\n", sd_strerror(st));
    return EXIT_TOL;
  }
  printf("# softdrop bench: S = %g, c = %g, A = %g; reference: real space at tol 1e-12 (estimate %.1e)\n",
         sc.softness, sc.gamma_ratio, sc.width, ref.error_estimate);
  printf("method\tresolution\tseconds\tmemory_MB\terror\n");
  double tols[] = {1e-4, 1e-6, 1e-8, 1e-10};
  for (int i = 0; i < 4; i++) {
    sd_result r;
    sc.tol = tols[i];
    sd_solve_scene(&sc, &r);
    /* memory: the dense matrix and the copy its refinement keeps */
    printf("bie\ttol %g, N %zu\t%.4f\t%.1f\t%.2e\n", tols[i], r.unknowns, r.seconds,
           16e-6 * r.unknowns * r.unknowns, sd_result_distance(&r, &ref, INFINITY));
    /* the sparse path on the same scene: entries kept, factor time */
    sd_scene sp = sc;
    sp.assembly = SD_ASSEMBLY_SPARSE;
    sd_result q;
    if (!sc.nonlinear && sd_solve_scene(&sp, &q) != SD_ENOMEM)
      printf("bie-sparse\ttol %g, N %zu, %.0f%% kept\t%.4f\t%.1f\t%.2e\n", tols[i], q.unknowns,
             100.0 * q.nonzeros / ((double)q.unknowns * q.unknowns), q.seconds,
             12e-6 * q.nonzeros + 8e-6 * q.unknowns * q.unknowns, /* factors + full matrix */
             sd_result_distance(&q, &ref, INFINITY));
    fflush(stdout);
  }
  if (sc.young_deg != 90.0 || sc.nonlinear) {
    printf("# no Fourier rows: the transform needs equal solid tensions (--young 90) and the linear model\n");
    return EXIT_OK;
  }
  if (sc.geometry == SD_GEOMETRY_AXI) {
    /* the FFT grid is 2D; the axisymmetric reference is point values */
    double h0, h1, mw, md, s = sin(ref.theta), t0 = now();
    int st = sd_hankel_point_values(&sc, &h0, &h1, &mw, &md);
    double t = now() - t0;
    if (st == SD_SUCCESS)
      printf("hankel	quadrature (h0, h1)	%.4f	-	%.2e\n", t,
             fmax(fabs(s * h0 - ref.h0) / fabs(ref.h0), fabs(s * h1 - ref.h1) / fabs(ref.h1)));
    printf("# axisymmetric: no FFT rows (the grid method is 2D); the Hankel row gives h0 and h1 only\n");
    return EXIT_OK;
  }
  size_t nmax, n;
  double L, Lx;
  sc.tol = 1e-10;
  sd_fft_grid_for_tol(&sc, 1, &nmax, &L);
  sc.tol = 1e-8;
  sd_fft_grid_for_tol(&sc, 1, &n, &Lx);
  nmax = (size_t)(nmax * (Lx / L));
  for (n = (size_t)(2 * Lx * 256); n <= nmax && n <= ((size_t)1 << 25); n *= 2) {
    if (1.5 * sd_fft_memory(n) > sd_memory_available())
      break;
    sd_result r;
    sd_fft_solve_grid(&sc, n, Lx, 1, &r);
    printf("fft\tN 2^%.0f, L %g\t%.4f\t%.1f\t%.2e\n", log2((double)n), Lx, r.seconds,
           (sd_fft_memory(n) + 16.0 * n) / 1e6, sd_result_distance(&r, &ref, INFINITY));
    fflush(stdout);
  }
  return EXIT_OK;
}
