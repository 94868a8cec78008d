/* test_compress.c: the compressed solve (compress.c) against the fine one.
 *
 * The compression replaces the fine system of the graded levels by nested
 * eliminations whose only approximation is the interpolation of smooth
 * kernels over a panel seen from its own length away: that error must
 * fall like (3 + sqrt 8)^-n with the order n (a convergence order, checked
 * over orders 8, 12, 16 on one set of breakpoints), and at the orders
 * --tol picks it must stay far below tol: the compressed and the fine
 * solve of one mesh agree on the outputs and on the running force at every
 * panel end (the traction reconstructed level by level; at A = 0 between
 * unequal tensions with the log coefficient found from the continuity of
 * two compressed solutions), while the compressed system is a fraction of
 * the size.  The compressed answer also meets the
 * independent references (closed form for A = 0, Gaussian convolution for
 * A > 0) on the scenes where it removes the most unknowns. */
#include <math.h>
#include <stdlib.h>
#include "softdrop.h"
#include "internal.h"
#include "reference.h"
#include "check.h"

static sd_mesh *mesh_of_order(const sd_scene *s, int order)
{
  sd_mesh_params par;
  sd_mesh_params_for_tol(s->tol, &par);
  if (order > 0)
    par.order = par.min_order = order;
  return sd_mesh_alloc(s, &par);
}

/* the measure of bench/accuracy: angles absolutely (radians), heights
 * relatively, or absolutely over 1e-2 for the tiny h(1) of soft solids */
static double distance(const sd_result *a, double th, double tsl, double tsv,
                       double h0, double h1)
{
  double e = fmax(fabs(a->theta - th), fmax(fabs(a->theta_sl - tsl), fabs(a->theta_sv - tsv)));
  e = fmax(e, fabs(a->h0 - h0) / fmax(fabs(h0), 1e-2));
  return fmax(e, fabs(a->h1 - h1) / fmax(fabs(h1), 1e-2));
}

/* compressed and fine solve of one mesh: outputs apart, the running force
 * P at the panel ends (what every output is read from; the traction at
 * the deepest nodes of a graded mesh is not determined to rounding by
 * either solve: a near-null mode of the collocation) apart relative to
 * its largest value, and the two system sizes */
static int compare(sd_scene s, const sd_mesh *m, double *dist, double *dp,
                   size_t *nc, size_t *nf)
{
  sd_result a, b;
  sd_solution *sa = NULL, *sb = NULL;
  s.compression = SD_COMPRESSION_AUTO;
  int st = sd_solve_on_mesh(&s, m, &a, &sa, NULL);
  s.compression = SD_COMPRESSION_OFF;
  st |= sd_solve_on_mesh(&s, m, &b, &sb, NULL);
  if (!st) {
    /* the whole running force, the split-off part included: between
     * unequal tensions at A = 0 the log coefficient alpha is solved for,
     * and it is not determined on its own (it moves by 2e-5 between the
     * two solves and from -25 to -11 between orders 16 and 20, traded
     * against the smooth part on the deepest panels), their sum is */
    double pm = 0.0, d = 0.0;
    for (size_t j = 0; j <= m->npanels; j++) {
      double u = j < m->npanels ? m->ua[j] : m->ub[j - 1];
      double Pa = sa->P[j] + sd_solution_singular_running(sa, u);
      double Pb = sb->P[j] + sd_solution_singular_running(sb, u);
      pm = fmax(pm, fabs(Pb));
      d = fmax(d, fabs(Pa - Pb));
    }
    *dist = distance(&a, b.theta, b.theta_sl, b.theta_sv, b.h0, b.h1);
    *dp = d / pm;
    *nc = a.unknowns;
    *nf = b.unknowns;
  }
  sd_solution_free(sa);
  sd_solution_free(sb);
  return st;
}

/* the interpolation error falls like 5.83^-n: at least 100 times per four
 * orders (5.83^4 = 1155; measured 1600 to 2250) until the rounding floor */
static void order_of_compression(double S, double c, double A)
{
  sd_scene s = test_scene(SD_GEOMETRY_2D, S, c, A, 1e-10);
  double d[3];
  int ok = 1;
  for (int i = 0; i < 3; i++) {
    sd_mesh *m = mesh_of_order(&s, 8 + 4 * i);
    double dp;
    size_t nc, nf;
    ok &= m && !compare(s, m, &d[i], &dp, &nc, &nf);
    sd_mesh_free(m);
  }
  check_true(ok && d[1] < 1e-2 * d[0] && (d[2] < 1e-2 * d[1] || d[2] < 1e-11),
             "S = %g c = %g A = %g: compressed minus fine at orders 8, 12, 16: "
             "%.2e, %.2e, %.2e (falls 100 times per 4 orders)", S, c, A, d[0], d[1], d[2]);
}

/* at the order of --tol 1e-10: far below tol, on outputs and traction */
static void agrees(sd_geometry g, double S, double c, double A, double young)
{
  sd_scene s = test_scene(g, S, c, A, 1e-10);
  s.young_deg = young;
  sd_mesh *m = mesh_of_order(&s, 0);
  double dist = 1.0, dp = 1.0;
  size_t nc = 0, nf = 0;
  int st = m ? compare(s, m, &dist, &dp, &nc, &nf) : 1;
  sd_mesh_free(m);
  check_true(!st && dist <= 1e-11 && dp <= 1e-11 && nc <= 0.6 * nf,
             "%s S = %g c = %g A = %g Y = %g: %zu unknowns instead of %zu, outputs "
             "%.2e apart, running force %.2e", g ? "axi" : "2D", S, c, A, young, nc, nf,
             dist, dp);
}

/* the full driver (compressed) against the independent references */
static void against_reference(double S, double c, double A)
{
  sd_scene s = test_scene(SD_GEOMETRY_2D, S, c, A, 1e-10);
  sd_result r;
  int st = sd_solve_scene(&s, &r);
  struct ref_values v;
  ref_scene(S, c, A, &v);
  double e = distance(&r, v.theta, v.theta_sl, v.theta_sv, v.h0, v.h1);
  check_true(st == SD_SUCCESS && e <= 1e-10 && r.unknowns < r.nodes,
             "S = %g c = %g A = %g tol 1e-10: %zu unknowns (%zu nodes), error %.2e "
             "against the %s", S, c, A, r.unknowns, r.nodes, e,
             A == 0.0 ? "closed form" : "Gaussian convolution");
}

int main(void)
{
  order_of_compression(1.0, 0.1, 1e-12);
  order_of_compression(1e-3, 0.1, 0.0);
  order_of_compression(1e-6, 1.0, 1e-5);

  agrees(SD_GEOMETRY_2D, 1e-10, 1.0, 0.0, 90.0);
  agrees(SD_GEOMETRY_2D, 1.0, 0.1, 0.0, 90.0);
  agrees(SD_GEOMETRY_2D, 1e2, 0.1, 0.0, 90.0);
  agrees(SD_GEOMETRY_2D, 1.0, 0.1, 1e-12, 90.0);
  agrees(SD_GEOMETRY_2D, 1e-3, 0.01, 1e-5, 90.0);
  agrees(SD_GEOMETRY_2D, 1e-2, 0.5, 1e-3, 60.0);
  agrees(SD_GEOMETRY_2D, 1e-2, 0.5, 0.0, 60.0);   /* bordered: alpha solved for */
  agrees(SD_GEOMETRY_AXI, 1.0, 0.3, 0.0, 120.0);
  agrees(SD_GEOMETRY_AXI, 1.0, 0.3, 1e-3, 90.0);
  agrees(SD_GEOMETRY_AXI, 1e-2, 0.1, 0.0, 90.0);

  against_reference(1e-10, 1.0, 1e-12);
  against_reference(1e-10, 1.0, 0.0);
  against_reference(1.0, 0.1, 1e-9);
  return check_summary();
}
