/* solver.c - the one solver interface: preparing, running, and the
 * coupled-system eigenvalues of `ballast modes`. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "ballast/rail.h"
#include "ballast/soil.h"
#include "engine.h"
#include "engine_impl.h"

/* Every solver's operations (one per record of solver_info.h, which each
 * names by its value), defined in the solver's own file. */
extern const bl_solver_ops bl_approach1_ops, bl_approach2_ops, bl_fe_ops, bl_bridge_ops;
static const bl_solver_ops *const OPS[] = {&bl_approach1_ops, &bl_approach2_ops, &bl_fe_ops, &bl_bridge_ops};

static const bl_solver_ops *ops_for(bl_approach a) {
  for (size_t i = 0; i < sizeof OPS / sizeof OPS[0]; i++)
    if (OPS[i]->approach == a) return OPS[i];
  return NULL;
}

void bl_solver_warn(const bl_model *m, char *warn, size_t len) {
  const bl_solver_ops *ops = ops_for(m->solver.approach);
  if (ops && ops->warn) ops->warn(m, warn, len);
}

#define BL_MAX_DECAY 1e4 /* m */
#define BL_MIN_DECAY 1e-2
#define BL_MAX_F1 1e5 /* Hz */
#define BL_MIN_F1 1e-3

int bl_solver_check_model(const bl_model *m, bl_error *err) {
  int rc = bl_model_check(m, err);
  if (rc) return rc;
  if (m->bridge.supports == BL_SUPPORT_SOIL) {
    double kb, cb, me;
    rc = bl_model_soil(m, &kb, &cb, &me, err);
    if (rc) return rc;
  }
  /* derived scales that set array sizes (grids, segments, modes): refused
   * before any of them is converted to an integer (a cast of a huge double is undefined) */
  double beta = bl_rail_beta(m);
  double decay = 2.0 * M_PI / beta;
  if (!(isfinite(decay) && decay <= BL_MAX_DECAY && decay >= BL_MIN_DECAY))
    return bl_error_set(err, BL_EINVAL,
                        "ballast.kz = %g N/m^2 with rail.EI = %g N m^2 gives a rail decay length 2 pi/beta = %g m "
                        "(eq. 35); allowed %g .. %g m, i.e. %.3g <= ballast.kz <= %.3g N/m^2 for this rail.EI",
                        m->ballast.kz, m->rail.EI, decay, BL_MIN_DECAY, BL_MAX_DECAY,
                        4 * m->rail.EI * pow(2 * M_PI / BL_MAX_DECAY, 4),
                        4 * m->rail.EI * pow(2 * M_PI / BL_MIN_DECAY, 4));
  double f1 = M_PI / (2 * m->bridge.L * m->bridge.L) * sqrt(m->bridge.EI / m->bridge.rhoA);
  if (!(isfinite(f1) && f1 <= BL_MAX_F1 && f1 >= BL_MIN_F1))
    return bl_error_set(err, BL_EINVAL,
                        "bridge.L = %g m, bridge.EI = %g N m^2, bridge.rhoA = %g kg/m give a first bending "
                        "frequency (pi/Lb)^2 sqrt(EI/rhoA)/(2 pi) = %g Hz (eq. 46); allowed %g .. %g Hz",
                        m->bridge.L, m->bridge.EI, m->bridge.rhoA, f1, BL_MIN_F1, BL_MAX_F1);
  return 0;
}

/* check_model: refuse what bl_solver_check_model refuses first (every run);
 * 0 for bl_solver_modes, whose matrices need no train and no run checks. */
static int solver_new(const bl_model *m, bl_approach a, int check_model, bl_solver **out, bl_error *err) {
  *out = NULL;
  const bl_solver_ops *ops = ops_for(a);
  if (!ops) return bl_error_set(err, BL_EINVAL, "solver.approach = %d is not a known solver", (int)a);
  if (bl_model_is_chain(m) && !ops->takes_chain) {
    char lay[256];
    bl_deck_describe(&m->deck, lay, sizeof lay);
    return bl_error_set(err, BL_EINVAL,
                        "bridge.spans = %d spans (%s): the %s solver takes one span only; allowed: a model "
                        "without bridge.spans",
                        m->deck.n, lay, bl_solver_info_of(a)->key);
  }
  if (check_model) {
    int rc = bl_solver_check_model(m, err);
    if (rc) return rc;
  }
  bl_solver *s = calloc(1, sizeof *s);
  if (!s) return bl_error_set(err, BL_ENOMEM, "out of memory (solver)");
  s->ops = ops;
  int rc = bl_model_copy(&s->model, m, err);
  if (rc) {
    free(s);
    return rc;
  }
  s->model.solver.approach = a;
  if (s->model.train.cars.ncars > 0 && (rc = bl_train_axles(&s->model.train.cars, &s->axles, err))) goto fail;
  if ((rc = bl_model_profile(&s->model, &s->profile, err))) goto fail;
  if ((rc = ops->prepare(s, err))) goto fail;
  if ((rc = bl_eng_ws_check(s, bl_modal_structure(s), err))) goto fail;
  *out = s;
  return 0;
fail:
  bl_solver_free(s);
  return rc;
}

int bl_solver_new_approach(const bl_model *m, bl_approach a, bl_solver **out, bl_error *err) {
  return solver_new(m, a, 1, out, err);
}

int bl_solver_new(const bl_model *m, bl_solver **out, bl_error *err) {
  return solver_new(m, m->solver.approach, 1, out, err);
}

int bl_solver_run(const bl_solver *s, double v, const bl_run_opts *opt, const bl_recorder *rec, bl_run_info *info,
                  bl_error *err) {
  if (!(isfinite(v) && v > 0 && v <= 500))
    return bl_error_set(err, BL_EINVAL, "speed %g m/s is out of range: expected (0, 500] m/s", v);
  for (int i = 0; i < opt->npoints; i++)
    if (!(opt->x[i] >= 0 && opt->x[i] <= bl_model_deck_length(&s->model)))
      return bl_error_set(err, BL_EINVAL, "output point x = %g m is outside the bridge [0, %g] m", opt->x[i],
                          bl_model_deck_length(&s->model));
  if (s->axles.n <= 0) return bl_error_set(err, BL_EINVAL, "the model has no train (train.name = \"%s\")", s->model.train.name);
  if (v > bl_solver_max_speed(s)) return s->ops->speed_error(s, v, err);
  bl_run_info tmp;
  if (!info) info = &tmp;
  memset(info, 0, sizeof *info);
  double t_after = opt->t_after >= 0 ? opt->t_after : s->model.solver.t_after;
  bl_run_times(s, v, t_after, info);
  long nsteps;
  int rc = bl_run_steps(info->t_end, s->model.solver.dt, &nsteps, err);
  if (rc) return rc;
  memset(info, 0, sizeof *info);
  return s->ops->run(s, v, opt, rec, info, err);
}

int bl_solver_reseed(const bl_solver *base, uint64_t seed, bl_solver **out, bl_error *err) {
  *out = NULL;
  bl_solver *s = calloc(1, sizeof *s);
  if (!s) return bl_error_set(err, BL_ENOMEM, "out of memory (solver)");
  s->ops = base->ops;
  int rc = bl_model_copy(&s->model, &base->model, err);
  if (rc) {
    free(s);
    return rc;
  }
  s->model.irregularity.seed = seed;
  s->impl = base->impl, s->impl_shared = 1;
  if (s->model.train.cars.ncars > 0 && (rc = bl_train_axles(&s->model.train.cars, &s->axles, err))) goto fail;
  if ((rc = bl_model_profile(&s->model, &s->profile, err))) goto fail;
  *out = s;
  return 0;
fail:
  bl_solver_free(s);
  return rc;
}

int bl_solver_has_ballast_x(const bl_solver *s) { return s->ops->set_ballast_x && !s->impl_shared; }

int bl_solver_set_ballast_x(bl_solver *s, double kx, double cx, bl_error *err) {
  if (!s->ops->set_ballast_x)
    return bl_error_set(err, BL_EINVAL, "ballast.kx, ballast.cx: the %s solver cannot change them in place; "
                        "prepare a new solver", bl_solver_info_of(s->ops->approach)->key);
  if (s->impl_shared)
    return bl_error_set(err, BL_EINVAL, "ballast.kx, ballast.cx: a reseeded solver shares its set-up with its base "
                        "and cannot change them in place; prepare a new solver");
  double kx0 = s->model.ballast.kx, cx0 = s->model.ballast.cx;
  s->model.ballast.kx = kx, s->model.ballast.cx = cx;
  int rc = bl_solver_check_model(&s->model, err);
  if (!rc) rc = s->ops->set_ballast_x(s, err);
  if (rc) s->model.ballast.kx = kx0, s->model.ballast.cx = cx0;
  return rc;
}

const char *bl_solver_name(const bl_solver *s) { return bl_solver_info_of(s->ops->approach)->key; }
const bl_model *bl_solver_model(const bl_solver *s) { return &s->model; }

void bl_solver_free(bl_solver *s) {
  if (!s) return;
  if (s->ops && s->ops->destroy && s->impl && !s->impl_shared) s->ops->destroy(s);
  bl_axles_free(&s->axles);
  bl_profile_free(s->profile);
  bl_model_free(&s->model);
  free(s);
}

const bl_structure *bl_modal_structure(const bl_solver *s) {
  return s->ops->structure ? s->ops->structure(s) : NULL;
}

double bl_solver_max_speed(const bl_solver *s) {
  return s->ops->max_speed ? s->ops->max_speed(s) : 1e300;
}

int bl_recorder_stopped(int status, double v, double t, bl_error *err) {
  if (status == BL_ENOMEM)
    return bl_error_set(err, BL_ENOMEM, "out of memory recording the response at speed %g m/s, t = %.4f s", v, t);
  if (status > 0 && status != BL_ECANCEL)
    return bl_error_set(err, status, "the recorder stopped the run at speed %g m/s, t = %.4f s", v, t);
  return bl_error_set(err, BL_ECANCEL, "cancelled at speed %g m/s, t = %.4f s", v, t);
}

int bl_run_steps(double t_end, double dt, long *nsteps, bl_error *err) {
  double n = ceil(t_end / dt - 1e-9);
  *nsteps = 0;
  if (!(n >= BL_MIN_STEPS && n <= BL_MAX_STEPS)) /* also NaN and inf: before any conversion */
    return bl_error_set(err, BL_EINVAL,
                        "the run from A to D takes %.4g s, which at solver.dt = %.4g s is %.4g time steps; "
                        "allowed %d .. %.0e (check the speed and solver.dt)",
                        t_end, dt, n, BL_MIN_STEPS, (double)BL_MAX_STEPS);
  *nsteps = (long)n;
  return BL_OK;
}

void bl_run_times(const bl_solver *s, double v, double t_after, bl_run_info *info) {
  double L0 = s->model.rail.L0, Lb = bl_model_deck_length(&s->model);
  double dl = s->axles.n > 0 ? s->axles.d_m[s->axles.n - 1] : 0;
  info->tB = L0 / v;
  info->tC = (L0 + Lb + dl) / v;
  info->tD = (2 * L0 + Lb + dl) / v;
  info->t_end = info->tD + (t_after > 0 ? t_after : 0);
}

/* ---- eigenvalues of the track-bridge system without train ---------------- */

typedef struct { double re, im, mag; } eig;
static int cmp_eig(const void *a, const void *b) {
  double x = ((const eig *)a)->mag, y = ((const eig *)b)->mag;
  return (x > y) - (x < y);
}

static void arrow_dense(const bl_arrow *a, double *A, int n) {
  int nb = a->nb, nd = a->nd;
  memset(A, 0, sizeof(double) * n * n);
  for (int i = 0; i < nb; i++)
    for (int j = 0; j < nb; j++) A[i * n + j] = a->Q[i * nb + j];
  for (int i = 0; i < nb; i++)
    for (int j = 0; j < nd; j++) A[i * n + nb + j] = a->U[(size_t)i * nd + j], A[(nb + j) * n + i] = a->L[(size_t)j * nb + i];
  for (int j = 0; j < nd; j++) A[(nb + j) * n + nb + j] = a->D[j];
}

int bl_solver_modes(const bl_model *m, int nmax, double *f_Hz, double *zeta, int *nout, bl_error *err) {
  bl_solver *s = NULL;
  *nout = 0;
  int rc = solver_new(m, BL_APPROACH_1, 0, &s, err);
  if (rc) return rc;
  const bl_structure *st = bl_modal_structure(s);
  int n = st->nq, N = 2 * n;
  double *M = malloc(sizeof(double) * n * n), *C = malloc(sizeof(double) * n * n), *K = malloc(sizeof(double) * n * n);
  double *Aeq = calloc((size_t)N * N, sizeof(double)), *wr = malloc(sizeof(double) * N), *wi = malloc(sizeof(double) * N);
  lapack_int *piv = malloc(sizeof(lapack_int) * n);
  eig *ev = malloc(sizeof(eig) * N);
  if (!M || !C || !K || !Aeq || !wr || !wi || !piv || !ev) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory (modes)");
    goto done;
  }
  arrow_dense(&st->M, M, n), arrow_dense(&st->C, C, n), arrow_dense(&st->K, K, n);
  /* state matrix [[0, I], [-M^-1 K, -M^-1 C]] (row-major) */
  double *MK = malloc(sizeof(double) * n * 2 * n);
  if (!MK) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory (modes)");
    goto done;
  }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) MK[i * 2 * n + j] = K[i * n + j], MK[i * 2 * n + n + j] = C[i * n + j];
  if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, n, 2 * n, M, n, piv, MK, 2 * n)) {
    free(MK);
    rc = bl_error_set(err, BL_ENUM, "modes: singular mass matrix");
    goto done;
  }
  for (int i = 0; i < n; i++) Aeq[i * N + n + i] = 1.0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < 2 * n; j++) Aeq[(n + i) * N + j] = -MK[i * 2 * n + j];
  free(MK);
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', N, Aeq, N, wr, wi, NULL, N, NULL, N)) {
    rc = bl_error_set(err, BL_ENUM, "modes: eigenvalue solver (dgeev) failed");
    goto done;
  }
  int ne = 0;
  for (int i = 0; i < N; i++)
    if (wi[i] > 0) ev[ne].re = wr[i], ev[ne].im = wi[i], ev[ne].mag = hypot(wr[i], wi[i]), ne++;
  qsort(ev, (size_t)ne, sizeof(eig), cmp_eig);
  for (int i = 0; i < ne && i < nmax; i++) {
    f_Hz[i] = ev[i].mag / (2 * M_PI);
    zeta[i] = -ev[i].re / ev[i].mag;
    (*nout)++;
  }
done:
  free(M), free(C), free(K), free(Aeq), free(wr), free(wi), free(piv), free(ev);
  bl_solver_free(s);
  return rc;
}
