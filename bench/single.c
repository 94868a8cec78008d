/* single.c: one scene, whole process against whole process (make bench,
 * README "Speed of one scene").  Runs `softdrop solve` and bench/fftbase
 * alternately, each as a fresh process (fork, exec, wait4), so that start-up,
 * dynamic linking and thread pools are counted as a user sees them, and the
 * two share the machine's load of the moment.  Scenes: c = 0.1, A = 1e-5,
 * S = 1e-3 and S = 1, --tol 1e-8.  Per run: wall time (CLOCK_MONOTONIC
 * round the fork and the wait), user and system CPU (wait4's rusage); per
 * program the median and the minimum over the runs, scenes per second from
 * the median, the ratio of the medians, and the error of h(1) (relative)
 * and theta_SL (rad) against the Gaussian-convolution reference
 * (tests/reference.c), read from each program's output.
 *
 * usage: bench/single [--reps N] SOFTDROP FFTBASE [softdrop options...]
 *        bench/single --time N COMMAND [ARGS...]   (one command, N runs)
 * The extra options go to every softdrop run (e.g. --threads 1).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include "reference.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* one run of argv: wall, user and system seconds; its standard output into
 * out (cap bytes, NUL-terminated; may be NULL: discarded).  0 when it
 * exited with status 0 or 1 (1: a missed tolerance, numbers printed). */
static int run(char *const *argv, double *wall, double *user, double *sys,
               char *out, size_t cap)
{
  int fd[2];
  if (pipe(fd) != 0)
    return -1;
  double t0 = now();
  pid_t pid = fork();
  if (pid < 0)
    return -1;
  if (pid == 0) {
    dup2(fd[1], 1);
    close(fd[0]);
    close(fd[1]);
    int dn = open("/dev/null", O_WRONLY);
    if (dn >= 0)
      dup2(dn, 2);
    execv(argv[0], argv);
    _exit(127);
  }
  close(fd[1]);
  size_t n = 0;
  char sink[4096];
  for (;;) {
    ssize_t r;
    if (out && n + 1 < cap)
      r = read(fd[0], out + n, cap - 1 - n);
    else
      r = read(fd[0], sink, sizeof sink);
    if (r <= 0)
      break;
    if (out && n + 1 < cap)
      n += (size_t)r;
  }
  if (out)
    out[n] = '\0';
  close(fd[0]);
  int st;
  struct rusage ru;
  if (wait4(pid, &st, 0, &ru) != pid)
    return -1;
  *wall = now() - t0;
  *user = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec;
  *sys = ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  return WIFEXITED(st) && WEXITSTATUS(st) <= 1 ? 0 : -1;
}

/* the number after "key" (JSON: "key": value; fftbase: key value) */
static double read_key(const char *out, const char *key)
{
  char pat[64];
  snprintf(pat, sizeof pat, "\"%s\":", key);
  const char *p = strstr(out, pat);
  if (p)
    return atof(p + strlen(pat));
  snprintf(pat, sizeof pat, "\n%s ", key);
  p = strstr(out, pat);
  if (p)
    return atof(p + strlen(pat));
  if (!strncmp(out, key, strlen(key)) && out[strlen(key)] == ' ')
    return atof(out + strlen(key) + 1);
  return NAN;
}

struct stats { double med, min, user, sys; };

static void summarise(double *w, double *u, double *s, int n, struct stats *st)
{
  double su = 0.0, ss = 0.0;
  for (int i = 0; i < n; i++)
    su += u[i], ss += s[i];
  qsort(w, (size_t)n, sizeof w[0], cmp);
  st->med = n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
  st->min = w[0];
  st->user = su / n;
  st->sys = ss / n;
}

static int time_one(int reps, char **argv)
{
  double *w = calloc((size_t)reps, sizeof *w), *u = calloc((size_t)reps, sizeof *u),
         *s = calloc((size_t)reps, sizeof *s);
  if (!w || !u || !s)
    return 1;
  for (int i = 0; i < reps; i++)
    if (run(argv, &w[i], &u[i], &s[i], NULL, 0)) {
      fprintf(stderr, "single: %s failed\n", argv[0]);
      return 1;
    }
  struct stats st;
  summarise(w, u, s, reps, &st);
  printf("median %.1f ms  min %.1f ms  user %.1f ms  sys %.1f ms  (%d runs)\n",
         1e3 * st.med, 1e3 * st.min, 1e3 * st.user, 1e3 * st.sys, reps);
  free(w); free(u); free(s);
  return 0;
}

int main(int argc, char **argv)
{
  int reps = 21, a = 1;
  if (argc > 2 && !strcmp(argv[1], "--time"))
    return time_one(atoi(argv[2]), argv + 3);
  if (argc > 2 && !strcmp(argv[1], "--reps")) {
    reps = atoi(argv[2]);
    a = 3;
  }
  if (argc < a + 2 || reps < 1) {
    fprintf(stderr, "usage: single [--reps N] SOFTDROP FFTBASE [softdrop options...]\n"
                    "       single --time N COMMAND [ARGS...]\n");
    return 2;
  }
  char *sd = argv[a], *fb = argv[a + 1];
  char **extra = argv + a + 2;
  int nextra = argc - a - 2;
  /* the FFT grids: S = 1e-3 reaches 1e-8 at 2^23 points, L = 16 (2.7e-9 in
   * h(1)); S = 1 does not at any grid that fits (1.4e-7 at 2^26, L = 256,
   * its best below 2^27): that row is the FFT's best, fewer runs */
  struct { const char *S, *lg, *L; int reps_div; } sc[] = {
    {"1e-3", "23", "16", 1}, {"1", "26", "256", 7}};
  double A = 1e-5, c = 0.1;
  printf("scene\tprogram\truns\twall_median_s\twall_min_s\tuser_s\tsys_s\tscenes_per_s\terr_h1\terr_theta_sl\tratio_fft_over_softdrop\n");
  for (size_t is = 0; is < sizeof sc / sizeof sc[0]; is++) {
    char *sdv[64], *fbv[16];
    int k = 0;
    sdv[k++] = sd;
    sdv[k++] = "solve";
    sdv[k++] = "--softness";
    sdv[k++] = (char *)sc[is].S;
    sdv[k++] = "--width";
    sdv[k++] = "1e-5";
    sdv[k++] = "--tol";
    sdv[k++] = "1e-8";
    sdv[k++] = "--format";
    sdv[k++] = "json";
    for (int i = 0; i < nextra && k < 63; i++)
      sdv[k++] = extra[i];
    sdv[k] = NULL;
    k = 0;
    fbv[k++] = fb;
    fbv[k++] = (char *)sc[is].S;
    fbv[k++] = "1e-5";
    fbv[k++] = (char *)sc[is].lg;
    fbv[k++] = (char *)sc[is].L;
    fbv[k++] = "2";
    fbv[k++] = "0.1";
    fbv[k] = NULL;
    int n = reps / sc[is].reps_div;
    if (n < 3)
      n = 3;
    double *w[2], *u[2], *s[2];
    for (int p = 0; p < 2; p++) {
      w[p] = calloc((size_t)n, sizeof(double));
      u[p] = calloc((size_t)n, sizeof(double));
      s[p] = calloc((size_t)n, sizeof(double));
      if (!w[p] || !u[p] || !s[p])
        return 1;
    }
    static char out[2][65536];
    /* alternate the two, so that both see the same load */
    for (int i = 0; i < n; i++)
      for (int p = 0; p < 2; p++)
        if (run(p ? fbv : sdv, &w[p][i], &u[p][i], &s[p][i], out[p], sizeof out[p])) {
          fprintf(stderr, "single: %s failed\n", p ? fb : sd);
          return 1;
        }
    struct ref_values rv;
    ref_scene(atof(sc[is].S), c, A, &rv);
    struct stats st[2];
    for (int p = 0; p < 2; p++)
      summarise(w[p], u[p], s[p], n, &st[p]);
    double eh[2], ea[2];
    eh[0] = fabs(read_key(out[0], "h1") - rv.h1) / fabs(rv.h1);
    ea[0] = fabs(read_key(out[0], "theta_sl") * M_PI / 180.0 - rv.theta_sl);
    eh[1] = fabs(read_key(out[1], "h1") - rv.h1) / fabs(rv.h1);
    ea[1] = fabs(read_key(out[1], "theta_sl") - rv.theta_sl);
    for (int p = 0; p < 2; p++) {
      char name[64];
      snprintf(name, sizeof name, "S=%s A=1e-5 tol=1e-8", sc[is].S);
      printf("%s\t%s\t%d\t%.4f\t%.4f\t%.4f\t%.4f\t%.2f\t%.2e\t%.2e\t", name,
             p ? "fftbase" : "softdrop", n, st[p].med, st[p].min, st[p].user, st[p].sys,
             1.0 / st[p].med, eh[p], ea[p]);
      if (p)
        printf("%.1f\n", st[1].med / st[0].med);
      else
        printf("-\n");
      fflush(stdout);
    }
    for (int p = 0; p < 2; p++) {
      free(w[p]); free(u[p]); free(s[p]);
    }
  }
  return 0;
}
