/* check_ladder.h - the decomposition ladder of the EN 1991-2 check (share/doc/check.md,
 * `ballast check --explain`, Lua ballast.check{explain = true}): one ladder of
 * models on the same trains and speeds, each rung changing one thing, so that
 * the reduction of the acceleration envelope by the track-bridge interaction
 * of Koenig & Adam (2024) is shown at equal damping, step by step:
 *
 *   0  the standard's check: moving loads on the bridge beam, Table 6.6 + delta zeta
 *   1  the same beam without delta zeta                        (Table 6.6)
 *   2  + the vertical track (rail, kz, cz, load spreading), kx = cx = cob = 0
 *   3  + the longitudinal ballast coupling kx, cx, cob: the paper's model
 *   4  rung 3 with the per-speed kx of the model's kx(u0) regression (kx_rule.h),
 *      only with a kx rule
 *   5  rung 3 + delta zeta: the paper's model in the standard's place (also with a kx
 *      rule: the per-speed iteration costs about 2 runs per speed, see performance.md)
 *   6  rung 3 with the trains' vehicle models (only with vehicle dynamic), no delta zeta
 *
 * Every rung is a bl_check_run with the options it names (the same trains,
 * speeds, points, track and limit), so each rung's envelope equals a separate
 * check with those options.  Rungs 1-6 use the structural damping zeta of
 * rung 0 (EN 1991-2 Table 6.6 or opts.zeta): for the interaction rungs it is
 * put into bridge.zeta.  The verdict remains rung 0's.
 *
 * Equivalent damping: the bridge-only zeta (no delta zeta) whose envelope
 * equals the envelope of rung 3 (and 4), found by bracketing root finding
 * (Illinois regula falsi) on the bridge-only check.
 *
 * Pure: nothing printed, no globals. */
#ifndef BALLAST_CHECK_LADDER_H
#define BALLAST_CHECK_LADDER_H

#include "ballast/check.h"

#define BL_LADDER_RUNGS 7
#define BL_ZETA_EQ_RTOL 1e-5   /* |a(zeta_eq) / a_target - 1| at which the root finding stops */

typedef struct bl_ladder_rung {
  int applies;               /* 0: left out (rung 4 without a kx rule, rung 6 without vehicle dynamic) */
  int computed;              /* 1: res holds the rung's check (possibly incomplete) */
  int reused;                /* >= 0: the same run as that rung (rung 6 when no train has a vehicle model) */
  char model[160];           /* what the rung is */
  bl_check_opts opts;        /* the options of the separate check it equals (pointers as given) */
  int zero_kx;               /* 1: the model with ballast.kx = cx = cob = 0 (rung 2) */
  bl_check_result res;
} bl_ladder_rung;

typedef struct bl_check_ladder {
  bl_approach solver;        /* the interaction rungs' solver (1 or 2) */
  double zeta;               /* structural damping of every rung [-] (Table 6.6 or opts.zeta) */
  double delta_zeta;         /* eq. (6.13) [-] */
  bl_ladder_rung rungs[BL_LADDER_RUNGS];
  double zeta_eq[BL_LADDER_RUNGS];   /* rungs 3, 4: the equivalent bridge-only zeta; NAN otherwise */
  double a_zeta_eq[BL_LADDER_RUNGS]; /* the bridge-only envelope at zeta_eq (fed back) [m/s^2] */
  int zeta_eq_evals[BL_LADDER_RUNGS];/* bridge-only checks the root finding ran */
  char note[512];
} bl_check_ladder;

/* Run the ladder of model m for trains (as bl_check_run); o->solver names the
 * interaction rungs' solver (BL_CHECK_EN_BEAM: 2), o->vehicle dynamic adds
 * rung 6, o->kx_rule rung 4; o->delta_zeta is not used (each rung names its
 * own); seeds are refused.  On cancel (BL_ECANCEL) or a failure the rungs
 * computed are kept. */
int bl_check_ladder_run(const bl_model *m, const bl_train *trains, int ntrains, const bl_check_opts *o,
                        bl_check_ladder *out, bl_error *err);
void bl_check_ladder_free(bl_check_ladder *l);
/* The rung a rung's "change from the rung before" refers to: the applying
 * rung below k (rungs 5 and 6 refer to rung 3); -1 for rung 0. */
int bl_check_ladder_prev(const bl_check_ladder *l, int k);

/* The bridge-only zeta (o's other options, no delta zeta) whose envelope is
 * a_target, by bracketing root finding; known[0..nknown) are (zeta, envelope)
 * pairs already computed (may be 0).  *zeta = NAN (and 0 returned) when no
 * zeta in [1e-5, 0.19] gives it. */
int bl_check_zeta_eq(const bl_model *m, const bl_train *trains, int ntrains, const bl_check_opts *o,
                     double a_target, const double (*known)[2], int nknown, double *zeta, double *a_at,
                     int *evals, bl_error *err);

#endif
