/* softdrop.h: public interface of libsoftdrop.
 *
 * A liquid drop on a thick incompressible elastic solid (doc/model.md): the
 * scene (dimensionless inputs), the graded panel mesh, the boundary-integral
 * solve for the normal traction p, and what follows from it (slopes,
 * heights, contact angles, energies).  Every name carries the prefix sd_.
 * Objects come in _alloc/_free pairs; functions return SD_SUCCESS or an
 * error code and never print or exit.
 */
#ifndef SOFTDROP_H
#define SOFTDROP_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  SD_SUCCESS = 0,
  SD_EINVAL = 1,   /* input out of range */
  SD_ENOMEM = 2,   /* allocation failed */
  SD_ETOL = 3,     /* tolerance not reached (numbers still valid, flagged) */
  SD_ESING = 4,    /* singular or hopelessly ill-conditioned system */
  SD_ENOTIMPL = 5, /* scene option not implemented yet */
  SD_ENAN = 6,     /* NaN or infinity met inside a solve */
  SD_EMAXITER = 7  /* iteration did not converge */
};

const char *sd_strerror(int status);

/* room for the one-line message of sd_result */
#define SD_MESSAGE_MAX 320

typedef enum { SD_GEOMETRY_2D = 0, SD_GEOMETRY_AXI = 1 } sd_geometry;
typedef enum { SD_METHOD_BIE = 0, SD_METHOD_FFT = 1 } sd_method;
typedef enum {
  SD_ASSEMBLY_AUTO = 0,
  SD_ASSEMBLY_DENSE = 1,
  SD_ASSEMBLY_SPARSE = 2
} sd_assembly;
typedef enum {
  SD_COMPRESSION_AUTO = 0, /* compress the graded levels when the scene allows */
  SD_COMPRESSION_OFF = 1   /* solve the fine system */
} sd_compression;

/* ---- scene: the inputs of one configuration (doc/model.md, Scene and units) */
typedef struct {
  sd_geometry geometry;
  double softness;    /* S = gamma/(E R) >= 0 */
  double gamma_ratio; /* c = gamma/gamma_s > 0 */
  double width;       /* A = a/R >= 0 */
  double tol;         /* target relative accuracy */
  sd_method method;
  sd_assembly assembly;
  sd_compression compression;
  double young_deg;   /* Young's angle, degrees */
  int nonlinear;
  int fixed_volume;
} sd_scene;

void sd_scene_set_default(sd_scene *scene);
/* Solid tensions over gamma on the wet and dry sides: gamma_s/gamma = 1/c
 * on average, gamma_SV - gamma_SL = gamma cos(young) (doc/model.md, Beyond). */
void sd_scene_tensions(const sd_scene *scene, double *G_wet, double *G_dry);
/* Checks ranges; on failure writes a one-line message naming the option
 * and its allowed range into msg and returns SD_EINVAL. */
int sd_scene_check(const sd_scene *scene, char *msg, size_t msglen);
/* Checks that the combination of options is implemented (--method fft is
 * 2D, equal solid tensions, linear and at fixed R); on failure writes a
 * one-line message into msg and returns SD_ENOTIMPL. */
int sd_scene_supported(const sd_scene *scene, char *msg, size_t msglen);

/* ---- panel rule: Gauss-Legendre nodes of one order with the Legendre
 * projection that turns node values into coefficients. */
#define SD_NEAR_LEVELS 56

typedef struct {
  size_t order;
  double *t, *w; /* nodes and weights on [-1, 1] */
  double *proj;  /* proj[k*order + m]: coefficient k from node value m */
  double *bary;  /* barycentric weights of the nodes (Lagrange basis) */
  /* near-field tables for a target beyond t = 1: the dyadic intervals
   * B_l = [1 - 2^(1-l), 1 - 2^-l] and T_l = [1 - 2^-l, 1], l < SD_NEAR_LEVELS;
   * for interval I and its Gauss node q: node[I][q] and
   * lag[(I*order + q)*order + m] = (Gauss weight) L_m(node), L_m the
   * Lagrange basis of the panel nodes (I = l for B_l, SD_NEAR_LEVELS + l for T_l) */
  double *near_node, *near_lag;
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
  void *gl;       /* A > 0: the Gauss-Legendre table (sd_lens_free) */
  int failed;     /* allocation failed */
} sd_lens;

/* ---- solution: the traction per unit sin(theta), p1 = p / sin(theta),
 * and what is read from it. */
typedef struct {
  const sd_mesh *mesh; /* not owned */
  sd_geometry geometry; /* axisymmetric: P holds Q = Int_0^r p s ds */
  double softness, gamma_ratio, width;
  double G_wet, G_dry;  /* solid tensions over gamma under the drop and outside */
  sd_singular sing;    /* p1 = sing.alpha sigma + (smooth part at the nodes) */
  sd_lens lens;        /* when on, p1 = p0 (the lens) + sing.alpha sigma + smooth part */
  double height_offset; /* lens on: the free constant of the heights, fixed by the far field */
  double *p;           /* smooth part of p1 at the nodes */
  double *P;           /* running integral of the smooth part at panel starts */
  double rcond;        /* reciprocal condition estimate after equilibration */
  double *dp;          /* the last refinement correction of p and alpha
                          (N + 1): what the rounding of the solve cost */
  double seconds_assembly, seconds_factor; /* where the time went */
  size_t nonzeros;     /* entries kept in the factored matrix (dense: N^2) */
  int refinements;     /* sparse path: refinement steps against the full matrix */
  size_t unknowns;     /* of the solved system (compressed: fewer than the nodes) */
  int nonlinear;       /* --nonlinear: p depends on theta; p1 = p / sin_theta */
  double sin_theta;    /* the sin(theta) of that solve */
} sd_solution;

sd_solution *sd_solution_alloc(const sd_mesh *mesh);
void sd_solution_free(sd_solution *sol);

/* Dense system storage for up to nmax unknowns, reused by the solves of a
 * scene (its pages are touched once, at allocation). */
typedef struct sd_system_workspace sd_system_workspace;
sd_system_workspace *sd_system_workspace_alloc(size_t nmax);
void sd_system_workspace_free(sd_system_workspace *ws);

/* Assemble P + (3 S G / 2) Hilb[p] = F, factor (LAPACK LU with
 * equilibration) and solve, in ws (NULL: a temporary one). */
int sd_solve_linear(const sd_scene *scene, sd_solution *sol,
                    sd_system_workspace *ws);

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
                       sd_newton_report *report);

/* ---- angles: the horizontal Neumann condition for theta */
int sd_theta_solve(double gamma_ratio, double m_wet, double m_dry,
                   double *theta);
/* the same with unequal tensions: cos theta = G_dry cos theta_SV - G_wet cos theta_SL */
int sd_theta_solve_tensions(double G_wet, double G_dry, double m_wet,
                            double m_dry, double *theta);

/* ---- result of one scene */
typedef struct {
  double theta, theta_sl, theta_sv, theta_s, epsilon; /* radians */
  double h0, h1;
  double F_el, F_S, F_gamma, area; /* area: 2D */
  double volume;                   /* axisymmetric */
  size_t unknowns; /* of the solved system */
  size_t nodes;    /* of the mesh the traction is known on */
  double seconds;
  double error_estimate;
  double rcond;
  double ferr; /* rounding error of the reported numbers, estimated from
                  the refinement correction of the linear solve */
  size_t nonzeros; /* entries of the factored matrix (dense: unknowns^2) */
  double u_wet, u_dry; /* where the slope extrema sit (offsets from x = 1) */
  double seconds_assembly, seconds_factor; /* of the reported solve */
  /* --fixed-volume (volume.c): R/R0 and energies in units gamma R0 relative
   * to the rigid drop of the same volume */
  double R_over_R0, dF_el, dF_S, dF_gamma, dF_total;
  /* --nonlinear: Newton steps of the first solve and in all */
  int newton_iterations, newton_total;
  const char *stage; /* on failure: the stage where it happened, else NULL */
  /* one line saying what went wrong (bad input: the option and its range,
   * as the command line prints it; a failed solve: the error and its
   * stage; SD_ETOL: the estimate against tol); empty on success */
  char message[SD_MESSAGE_MAX];
} sd_result;

/* Every entry point that fills an sd_result sets all of its fields: the
 * numbers it does not compute are NaN (the fixed-volume ones outside
 * --fixed-volume, area or volume for the other geometry, the scene's
 * numbers after a failure), counts and times 0.
 *
 * GSL's error handler is switched off inside every library call (its
 * failures come back as status codes) and the caller's handler is
 * restored before the call returns.  GSL keeps one handler for the whole
 * process: a program that calls the library from several threads at once
 * switches the handler off itself beforehand. */

/* The full driver: validates the scene (SD_EINVAL, SD_ENOTIMPL, with
 * result->message), then solves it by the method and at the fixed R or
 * volume the scene asks for: the real-space method (mesh from tol, solve,
 * second mesh for the error estimate), sd_solve_fixed_volume, or
 * sd_fft_solve_scene on the automatic grid with the far field subtracted.
 * Returns SD_ETOL when the estimate exceeds tol (result valid). */
int sd_solve_scene(const sd_scene *scene, sd_result *result);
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
double sd_result_distance(const sd_result *a, const sd_result *b);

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
  double *x, *h, *dh, *H;
  int *wet; /* 1 where |x| <= 1 */
} sd_profile;

sd_profile *sd_profile_alloc(const sd_solution *sol, double theta,
                             double h1_value);
void sd_profile_free(sd_profile *prof);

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
/* bytes this machine can give (70% of the free physical memory) */
double sd_memory_available(void);
/* h1(0), h1(1) and, for A = 0, the one-sided slopes at x = 1 (per unit
 * sin theta) by oscillatory quadrature of the inverse transform */
int sd_fourier_point_values(const sd_scene *scene, double *h0, double *h1,
                            double *m_wet, double *m_dry);

/* ---- hankel: the axisymmetric reference (hankel.c).  h1(0), h1(1) and,
 * for A = 0, the one-sided slopes at r = 1 (per unit sin theta; for A > 0
 * both are h1'(1)), by oscillatory quadrature of the Hankel transform;
 * equal solid tensions only (SD_EINVAL otherwise) */
int sd_hankel_point_values(const sd_scene *scene, double *h0, double *h1,
                           double *m_wet, double *m_dry);
/* F_el and the quadratic (small-slope) F_S of the axisymmetric drop per unit
 * sin^2(theta), by Parseval's relation of the Hankel transform */
int sd_hankel_energies(const sd_scene *scene, double *F_el1, double *F_S1);

#ifdef __cplusplus
}
#endif
#endif
