/* montecarlo.c - work items of a Monte Carlo spectrum job (parameter set x
 * irregularity seed x speed), their schedule, the per-(set, seed) solver
 * cache and the runner.
 *
 * Reproducibility: an item is always computed by bl_spectrum_run on a
 * solver built from models[set] with irregularity.seed = seeds[seed], for
 * the one speed, on one thread.  The profile of a seed is a pure function
 * of the seed (counter-based phases, irregularity.c), the solver is
 * immutable once prepared, so the row is the same bits whatever else runs,
 * in whatever order, on whatever thread or MPI rank. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/montecarlo.h"
#include "ballast/response.h"
#include "ballast/solver.h"

long bl_mc_item_count(const bl_mc_job *j) {
  return (long)j->nsets * (long)j->nseeds * (long)j->nspeeds;
}

void bl_mc_item_decode(const bl_mc_job *j, long item, bl_mc_item *out) {
  out->speed = (int)(item % j->nspeeds);
  long pair = item / j->nspeeds;
  out->seed = (int)(pair % j->nseeds);
  out->set = (int)(pair / j->nseeds);
}

static int cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return (x > y) - (x < y);
}

int bl_mc_job_check(const bl_mc_job *j, bl_error *err) {
  if (!j || j->nsets < 1 || !j->models)
    return bl_error_set(err, BL_EINVAL, "Monte Carlo job: at least one parameter set (model) needed");
  if (j->nseeds < 1 || j->nseeds > BL_MC_MAX_SEEDS || !j->seeds)
    return bl_error_set(err, BL_EINVAL, "Monte Carlo job: %d seeds; allowed 1..%d", j->nseeds,
                        BL_MC_MAX_SEEDS);
  if (j->nspeeds < 1 || !j->speeds)
    return bl_error_set(err, BL_EINVAL, "Monte Carlo job: at least one speed needed");
  if ((double)j->nsets * j->nseeds * j->nspeeds > 1e9)
    return bl_error_set(err, BL_EINVAL,
                        "Monte Carlo job: %d sets x %d seeds x %d speeds is more than 1e9 work items",
                        j->nsets, j->nseeds, j->nspeeds);
  for (int i = 0; i < j->nspeeds; i++)
    if (!(isfinite(j->speeds[i]) && j->speeds[i] > 0.0))
      return bl_error_set(err, BL_EINVAL, "speed %d = %g m/s: must be finite and > 0 m/s", i + 1,
                          j->speeds[i]);
  /* distinct seeds: sort a copy (a duplicated seed would count one
   * realisation twice and bias the statistics) */
  uint64_t *s = malloc((size_t)j->nseeds * sizeof *s);
  if (!s) return bl_error_set(err, BL_ENOMEM, "out of memory checking %d seeds", j->nseeds);
  memcpy(s, j->seeds, (size_t)j->nseeds * sizeof *s);
  qsort(s, (size_t)j->nseeds, sizeof *s, cmp_u64);
  int rc = 0;
  for (int i = 1; i < j->nseeds && !rc; i++)
    if (s[i] == s[i - 1])
      rc = bl_error_set(err, BL_EINVAL, "seed %llu appears twice; seeds must be distinct",
                        (unsigned long long)s[i]);
  free(s);
  return rc;
}

double bl_mc_item_cost(const bl_model *m, double speed_mps) {
  double Ltrain = bl_train_length(&m->train.cars);
  if (!isfinite(Ltrain) || Ltrain < 0.0) Ltrain = 0.0;
  double Lr = bl_model_rail_length(m); /* a chain: its whole deck */
  double t_after = m->solver.t_after > 0.0 ? m->solver.t_after : 0.0;
  double dt = m->solver.dt > 0.0 ? m->solver.dt : 1.0;
  double t = (Lr + Ltrain) / speed_mps + t_after;
  return t / dt;
}

/* ---------------------------------------------------------------- schedule */

typedef struct { double cost; long item; } costed;

static int cmp_costed(const void *a, const void *b) {
  const costed *x = a, *y = b;
  if (x->cost != y->cost) return x->cost > y->cost ? -1 : 1;
  return (x->item > y->item) - (x->item < y->item);
}

int bl_mc_schedule(const bl_mc_job *j, long *order, bl_error *err) {
  long n = bl_mc_item_count(j);
  costed *c = malloc((size_t)n * sizeof *c);
  if (!c) return bl_error_set(err, BL_ENOMEM, "out of memory scheduling %ld work items", n);
  for (long i = 0; i < n; i++) {
    bl_mc_item it;
    bl_mc_item_decode(j, i, &it);
    c[i].cost = bl_mc_item_cost(&j->models[it.set], j->speeds[it.speed]);
    c[i].item = i;
  }
  qsort(c, (size_t)n, sizeof *c, cmp_costed);
  for (long i = 0; i < n; i++) order[i] = c[i].item;
  free(c);
  return 0;
}

/* ----------------------------------------------------------------- results */

int bl_mc_result_init(const bl_mc_job *j, bl_mc_result *r, bl_error *err) {
  memset(r, 0, sizeof *r);
  int rc = bl_mc_job_check(j, err);
  if (rc) return rc;
  long n = bl_mc_item_count(j);
  r->rows = calloc((size_t)n, sizeof *r->rows);
  r->sets = calloc((size_t)j->nsets, sizeof *r->sets);
  if (!r->rows || !r->sets) {
    bl_mc_result_free(r);
    return bl_error_set(err, BL_ENOMEM, "out of memory for %ld work items", n);
  }
  r->nsets = j->nsets;
  r->nseeds = j->nseeds;
  r->nspeeds = j->nspeeds;
  for (long i = 0; i < n; i++) r->rows[i].v = j->speeds[i % j->nspeeds];
  return 0;
}

void bl_mc_result_free(bl_mc_result *r) {
  if (!r) return;
  free(r->rows);
  free(r->sets);
  free(r->stats);
  memset(r, 0, sizeof *r);
}

const bl_spectrum_row *bl_mc_spectrum_rows(const bl_mc_result *r, int set, int seed) {
  return &r->rows[((long)set * r->nseeds + seed) * r->nspeeds];
}

/* ------------------------------------------------------------------- cache */

typedef struct cache_entry {
  omp_lock_t lock;
  bl_solver *solver;  /* built here (owned) */
  const bl_solver *borrowed;
  int rc;             /* preparation failed: the code, message in err */
  bl_error err;
  long left;          /* release mode: items of this pair not yet finished */
  double cutoff;      /* the pair's acceleration cutoff [Hz] (bl_response_cutoff), 0 until known:
                       * found once per pair, not in every item (its default needs the bridge's
                       * complex modes, ~45 M instructions, as much as a short crossing) */
  char filtered[48];  /* the filtered column's name for that cutoff (bl_response_cutoff_rule_find) */
} cache_entry;

struct bl_mc_cache {
  const bl_mc_job *job;
  long npairs;
  cache_entry *e;
  cache_entry *base;  /* per parameter set: the solver whose set-up the seeds share */
};

int bl_mc_cache_new(const bl_mc_job *j, bl_mc_cache **out, bl_error *err) {
  *out = NULL;
  int rc = bl_mc_job_check(j, err);
  if (rc) return rc;
  bl_mc_cache *c = calloc(1, sizeof *c);
  long np = (long)j->nsets * j->nseeds;
  if (c) c->e = calloc((size_t)np, sizeof *c->e), c->base = calloc((size_t)j->nsets, sizeof *c->base);
  if (!c || !c->e || !c->base) {
    if (c) free(c->e), free(c->base);
    free(c);
    return bl_error_set(err, BL_ENOMEM, "out of memory for %ld solver slots", np);
  }
  c->job = j;
  c->npairs = np;
  for (long i = 0; i < np; i++) omp_init_lock(&c->e[i].lock);
  for (int i = 0; i < j->nsets; i++) omp_init_lock(&c->base[i].lock);
  *out = c;
  return 0;
}

int bl_mc_cache_put(bl_mc_cache *c, int set, int seed, const bl_solver *s) {
  if (set < 0 || set >= c->job->nsets || seed < 0 || seed >= c->job->nseeds) return BL_EINVAL;
  cache_entry *e = &c->e[(long)set * c->job->nseeds + seed];
  omp_set_lock(&e->lock);
  e->borrowed = s, e->cutoff = 0;
  omp_unset_lock(&e->lock);
  return 0;
}

int bl_mc_cache_count(const bl_mc_cache *c) {
  int n = 0;
  for (long i = 0; i < c->npairs; i++) n += (c->e[i].solver || c->e[i].borrowed);
  return n;
}

void bl_mc_cache_free(bl_mc_cache *c) {
  if (!c) return;
  for (long i = 0; i < c->npairs; i++) {
    bl_solver_free(c->e[i].solver);
    omp_destroy_lock(&c->e[i].lock);
  }
  for (int i = 0; i < c->job->nsets; i++) { /* after the seeds' solvers that share them */
    bl_solver_free(c->base[i].solver);
    omp_destroy_lock(&c->base[i].lock);
  }
  free(c->e), free(c->base);
  free(c);
}

/* The solver of parameter set `set` prepared once (its speed-independent
 * set-up is shared by every seed), by the first thread that needs it. */
static int base_get(bl_mc_cache *c, int set, const bl_solver **s, bl_error *err) {
  cache_entry *e = &c->base[set];
  omp_set_lock(&e->lock);
  if (!e->solver && !e->rc) {
    bl_error_clear(&e->err);
    e->rc = bl_solver_new(&c->job->models[set], &e->solver, &e->err);
  }
  int rc = e->rc;
  if (rc && err) *err = e->err;
  *s = e->solver;
  omp_unset_lock(&e->lock);
  return rc;
}

/* The solver of (set, seed), made by the first thread that needs it from
 * the set's base solver (bl_solver_reseed: only the profile of the seed is
 * built; the rows are those of a solver prepared from scratch); one lock per
 * pair, so different seeds are made in parallel. */
static int cache_get(bl_mc_cache *c, int set, int seed, const bl_solver **s, double *cutoff, char *filtered,
                     bl_error *err) {
  cache_entry *e = &c->e[(long)set * c->job->nseeds + seed];
  omp_set_lock(&e->lock);
  if (!e->borrowed && !e->solver && !e->rc) {
    const bl_solver *b = NULL;
    bl_error_clear(&e->err);
    e->rc = base_get(c, set, &b, &e->err);
    if (!e->rc) e->rc = bl_solver_reseed(b, c->job->seeds[seed], &e->solver, &e->err);
  }
  int rc = e->rc;
  if (rc && err) *err = e->err;
  *s = e->borrowed ? e->borrowed : e->solver;
  if (!rc && !(e->cutoff > 0)) {
    const bl_model *m = bl_solver_model(*s);
    bl_cutoff_rule rule = c->job->opts.cutoff_rule == BL_CUTOFF_PAPER ? BL_CUTOFF_PAPER : BL_CUTOFF_EN;
    if ((rc = bl_response_cutoff_rule_find(m, c->job->opts.cutoff_Hz, rule, &e->cutoff, e->filtered,
                                           sizeof e->filtered, &e->err)) && err)
      *err = e->err;
  }
  *cutoff = e->cutoff;
  if (filtered) memcpy(filtered, e->filtered, sizeof e->filtered);
  omp_unset_lock(&e->lock);
  return rc;
}

/* ------------------------------------------------------------------ runner */

void bl_mc_item_describe(const bl_mc_job *j, long item, char *buf, size_t len) {
  bl_mc_item it;
  bl_mc_item_decode(j, item, &it);
  if (j->nsets > 1)
    snprintf(buf, len, "work item %ld (parameter set %d, seed %llu, v = %g m/s)", item, it.set + 1,
             (unsigned long long)j->seeds[it.seed], j->speeds[it.speed]);
  else
    snprintf(buf, len, "work item %ld (seed %llu, v = %g m/s)", item,
             (unsigned long long)j->seeds[it.seed], j->speeds[it.speed]);
}

static int run_one(const bl_mc_job *j, bl_mc_cache *c, long item, bl_spectrum_row *row,
                   bl_mc_setinfo *info, bl_error *err) {
  bl_mc_item it;
  bl_mc_item_decode(j, item, &it);
  const bl_solver *s = NULL;
  double cutoff = 0;
  char filtered[48] = "";
  int rc = cache_get(c, it.set, it.seed, &s, &cutoff, filtered, err);
  if (rc) return rc;
  bl_spectrum_opts o = j->opts;
  o.cutoff_Hz = cutoff; /* what bl_spectrum_run would find from the same model */
  o.threads = 1;
  o.progress = NULL;
  o.progress_ctx = NULL;
  bl_spectrum sp;
  memset(&sp, 0, sizeof sp);
  rc = bl_spectrum_run(s, &j->speeds[it.speed], 1, &o, &sp, err);
  if (!rc && (sp.n != 1 || !sp.rows || !sp.rows[0].done))
    rc = bl_error_set(err, BL_ENUM, "the spectrum run returned no row");
  if (!rc) {
    *row = sp.rows[0];
    info->known = 1;
    info->npoints = sp.npoints;
    info->cutoff_Hz = sp.cutoff_Hz;
    memcpy(info->filtered, filtered, sizeof info->filtered);
    memcpy(info->solver, sp.solver, sizeof info->solver);
    info->solver[sizeof info->solver - 1] = '\0';
  }
  bl_spectrum_free(&sp);
  return rc;
}

/* A finished item of (set, seed) in release mode: the pair's own solver is
 * freed after its last item (memory stays at a few solvers, not one per seed). */
static void cache_done(bl_mc_cache *c, int set, int seed) {
  cache_entry *e = &c->e[(long)set * c->job->nseeds + seed];
  omp_set_lock(&e->lock);
  if (--e->left == 0) {
    bl_solver_free(e->solver);
    e->solver = NULL;
  }
  omp_unset_lock(&e->lock);
}

static int run_items(const bl_mc_job *j, bl_mc_cache *c, const long *items, long n, bl_mc_result *r,
                     long *failed_item, int release, bl_error *err);

int bl_mc_run_items(const bl_mc_job *j, bl_mc_cache *c, const long *items, long n,
                    bl_mc_result *r, long *failed_item, bl_error *err) {
  return run_items(j, c, items, n, r, failed_item, 0, err);
}

static int run_items(const bl_mc_job *j, bl_mc_cache *c, const long *items, long n, bl_mc_result *r,
                     long *failed_item, int release, bl_error *err) {
  if (failed_item) *failed_item = -1;
  long total = bl_mc_item_count(j);
  for (long k = 0; k < n; k++)
    if (items[k] < 0 || items[k] >= total)
      return bl_error_set(err, BL_EINVAL, "work item %ld out of range 0..%ld", items[k], total - 1);
  /* release mode (the items grouped by pair): the thread that takes the
   * first item of a pair also makes the solver of the next pair, so that the
   * threads arriving there find it ready instead of waiting for its profile */
  long *ahead = NULL;
  if (release) {
    for (long k = 0; k < n; k++) c->e[items[k] / j->nspeeds].left++;
    ahead = malloc(((size_t)n + 1) * sizeof *ahead);
    if (!ahead) return bl_error_set(err, BL_ENOMEM, "out of memory for %ld work items", n);
    long next = -1; /* the pair of the group after the current one */
    for (long k = n - 1; k >= 0; k--) {
      long p = items[k] / j->nspeeds;
      int first = k == 0 || items[k - 1] / j->nspeeds != p;
      ahead[k] = first ? next : -1;
      if (first) next = p;
    }
  }
  int threads = j->opts.threads > 0 ? j->opts.threads : omp_get_max_threads();
  if (threads > n) threads = n > 0 ? (int)n : 1;
  volatile const int *cancel = j->opts.cancel;
  int stop = 0, fail_rc = 0;
  long fail_item = -1, done = 0;
  bl_error fail_err;
  bl_error_clear(&fail_err);

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long k = 0; k < n; k++) {
    int stopped;
#pragma omp atomic read
    stopped = stop;
    if (stopped || (cancel && *cancel)) continue;
    long item = items[k];
    bl_mc_item it;
    bl_mc_item_decode(j, item, &it);
    bl_spectrum_row row;
    bl_mc_setinfo info;
    memset(&info, 0, sizeof info);
    bl_error e;
    bl_error_clear(&e);
    int rc = run_one(j, c, item, &row, &info, &e);
    if (ahead && ahead[k] >= 0) { /* (its own error, if any, is reported by its items) */
      const bl_solver *sn;
      double cn;
      cache_get(c, (int)(ahead[k] / j->nseeds), (int)(ahead[k] % j->nseeds), &sn, &cn, NULL, NULL);
    }
    if (release) cache_done(c, it.set, it.seed);
    if (rc == BL_ECANCEL && cancel && *cancel) continue;
    if (rc) {
#pragma omp critical(bl_mc_fail)
      {
        if (fail_item < 0 || item < fail_item) {
          fail_item = item;
          fail_rc = rc;
          fail_err = e;
        }
      }
#pragma omp atomic write
      stop = 1;
      continue;
    }
    row.done = 1;
    r->rows[item] = row;
#pragma omp critical(bl_mc_done)
    {
      if (!r->sets[it.set].known) r->sets[it.set] = info;
      r->ndone++;
      done++;
      if (j->opts.progress) j->opts.progress(j->opts.progress_ctx, (int)done, (int)n);
    }
  }

  free(ahead);
  if (fail_item >= 0) {
    char what[160];
    bl_mc_item_describe(j, fail_item, what, sizeof what);
    if (failed_item) *failed_item = fail_item;
    return bl_error_set(err, fail_rc, "%s: %s", what, fail_err.msg);
  }
  if (cancel && *cancel)
    return bl_error_set(err, BL_ECANCEL, "cancelled after %ld of %ld work items", done, n);
  return 0;
}

/* All items on this process: pair by pair ((set, seed) in canonical order),
 * each pair's speeds longest first, and a pair's solver freed after its last
 * item, so that only about one solver per thread is alive (a solver holds
 * ~1.3 MB of tables for the ICE 3 case: 100 seeds would otherwise keep 130 MB).
 * Results do not depend on the order (see the top of this file). */
int bl_mc_run(const bl_mc_job *j, bl_mc_result *r, bl_error *err) {
  long n = bl_mc_item_count(j);
  long *order = malloc((size_t)n * sizeof *order);
  if (!order) return bl_error_set(err, BL_ENOMEM, "out of memory for %ld work items", n);
  bl_mc_cache *c = NULL;
  int rc = bl_mc_schedule(j, order, err);
  if (!rc) { /* stable regrouping of the schedule by pair (keeps longest first in each) */
    long npairs = (long)j->nsets * j->nseeds, *start = calloc((size_t)npairs + 1, sizeof *start);
    long *tmp = malloc((size_t)n * sizeof *tmp);
    if (!start || !tmp) {
      rc = bl_error_set(err, BL_ENOMEM, "out of memory for %ld work items", n);
    } else {
      for (long k = 0; k < n; k++) start[order[k] / j->nspeeds + 1]++;
      for (long p = 0; p < npairs; p++) start[p + 1] += start[p];
      for (long k = 0; k < n; k++) tmp[start[order[k] / j->nspeeds]++] = order[k];
      memcpy(order, tmp, (size_t)n * sizeof *order);
    }
    free(start), free(tmp);
  }
  if (!rc) rc = bl_mc_cache_new(j, &c, err);
  if (!rc) rc = run_items(j, c, order, n, r, NULL, 1, err);
  bl_mc_cache_free(c);
  free(order);
  return rc;
}
