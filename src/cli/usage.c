/* usage.c: the help texts of the commands, and the options the library does
 * not implement yet (kept apart from main so that the parsers link alone). */
#include <stdio.h>
#include <string.h>
#include "cli.h"

void cli_usage(FILE *out, const char *command)
{
  if (command && !strcmp(command, "sweep")) {
    fprintf(out, "usage: softdrop sweep [scene options] --vary NAME --from X --to Y --points N\n"
            "                      [--linear] [--shard K/N] [--table tsv|csv|jsonl] [--output FILE]\n\n"
            "Many scenes, one table: NAME is softness (default), gamma-ratio, width, tol,\n"
            "young or thickness; log-spaced from X to Y unless --linear.  One row a scene, in order,\n"
            "the JSON keys of solve as columns plus status (ok, tol: the estimate exceeded\n"
            "--tol, failed: inputs only).  Rows are flushed as they finish; with --output\n"
            "they go to FILE.partial, renamed to FILE at the end.  --shard K/N keeps the\n"
            "scenes i with i mod N = K-1: the shards concatenated and sorted by the varied\n"
            "column give the one-run table.  Real-space scenes run in parallel (OpenMP).\n"
            "The varied option itself is not given as well (--softness with --vary\n"
            "softness is refused); --points 1 is the scene at --from (--to left out, or\n"
            "equal to it).\n"
            "Exit 1 when any scene did not reach --tol or failed.\n");
    return;
  }
  if (command && !strcmp(command, "bench")) {
    fprintf(out, "usage: softdrop bench [scene options]\n\n"
            "Speed against error for one scene: the real-space solve at --tol 1e-4 ..\n"
            "1e-10 and the Fourier method (far field subtracted) over grid sizes, against\n"
            "the real-space solve at --tol 1e-12.  One TSV table on stdout.  The full\n"
            "study against closed-form references is make bench.\n");
    return;
  }
  if (command && !strcmp(command, "validate")) {
    fprintf(out,
      "usage: softdrop validate [solve options] [--against FILE]\n"
      "\n"
      "Solve the scene by the real-space method, by the Fourier method on a\n"
      "periodic grid, and by oscillatory quadrature of the inverse transform\n"
      "(h(0), h(1), and for A = 0 the one-sided slopes), and print them side by\n"
      "side with their differences.  Exit 0 when they agree within the combined\n"
      "error estimates, 1 when not (the quantity is named on stderr).\n"
      "\n"
      "  --against FILE   compare the real-space profile with your own: columns\n"
      "                   x h [h'], # comments, any spacing; prints the largest\n"
      "                   differences and where, and the angles when slopes are given\n");
    return;
  }
  if (!command) {
    fprintf(out,
      "usage: softdrop COMMAND [options]\n"
      "\n"
      "A liquid drop on a thick incompressible elastic solid: solid deflection\n"
      "and contact angles (Lubbers et al., J. Fluid Mech. 2014).\n"
      "\n"
      "commands:\n"
      "  solve      one scene, solved and summarised (the default command)\n"
      "  sweep      many scenes, one table (one option varied, rows in order)\n"
      "  validate   real-space against Fourier and quadrature, or --against FILE\n"
      "  bench      speed against error for one scene (the full study: make bench)\n"
      "\n"
      "softdrop COMMAND --help, or softdrop --help COMMAND, describes the options\n"
      "of a command.\n");
    return;
  }
  fprintf(out,
    "usage: softdrop solve [options]\n"
    "\n"
    "Solve one scene by the real-space boundary-integral method: the traction\n"
    "on a mesh graded from the scene's own length scales and --tol, one LU\n"
    "factorization, then theta from the horizontal Neumann condition.\n"
    "\n"
    "scene options (units: R the drop half-width; gamma the liquid tension):\n"
    "  --geometry 2d|axi     2D drop (two contact lines) or axisymmetric drop\n"
    "                        (contact line at r = 1; volume for area)    [2d]\n"
    "  --softness S          gamma/(E R): 0 (rigid: flat, theta = Young's)\n"
    "                        or 1e-12 .. 1e8                              [1]\n"
    "  --gamma-ratio C       gamma/gamma_s in [1e-3, 1]                    [0.1]\n"
    "  --width A             a/R: 0 (Dirac line forces) or 1e-12 .. 0.1    [1e-5]\n"
    "  --tol T               target relative accuracy, 1e-12 .. 1e-2       [1e-8]\n"
    "  --method bie|fft      real space, or the Fourier reference on a periodic\n"
    "                        grid (FFTW); with fft: --fft-far-field subtract|none\n"
    "                        (subtract the periodic images of the algebraic far\n"
    "                        field, or the paper's plain method), --grid N and\n"
    "                        --period L (half-period) instead of the automatic\n"
    "                        choice (bie refuses these three); a grid that does\n"
    "                        not fit in memory, or whose halved estimate grid\n"
    "                        misses x = 1 (N/(2L) + 8 < N/4), is refused.\n"
    "                        With A = 0 the FFT takes h' at x = 1 (the mean of the\n"
    "                        two sides) and the exact jump -c sin(theta): the grid\n"
    "                        extrema converge to the Gibbs overshoot instead.  [bie]\n"
    "  --assembly dense|sparse|auto   dense LAPACK LU; or UMFPACK on the\n"
    "                        equilibrated matrix without entries below\n"
    "                        sqrt(tol)/100, refined against the full one; auto\n"
    "                        picks by the cost model (dense: the matrix keeps\n"
    "                        70-90 %% of its entries)                    [auto]\n"
    "  --compression auto|off   auto: the graded levels round the contact\n"
    "                        line are compressed recursively (RCIP) and the\n"
    "                        solved system keeps about 4 order unknowns for\n"
    "                        them; off: the fine system (every node) is solved.\n"
    "                        Dense 2D and axi solves of the linear model; the\n"
    "                        traction is known on every node either way  [auto]\n"
    "  --young DEG           Young's angle: gamma_SV - gamma_SL = gamma cos(DEG),\n"
    "                        gamma_s their mean; --method bie only; with A = 0\n"
    "                        the log coefficient of the traction is an unknown\n"
    "                        (a bordered system)                          [90]\n"
    "  --nonlinear           exact solid-tension term G (h'/sqrt(1+h'^2))', exact\n"
    "                        Neumann conditions and angles, by Newton's method\n"
    "                        inside the theta iteration; the elastic\n"
    "                        kernel stays linear\n"
    "  --thickness T         a solid layer of thickness T (units of R), in\n"
    "                        [1e-4, 1e3], bonded to a rigid base, shear-free\n"
    "                        on top; in real space (2D and axi),\n"
    "                        or --method fft (2D) (JSON key thickness)\n"
    "                        [omitted: half-space]\n"
    "  --fixed-volume        hold the drop's area (2D) or volume (axi) fixed:\n"
    "                        --softness and --width are then relative to R0\n"
    "  --scene FILE          key = value lines (keys as the long options,\n"
    "                        # comments; a regular file, every value given:\n"
    "                        nonlinear = true); the command line wins\n"
    "\n"
    "output options:\n"
    "  --format text|json    human-readable lines or one JSON object      [text]\n"
    "  --profile FILE        also write x, h, h', H (liquid arc) to FILE,\n"
    "                        log-spaced in |x-1| to show the ridge; with\n"
    "                        --method fft (needs --width > 0) h and h' are\n"
    "                        read from the grid by windowed sinc\n"
    "                        interpolation, the slope's first-order rest\n"
    "                        at x = 1 added, out to the grid's half-period\n"
    "\n"
    "run options:\n"
    "  --threads N           threads for the library's parallel parts, N in\n"
    "                        [1, 1024] (OpenMP: the rows of systems of 2000\n"
    "                        rows or more, the Fourier method's transform, a\n"
    "                        sweep's scenes); the BLAS runs on one thread; the\n"
    "                        numbers do not depend on N  [OMP_NUM_THREADS, else\n"
    "                        one per core]\n"
    "\n"
    "Angles in degrees.  theta_sl, theta_sv are the extreme solid slopes on\n"
    "either side of the contact line (one-sided limits when A = 0).  The\n"
    "error_estimate compares the reported solve with one two orders higher\n"
    "on the same mesh (both move up while it exceeds --tol, at most twice),\n"
    "or is ferr (what the rounding of the linear solve costs) if larger;\n"
    "when it exceeds --tol the numbers are printed, a warning goes to stderr\n"
    "and the exit status is 1.  Bad input: exit 2, nothing on stdout.\n"
    "Numbers are plain decimal (1e-3, 0.5, 120: no hexadecimal, no spaces).\n"
    "\n"
    "Very soft solids (k = 3 S / (2 C) >= 1): the floating lens is split off\n"
    "in closed form (axisymmetric with A > 0: from k = 300), and the heights'\n"
    "constant is fixed from the slopes and the drop's far field, so the tiny\n"
    "h(1) keeps its digits (about 1e-12 relative up to S = 1e8), with\n"
    "--young and --nonlinear too.  Less accurate there: axisymmetric\n"
    "--nonlinear with A > 0 from k = 300, which does not split the lens off;\n"
    "such scenes exit 1 and the estimate says how far off they are.\n");
}

int cli_not_yet(const cli_options *o, char *err, size_t len)
{
  return sd_scene_supported(&o->scene, err, len) != SD_SUCCESS;
}

