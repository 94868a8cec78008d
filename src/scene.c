/* scene.c: the inputs of one configuration, their defaults (doc/interface.md)
 * and their allowed ranges (doc/model.md, Scene and units). */
#include <math.h>
#include <stdio.h>
#include "softdrop.h"
#include "internal.h"
#include "dynload.h"

const char *sd_strerror(int status)
{
  switch (status) {
  case SD_SUCCESS: return "success";
  case SD_EINVAL: return "invalid input";
  case SD_ENOMEM: return "out of memory";
  case SD_ETOL: return "tolerance not reached";
  case SD_ESING: return "singular system";
  case SD_ENOTIMPL: return "not implemented";
  case SD_ENAN: return "NaN or infinity in the solve";
  case SD_EMAXITER: return "iteration did not converge";
  case SD_ENOLIB: {
    const char *why = sd_dynload_error(); /* the library and the reason */
    return why ? why : "a library loaded on first use cannot be loaded";
  }
  default: return "unknown error";
  }
}

void sd_scene_set_default(sd_scene *s)
{
  s->geometry = SD_GEOMETRY_2D;
  s->softness = 1.0;
  s->gamma_ratio = 0.1;
  s->width = 1e-5;
  s->tol = 1e-8;
  s->method = SD_METHOD_BIE;
  s->assembly = SD_ASSEMBLY_AUTO;
  s->compression = SD_COMPRESSION_AUTO;
  s->young_deg = 90.0;
  s->nonlinear = 0;
  s->fixed_volume = 0;
  s->thickness = INFINITY; /* the half-space */
}

#define FAIL(...)                                 \
  do {                                            \
    if (msg) snprintf(msg, msglen, __VA_ARGS__);  \
    return SD_EINVAL;                             \
  } while (0)

int sd_scene_check(const sd_scene *s, char *msg, size_t msglen)
{
  if (s->geometry != SD_GEOMETRY_2D && s->geometry != SD_GEOMETRY_AXI)
    FAIL("--geometry must be 2d or axi, got %d", (int)s->geometry);
  if (s->method != SD_METHOD_BIE && s->method != SD_METHOD_FFT)
    FAIL("--method must be bie or fft, got %d", (int)s->method);
  if (s->assembly != SD_ASSEMBLY_AUTO && s->assembly != SD_ASSEMBLY_DENSE &&
      s->assembly != SD_ASSEMBLY_SPARSE)
    FAIL("--assembly must be dense, sparse or auto, got %d", (int)s->assembly);
  if (s->compression != SD_COMPRESSION_AUTO && s->compression != SD_COMPRESSION_OFF)
    FAIL("--compression must be auto or off, got %d", (int)s->compression);
  if (!isfinite(s->softness) || !(s->softness == 0.0 ||
      (s->softness >= 1e-12 && s->softness <= 1e8)))
    FAIL("--softness must be 0 or in [1e-12, 1e8], got %.17g", s->softness);
  if (!isfinite(s->gamma_ratio) || s->gamma_ratio < 1e-3 || s->gamma_ratio > 1.0)
    FAIL("--gamma-ratio must be in [1e-3, 1], got %.17g", s->gamma_ratio);
  if (!isfinite(s->width) || !(s->width == 0.0 ||
      (s->width >= 1e-12 && s->width <= 0.1)))
    FAIL("--width must be 0 or in [1e-12, 0.1], got %.17g", s->width);
  if (!isfinite(s->tol) || s->tol < 1e-12 || s->tol > 1e-2)
    FAIL("--tol must be in [1e-12, 1e-2], got %.17g", s->tol);
  if (!isfinite(s->young_deg) || s->young_deg <= 0.0 || s->young_deg >= 180.0)
    FAIL("--young must be in (0, 180) degrees, got %.17g", s->young_deg);
  if (!(isinf(s->thickness) && s->thickness > 0.0) &&
      !(s->thickness >= 1e-4 && s->thickness <= 1e3))
    FAIL("--thickness must be in [1e-4, 1e3] (a layer on a rigid base; omitted: the half-space), got %.17g", s->thickness);
  double gw, gd;
  sd_scene_tensions(s, &gw, &gd);
  if (!(gw > 0.0) || !(gd > 0.0))
    FAIL("--young %g with --gamma-ratio %g makes a solid tension non-positive: need |cos(young)| < 2/gamma-ratio", s->young_deg, s->gamma_ratio);
  return SD_SUCCESS;
}

/* the combinations the methods cannot do (the CLI's messages, exit 2) */
int sd_scene_supported(const sd_scene *s, char *msg, size_t msglen)
{
  const char *what = NULL;
  if (isfinite(s->thickness) && s->geometry == SD_GEOMETRY_AXI && s->method == SD_METHOD_FFT) {
    if (msg)
      snprintf(msg, msglen, "--thickness with --geometry axi needs the real-space method (--method bie; the Fourier method is 2D)");
    return SD_ENOTIMPL;
  }
  if (s->geometry == SD_GEOMETRY_AXI && s->method == SD_METHOD_FFT)
    what = "--geometry axi with --method fft (the axisymmetric reference is the Hankel transform, in validate)";
  else if (s->young_deg != 90.0 && s->method == SD_METHOD_FFT)
    what = "--young other than 90 with --method fft (the Fourier method needs equal solid tensions)";
  else if (s->nonlinear && s->method == SD_METHOD_FFT)
    what = "--nonlinear with --method fft (the Fourier method is linear)";
  else if (s->fixed_volume && s->method == SD_METHOD_FFT)
    what = "--fixed-volume with --method fft";
  if (!what)
    return SD_SUCCESS;
  if (msg)
    snprintf(msg, msglen, "%s is not available in this version of softdrop (allowed now: --young and --nonlinear with --method bie)", what);
  return SD_ENOTIMPL;
}

void sd_scene_tensions(const sd_scene *s, double *G_wet, double *G_dry)
{
  double G = 1.0 / s->gamma_ratio;
  double cy = s->young_deg == 90.0 ? 0.0 : cos(s->young_deg * M_PI / 180.0);
  *G_wet = G - 0.5 * cy;
  *G_dry = G + 0.5 * cy;
}
