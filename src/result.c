/* result.c: what every entry point does to an sd_result: reset every
 * field to "not computed", the scene's checks into its message, and the
 * one-line message of a status.  Below the solves (driver.c, spectral.c,
 * volume.c, solve.c), which call it.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "softdrop.h"
#include "internal.h"

void sd_result_reset(sd_result *r)
{
  memset(r, 0, sizeof *r);
  r->theta = r->theta_sl = r->theta_sv = r->theta_s = r->epsilon = NAN;
  r->h0 = r->h1 = NAN;
  r->F_el = r->F_S = r->F_gamma = r->area = r->volume = NAN;
  r->error_estimate = r->rcond = r->ferr = NAN;
  r->u_wet = r->u_dry = NAN;
  r->R_over_R0 = r->dF_el = r->dF_S = r->dF_gamma = r->dF_total = NAN;
  r->stage = NULL;
  r->message[0] = '\0';
}

int sd_scene_validate(const sd_scene *scene, sd_result *r)
{
  int st = sd_scene_check(scene, r->message, sizeof r->message);
  if (!st)
    st = sd_scene_supported(scene, r->message, sizeof r->message);
  return st;
}

/* the message of a solve that did not simply succeed (the command line's
 * texts, without its "softdrop: " and "warning: ") */
void sd_result_describe(const sd_scene *scene, int status, sd_result *r)
{
  if (r->assembly == SD_ASSEMBLY_AUTO)
    r->assembly = scene->assembly; /* no system assembled */
  if (status == SD_SUCCESS || r->message[0])
    return;
  if (status == SD_ETOL && r->ferr > scene->tol)
    snprintf(r->message, sizeof r->message,
             "the rounding of the linear solve alone costs an estimated %.2e (ferr; rcond %.2e), "
             "above --tol %.2e: this tolerance is out of reach in double precision",
             r->ferr, r->rcond, scene->tol);
  else if (status == SD_ETOL)
    snprintf(r->message, sizeof r->message, "error estimate %.2e exceeds --tol %.2e",
             r->error_estimate, scene->tol);
  else
    snprintf(r->message, sizeof r->message, "solve failed: %s%s%s", sd_strerror(status),
             r->stage ? ", in the " : "", r->stage ? r->stage : "");
}
