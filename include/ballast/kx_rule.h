/* kx_rule.h - amplitude-dependent ballast inside a run (share/doc/check.md):
 * each speed gets its own equivalent-linear longitudinal ballast stiffness kx
 * (and damping cx, when the regression gives one) from that speed's own
 * deflection, through a kx(u0) regression such as Stollwitzer's, eq. (47) of
 * Koenig & Adam (2024), with the equivalent shear-plane amplitude u0,eq of
 * eq. (48) computed from the midspan deflection w_b0 by the regression.
 *
 * The core never calls Lua: the front end resolves the regression plugin
 * into a table of kx (and cx) against ln w_b0 (bl_kx_rule), which the core
 * interpolates linearly in ln w_b0.  For Stollwitzer's law kx is linear in
 * ln u0 and u0,eq is proportional to w_b0, so the interpolation is exact up
 * to rounding.
 *
 * Per speed, the root of F(kx) = R(w(kx)) - kx: w_0 from the run at the
 * model's kx (no run when |F| / kx < BL_KX_RULE_TOL there), then runs at
 * kx_1, kx_2, ... until |R(w_k) - kx_k| / kx_k < BL_KX_RULE_TOL, at most
 * BL_KX_RULE_MAXIT runs; the result of a speed is the run at kx_k (the kx
 * consistent with its own deflection to the tolerance).  Each next kx is
 * the secant step on F through the last two points (the fixed-point step
 * kx = R(w) when the slope dF/dkx is not within -10 .. -0.1, i.e. not that
 * of a contraction); the first run of a speed is at R(w_0) or, when the
 * speed before it in its block converged, at the kx extrapolated linearly
 * from the R(w) of the accepted runs of the two speeds before (one speed
 * before: its value).  The speeds are taken in blocks of BL_KX_RULE_BLOCK
 * consecutive entries of the speed list, run in order inside a block; the
 * blocks depend on the speed list only, so the result does not depend on
 * the number of threads (a speed's kx depends on its block's earlier speeds
 * within the tolerance).  Each block prepares one solver and changes its
 * kx, cx in place (bl_solver_set_ballast_x, bit for bit a fresh solver)
 * where the solver provides it (Approach 2), else prepares one per run.
 * w_b0 is the largest deflection over the output points (the midspan
 * deflection of the first-mode-dominated response; it is the midspan value
 * whenever the maximum lies at x = L/2).
 *
 * Pure and re-entrant: the table is read only; speeds run in parallel. */
#ifndef BALLAST_KX_RULE_H
#define BALLAST_KX_RULE_H

#include "ballast/error.h"
#include "ballast/model.h"
#include "ballast/spectrum.h"

#define BL_KX_RULE_TOL 1e-3  /* |dkx| / kx at which the iteration stops */
#define BL_KX_RULE_MAXIT 8   /* at most this many runs per speed beyond the first */
#define BL_KX_RULE_SLOPE_MIN 0.1 /* secant steps only for slopes -10 < dF/dkx < -0.1 */
#define BL_KX_RULE_BLOCK 8   /* consecutive speeds run in order, each started from the one before */

typedef struct bl_kx_rule {
  char name[64];   /* the regression plugin */
  int n;           /* nodes, >= 2 */
  double *ln_w;    /* ln(w_b0 / 1 m), increasing */
  double *kx;      /* kx at the nodes [N/m^2] */
  double *cx;      /* cx at the nodes [N s/m^2], or NULL when the regression gives none */
} bl_kx_rule;

/* Allocate a rule of n nodes (cx when with_cx); the caller fills the nodes. */
int bl_kx_rule_init(bl_kx_rule *r, const char *name, int n, int with_cx, bl_error *err);
void bl_kx_rule_free(bl_kx_rule *r);
/* kx (and cx; NAN without) at the deflection w_b0 [m]; outside the table
 * (or w_b0 <= 0) an error names the value and the range. */
int bl_kx_rule_eval(const bl_kx_rule *r, double w_b0, double *kx, double *cx, bl_error *err);

typedef struct bl_kx_speeds {
  int n;
  double *kx, *cx;   /* per speed: the kx [N/m^2] (cx [N s/m^2]; NAN without) of the result */
  int *iter;         /* per speed: runs beyond the one at the model's kx (0: the model's kx holds) */
  int *converged;    /* per speed: 1 when |dkx|/kx < BL_KX_RULE_TOL was reached */
  int nconverged;
} bl_kx_speeds;

void bl_kx_speeds_free(bl_kx_speeds *k);

/* The spectrum of model m with solver a and the per-speed kx of rule r.
 * start: the spectrum at the model's kx over the same speeds (reused as
 * iteration 0, e.g. the ladder's rung 3), or NULL (computed here).  Rows of
 * out and k are filled for the speeds that finished (cancel: BL_ECANCEL,
 * what was computed is kept; a speed that does not converge keeps its last
 * run, converged = 0). */
int bl_spectrum_run_kx(const bl_model *m, bl_approach a, const bl_kx_rule *r, const double *speeds, int n,
                       const bl_spectrum_opts *o, const bl_spectrum *start, bl_spectrum *out, bl_kx_speeds *k,
                       bl_error *err);

#endif
