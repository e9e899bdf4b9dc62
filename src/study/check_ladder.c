/* check_ladder.c - the decomposition ladder of the EN 1991-2 check and the
 * equivalent bridge-only damping (check_ladder.h).  Each rung is one
 * bl_check_run; no run is repeated: the kx iteration of rung 4 starts from
 * rung 3's deflections, and rung 6 is rung 3 when no train has a vehicle
 * model.  Clause numbers: EN 1991-2:2003 6.4.6.3.1 (Table 6.6, eq. 6.13). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/bridge.h"
#include "ballast/check_ladder.h"
#include "ballast/en1991.h"
#include "ballast/kx_rule.h"

void bl_check_ladder_free(bl_check_ladder *l) {
  if (!l) return;
  for (int k = 0; k < BL_LADDER_RUNGS; k++) bl_check_free(&l->rungs[k].res);
  memset(l, 0, sizeof *l);
}

int bl_check_ladder_prev(const bl_check_ladder *l, int k) {
  int p = k == 5 || k == 6 ? 3 : k - 1;
  while (p >= 0 && !l->rungs[p].applies) p--;
  return p;
}

static void note_add(bl_check_ladder *l, const char *s) {
  size_t n = strlen(l->note);
  if (n + 3 >= sizeof l->note) return;
  snprintf(l->note + n, sizeof l->note - n, "%s%s", n ? "; " : "", s);
}

static int copy_result(bl_check_result *d, const bl_check_result *s, bl_error *err) {
  *d = *s;
  d->trains = calloc((size_t)s->ntrains, sizeof *d->trains);
  if (!d->trains) return memset(d, 0, sizeof *d), bl_error_set(err, BL_ENOMEM, "out of memory (ladder)");
  for (int i = 0; i < s->ntrains; i++) {
    d->trains[i] = s->trains[i];
    d->trains[i].rows = malloc(sizeof *d->trains[i].rows * (size_t)s->trains[i].nspeeds);
    if (!d->trains[i].rows) {
      d->ntrains = i;
      bl_check_free(d);
      return bl_error_set(err, BL_ENOMEM, "out of memory (ladder)");
    }
    memcpy(d->trains[i].rows, s->trains[i].rows, sizeof *d->trains[i].rows * (size_t)s->trains[i].nspeeds);
  }
  return 0;
}

/* ---- equivalent damping ---------------------------------------------------------- */

static int envelope_at(const bl_model *m, const bl_train *trains, int ntrains, const bl_check_opts *o, double zeta,
                       double *a, int *evals, bl_error *err) {
  bl_check_opts q = *o;
  q.solver = BL_CHECK_EN_BEAM, q.delta_zeta = BL_CHECK_DZ_OFF, q.zeta = zeta;
  q.vehicle = BL_VEHICLE_LOADS, q.kx_rule = NULL, q.kx_start = NULL, q.nseeds = 0, q.seeds = NULL;
  q.progress = NULL, q.progress_ctx = NULL;
  bl_check_result r;
  int rc = bl_check_run(m, trains, ntrains, &q, &r, err);
  (*evals)++;
  *a = r.a_env;
  int complete = r.complete;
  bl_check_free(&r);
  if (!rc && !complete) rc = bl_error_set(err, BL_ENUM, "equivalent damping: bridge-only check at zeta = %g %% incomplete", 100 * zeta);
  return rc;
}

int bl_check_zeta_eq(const bl_model *m, const bl_train *trains, int ntrains, const bl_check_opts *o,
                     double target, const double (*known)[2], int nknown, double *zeta, double *a_at, int *evals,
                     bl_error *err) {
  *zeta = *a_at = NAN, *evals = 0;
  if (!(target > 0)) return bl_error_set(err, BL_EINVAL, "equivalent damping: target envelope %g m/s^2 is not positive", target);
  const double ZMIN = 1e-5, ZMAX = 0.19; /* opts.zeta < 0.2 */
  /* bracket: f(z) = a(z) - target, a falling with z: f(lo) > 0 > f(hi) */
  double lo = NAN, flo = NAN, hi = NAN, fhi = NAN;
  for (int i = 0; i < nknown; i++) {
    double z = known[i][0], f = known[i][1] - target;
    if (!(z > 0) || !isfinite(f)) continue;
    if (f == 0) return *zeta = z, *a_at = known[i][1], 0;
    if (f > 0 && (isnan(lo) || z > lo)) lo = z, flo = f;
    if (f < 0 && (isnan(hi) || z < hi)) hi = z, fhi = f;
  }
  int rc;
  double a;
  if (isnan(lo) && isnan(hi)) {
    lo = 0.01;
    if ((rc = envelope_at(m, trains, ntrains, o, lo, &a, evals, err))) return rc;
    flo = a - target;
    if (flo < 0) hi = lo, fhi = flo, lo = NAN;
  }
  while (isnan(lo)) { /* target above a(hi): less damping */
    double z = hi / 4;
    if (z < ZMIN) return 0;
    if ((rc = envelope_at(m, trains, ntrains, o, z, &a, evals, err))) return rc;
    if (a - target > 0) lo = z, flo = a - target;
    else hi = z, fhi = a - target;
  }
  while (isnan(hi)) { /* target below a(lo): more damping */
    double z = fmin(lo * 2, ZMAX);
    if (z <= lo) return 0;
    if ((rc = envelope_at(m, trains, ntrains, o, z, &a, evals, err))) return rc;
    if (a - target < 0) hi = z, fhi = a - target;
    else lo = z, flo = a - target;
  }
  /* Illinois regula falsi: the retained end's value halved when an end is kept twice */
  int side = 0;
  for (int it = 0; it < 60; it++) {
    double z = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(z > lo && z < hi)) z = 0.5 * (lo + hi);
    if ((rc = envelope_at(m, trains, ntrains, o, z, &a, evals, err))) return rc;
    double f = a - target;
    if (fabs(f) <= BL_ZETA_EQ_RTOL * target || hi - lo < 1e-9) return *zeta = z, *a_at = a, 0;
    if (f > 0) {
      lo = z, flo = f;
      if (side == 1) fhi *= 0.5;
      side = 1;
    } else {
      hi = z, fhi = f;
      if (side == -1) flo *= 0.5;
      side = -1;
    }
  }
  return bl_error_set(err, BL_ENUM, "equivalent damping: no convergence in 60 steps (bracket %g .. %g %%)", 100 * lo,
                      100 * hi);
}

/* ---- the ladder --------------------------------------------------------------------- */

typedef struct lprog {
  const bl_check_opts *o;
  int base, total;
} lprog;

static void lprog_cb(void *ctx, int done, int total) {
  (void)total;
  lprog *p = ctx;
  if (p->o->progress) p->o->progress(p->o->progress_ctx, p->base + done, p->total);
}

static int any_dynamic(const bl_train *trains, int ntrains) {
  for (int i = 0; i < ntrains; i++)
    for (int c = 0; c < trains[i].ncars; c++)
      if (trains[i].cars[c].kind != BL_CAR_LOADS) return 1;
  return 0;
}

int bl_check_ladder_run(const bl_model *m, const bl_train *trains, int ntrains, const bl_check_opts *o,
                        bl_check_ladder *l, bl_error *err) {
  memset(l, 0, sizeof *l);
  for (int k = 0; k < BL_LADDER_RUNGS; k++) l->zeta_eq[k] = l->a_zeta_eq[k] = NAN, l->rungs[k].reused = -1;
  if (o->nseeds > 1)
    return bl_error_set(err, BL_EINVAL, "ladder (explain): not with seeds; the ladder runs the smooth track");
  l->solver = o->solver == BL_CHECK_EN_BEAM ? BL_APPROACH_2 : o->solver;
  /* the structural damping of every rung: Table 6.6 (or the given zeta), and delta zeta */
  int rc = 0;
  if (o->zeta > 0) {
    l->zeta = o->zeta;
  } else {
    char nt[256];
    rc = bl_en_structural_damping(o->material < 0 ? BL_EN_STEEL_COMPOSITE : (bl_en_material)o->material, m->bridge.L,
                                  &l->zeta, nt, sizeof nt, err);
    if (rc) return rc;
  }
  double n0 = bl_bridge_f_rigid(m->bridge.L, m->bridge.EI, m->bridge.rhoA, 1);
  if ((rc = bl_en_additional_damping(m->bridge.L, n0, &l->delta_zeta, err))) return rc;
  /* interaction rungs: bridge.zeta = zeta (through opts.zeta only when the model's differs) */
  double zi = fabs(m->bridge.zeta - l->zeta) <= 1e-12 * l->zeta ? 0 : l->zeta;
  if (zi > 0 && o->zeta <= 0) {
    char s[200];
    snprintf(s, sizeof s, "the model's bridge.zeta = %.4g %% is replaced by the Table 6.6 value %.4g %% in every "
             "interaction rung, so that all rungs have the same damping", 100 * m->bridge.zeta, 100 * l->zeta);
    note_add(l, s);
  }
  bl_check_opts base = *o;
  base.kx_rule = NULL, base.kx_start = NULL, base.nseeds = 0, base.seeds = NULL, base.vehicle = BL_VEHICLE_LOADS;
  static const char *const names[BL_LADDER_RUNGS] = {
      "EN check: moving loads on the bridge beam",
      "the same beam without delta zeta",
      "+ vertical track (rail, kz, cz), kx = cx = cob = 0",
      "+ longitudinal coupling kx, cx, cob: paper's model",
      "rung 3 with kx per speed from the kx(u0) rule",
      "rung 3 + delta zeta: paper's model in EN's place",
      "rung 3 with the trains' vehicle models"};
  int dyn = o->vehicle == BL_VEHICLE_DYNAMIC;
  for (int k = 0; k < BL_LADDER_RUNGS; k++) {
    bl_ladder_rung *g = &l->rungs[k];
    snprintf(g->model, sizeof g->model, "%s", names[k]);
    g->applies = (k != 4 || o->kx_rule) && (k != 6 || dyn);
    bl_check_opts q = base;
    q.delta_zeta = k == 0 || k == 5 ? BL_CHECK_DZ_ON : BL_CHECK_DZ_OFF;
    if (k <= 1) q.solver = BL_CHECK_EN_BEAM, q.zeta = o->zeta;
    else q.solver = l->solver, q.zeta = zi;
    if (k == 2) g->zero_kx = 1;
    if (k == 4) q.kx_rule = o->kx_rule; /* rung 5 is rung 3 + delta zeta, also with a kx rule */
    if (k == 6) q.vehicle = BL_VEHICLE_DYNAMIC;
    g->opts = q;
  }
  if (dyn && !any_dynamic(trains, ntrains)) l->rungs[6].reused = 3;
  lprog pg = {o, 0, 0};
  int nsp = 0;
  {
    double *v = NULL;
    if ((rc = bl_check_speeds(m, o->line_speed_kmh, o->v_step, &v, &nsp, err))) return rc;
    free(v);
  }
  for (int k = 0; k < BL_LADDER_RUNGS; k++)
    if (l->rungs[k].applies && l->rungs[k].reused < 0) pg.total += nsp * ntrains;
  bl_model m0;
  memset(&m0, 0, sizeof m0);
  if ((rc = bl_model_copy(&m0, m, err))) return rc;
  m0.ballast.kx = m0.ballast.cx = m0.ballast.cob = 0;
  for (int k = 0; k < BL_LADDER_RUNGS && !rc; k++) {
    bl_ladder_rung *g = &l->rungs[k];
    if (!g->applies) continue;
    if (g->reused >= 0) {
      if ((rc = copy_result(&g->res, &l->rungs[g->reused].res, err))) break;
      g->computed = 1;
      continue;
    }
    bl_check_opts q = g->opts;
    q.progress = lprog_cb, q.progress_ctx = &pg;
    if (q.kx_rule) q.kx_start = k == 4 ? &l->rungs[3].res : NULL;
    rc = bl_check_run(g->zero_kx ? &m0 : m, trains, ntrains, &q, &g->res, err);
    g->computed = g->res.ntrains > 0;
    pg.base += nsp * ntrains;
    if (rc) bl_error_prefix(err, "ladder rung %d: ", k);
  }
  bl_model_free(&m0);
  if (rc) return rc;
  /* equivalent damping of rungs 3 and 4: (zeta, envelope) of rungs 1 and 0 are known points */
  double known[2][2] = {{l->zeta, l->rungs[1].res.a_env}, {l->zeta + l->delta_zeta, l->rungs[0].res.a_env}};
  for (int k = 3; k <= 4 && !rc; k++) {
    if (!l->rungs[k].applies || !l->rungs[k].res.complete) continue;
    rc = bl_check_zeta_eq(m, trains, ntrains, &base, l->rungs[k].res.a_env, (const double(*)[2])known, 2,
                          &l->zeta_eq[k], &l->a_zeta_eq[k], &l->zeta_eq_evals[k], err);
    if (!rc && isnan(l->zeta_eq[k])) {
      char s[160];
      snprintf(s, sizeof s, "no bridge-only zeta in 0.001 .. 19 %% gives the envelope of rung %d", k);
      note_add(l, s);
    }
    if (o->cancel && *o->cancel) rc = bl_error_set(err, BL_ECANCEL, "cancelled");
  }
  return rc;
}
