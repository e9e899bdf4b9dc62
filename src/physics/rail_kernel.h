/* rail_kernel.h - internal: the rail-mode sums of Approach 1 tabulated over
 * axle position, for the Woodbury step of the engine (engine.c).
 *
 * In Approach 1 the contact vector of an axle at x is g(x) = [Psi(x); s(x)]
 * with the hinged-rail sines s_n(x) = sin(n theta), theta = pi (x + L0) / Lr
 * (paper eqs. 24-28).  The Woodbury capacitance of the step matrix
 * Ahat = M + cg C + cb K = [Q U; U^T D] needs g_a^T Ahat^-1 g_b for every pair
 * of axles on the track.  With the Schur complement S = Q - U D^-1 U^T,
 *   a^T Ahat^-1 b = a_r^T D^-1 b_r + (a_b - U D^-1 a_r)^T S^-1 (b_b - U D^-1 b_r),
 * and for sine vectors
 *   sum_n s_n(x_a) s_n(x_b) / D_n = Kc(theta_a - theta_b) - Kc(theta_a + theta_b),
 *   Kc(phi) = 1/2 sum_n cos(n phi) / D_n,
 *   U D^-1 s(x) = F(theta),  F_i(theta) = sum_n (U_in / D_n) sin(n theta),
 * so both are functions of one variable.  They are tabulated once per model
 * and step coefficients (cg, cb) and interpolated by cubic Hermite
 * polynomials (each of Kc, Kc', Kc'' from its value and next derivative at
 * the nodes, likewise F); the per-step cost of the capacitance drops from
 * O(nr^2 Nr) to O(nr^2 + nr Nb^2).  Node spacing pi / (64 Nr) for Kc and
 * pi / (32 Nr) for F: the interpolation error of a term cos(n phi) is at most
 * (pi/64)^4 / 384 = 1.5e-8 (2.4e-7 for F, whose high modes carry little) of
 * its amplitude (tested against the direct sums in test_rail_kernel.c).
 * The differences theta_a - theta_b of two axles do not change during a
 * crossing, so Kc there is looked up once per run (bl_rail_kernel_pairs). */
#ifndef BALLAST_RAIL_KERNEL_H
#define BALLAST_RAIL_KERNEL_H

#include "engine.h"

typedef struct bl_rail_kernel {
  double cg, cb;      /* the step coefficients the tables are for */
  int nb, nd;         /* bridge modes, rail modes */
  int nnode, fnode;   /* nodes over theta in [0, pi] of the Kc and F tables */
  double h, ih, fh, fih; /* their spacings in theta and inverses */
  double k1, x0;      /* theta = k1 (x - x0): k1 = pi / Lr, x0 = -L0 */
  double *K;          /* nnode x 4: Kc, Kc', Kc'', Kc''' (theta derivatives) */
  double *F;          /* nnode x 4 x nb: F, F', F'', F''' (theta derivatives) */
} bl_rail_kernel;

/* Tables for the arrowhead matrices of st (nd rail sines sin(n k1 (x - x0)))
 * combined as M + cg C + cb K, exactly as engine.c combines them.
 * Returns 0, -1 out of memory, -2 tables too large (more than 64 MB: the
 * engine then uses the direct Woodbury step). */
int bl_rail_kernel_build(bl_rail_kernel *k, const bl_structure *st, double k1, double x0, double cg, double cb);
void bl_rail_kernel_free(bl_rail_kernel *k);

/* Kc(phi), dKc/dphi, d2Kc/dphi2 for any phi in [-pi, 2 pi]. */
void bl_rail_kernel_kc(const bl_rail_kernel *k, double phi, double out[3]);
/* F(theta) and its first two x-derivatives (nb each), theta in [0, pi]. */
void bl_rail_kernel_f(const bl_rail_kernel *k, double theta, double *f0, double *f1, double *f2);

/* W_j[i][b] = g^(j)(x_i)^T Ahat^-1 g(x_b), j = 0, 1, 2 (x-derivatives), for
 * nr axles at theta[i] with contact vectors in the rows of G, G1, G2 (nq
 * entries each; only their bridge parts Psi^(j), the first nb, are read).
 * lu: the arrowhead factorisation of Ahat (its Schur block S).  W holds
 * 3 nr^2 doubles (W_0, W_1, W_2 row-major), scratch 4 nr nb.  axle[i]: the
 * axle (of na) on slot i; kdiff[3 (a na + b) + j] = Kc^(j)(theta_a - theta_b)
 * for every pair of axles (constant while the train crosses). */
void bl_rail_kernel_pairs(const bl_rail_kernel *k, const bl_arrow_lu *lu, int nr, int nq, const double *theta,
                          const double *G, const double *G1, const double *G2, const int *axle, int na,
                          const double *kdiff, double *W, double *scratch);

#endif
