/* layer_check.h: how the layer's tests measure heights against a
 * reference (QAWF, the Fourier method, the Hankel quadrature): h(0)
 * relative to the larger height, since a thin film's h(0) vanishes, and
 * h(1) relative; the reference's h0, h1 per unit sin theta, as the
 * transforms give them. */
#ifndef SD_LAYER_CHECK_H
#define SD_LAYER_CHECK_H
#include <math.h>
#include "softdrop.h"

static inline void layer_height_errors(const sd_result *r, double h0, double h1, double *d0,
                                       double *d1)
{
  double sn = sin(r->theta), hm = fmax(fabs(h0), fabs(h1));
  *d0 = fabs(r->h0 / sn - h0) / hm;
  *d1 = fabs(r->h1 / sn - h1) / fabs(h1);
}
#endif
