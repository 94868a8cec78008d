/* softdrop.h: the public interface of libsoftdrop, the only header
 * installed.
 *
 * A liquid drop on a soft elastic solid (doc/model.md): fill an sd_scene (the
 * dimensionless inputs; start from sd_scene_set_default), solve it with
 * sd_solve_scene into an sd_result (contact angles, heights, energies and
 * the solver's error estimate), or get the solid's profile with
 * sd_solve_profile, or a series of scenes with sd_sweep.  Every name
 * carries the prefix sd_.  Functions return SD_SUCCESS or an error code
 * (sd_strerror) with a one-line message in the result, and never print or
 * exit.  Link with pkg-config: cc prog.c $(pkg-config --cflags --libs
 * softdrop).
 *
 * Compatibility: the names below are kept; sd_scene and sd_result only
 * ever grow at their end (set a scene with sd_scene_set_default before
 * setting its fields, so that new fields get their defaults).  Growing
 * sd_scene changes the size a caller allocates: the shared library's
 * soname moves with it (libsoftdrop.so.2 since thickness was added).
 *
 * Threads: the library keeps no global state between calls (only a note
 * per thread that OpenBLAS has its buffer for it), so
 * sd_solve_scene, sd_solve_profile and sd_sweep may run in several threads
 * at once on different scenes and results, with two limits that come from
 * the libraries underneath: GSL has one error handler for the whole
 * process (a global, not per thread), which every call saves, switches
 * off and restores on return.  Calls in several threads at once
 * interleave those writes: one thread can restore the caller's handler
 * while another is still inside (a GSL error there then reaches it, and
 * GSL's default handler aborts), or save another's "off" and leave it in
 * place.  So a program calling from several threads switches it off
 * itself first (gsl_set_error_handler_off()), before the threads start,
 * and restores it after they end: the calls then only write "off" over
 * "off".  The library's own threads (the parallel assembly) never touch
 * it.  And FFTW's
 * planner, which is not thread-safe, is entered by one thread at a time
 * (an OpenMP critical section named sd_fftw_planner), so a program that
 * makes FFTW plans of its own in other threads meanwhile wraps them in the
 * same.
 *
 * One threading layer, OpenMP: the library's own threads are OpenMP's (the
 * rows of a large real-space system, the Fourier method's fill and
 * transform), their number the calling thread's OpenMP count (OMP_NUM_THREADS,
 * omp_set_num_threads, or sd_set_threads below).  Its linear systems, a few
 * hundred to a few thousand unknowns, are factored best on one BLAS thread:
 * sd_set_threads makes OpenBLAS's count one.  That count is OpenBLAS's
 * and one for the whole process; the library changes it only in
 * sd_set_threads, never by itself.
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
  SD_EMAXITER = 7, /* iteration did not converge */
  SD_ENOLIB = 8    /* a library loaded on first use (FFTW for the Fourier
                      method, UMFPACK for the sparse path) cannot be
                      loaded: sd_strerror names it and says why */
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

/* ---- scene: the inputs of one configuration (doc/model.md, Scene and units;
 * the command line's options of the same names, doc/interface.md) */
typedef struct {
  sd_geometry geometry; /* --geometry: 2D drop or axisymmetric drop */
  double softness;    /* --softness: S = gamma/(E R) >= 0 (0: rigid);
                         with fixed_volume, gamma/(E R0) */
  double gamma_ratio; /* --gamma-ratio: c = gamma/gamma_s in [1e-3, 1] */
  double width;       /* --width: A = a/R >= 0 (0: Dirac line forces) */
  double tol;         /* --tol: target relative accuracy of every number */
  sd_method method;   /* --method: real space (BIE) or the Fourier reference */
  sd_assembly assembly;       /* --assembly: dense, sparse or by cost */
  sd_compression compression; /* --compression: of the graded levels */
  double young_deg;   /* --young: Young's angle in degrees, (0, 180) */
  int nonlinear;      /* --nonlinear: exact solid-tension terms (0 or 1) */
  int fixed_volume;   /* --fixed-volume: hold the volume, not R (0 or 1) */
  double thickness;   /* --thickness: T = layer thickness / R of a film bonded
                         to a rigid base, in [1e-4, 1e3]; INFINITY (the
                         default): the half-space.  Both geometries in
                         real space; SD_METHOD_FFT only for the 2D drop
                         (sd_scene_supported) */
} sd_scene;

/* the defaults of the command line (doc/interface.md) */
void sd_scene_set_default(sd_scene *scene);
/* Checks ranges; on failure writes a one-line message naming the option
 * and its allowed range into msg (the command line's message) and returns
 * SD_EINVAL.  sd_solve_scene makes the same checks itself. */
int sd_scene_check(const sd_scene *scene, char *msg, size_t msglen);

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
  /* the assembly of the reported solve's system, SD_ASSEMBLY_DENSE or
   * SD_ASSEMBLY_SPARSE (the Newton Jacobian and the bordered systems of
   * unequal tensions are dense whatever was asked); where no system is
   * assembled (S = 0, the Fourier method) or none was reached, the
   * scene's --assembly as given */
  sd_assembly assembly;
} sd_result;

/* Every entry point that fills an sd_result sets all of its fields: the
 * numbers it does not compute are NaN (the fixed-volume ones outside
 * --fixed-volume, area or volume for the other geometry, the scene's
 * numbers after a failure), counts and times 0. */

/* Validates the scene (SD_EINVAL for a value out of range, SD_ENOTIMPL for
 * a combination no method implements, each with the command line's
 * message in result->message), then solves it by the method and at the
 * fixed R or volume the scene asks for, with the solver's own error
 * estimate.  Returns SD_ETOL when the estimate exceeds tol (the numbers
 * are still valid, and result->message says by how much). */
int sd_solve_scene(const sd_scene *scene, sd_result *result);

/* What a series of solves in one thread can share (a sweep's scenes): the
 * rows of the real-space system apart from the scene, for the meshes the
 * last few solves used (a few tens of MB at most).  The same numbers as
 * without it, bit for bit; faster where scenes share a mesh (stiff solids
 * at the same gamma_ratio, width and tol).  One workspace per thread: it
 * is not shared between threads.  sd_sweep uses one. */
typedef struct sd_workspace sd_workspace;
sd_workspace *sd_workspace_alloc(void);
void sd_workspace_free(sd_workspace *w);
/* sd_solve_scene with the workspace w (NULL: none, as sd_solve_scene) */
int sd_solve_scene_ws(const sd_scene *scene, sd_result *result, sd_workspace *w);

/* The scene solved (as sd_solve_scene) and the solid's profile on *n
 * points x >= 0 that show the ridge (log-spaced in |x - 1|; lengths in
 * units of R): height h, slope hp = h' and, on the wet side x <= 1, the
 * liquid's surface H (NaN outside).  On SD_SUCCESS or SD_ETOL the four
 * arrays are allocated with malloc and the caller frees them (free or
 * sd_free); otherwise they are NULL and *n is 0.  SD_METHOD_FFT gives
 * the same points, h and h' by oscillatory quadrature of the inverse
 * transform (the scene's automatic grid for the angles). */
int sd_solve_profile(const sd_scene *scene, sd_result *result, size_t *n,
                     double **x, double **h, double **hp, double **H);
/* free() of the library's C runtime, for callers without one (Python) */
void sd_free(void *p);

/* Solves the scene base with one field set to each of values[0..n) in
 * turn: name is the command line's option without its dashes (softness,
 * gamma-ratio, width, tol, young, thickness; gamma_ratio is taken too).  results[i]
 * and, unless NULL, status[i] receive the outcome of scene i, in order.
 * Returns SD_SUCCESS when every scene succeeded, SD_EINVAL (every result's
 * message saying so) for an unknown name, else the first status of a
 * scene that did not succeed. */
int sd_sweep(const sd_scene *base, const char *name, size_t n,
             const double *values, sd_result *results, int *status);

/* The threads the library's own parallel parts may use in the calls made
 * from the calling thread: n in [1, SD_THREADS_MAX], or 0 to keep the
 * calling thread's current OpenMP count.  It sets the
 * calling thread's OpenMP count (omp_set_num_threads: other threads keep
 * theirs) and OpenBLAS's thread count, for the whole process, to one (a
 * no-op with another BLAS; the library loads LAPACK and BLAS at its first
 * factorization, and a count asked for before that is set right after the
 * load).  The real-space rows run in parallel only for
 * systems of 2000 rows or more (below that the threads cost more than they
 * save); the real-space results do not depend on n (the Fourier method's
 * energy sums and FFTW's threaded plans may move in the last bits).
 * SD_EINVAL for n out of range.
 * Call it before the solves, while no other thread of the program is inside
 * a BLAS call. */
#define SD_THREADS_MAX 1024
int sd_set_threads(int n);

/* the library's version, "MAJOR.MINOR.PATCH" (the package's) */
const char *sd_version(void);

#ifdef __cplusplus
}
#endif
#endif
