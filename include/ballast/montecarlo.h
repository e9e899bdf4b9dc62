/* montecarlo.h - response spectra over random track-irregularity
 * realisations: work items, their schedule, the runner and the
 * statistics per speed.
 *
 * A job is nsets parameter sets (models) x nseeds irregularity seeds x
 * nspeeds speeds.  One work item is one crossing: (set, seed, speed).  Its
 * canonical index is  item = (set * nseeds + seed) * nspeeds + speed,  so
 * the rows of one (set, seed) form one ordinary spectrum.  Each item's
 * model is models[set] with irregularity.seed = seeds[seed]; profiles are
 * counter-based (bl_profile_psd), so an item's result does not depend on
 * which other items run, in which order, on which thread or MPI rank.
 *
 * Everything here is pure (no I/O, no globals); the runner uses OpenMP. */
#ifndef BALLAST_MONTECARLO_H
#define BALLAST_MONTECARLO_H

#include <stdint.h>
#include "ballast/error.h"
#include "ballast/model.h"
#include "ballast/spectrum.h"

#define BL_MC_MAX_FRACTILES 8
#define BL_MC_MAX_SEEDS 1000000

/* The statistics are per quantity of the quantity table (bl_quantity,
 * response.h: BL_QTY_N of them, in its order). */

/* ------------------------------------------------------------ statistics */

/* Statistics of one sample (one quantity at one speed over the seeds). */
typedef struct bl_mc_stat {
  double mean;                     /* arithmetic mean */
  double std;                      /* sample standard deviation, divisor n - 1 */
  double min, max;
  double q[BL_MC_MAX_FRACTILES];   /* fractiles, in the order asked for */
} bl_mc_stat;

/* Quantile of sorted[0..n) (ascending) at probability p in [0, 1] by
 * linear interpolation between order statistics (Hyndman & Fan type 7,
 * the default of R and NumPy): h = (n - 1) p, j = floor(h),
 * Q = x[j] + (h - j) (x[j+1] - x[j]).  Q(0) = min, Q(1) = max. */
double bl_quantile_type7(const double *sorted, int n, double p);

/* Seeds a fractile of fractile_pct percent needs to mean more than the
 * largest values: a p-fractile of n samples (type 7) interpolates between the
 * two largest while p > (n - 2) / (n - 1), so with fewer than
 * 1 + 1 / (1 - p) seeds (21 for 95 %) it says little more than the maximum.  0 for p <= 50 % or >= 100 %
 * (the median and the maximum need no more than two). */
int bl_mc_fractile_seeds_needed(double fractile_pct);

/* Statistics of x[0..n), n >= 2, all finite; fractiles_pct in [0, 100]
 * (at most BL_MC_MAX_FRACTILES).  The mean and the squared deviations are
 * summed in index order (two-pass), so the result is reproducible bit for
 * bit.  work: n doubles of scratch (sorted copy). */
int bl_mc_sample_stats(const double *x, int n, const double *fractiles_pct, int nfrac,
                       double *work, bl_mc_stat *out, bl_error *err);

/* ------------------------------------------------------------ work items */

typedef struct bl_mc_job {
  int nsets;
  const bl_model *models;        /* nsets valid models, train resolved, irregularity psd */
  int nseeds;
  const uint64_t *seeds;         /* nseeds seeds (distinct) */
  int nspeeds;
  const double *speeds;          /* nspeeds speeds [m/s] */
  bl_spectrum_opts opts;         /* npoints, cutoff_Hz, threads, cancel, progress (per item) */
} bl_mc_job;

typedef struct bl_mc_item { int set, seed, speed; } bl_mc_item;

long bl_mc_item_count(const bl_mc_job *j);
/* "work item N (seed S, v = V m/s)" (with the parameter set when nsets > 1). */
void bl_mc_item_describe(const bl_mc_job *j, long item, char *buf, size_t len);
void bl_mc_item_decode(const bl_mc_job *j, long item, bl_mc_item *out);
/* Check counts, pointers, speeds (finite, > 0) and seeds (distinct). */
int bl_mc_job_check(const bl_mc_job *j, bl_error *err);

/* Estimated cost of a crossing in time steps: the run lasts from the first
 * axle at A until the last leaves D, (Lr + train length)/v, plus the free
 * vibration t_after, at step dt (share/doc/model.md "Start and end").  Only the
 * schedule uses it; results never depend on it. */
double bl_mc_item_cost(const bl_model *m, double speed_mps);

/* The schedule: a permutation of all items, longest (estimated) first,
 * ties in canonical order, so that the slow low-speed crossings do not end
 * up last on one thread or rank.  order: bl_mc_item_count(j) entries. */
int bl_mc_schedule(const bl_mc_job *j, long *order, bl_error *err);

/* A dispatch queue over the schedule for nworkers workers (threads or
 * ranks) that pull items.  bl_mc_queue_take hands out up to max items, each
 * exactly once: it scans the pending items whose cost is within 10 % of
 * the longest pending one and prefers those whose (set, seed) the worker
 * already holds a solver for (so a worker prepares few solvers), then
 * takes the longest pending ones (affinity is off when workers x (set,
 * seed) pairs exceed 64 Mi).  Returns the number taken (0: empty). */
typedef struct bl_mc_queue bl_mc_queue;
int bl_mc_queue_new(const bl_mc_job *j, int nworkers, bl_mc_queue **out, bl_error *err);
int bl_mc_queue_take(bl_mc_queue *q, int worker, int max, long *items);
long bl_mc_queue_pending(const bl_mc_queue *q);
void bl_mc_queue_free(bl_mc_queue *q);

/* --------------------------------------------------------------- results */

/* What bl_spectrum reports about a set (same for all its items). */
typedef struct bl_mc_setinfo {
  int known;            /* 1 once an item of the set finished */
  int npoints;
  double cutoff_Hz;
  char filtered[48];    /* the filtered column's name (bl_response_cutoff_rule_find) */
  char solver[32];
} bl_mc_setinfo;

typedef struct bl_mc_result {
  int nsets, nseeds, nspeeds;
  bl_spectrum_row *rows;   /* all items, canonical order; done = 1 when computed */
  long ndone;
  bl_mc_setinfo *sets;     /* nsets */
  int nfrac;
  double fractiles_pct[BL_MC_MAX_FRACTILES];
  bl_mc_stat *stats;       /* [set][speed][quantity], after bl_mc_compute_stats */
} bl_mc_result;

int bl_mc_result_init(const bl_mc_job *j, bl_mc_result *r, bl_error *err);
void bl_mc_result_free(bl_mc_result *r);
/* The rows of one (set, seed) as a spectrum (points into r; do not free). */
const bl_spectrum_row *bl_mc_spectrum_rows(const bl_mc_result *r, int set, int seed);
const bl_mc_stat *bl_mc_stat_at(const bl_mc_result *r, int set, int speed, int q);

/* Solvers of a job, one per (set, seed), built on first use (thread-safe)
 * and kept until bl_mc_cache_free.  A caller may hand in a solver it owns
 * (bl_mc_cache_put, not freed by the cache). */
typedef struct bl_mc_cache bl_mc_cache;
int bl_mc_cache_new(const bl_mc_job *j, bl_mc_cache **out, bl_error *err);
int bl_mc_cache_put(bl_mc_cache *c, int set, int seed, const bl_solver *s);
int bl_mc_cache_count(const bl_mc_cache *c);   /* solvers built or put */
void bl_mc_cache_free(bl_mc_cache *c);

/* Run items[0..n) (in that order, OpenMP dynamic over opts.threads threads;
 * each item through bl_spectrum_run with one speed and one thread, exactly
 * as a serial spectrum computes it) into r->rows[item].  On failure the
 * remaining items are skipped, *failed_item (if non-NULL) is the failing
 * item with the lowest canonical index and err names it (set, seed, speed).
 * opts.progress is called (serialised) with (items done, n). */
int bl_mc_run_items(const bl_mc_job *j, bl_mc_cache *c, const long *items, long n,
                    bl_mc_result *r, long *failed_item, bl_error *err);
/* All items of the job in schedule order (cache built internally). */
int bl_mc_run(const bl_mc_job *j, bl_mc_result *r, bl_error *err);

/* Statistics over the seeds of every (set, speed, quantity); all rows must
 * be done and nseeds >= 2. */
int bl_mc_compute_stats(bl_mc_result *r, const double *fractiles_pct, int nfrac, bl_error *err);

#endif
