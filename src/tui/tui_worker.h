/* tui_worker.h - runs a spectrum, a single crossing or a parameter sweep
 * in a background thread through the public solver interface, so the
 * workbench stays responsive.  Progress is read under a mutex; a cancel
 * flag stops the run and keeps what finished.  No curses. */
#ifndef BALLAST_TUI_WORKER_H
#define BALLAST_TUI_WORKER_H

#include <pthread.h>
#include "ballast/check_ladder.h"
#include "ballast/error.h"
#include "ballast/model.h"
#include "ballast/params.h"
#include "ballast/solver.h"
#include "tui_runs.h"

/* TUI_JOB_LADDER: the EN check's decomposition ladder (check_ladder.h) of
 * the job's model and trains with the job's check options */
typedef enum { TUI_JOB_SPECTRUM = 0, TUI_JOB_HISTORY = 1, TUI_JOB_SWEEP = 2, TUI_JOB_LADDER = 3 } tui_job_kind;

#define TUI_SWEEP_MAX 12
#define TUI_WORKER_RESULTS TUI_SWEEP_MAX

typedef struct tui_job {
  tui_job_kind kind;
  bl_model model;               /* resolved (train, PSD) and validated; the worker owns it */
  /* sweep: p takes base value times each multiplier; the base is
   * sweep_base when has_base (the model as loaded), else p's value in model */
  const bl_param *sweep_p;
  double mult[TUI_SWEEP_MAX];
  int nmult;
  int sweep_id;
  int has_base;
  double sweep_base;
  /* a finished spectrum of exactly member i's model, used instead of
   * running it again (the worker takes ownership; NULL: run it) */
  tui_run *reuse[TUI_SWEEP_MAX];
  int threads;                  /* spectrum threads, 0 = OpenMP default */
  /* ladder: the trains (the worker owns them) and the check's options
   * (cancel and progress are the worker's) */
  bl_train *trains;
  int ntrains;
  bl_check_opts check;
} tui_job;

typedef struct tui_progress {
  int running;                  /* a job is in flight (not yet collected) */
  long done, total;             /* units of work (speeds, or time steps) */
  double elapsed_s, left_s;     /* left_s < 0: unknown yet */
  double first_curve_s;         /* job start to the first whole (coarse) curve, < 0: not yet */
  char phase[96];
} tui_progress;

typedef struct tui_worker {
  pthread_t thread;
  pthread_mutex_t mu;
  int started, finished;        /* thread created; thread body returned */
  volatile int cancel;
  tui_job job;
  long done, total;
  double t0;                    /* monotonic start [s] */
  /* the time-left estimate: work of a speed ~ its number of time steps
   * ~ 1/v; solver set-up time counted apart (prep_s over nprep members) */
  double work_done, work_total, prep_s, t_first_curve;
  int nprep, members_left;
  /* progressive spectra: the curve so far after each refinement stage
   * (owned until taken), preview_gen counts them */
  tui_run *preview;
  int preview_gen;
  char phase[96];
  /* results, valid after finishing */
  tui_run *results[TUI_WORKER_RESULTS];
  int nresults, ntaken;         /* ntaken: handed over while running */
  int status;                   /* 0, BL_ECANCEL or an error */
  bl_check_ladder *ladder;      /* a ladder job's result (the rungs computed), until taken */
  bl_error err;
  /* the last prepared solver, reused while only study.* changes (a new
   * speed needs no new set-up); touched by the worker thread only */
  struct bl_solver *cache;
  char *cache_key;
  int cache_hits;
} tui_worker;

void tui_worker_init(tui_worker *w);
/* Start job (the worker takes the job's model, even on failure).
 * Fails with BL_EINVAL when a job is still in flight. */
int tui_worker_start(tui_worker *w, tui_job *job, bl_error *err);
/* Fill progress; returns 1 when a job has finished and awaits collection. */
int tui_worker_poll(tui_worker *w, tui_progress *pr);
void tui_worker_cancel(tui_worker *w);
/* Runs finished since the last call (the members of a sweep so far), handed
 * over while the job goes on; the caller owns them (at most
 * TUI_WORKER_RESULTS).  Returns the count. */
int tui_worker_take_finished(tui_worker *w, tui_run **runs);
/* The spectrum so far (coarse grid first, then refined) when a newer one
 * than *gen was published: the caller owns the copy.  NULL otherwise. */
tui_run *tui_worker_take_preview(tui_worker *w, int *gen);
/* Order of the speeds of a progressive spectrum: stage[i] (0, 1, ...) of
 * speed i of n: stage 0 is every 2^k-th speed and the last (about five
 * speeds over the whole range), each later stage halves the spacing.
 * Returns the number of stages. */
int tui_progressive_stages(int n, int *stage);
/* Join a finished (or, with wait = 1, a running) job and hand over its runs
 * (caller owns them).  Returns the job status; err gets its message. */
int tui_worker_collect(tui_worker *w, int wait, tui_run **runs, int *nruns, bl_error *err);
/* The ladder of a collected ladder job (the rungs computed, also after a
 * cancel or a failure); the caller owns it (bl_check_ladder_free, free).
 * NULL when there is none. */
bl_check_ladder *tui_worker_take_ladder(tui_worker *w);
/* Cancel, join and free whatever is left (at exit). */
void tui_worker_destroy(tui_worker *w);
/* Parse "PATH m1,m2,..." (or "PATH: m1 m2 ...") for a sweep: PATH must be
 * a REAL or INT parameter, multipliers finite and > 0, at most
 * TUI_SWEEP_MAX of them.*/
int tui_sweep_parse(const char *text, const bl_param **p, double *mult, int *n, bl_error *err);

/* Legend text of a sweep member with value v of p: "kx = 5.2e+06 N/m^2". */
void tui_sweep_tag(const bl_param *p, double v, char *buf, size_t len);

/* Monotonic clock [s]. */
double tui_now(void);

#endif
