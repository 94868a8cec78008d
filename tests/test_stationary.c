/* test_stationary.c: the reported state against the free energy it must
 * minimise, an independent route to theta (doc/model.md: minimising
 * F_el + F_S + F_gamma at fixed drop volume yields the Neumann conditions).
 *
 * The energy.  A drop of half-width R (radius, axisymmetric) and angle
 * theta on the solid, lengths in units of R0, rho = R/R0; in units of R the
 * scene is S = S0/rho, A = A0/rho, energies in units gamma R (gamma R^2)
 * times rho (rho^2).  Over a flat reference solid wetted by nothing,
 *     E(rho) = rho^d [F_el + F_S + F_gamma + w (G_SL - G_SV)],
 * d = 1, w = 2 (the wet length) in 2D; d = 2, w = pi (the wet area) axi;
 * G_SL - G_SV = -cos(theta_Y) (scene.c), so the last term is -w cos(theta_Y).
 * The volume rho^2 area = V (rho^3 volume = V) is held with
 *     area = cap(theta) + 2 h(1) - Int_{-1}^{1} h     (doc/model.md),
 * and for each rho the solid is relaxed: the linear solve at S0/rho gives
 * h = sin(theta) h1, so area(theta) = cap(theta) + sin(theta) a1 and
 * F_el = sin^2(theta) F_el1 with a1, F_el1 of that solve; theta(rho) is the
 * root of the volume condition.  The relaxed solid p = sin(theta) f +
 * (G h')' is the stationary point in h of F_el + F_S - lambda area with the
 * Laplace pressure lambda = sin(theta) (2 sin(theta) axi) -- which is also
 * what the theta-derivative of F_gamma - lambda cap(theta) = 0 gives -- only
 * when F_S is the quadratic form consistent with that equation,
 *     F_Sq = (1/2) Int G(x) h'^2 dx          (axi: pi Int G h'^2 r dr),
 * so F_Sq, not the exact root, is the energy of the linear model.  By the
 * envelope theorem dE/drho at the reported state is then the partial
 * derivative along the dilation of the configuration (h and theta fixed in
 * units of R):
 *     dE/drho = 2 F_el + F_Sq + F_gamma - 2 cos(theta_Y) - 2 sin(theta) area
 * in 2D (F_el carries the extra rho of 1/S; axi: 3 F_el + 2 (F_Sq + F_gamma)
 * - 2 pi cos(theta_Y) - 6 sin(theta) volume), and for a Dirac contact line
 * (A = 0) it works out to a contact-line balance with the slopes
 * t_SL = tan(theta_SL), t_SV = tan(theta_SV):
 *     dE/drho = 2 [cos(theta) - G_SV (1 - t_SV^2/2) + G_SL (1 - t_SL^2/2)]
 * (2 pi [...] axi): the linear model's energy is stationary exactly at the
 * Neumann condition with the cosines to second order in the slopes.  The
 * library reports the state of cos(theta) = G_SV cos(theta_SV) -
 * G_SL cos(theta_SL) with the exact cosines (doc/model.md), so its state is
 * stationary only up to the quartic terms: there dE/drho must be
 *     2 [G_SV (cos(theta_SV) - 1 + t_SV^2/2) - G_SL (cos(theta_SL) - 1 + t_SL^2/2)]
 *   = (3/4) (G_SV t_SV^4 - G_SL t_SL^4) + O(t^6),   G t^4 ~ c^3 (t ~ c sin(theta)),
 * a number of the reported slopes alone, while the left side is the
 * energy of neighbouring states and knows nothing of the Neumann condition.
 * Checked here, with dE/drho by central differences of E(rho) over five
 * relaxed solves (rho = 1 +- delta, 1 +- 2 delta), Richardson-extrapolated:
 *  - the difference quotient converges like delta^2;
 *  - dE/drho equals that quartic remainder, to 1e-8 of the terms' own
 *    derivatives (measured 1e-10 or better), in 2D and axisymmetric, with
 *    equal and unequal tensions;
 *  - |dE/drho| falls like c^3 (measured order 2.85 from c = 0.2 to 0.1,
 *    2.93 from 0.1 to 0.05), the terms' derivatives like c^0.7.
 * --nonlinear uses the exact root and the exact Neumann conditions, so its
 * state must be stationary outright: the dilation derivative above with
 * the exact-root F_S (the Newton solve is the stationary point of that
 * energy) vanishes, to 1e-9 of the terms (measured 1e-15 at tol 1e-8,
 * 1e-10 at tol 1e-5 where it runs here, 2e-9 at tol 1e-3: it converges
 * with the solve, it is no identity of the discretisation).
 * A > 0: the Neumann condition is read at the slope extrema, a few A from
 * the contact line, and the Gaussian line force is not a sharp contact
 * line's energy: the nonlinear state is stationary to about 0.7 A ln(1/A)
 * (measured 4.8e-3, 6.6e-4, 8.5e-5 at A = 1e-3, 1e-4, 1e-5), the linear
 * one misses its quartic remainder by about 0.1 A ln(1/A) (8.9e-5 at
 * A = 1e-4, order 0.93 to 1e-5); asserted for both: the order in A over
 * 1e-4 .. 1e-5 is between 0.75 and 1.05, and the deviation (nonlinear:
 * relative to the terms; linear: absolute) is below A ln(1/A). */
#include <stdlib.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"
#include "check.h"

#define DEG (180.0 / M_PI)

/* the drop's cap (area or volume) and liquid arc for the unit chord */
static double cap(int axi, double t)
{
  double s = sin(t), c = cos(t);
  return axi ? M_PI * (1 - c) * (1 - c) * (2 + c) / (3 * s * s * s) : (t - s * c) / (s * s);
}
static double dcap(int axi, double t)
{
  double s = sin(t), c = cos(t);
  return axi ? M_PI / (1 + c) / (1 + c) : 2.0 * (s - c * t) / (s * s * s);
}
static double arc(int axi, double t)
{
  double s = sin(t);
  return axi ? 2.0 * M_PI * (1 - cos(t)) / (s * s) : 2.0 * t / s;
}

/* one relaxed solid per unit sin(theta): F_el1, a1, F_Sq1 */
struct relaxed { double Fel1, a1, FSq1, theta; sd_result r; int status; };

static struct relaxed relax(const sd_scene *sc)
{
  struct relaxed q;
  memset(&q, 0, sizeof q);
  sd_solution *sol;
  sd_mesh *m;
  int axi = sc->geometry == SD_GEOMETRY_AXI;
  q.status = sd_solve_scene_keep(sc, &q.r, &sol, &m);
  if (q.status != SD_SUCCESS || !sol)
    return q;
  double s = sin(q.r.theta), Gw, Gd, f = 0.0;
  sd_scene_tensions(sc, &Gw, &Gd);
  for (size_t i = 0; i < m->n; i++) {
    double d = sd_solution_slope(sol, m->u[i]), G = m->u[i] < 0.0 ? Gw : Gd;
    f += m->w[i] * G * d * d * (axi ? M_PI * (1.0 + m->u[i]) : 1.0);
  }
  q.theta = q.r.theta;
  q.Fel1 = q.r.F_el / (s * s);
  q.a1 = ((axi ? q.r.volume : q.r.area) - cap(axi, q.theta)) / s;
  q.FSq1 = f;
  sd_solution_free(sol);
  sd_mesh_free(m);
  return q;
}

struct stationarity { double dE, dE1, dE2, scale, predicted; int ok; sd_result r; };

/* E(rho) over the relaxed family at fixed volume; its derivative at rho = 1 */
static struct stationarity linear_family(sd_scene sc, double delta)
{
  struct stationarity out;
  memset(&out, 0, sizeof out);
  out.ok = 1;
  int axi = sc.geometry == SD_GEOMETRY_AXI, d = axi ? 2 : 1, pw = axi ? 3 : 2;
  double cy = sc.young_deg == 90.0 ? 0.0 : cos(sc.young_deg / DEG), wet = axi ? M_PI : 2.0;
  double rho[5] = {1 - 2 * delta, 1 - delta, 1, 1 + delta, 1 + 2 * delta}, E[5], T[5][4];
  double V = NAN;
  for (int k = 2, n = 0; n < 5; n++, k = (k + 1) % 5) { /* rho = 1 first: V */
    sd_scene s = sc;
    s.softness = sc.softness / rho[k];
    s.width = sc.width / rho[k];
    struct relaxed q = relax(&s);
    if (q.status != SD_SUCCESS) {
      out.ok = 0;
      return out;
    }
    double t = q.theta, rp = pow(rho[k], pw);
    if (k == 2) {
      V = axi ? q.r.volume : q.r.area;
      out.r = q.r;
    }
    for (int it = 0; it < 60; it++) { /* Newton on rho^pw (cap + sin a1) = V */
      double f = rp * (cap(axi, t) + sin(t) * q.a1) - V;
      double dt = -f / (rp * (dcap(axi, t) + cos(t) * q.a1));
      t += dt;
      if (fabs(dt) < 1e-15)
        break;
    }
    double sn = sin(t), sc_ = pow(rho[k], d);
    T[k][0] = sc_ * sn * sn * q.Fel1;
    T[k][1] = sc_ * sn * sn * q.FSq1;
    T[k][2] = sc_ * arc(axi, t);
    T[k][3] = -sc_ * wet * cy;
    E[k] = T[k][0] + T[k][1] + T[k][2] + T[k][3];
  }
  out.dE1 = (E[3] - E[1]) / (2 * delta);
  out.dE2 = (E[4] - E[0]) / (4 * delta);
  out.dE = (4 * out.dE1 - out.dE2) / 3;
  out.scale = 0.0;
  for (int j = 0; j < 4; j++)
    out.scale = fmax(out.scale, fabs((T[3][j] - T[1][j]) / (2 * delta)));
  double Gw, Gd;
  sd_scene_tensions(&sc, &Gw, &Gd);
  /* the quartic remainder of the cosines at the reported slopes alone: what
   * dE/drho must be if cos(theta) = G_SV cos(theta_SV) - G_SL cos(theta_SL)
   * holds (the identity below with cos(theta) replaced by it) */
  double a = tan(out.r.theta_sv), b = tan(out.r.theta_sl);
  out.predicted = (axi ? 2 * M_PI : 2.0) * (Gd * (cos(out.r.theta_sv) - 1 + 0.5 * a * a) -
                                            Gw * (cos(out.r.theta_sl) - 1 + 0.5 * b * b));
  return out;
}

static double linear_case(sd_geometry g, double S, double c, double young, double tol)
{
  sd_scene sc = test_scene(g, S, c, 0.0, tol);
  sc.young_deg = young;
  const char *gn = g == SD_GEOMETRY_AXI ? "axi" : "2D";
  struct stationarity st = linear_family(sc, 1e-3);
  check_true(st.ok, "%s S=%g c=%g theta_Y=%g: the five relaxed solves at tol %g succeed", gn, S, c,
             young, tol);
  if (!st.ok)
    return NAN;
  /* delta^2: against the predicted derivative the quotient of step 2 delta
   * is off 4 times as much as the one of step delta */
  double q = (st.dE2 - st.predicted) / (st.dE1 - st.predicted);
  check_close(q, 4.0, 0, 0.2, "%s S=%g c=%g theta_Y=%g: dE/drho %.6e (delta = 1e-3), %.6e (2 delta): "
              "errors in the ratio 4 of O(delta^2)", gn, S, c, young, st.dE1, st.dE2);
  check_close(st.dE, st.predicted, 0, 1e-8 * st.scale,
              "%s S=%g c=%g theta_Y=%g: dE/drho of the relaxed family = the quartic remainder of "
              "the Neumann cosines at the reported slopes (terms' derivatives up to %.2e)", gn, S, c, young, st.scale);
  printf("      stationarity: |dE/drho| = %.3e, %.2e of the terms' derivatives\n", fabs(st.dE),
         fabs(st.dE) / st.scale);
  return fabs(st.dE);
}

/* the dilation derivative of the exact-root energy at a reported state */
static double dilation(const sd_scene *sc, const sd_result *r, double *scale)
{
  int axi = sc->geometry == SD_GEOMETRY_AXI;
  double cy = sc->young_deg == 90.0 ? 0.0 : cos(sc->young_deg / DEG), s = sin(r->theta);
  double t[5];
  if (axi) {
    t[0] = 3 * r->F_el; t[1] = 2 * r->F_S; t[2] = 2 * r->F_gamma;
    t[3] = -2 * M_PI * cy; t[4] = -6 * s * r->volume;
  } else {
    t[0] = 2 * r->F_el; t[1] = r->F_S; t[2] = r->F_gamma;
    t[3] = -2 * cy; t[4] = -2 * s * r->area;
  }
  *scale = 0.0;
  for (int j = 0; j < 5; j++)
    *scale = fmax(*scale, fabs(t[j]));
  return t[0] + t[1] + t[2] + t[3] + t[4];
}

static double nonlinear_case(sd_geometry g, double S, double c, double A, double young, int dirac)
{
  /* A = 0 at tol 1e-5 (the residual was 1e-10 there, 1e-15 at 1e-8) */
  sd_scene sc = test_scene(g, S, c, A, dirac ? 1e-5 : 1e-6);
  sc.young_deg = young;
  sc.nonlinear = 1;
  sd_result r;
  int st = sd_solve_scene(&sc, &r);
  const char *gn = g == SD_GEOMETRY_AXI ? "axi" : "2D";
  check_true(st == SD_SUCCESS || st == SD_ETOL, "nonlinear %s S=%g c=%g A=%g theta_Y=%g: status %d, estimate %.1e",
             gn, S, c, A, young, st, r.error_estimate);
  double scale, dE = dilation(&sc, &r, &scale);
  if (dirac)
    check_close(dE, 0.0, 0, 1e-9 * scale,
                "nonlinear %s S=%g c=%g A=0 theta_Y=%g: dE/drho of the exact-root energy vanishes "
                "(terms up to %.2e)", gn, S, c, young, scale);
  return fabs(dE) / scale;
}

int main(void)
{
  /* the linear model: the identity, in both geometries and with unequal tensions */
  linear_case(SD_GEOMETRY_2D, 1e-2, 0.3, 90.0, 1e-8);
  linear_case(SD_GEOMETRY_2D, 1.0, 0.1, 60.0, 1e-10);
  linear_case(SD_GEOMETRY_AXI, 1.0, 0.1, 90.0, 1e-8);
  /* and its order in c */
  double d[3], cs[3] = {0.2, 0.1, 0.05};
  for (int i = 0; i < 3; i++)
    d[i] = linear_case(SD_GEOMETRY_2D, 1.0, cs[i], 90.0, 1e-8);
  double p1 = log(d[0] / d[1]) / log(2.0), p2 = log(d[1] / d[2]) / log(2.0);
  check_true(p1 > 2.6 && p1 < 3.2 && p2 > 2.75 && p2 < 3.2 && p2 > p1 - 0.05,
             "linear model: |dE/drho| at the reported state falls like c^3 (G t^4): orders %.2f "
             "(c = 0.2 -> 0.1), %.2f (0.1 -> 0.05)", p1, p2);
  /* A > 0, linear: the same comparison is off by about A ln(1/A) (the
   * angles are read at the slope extrema of a spread line force) */
  {
    double dev[2], As[2] = {1e-4, 1e-5};
    for (int i = 0; i < 2; i++) {
      sd_scene sa = test_scene(SD_GEOMETRY_2D, 1.0, 0.1, As[i], 1e-8);
      struct stationarity st = linear_family(sa, 1e-3);
      check_true(st.ok, "2D S=1 c=0.1 A=%g: the five relaxed solves succeed", As[i]);
      dev[i] = fabs(st.dE - st.predicted);
    }
    double p = log10(dev[0] / dev[1]);
    check_true(p > 0.75 && p < 1.05 && dev[0] < 1e-4 * log(1e4) && dev[1] < 1e-5 * log(1e5),
               "linear, A > 0: dE/drho off the quartic remainder by O(A ln 1/A): %.2e, %.2e at "
               "A = 1e-4, 1e-5 (order %.2f)", dev[0], dev[1], p);
  }
  /* --nonlinear: stationary outright at a Dirac contact line */
  nonlinear_case(SD_GEOMETRY_2D, 1.0, 0.5, 0.0, 90.0, 1);
  nonlinear_case(SD_GEOMETRY_2D, 1.0, 1.0, 0.0, 90.0, 1);
  nonlinear_case(SD_GEOMETRY_2D, 1.0, 0.5, 0.0, 60.0, 1);
  nonlinear_case(SD_GEOMETRY_AXI, 1.0, 0.5, 0.0, 60.0, 1);
  /* A > 0: to about A ln(1/A) */
  double e4 = nonlinear_case(SD_GEOMETRY_2D, 1.0, 0.5, 1e-4, 90.0, 0);
  double e5 = nonlinear_case(SD_GEOMETRY_2D, 1.0, 0.5, 1e-5, 90.0, 0);
  double pA = log10(e4 / e5);
  check_true(pA > 0.75 && pA < 1.05 && e4 < 1e-4 * log(1e4) && e5 < 1e-5 * log(1e5),
             "nonlinear, A > 0: stationary to O(A ln 1/A): %.2e, %.2e of the terms at A = 1e-4, "
             "1e-5 (order %.2f)", e4, e5, pA);
  return check_summary();
}
