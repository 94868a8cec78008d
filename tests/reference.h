/* reference.h: independent references for the tests (no solver code). */
#ifndef SD_REFERENCE_H
#define SD_REFERENCE_H
/* A = 0, 2D: closed form of h1 = h/sin(theta) and h1' (sine and cosine
 * integrals), doc/model.md with the line forces as Dirac deltas */
double ref_dirac_height(double S, double c, double x);
double ref_dirac_slope(double S, double c, double x, int side);
/* A > 0, 2D: the same Green's function convolved with the Gaussian, by
 * adaptive quadrature (GSL QAG); slope and its extrema */
/* arguments are offsets u = x - 1 from the contact line (absolute x
 * would lose the digits of a ridge of width 1e-9) */
double ref_gauss_slope(double S, double c, double A, double u);
double ref_gauss_height(double S, double c, double A, double u);
void ref_gauss_extrema(double S, double c, double A, double *mwet, double *mdry);
/* horizontal Neumann condition, solved by plain bisection */
double ref_theta(double c, double mwet, double mdry);

/* the numbers of one scene by the references above: theta and the solid
 * angles (radians), h(0) and h(1) (units of R, with the sin theta factor) */
struct ref_values { double theta, theta_sl, theta_sv, h0, h1; };
void ref_scene(double S, double c, double A, struct ref_values *v);
/* the same from one-sided (or extreme) slopes and heights per unit
 * sin(theta): theta by the Neumann condition, then the angles and heights */
void ref_values_from(double c, double mw, double md, double h0, double h1,
                     struct ref_values *v);
/* rounding bounds of the two height references (absolute) */
double ref_dirac_height_unc(double S, double c, double x);
double ref_gauss_height_unc(double S, double c, double A, double u);

/* any S, 2D (soft_reference.c): the floating lens in closed form plus its
 * elastic correction by quadrature, cancellation-free for k = 3S/(2c) >= 1;
 * h1 = h/sin(theta) and h1' (side -1: x -> 1-, +1: x -> 1+) at x >= 0;
 * a GSL status (the value is still the best estimate) */
int ref_soft_height(double S, double c, double A, double x, double *h1);
int ref_soft_slope(double S, double c, double A, double x, int side, double *m);
/* the A = 0 closed form of this file in __float128 (quad_reference.c), for
 * k >= 10 (NaN below) */
double ref_quad_height(double S, double c, double x);
double ref_quad_slope(double S, double c, double x, int side);
#endif
