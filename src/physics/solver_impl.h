/* solver_impl.h - internal: the solver vtable shared by all approaches. */
#ifndef BALLAST_SOLVER_IMPL_H
#define BALLAST_SOLVER_IMPL_H

#include "ballast/solver.h"
#include "ballast/train.h"
#include "ballast/irregularity.h"

struct bl_solver;
struct bl_structure;
/* One solver type (GSL's step types, FFTW's plans): every question that
 * depends on the solver is answered here, never by testing which table a
 * solver has. */
typedef struct bl_solver_ops {
  bl_approach approach; /* its record (solver_info.h): name, tag, key, title, flags */
  /* Speed-independent set-up; store state in s->impl. */
  int (*prepare)(struct bl_solver *s, bl_error *err);
  /* One crossing; must not modify s (called concurrently). */
  int (*run)(const struct bl_solver *s, double v, const bl_run_opts *opt, const bl_recorder *rec,
             bl_run_info *info, bl_error *err);
  void (*destroy)(struct bl_solver *s);
  /* The modal structure of a prepared modal solver; NULL: none (FE). */
  const struct bl_structure *(*structure)(const struct bl_solver *s);
  /* Largest speed integrated stably at the model's dt [m/s]; NULL: no limit. */
  double (*max_speed)(const struct bl_solver *s);
  /* The error for a speed above max_speed (names the limit and the remedy). */
  int (*speed_error)(const struct bl_solver *s, double v, bl_error *err);
  /* Optional: the warnings (suspicious but legal values) of a model this
   * solver is to run, appended to warn (bl_warn_append); NULL: none. */
  void (*warn)(const bl_model *m, char *warn, size_t len);
  /* s->model.ballast.kx and cx were changed: rebuild what depends on them so
   * that runs equal those of a solver prepared with them; on failure s is as
   * before.  NULL: not provided (bl_solver_set_ballast_x refuses). */
  int (*set_ballast_x)(struct bl_solver *s, bl_error *err);
  /* 1: the solver takes a deck layout (bridge.spans); 0: refused. */
  int takes_chain;
} bl_solver_ops;

struct bl_solver {
  const bl_solver_ops *ops;
  bl_model model;        /* private copy */
  bl_axles axles;        /* axle list of the train */
  bl_profile *profile;   /* irregularity r(x) */
  void *impl;
  int impl_shared;       /* impl belongs to another solver (bl_solver_reseed) */
};

/* Each solver file defines one `const bl_solver_ops bl_<name>_ops`; solver.c
 * declares and lists them (the one list of solver operations). */

/* Shared kinematics (share/doc/model.md "Start and end"): axle k at x_k(t) = -L0 + v t - d_k. */
void bl_run_times(const bl_solver *s, double v, double t_after, bl_run_info *info);
/* Number of time steps ceil(t_end/dt), refused (BL_EINVAL, naming t_end, dt
 * and the count) outside [BL_MIN_STEPS, BL_MAX_STEPS] or when not finite, so
 * that a degenerate count never reaches an integer conversion or a run that
 * records nothing. */
#define BL_MIN_STEPS 2
#define BL_MAX_STEPS 100000000L
int bl_run_steps(double t_end, double dt, long *nsteps, bl_error *err);
static inline double bl_axle_x(const bl_solver *s, int k, double v, double t) {
  return -s->model.rail.L0 + v * t - s->axles.d_m[k];
}

/* The error of a recorder that stopped a run at time t: its own bl_status
 * when it returned one (BL_ENOMEM: out of memory), else BL_ECANCEL. */
int bl_recorder_stopped(int status, double v, double t, bl_error *err);

#endif
