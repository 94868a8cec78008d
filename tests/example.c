/* example.c: how another C program uses libsoftdrop (README); built and
 * run by make check.  cc example.c $(pkg-config --cflags --libs --static softdrop) */
#include <math.h>
#include <stdio.h>
#include <softdrop.h>

int main(void)
{
  sd_scene scene;
  sd_result r;
  sd_scene_set_default(&scene);
  scene.softness = 1e-3;                     /* gamma/(E R) */
  scene.width = 1e-5;                        /* a/R */
  int status = sd_solve_scene(&scene, &r);
  printf("theta = %.10f deg, h(1) = %.6e (error estimate %.1e): %s\n",
         r.theta * 180 / M_PI, r.h1, r.error_estimate, sd_strerror(status));
  /* a stiff solid (S << 1) keeps Young's 90 degrees to a fraction of a degree */
  double deg = r.theta * 180 / M_PI;
  return status == SD_SUCCESS && deg < 90.0 && deg > 89.5 ? 0 : 1;
}
