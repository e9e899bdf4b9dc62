/* en1991_lm71.h - the static load models LM71 and SW/0 of EN 1991-2:2003
 * (6.3.2, 6.3.3) on the simply supported beam, for the design envelope of
 * 6.4.6.5(3) (deflection, midspan moment, support reaction) and the
 * deformation checks (check_design.c).  Geometry as in a
 * public coding of 6.3.2/6.3.3 (share/doc/check.md, source 6):
 *   LM71: four point forces of 250 kN at 1.6 m spacing and 80 kN/m beyond
 *         0.8 m outside the outer forces, where unfavourable (for the
 *         deflection and the end rotation of a simply supported beam the
 *         whole rest of the span);
 *   SW/0: 133 kN/m over two lengths of 15 m, 5.3 m apart;
 * both times the classification factor alpha (6.3.2(3)).  The effects are
 * closed forms: the influence lines of the simply supported beam and their
 * exact integrals over the distributed loads; the maximum over load
 * positions is a scan at L/200 steps refined by golden section to 1e-9 L. */
#ifndef BALLAST_EN1991_LM71_H
#define BALLAST_EN1991_LM71_H

/* deflection at x [m] of a simply supported beam (span L, EI) under a
 * distributed load q [N/m] on [a1, a2] (clipped to the span) [m] */
double bl_en_udl_deflection(double L, double EI, double x, double q, double a1, double a2);
/* end rotation at x = 0 [rad] under q on [a1, a2] */
double bl_en_udl_end_rotation(double L, double EI, double q, double a1, double a2);
/* deflection at x under P at a; end rotation at 0 under P at a */
double bl_en_point_deflection(double L, double EI, double x, double P, double a);
double bl_en_point_end_rotation(double L, double EI, double P, double a);

/* bending moment at midspan [N m] and support reaction at x = 0 [N] under
 * P at a, and under q on [a1, a2] (exact integrals of the influence lines
 * a/2 | (L - a)/2 and (L - a)/L) */
double bl_en_point_moment_mid(double L, double P, double a);
double bl_en_point_reaction0(double L, double P, double a);
double bl_en_udl_moment_mid(double L, double q, double a1, double a2);
double bl_en_udl_reaction0(double L, double q, double a1, double a2);

/* max over load positions and npoints points of the deflection [m], and the
 * max end rotation [rad], of LM71 (sw0 = 0) or SW/0 (sw0 = 1) with alpha = 1 */
void bl_en_lm71_max(double L, double EI, int npoints, int sw0, double *w_max, double *theta_max);
/* max over load positions of M(L/2) [N m] and R(0) [N] (= the shear next
 * to the support) of LM71 (sw0 = 0) or SW/0 (sw0 = 1) with alpha = 1 */
void bl_en_lm71_forces(double L, int sw0, double *M_mid, double *R_0);

#endif
