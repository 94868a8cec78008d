/* internal.h: the library's internals, shared between its modules and
 * used by the command line (src/cli/), the tests and the benchmarks; not
 * installed (the public interface is softdrop.h).  The layers below and
 * above have their own headers: util.h and dense.h (included here), and
 * assemble.h and compress.h, which include this one. */
#ifndef SD_INTERNAL_H
#define SD_INTERNAL_H
#include <stddef.h>
#include "softdrop.h"
#include "util.h"
#include "dense.h"

/* ---- moved from softdrop.h: the solver's internals (not installed) */

/* Solid tensions over gamma on the wet and dry sides: gamma_s/gamma = 1/c
 * on average, gamma_SV - gamma_SL = gamma cos(young) (doc/model.md, Beyond). */
void sd_scene_tensions(const sd_scene *scene, double *G_wet, double *G_dry);
/* Checks that the combination of options is implemented (--method fft is
 * 2D, equal solid tensions, linear and at fixed R); on failure writes a
 * one-line message into msg and returns SD_ENOTIMPL. */
int sd_scene_supported(const sd_scene *scene, char *msg, size_t msglen);

/* ---- panel rule: Gauss-Legendre nodes of one order with the Legendre
 * projection that turns node values into coefficients. */
typedef struct {
  size_t order;
  double *t, *w; /* nodes and weights on [-1, 1] */
  double *proj;  /* proj[k*order + m]: coefficient k from node value m */
  double *bary;  /* barycentric weights of the nodes (Lagrange basis) */
  double far_gap; /* targets at least this many half-lengths off the panel
                     take the plain rule (kernel.c) */
} sd_rule;

sd_rule *sd_rule_alloc(size_t order);
void sd_rule_free(sd_rule *rule);

/* ---- mesh: panels on x >= 0 (2D symmetry), node positions stored as
 * offsets u = x - 1 from the contact line. */
typedef struct {
  int order;        /* Gauss-Legendre points on a panel that matters fully */
  int min_order;    /* fewest points on a panel of small weight */
  double ratio;     /* geometric grading ratio near the contact line */
  double far_ratio; /* grading ratio far from the drop */
  double inner;     /* smallest panel (A = 0), in units of the inner scale */
  double extent;    /* truncation, in units of max(1, 3 S G / 2) */
  double step_panel; /* smallest core panel at the pressure step (A > 0) */
  double young_inner; /* grading depth at the contact line, unequal tensions */
  double layer_decays; /* a layer's extent, in its traction's decay lengths */
} sd_mesh_params;

#define SD_MAX_ORDER 40

typedef struct {
  size_t npanels, order, n; /* order: the largest panel order; n unknowns */
  double *ua, *ub;          /* panel ends, offsets from the contact line */
  double *u, *w;            /* nodes (offsets) and quadrature weights */
  size_t *start;            /* panel j holds nodes start[j] .. start[j+1]-1 */
  const sd_rule **prule;    /* the rule of each panel */
  sd_rule *rules[SD_MAX_ORDER + 1]; /* by order; owned unless borrowed */
  unsigned long long borrowed; /* bit o: rules[o] belongs to a donor mesh */
  double levels_end; /* compress.c's graded levels end at or below this
                      * offset (0: at 1/2; a 2D thin film's panels cut to
                      * the layer's scale end them sooner, mesh.c) */
} sd_mesh;

/* Mesh parameters that aim at relative accuracy tol. */
void sd_mesh_params_for_tol(double tol, sd_mesh_params *params);
sd_mesh *sd_mesh_alloc(const sd_scene *scene, const sd_mesh_params *params);
/* a mesh from given panels and orders (panels in increasing u) */
sd_mesh *sd_mesh_alloc_panels(size_t npanels, const double *ua,
                              const double *ub, const int *order);
void sd_mesh_free(sd_mesh *mesh);
/* the same, with the rules of donor (which must outlive the mesh) */
sd_mesh *sd_mesh_alloc_like(const sd_mesh *donor, size_t npanels,
                            const double *ua, const double *ub, const int *order);
/* the same panels and orders with new ends (increasing u) */
int sd_mesh_set_panels(sd_mesh *mesh, const double *ua, const double *ub);

/* ---- kernel: product-integration weights of one panel for one target X
 * (an offset from the contact line, anywhere on the line). */
typedef struct sd_kernel_workspace sd_kernel_workspace;
sd_kernel_workspace *sd_kernel_workspace_alloc(size_t order);
void sd_kernel_workspace_free(sd_kernel_workspace *ws);
/* weights c[m], l[m] with  Integral_panel p(y)/(X-y) dy = sum c[m] p[m]  and
 * Integral_panel p(y) ln|X-y| dy = sum l[m] p[m]; either may be NULL. */
void sd_kernel_panel_weights(const sd_mesh *mesh, size_t panel, double X,
                             double *c, double *l, sd_kernel_workspace *ws);

/* ---- ring: the axisymmetric ring-load kernel (ring.c).  G(r, s) and
 * dG/dr per unit S, with d = r - s given (from offsets) to keep its digits */
void sd_ring_kernel(double r, double s, double d, double *G, double *dG);
/* weights with Integral_panel dG/dr(r, y) p(y) dy = sum dg[m] p[m] and
 * Integral_panel G(r, y) p(y) dy = sum g[m] p[m] at r = 1 + X; either may be NULL */
void sd_ring_panel_weights(const sd_mesh *mesh, size_t panel, double X,
                           double *dg, double *g, sd_kernel_workspace *ws);
/* the ring kernel less the 2D line kernel: G + (3/2pi) ln|d| and
 * dG/dr + (3/2pi)/d, log singular at most */
void sd_ring_less_line(double r, double s, double d, double *Gd, double *Dd);

/* split-off log singularity of a Dirac contact line (singular.c) */
typedef struct { double alpha, b; } sd_singular;

/* the floating lens of the Dirac line forces, split off the traction of a
 * soft solid (lens.c): on when k = 3 S G_wet / 2 >= SD_LENS_MIN_K */
#define SD_LENS_MIN_K 1.0
#define SD_LENS_OFFSET_K 300.0 /* k from which the far field fixes the heights' constant */
typedef struct {
  int on, axi;
  double c_wet, c_dry; /* 1/G on the wet and the dry side */
  double width;
  double coef;  /* 2 c_wet / (3 pi S) = 1/(pi k_wet) */
  double S;
  double x_trunc; /* where the mesh ends: the traction is cut there */
  double tail;    /* 1 + 3 A^2 / 2: the far traction's factor */
  double pole_1;  /* A > 0: a constant of the Gaussian's part */
  /* A > 0 (2D): the Gaussian's part's integrals (lens.c; F Dawson's
   * integral): on each unit interval [n, n+1] of v < 20 the Chebyshev
   * series of Int_n^v of F - 1/(2v) (ipole, n >= 1), v F - 1/2 (imom) and F
   * (ifn, n = 0); and their sums between the integers, far[n] = Int_n^20
   * (F - 1/(2v)) + the tail beyond, mom[n] = Int_0^n (v F - 1/2) for n < 5
   * and Int_n^20 (v F - 1/2) + the tail for n > 5 */
#define SD_LENS_CHEB 24
  double far[21], mom[21];
  double ipole[20][SD_LENS_CHEB + 1], imom[20][SD_LENS_CHEB + 1], ifn[SD_LENS_CHEB + 1];
  void *gl;       /* axisymmetric: the Gauss-Legendre table of the far field (sd_lens_free) */
  int failed;     /* allocation failed */
} sd_lens;

/* ---- solution: the traction per unit sin(theta), p1 = p / sin(theta),
 * and what is read from it. */
typedef struct {
  const sd_mesh *mesh; /* not owned */
  sd_geometry geometry; /* axisymmetric: P holds Q = Int_0^r p s ds */
  double softness, gamma_ratio, width;
  double thickness;     /* the layer's T (INFINITY: the half-space) */
  double G_wet, G_dry;  /* solid tensions over gamma under the drop and outside */
  sd_singular sing;    /* p1 = sing.alpha sigma + (smooth part at the nodes) */
  sd_lens lens;        /* when on, p1 = p0 (the lens) + sing.alpha sigma + smooth part */
  double height_offset; /* lens on: the free constant of the heights, fixed by the far field */
  double *p;           /* smooth part of p1 at the nodes */
  double *P;           /* running integral of the smooth part at panel starts */
  double rcond;        /* reciprocal condition estimate after equilibration */
  double *last_correction; /* the last refinement correction of p and alpha
                          (N + 1): what the rounding of the solve cost */
  size_t nonzeros;     /* entries kept in the factored matrix (dense: N^2) */
  int refinements;     /* sparse path: refinement steps against the full matrix */
  size_t unknowns;     /* of the solved system (compressed: fewer than the nodes) */
  int nonlinear;       /* --nonlinear: p depends on theta; p1 = p / sin_theta */
  sd_assembly assembly; /* of the solved system: dense or sparse */
  double sin_theta;    /* the sin(theta) of that solve */
} sd_solution;

sd_solution *sd_solution_alloc(const sd_mesh *mesh);
void sd_solution_free(sd_solution *sol);


/* Assemble P + (3 S G / 2) Hilb[p] = F, factor (LAPACK LU with
 * equilibration) and solve, in ws (NULL: a temporary one); the time of
 * the assembly and of the factorization added to stats (may be NULL). */
int sd_solve_linear(const sd_scene *scene, sd_solution *sol,
                    sd_system_workspace *ws, sd_stats *stats);

double sd_line_force_cumulative(double u, double width); /* F(x), x = 1 + u */
double sd_line_force(double u, double width);            /* f(x) */
/* axisymmetric: f(r) = g(r-1) - 2 1{r<1} and Int_0^r f s ds at r = 1 + u */
double sd_line_force_axi(double u, double width);
double sd_line_force_cumulative_axi(double u, double width);
/* h1'(x) and h1(x) = h(x)/sin(theta) at x = 1 + u */
double sd_solution_slope(const sd_solution *sol, double u);
double sd_solution_height(const sd_solution *sol, double u,
                          sd_kernel_workspace *ws);
/* Extreme slopes per unit sin(theta): m_wet = max h1' on [0,1],
 * m_dry = min h1' on [1, inf), and where they sit (offsets). */
int sd_contact_slopes(const sd_solution *sol, double *m_wet, double *u_wet,
                      double *m_dry, double *u_dry);
/* the same on the panels at and next to *u_wet, *u_dry (given on entry):
 * for a traction that differs by its rounding only */
int sd_contact_slopes_near(const sd_solution *sol, double *m_wet, double *u_wet,
                           double *m_dry, double *u_dry);

/* ---- nonlinear: the exact solid-tension term (nonlinear.c).  Newton's
 * method on the traction inside a secant iteration on theta; A > 0. */
#define SD_NEWTON_HISTORY 40
typedef struct {
  int iterations;  /* Newton steps of the first solve (from the linear one) */
  int total;       /* Newton steps over the whole theta iteration */
  double history[SD_NEWTON_HISTORY]; /* residual norms of the first solve */
} sd_newton_report;
int sd_solve_nonlinear(const sd_scene *scene, sd_solution *sol,
                       sd_system_workspace *ws, double *theta,
                       sd_newton_report *report, sd_stats *stats);

/* ---- angles: the horizontal Neumann condition for theta */
int sd_theta_solve(double gamma_ratio, double m_wet, double m_dry,
                   double *theta);
/* the same with unequal tensions: cos theta = G_dry cos theta_SV - G_wet cos theta_SL */
int sd_theta_solve_tensions(double G_wet, double G_dry, double m_wet,
                            double m_dry, double *theta);

/* The drop of fixed volume: softness and width of the scene are S0 =
 * gamma/(E R0) and a/R0; the result is the scene at the R found (the
 * scene's fixed_volume flag is implied). */
/* the address space left under an address-space limit (ulimit -v), in
 * bytes; 1e300 without one (memory.c) */
double sd_address_headroom(void);
int sd_solve_fixed_volume(const sd_scene *scene, sd_result *result);
/* the same, keeping the solution of the drop found (lengths in units of R;
 * the caller frees both) */
int sd_solve_fixed_volume_keep(const sd_scene *scene, sd_result *result,
                               sd_solution **sol, sd_mesh **mesh);

/* largest difference between two results among h0, h1 (relative) and the
 * angles theta, theta_SL, theta_SV, epsilon (absolute, radians): the measure
 * of error_estimate (doc/interface.md) */
/* thickness finite: h0 relative to the larger height (a layer) */
double sd_result_distance(const sd_result *a, const sd_result *b, double thickness);

/* The same, keeping the reported solution, its mesh and rule for profiles
 * (the caller frees both; NULL for a rigid solid); SD_ENOTIMPL for
 * --method fft, whose solution is a grid. */
int sd_solve_scene_keep(const sd_scene *scene, sd_result *result,
                        sd_solution **sol, sd_mesh **mesh);

/* Solve on one given mesh (no error estimate); also returns the solution
 * when sol_out is not NULL (caller frees it and the mesh stays alive). */
/* What the rounding of the linear solve costs the numbers of res, read
 * from sol (the result's ferr; sd_solve_on_mesh leaves it 0) */
double sd_rounding_error(const sd_scene *scene, sd_solution *sol,
                         const sd_result *res);
int sd_solve_on_mesh(const sd_scene *scene, const sd_mesh *mesh,
                     sd_result *result, sd_solution **sol_out,
                     sd_system_workspace *ws);

/* Profile: nx points x >= 0 chosen to show the ridge (log-spaced in |x-1|);
 * writes x, h, h', H (NaN-free: H is 0 outside |x| <= 1 and flagged). */
typedef struct {
  size_t n;
  double *x, *u, *h, *dh, *H; /* u = x - 1, the points as computed */
  int *wet; /* 1 where |x| <= 1 */
} sd_profile;

/* the points (out to far, at most 1e4, finest near x = 1 for width A and
 * k = 3 S G / 2), wet flags and liquid arc; h, h' zero (a rigid solid's) */
sd_profile *sd_profile_points(double A, double k, double far, double theta,
                              double h1_value);
/* the points of sd_profile_points with the real-space solution's h, h'
 * (sol NULL: the rigid solid, flat) */
sd_profile *sd_profile_alloc(const sd_solution *sol, double theta,
                             double h1_value);
void sd_profile_free(sd_profile *prof);

/* ---- layer: a finite incompressible layer of thickness T bonded to a
 * rigid base, shear-free at its top (layer.c, doc/model.md): the
 * half-space symbol 3/(2|q|) times R(|q| T), R(u) = (sinh 2u - 2u) /
 * (cosh 2u + 2u^2 + 1); R(0) = 0, R(inf) = 1, NaN for u < 0 */
double sd_layer_symbol(double u);
/* R(|q| T), 1 for the half-space (T infinite) */
double sd_layer_factor(double q, double thickness);
/* The layer in real space.  Height at x per unit normal line load at 0
 * (the units of solution.c's kernel, whose half-space Green's function is
 * -(3/2pi) ln|x|): g_T(x) = g_1(x/T) = -(3/2pi) ln|x| + r_T(x), with the
 * smooth even remainder
 *     r_T(x) = (3/2pi) ln T + sigma(x/T),
 * so that solution.c's h1(x) = S (3/2pi) Int p1(y) (ln 1/|x-y| + ln 1/|x+y|) dy
 * gains S Int p1(y) (r_T(x-y) + r_T(x+y)) dy on a layer, and its slope
 * S Int p1(y) (r_T'(x-y) + r_T'(x+y)) dy, r_T'(x) = sigma'(x/T)/T.  In
 * assemble.c's rows P + k Hilb[p] = F (k = 3 S G/2, Hilb[p] = (1/pi) Int p(y)
 * (1/(x-y) + 1/(x+y)) dy, i.e. G h1' = P - F with the Cauchy kernel
 * -(3/2pi)/(x-y) of the slope), the layer's rows read
 *     P + k Hilb[p] - (2k/3) Int p(y) (r_T'(x-y) + r_T'(x+y)) dy = F.
 * sigma(0) = -0.4662, sigma ~ (3/2pi) ln xi - 0.1979 exp(-0.7391 xi) for
 * large xi (cos y0 = y0).  About 1e-16 absolute, 22-50 ns a call. */
/* sigma(xi), even; NaN for NaN */
double sd_layer_sigma(double xi);
/* sigma'(xi), odd */
double sd_layer_sigma_slope(double xi);
/* g_1(xi) = -(3/2pi) ln|xi| + sigma(xi), the layer's Green's function at
 * T = 1 (+inf at 0) */
double sd_layer_green(double xi);
/* g_1'(xi), odd (infinite at 0) */
double sd_layer_green_slope(double xi);
/* r_T(x), 0 for T infinite, NaN for T <= 0 */
double sd_layer_remainder(double x, double thickness);
/* r_T'(x) = d r_T / dx, odd in x, 0 for T infinite */
double sd_layer_remainder_slope(double x, double thickness);
/* The layer's whole kernel against a panel (layer_panel.c): for the
 * Lagrange basis l_m of panel j and a target offset Z,
 *     wg[m] = Int l_m(u) g_T(Z - u) du,  wgd[m] = Int l_m(u) g_T'(Z - u) du
 * (either may be NULL; g_T' the Cauchy principal value at u = Z), without
 * cancellation between the half-space's part and the remainder; SD_EINVAL
 * unless T > 0 finite and Z finite.  The workspace holds the pieces' rule;
 * ws is the half-space kernel's. */
typedef struct sd_layer_panel sd_layer_panel;
sd_layer_panel *sd_layer_panel_alloc(void);
void sd_layer_panel_free(sd_layer_panel *w);
int sd_layer_panel_weights(const sd_mesh *mesh, size_t panel, double Z, double thickness,
                           double *wg, double *wgd, sd_kernel_workspace *ws,
                           sd_layer_panel *w);
/* the distance from a target beyond which the layer's whole kernel
 * (half-space plus remainder) is dropped, for k = 3 S G / 2: below 1e-17
 * of a row or a height */
double sd_layer_reach(double thickness, double k);
/* the distance from Z to panel j (0 inside) */
double sd_layer_panel_gap(const sd_mesh *mesh, size_t panel, double Z);
/* the split-off singular traction's transforms by the layer's remainder,
 * per unit alpha (2D): *value = Int_0^inf sigma(y) (r_T(x - y) + r_T(x +
 * y)) dy, *slope the same with r_T' (either may be NULL), x = 1 + X, by a
 * composite Gauss rule (its rule kept in w); SD_ENOMEM, SD_ENAN */
int sd_layer_singular(const sd_singular *sg, double X, double thickness, double *value,
                      double *slope, sd_layer_panel *w);
/* a composite Gauss rule's pieces: [a, c] bisected until a rule of
 * polynomial degree m reaches e^-46 (its Bernstein ellipse) for every pole
 * (a singularity at at + i off), or the pieces are minlen short; fn(ctx,
 * a, c) on each piece, left to right; returns how many pieces stopped at
 * minlen unconverged */
typedef struct { double at, off; } sd_layer_pole;
/* whether that rule on [a, b] reaches e^-46 for a singularity at Z + i off */
/* the order of the Gauss rule that the split-off singular traction's layer
 * transforms bisect with (2D: layer_panel.c, axisymmetric: layer_ring.c) */
#define SD_LAYER_SINGULAR_ORDER 20
int sd_layer_converges(double a, double b, double Z, double off, size_t m);
typedef void (*sd_layer_piece_fn)(void *ctx, double a, double c);
int sd_layer_bisect(double a, double c, const sd_layer_pole *poles, int npoles, size_t m,
                    double minlen, sd_layer_piece_fn fn, void *ctx);
/* The axisymmetric ring kernel on a layer (ring.c's G = (3 s/(pi (r+s)))
 * K(m) per unit ring load and unit S, = (3/2) s Int_0^inf J0(kr) J0(ks) dk):
 *     G_T(r, s) = (3/2) s Int_0^inf R(kT) J0(kr) J0(ks) dk = G(r, s) + D_T(r, s),
 *     D_T(r, s) = -(3/2) (s/T) Int_0^inf (1 - R(u)) J0(u r/T) J0(u s/T) du,
 * D_T smooth in r and s (G_T(r, s) = (s/T) Gamma(r/T, s/T)).  A point
 * evaluation by quadrature (its cost grows like (r + s)/T: about 0.4 ms at
 * r + s = 4 T), with the workspace of the Gauss rule: */
typedef struct sd_layer_ring sd_layer_ring;
sd_layer_ring *sd_layer_ring_alloc(void);
void sd_layer_ring_free(sd_layer_ring *w);
/* D_T(r, s) and dD_T/dr (either may be NULL), 0 for T infinite;
 * SD_EINVAL unless r, s >= 0 finite and T > 0 */
int sd_layer_ring_remainder(const sd_layer_ring *w, double r, double s, double thickness,
                            double *D, double *dD);
/* sum c_k T_k(z) of a Chebyshev table (Clenshaw), |z| <= 1 */
double sd_layer_chebyshev(const double *c, int n, double z);
/* two such sums at the same z at once */
void sd_layer_chebyshev2(const double *a, int na, const double *b, int nb, double z,
                         double *va, double *vb);

/* The same fast (layer_ring.c), from the layer's point load: D_T is the
 * ring integral (s/T) Int_0^2pi gamma(d/T) dphi, d^2 = r^2 + s^2 - 2 r s
 * cos phi, of the change of the half-space's point kernel (3/4pi)/xi,
 *     gamma(xi) = -(3/4pi) Int_0^inf (1 - R(u)) J0(u xi) du,
 * even, gamma(0) = -0.4226, gamma + (3/4pi)/xi -> -0.04656 K0(0.7391 xi)
 * for large xi.  About 1e-16 absolute. */
double sd_layer_point(double xi);
/* gamma'(xi), odd */
double sd_layer_point_slope(double xi);
/* the workspace of the fast ring kernel and its panel weights */
typedef struct sd_layer_ring_panel sd_layer_ring_panel;
sd_layer_ring_panel *sd_layer_ring_panel_alloc(void);
void sd_layer_ring_panel_free(sd_layer_ring_panel *w);
/* D_T(r, s) and dD_T/dr (either may be NULL) with d = r - s given (from
 * offsets, to keep its digits); 0 for T infinite, -G and -dG/dr exactly
 * where |d| >= 50 T; SD_EINVAL unless r, s >= 0 finite and T > 0 */
int sd_layer_ring_point(const sd_layer_ring_panel *w, double r, double s, double d,
                        double thickness, double *D, double *dD);
/* Weights of panel j for the target r = 1 + X:
 *     Int_panel D_T(r, y) p(y) dy = sum wD[m] p[m],
 *     Int_panel dD_T/dr(r, y) p(y) dy = sum wdD[m] p[m]  (wdD may be NULL).
 * vanish (may be NULL) is set to 1 when the panel is at least 50 T from the
 * target: there G_T = 0 to e^-40, wD and wdD are minus ring.c's weights of
 * G, and the caller may drop the panel's G and D_T together.  SD_EINVAL
 * for T <= 0 or X < -1, SD_ENOMEM */
int sd_layer_ring_panel_weights(const sd_mesh *mesh, size_t j, double X, double thickness,
                                double *wD, double *wdD, int *vanish,
                                sd_layer_ring_panel *w);
/* The split-off singular traction s(r - 1) (singular.c, per unit alpha)
 * by the layer's change of the ring kernel, target r = 1 + X:
 *     *D = Int_{-1}^inf s(v) D_T(r, 1 + v) dv,  *dD the same with dD_T/dr
 * (either may be NULL; the half-space's G and dG/dr transforms are
 * sd_singular_transforms_axi's, the layer's total their sum); a composite
 * Gauss rule, its rule kept in w.  SD_EINVAL for T <= 0 or X < -1,
 * SD_ENOMEM, SD_EMAXITER (a piece that cannot converge), SD_ENAN */
int sd_layer_ring_singular(const sd_singular *sg, double X, double thickness, double *D,
                           double *dD, sd_layer_ring_panel *w);

/* ---- spectral: the Fourier reference (spectral.c) */
/* bytes the FFT of n points needs */
double sd_fft_memory(size_t n);
/* automatic grid for tol: n points, half-period L */
void sd_fft_grid_for_tol(const sd_scene *scene, int far_field, size_t *n,
                         double *L);
/* one grid, no error estimate (benchmarks) */
int sd_fft_solve_grid(const sd_scene *scene, size_t n, double L,
                      int far_field, sd_result *result);
/* the same, with A = 0 read the paper's way (grid extrema of h', which
 * converge to the Gibbs overshoot) when grid_extrema is 1 */
int sd_fft_solve_grid_slopes(const sd_scene *scene, size_t n, double L,
                             int far_field, int grid_extrema,
                             sd_result *result);
/* solve on the grid (n, L), with the error estimate from (n/2, L) and
 * (n/2, L/2); SD_ETOL when it exceeds tol.  Validates the scene like
 * sd_solve_scene (its method field is implied); SD_EINVAL for an odd n or
 * n < 32 */
int sd_fft_solve_scene(const sd_scene *scene, int far_field, size_t n,
                       double L, sd_result *result);
/* The same, and with prof not NULL the profile (A > 0; SD_ENOTIMPL for
 * A = 0): the points of sd_profile_points out to x = L, h and h' read from
 * the grid by windowed sinc interpolation (the caller frees *prof) */
int sd_fft_solve_scene_profile(const sd_scene *scene, int far_field, size_t n,
                               double L, sd_result *result, sd_profile **prof);
/* bytes this machine can give (70% of the free physical memory) */
double sd_memory_available(void);
/* h1(0), h1(1) and, for A = 0, the one-sided slopes at x = 1 (per unit
 * sin theta) by oscillatory quadrature of the inverse transform */
int sd_fourier_point_values(const sd_scene *scene, double *h0, double *h1,
                            double *m_wet, double *m_dry);

/* ---- hankel: the axisymmetric reference (hankel.c).  h1(0), h1(1) and,
 * for A = 0, the one-sided slopes at r = 1 (per unit sin theta; for A > 0
 * both are h1'(1)), by oscillatory quadrature of the Hankel transform;
 * equal solid tensions only (SD_EINVAL otherwise).  A finite scene
 * thickness gives the layer on a rigid base (the symbol times R(kT); not
 * reachable from the command line yet), INFINITY the half-space */
int sd_hankel_point_values(const sd_scene *scene, double *h0, double *h1,
                           double *m_wet, double *m_dry);
/* F_el and the quadratic (small-slope) F_S of the axisymmetric drop per unit
 * sin^2(theta), by Parseval's relation of the Hankel transform */
int sd_hankel_energies(const sd_scene *scene, double *F_el1, double *F_S1);

/* rule.c: P_0(t) .. P_nmax(t) by the three-term recurrence */
void sd_legendre_values(size_t nmax, double t, double *P);
/* rule.c: the Lagrange basis L[m] of the rule's nodes at t (barycentric) */
void sd_rule_lagrange(const sd_rule *rule, double t, double *L);

/* kernel.c: Int_{ua}^{X} p over panel j, and the panel interpolant at X */
void sd_kernel_running_weights(const sd_mesh *mesh, size_t j, double X,
                               double *r, sd_kernel_workspace *ws);
double sd_kernel_interpolate(const sd_mesh *mesh, size_t j, const double *pj,
                             double X, sd_kernel_workspace *ws);
/* kernel.c: panel j's interpolant of node values as a Legendre series;
 * its value at X and (run, may be NULL) its integral from the panel's start */
typedef struct {
  size_t n;
  double mid, half;
  double c[SD_MAX_ORDER];     /* the interpolant's Legendre coefficients */
  double e[SD_MAX_ORDER + 1]; /* its running integral's, over half */
} sd_panel_series;
void sd_panel_series_set(const sd_mesh *mesh, size_t j, const double *v,
                         sd_panel_series *s);
double sd_panel_series_eval(const sd_panel_series *s, double X, double *run);
/* the same within rounding, faster (the slope scans' samples) */
double sd_panel_series_scan(const sd_panel_series *s, double X, double *run);
/* kernel.c: whether a target gap off a panel of length len takes the
 * panel's plain rule (the rule's far_gap) */
int sd_kernel_far(const sd_rule *rule, double gap, double len);
/* weights of sd_kernel_panel_weights on any interval carrying the nodes of rule */
void sd_kernel_interval_weights(const sd_rule *rule, double ua, double ub,
                                double X, double *c, double *l,
                                sd_kernel_workspace *ws);

/* mesh.c: index of the panel holding offset u (clamped to the mesh) */
size_t sd_mesh_find_panel(const sd_mesh *mesh, double u);

/* energy.c: F_el, F_S, F_gamma and the area of one solve into res */
int sd_energies(const sd_solution *sol, double theta, sd_result *res);

/* solution.c: F(x) = Int_0^x f (2D) or Int_0^r f s ds (axisymmetric) */
double sd_solution_forcing(const sd_solution *sol, double u);
/* P(u) = Int_0^x p (2D) or Q = Int_0^r p s ds (axisymmetric), u in panel
 * j, the split-off part included; r: scratch of the panel's order */
double sd_solution_running(const sd_solution *sol, size_t j, double u,
                           sd_kernel_workspace *ws, double *r);
/* alpha times the running integral of the split-off singular traction */
double sd_solution_singular_running(const sd_solution *sol, double u);
/* h'/sin(theta) from (P - F)/G per unit sin(theta) (nonlinear: exact) */
double sd_solution_slope_map(const sd_solution *sol, double v);

/* solution_alloc.c: the running integrals at the panel ends (after a solve) */
void sd_solution_running_ends(sd_solution *sol);
/* system.c: dense or sparse for this scene (--assembly auto: cost model) */
int sd_assembly_choice(const sd_scene *scene, size_t N);
/* system.c: unknowns of the system a linear solve on this mesh factors
 * (compressed, or the nodes and a border) */
size_t sd_system_size(const sd_scene *scene, const sd_mesh *mesh);
/* sparse.c: drop, factor (UMFPACK), refine against the full matrix */
int sd_sparse_solve(double *Amat, double *b, int M, double tol,
                    sd_system_workspace *sws, double *rcond, double *corr,
                    size_t *nonzeros, int *refinements);

/* lens.c: the floating lens (Dirac line forces) split off the traction of
 * a soft solid: the running integral P0 of its traction, its height (with
 * the tail beyond the mesh taken off), and P0 + k Hilb[p0] (what it takes
 * off the right-hand side), at x = 1 + u */
void sd_lens_set(sd_lens *lens, const sd_scene *scene, double x_trunc);
/* Hilb[p0 1{|x| > L}], the cut tail's Hilbert transform at x = 1 + u < L */
double sd_lens_tail_hilbert(const sd_lens *lens, double u);
double sd_lens_running(const sd_lens *lens, double u);
double sd_lens_height(const sd_lens *lens, double u);
double sd_lens_forcing(const sd_lens *lens, double u, double k);
/* its kernel part alone, k Hilb[p0] (the nonlinear rows keep it inside phi) */
double sd_lens_kernel(const sd_lens *lens, double u, double k);
/* p0 itself (curvature: the slope extrema for A > 0) */
double sd_lens_traction(const sd_lens *lens, double u);
void sd_lens_free(sd_lens *lens);
/* the far field of the whole solution (x >> 1), per unit sin theta, its two
 * multipoles shifted by dphi0, dphi1 (solution.c); lens on */
double sd_lens_far_height(const sd_lens *lens, double u, double dphi0, double dphi1);
/* solution.c: fix the heights' free constant from the far field (lens on,
 * from k = 300) */
void sd_solution_far_offset(sd_solution *sol);
/* the same, matched to the far field at x_match instead of 1e4 (tests) */
void sd_solution_far_offset_at(sd_solution *sol, double x_match);

/* driver.c */
/* the real-space solve at fixed R of a checked scene (sd_solve_scene_keep
 * without the checks and the dispatch) */
int sd_solve_bie_keep(const sd_scene *scene, sd_result *result,
                      sd_solution **sol, sd_mesh **mesh);
/* the same with the rows a series of solves shares (assemble.h; cache may
 * be NULL) */
struct sd_assembly_cache;
int sd_solve_bie_cached(const sd_scene *scene, sd_result *result,
                        sd_solution **sol, sd_mesh **mesh,
                        struct sd_assembly_cache *cache);
/* result.c: every field of result to "not computed" (NaN numbers, zero
 * counts and times, no stage, an empty message) */
void sd_result_reset(sd_result *result);
/* result.c: sd_scene_check and sd_scene_supported into result->message */
int sd_scene_validate(const sd_scene *scene, sd_result *result);
/* result.c: the message of a status other than SD_SUCCESS, unless one is set */
void sd_result_describe(const sd_scene *scene, int status, sd_result *result);

/* singular.c: the split-off log singularity of a Dirac contact line */
void sd_singular_set(sd_singular *sg, double softness, double gamma_ratio,
                     double width);
double sd_singular_value(const sd_singular *sg, double u);
double sd_singular_hilbert(const sd_singular *sg, double u);
double sd_singular_running(const sd_singular *sg, double u);
double sd_singular_total(const sd_singular *sg);
double sd_singular_potential(const sd_singular *sg, double u);
/* axisymmetric: Int_0^r s(s'-1) s' ds' in closed form, and the ring-kernel
 * transforms Int G(r,s) s(s-1) ds, PV Int dG/dr s(s-1) ds (either may be NULL) */
double sd_singular_running_axi(const sd_singular *sg, double u);
/* the axisymmetric s(u) alone (one contact line, no image) and its Int_0^u */
double sd_singular_value_axi(const sd_singular *sg, double u);
double sd_singular_value_less_log(const sd_singular *sg, double u);
int sd_singular_transforms_axi(const sd_singular *sg, double u, double *G,
                               double *D, void *gsl_workspace);
/* the drop on the rigid solid at Young's angle (energy.c): theta, its
 * liquid energy and its area (2D) or volume (axi), half-width R = 1 */
void sd_rigid_drop(const sd_scene *scene, double *theta, double *F_gamma,
                   double *size);
/* memory.c: sd_blas_reserve: SD_ENOMEM unless bytes and OpenBLAS's buffer
 * fit; sd_threads_fit: whether a parallel region of that many more
 * threads leaves room for the buffer */
int sd_blas_reserve(double bytes);
void sd_blas_mapped(void); /* after a solve: this thread's buffer exists */
int sd_threads_fit(int nthreads);
#endif
