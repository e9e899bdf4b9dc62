/* test_montecarlo.c - Monte Carlo spectra over irregularity seeds (issue 8):
 * the statistics against a direct computation, the fractile rule against
 * its definition and reference values, the schedule and the dispatch queue
 * hand out every work item exactly once, and a seed gives the same rows
 * whatever else runs (other seeds, order, thread count). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ballast/ballast.h"
#include "ballast/montecarlo.h"

/* ------------------------------------------------------------- fractiles */

static void test_quantile_type7_reference(void **state) {
  (void)state;
  /* values of R's quantile(x, p, type = 7) / NumPy's percentile, worked by
   * hand from h = (n-1) p: x = 1..10, p = 0.95 -> h = 8.55 -> 9.55 */
  double x10[10];
  for (int i = 0; i < 10; i++) x10[i] = i + 1;
  assert_float_equal(bl_quantile_type7(x10, 10, 0.95), 9.55, 1e-12);
  assert_float_equal(bl_quantile_type7(x10, 10, 0.5), 5.5, 1e-12);
  assert_float_equal(bl_quantile_type7(x10, 10, 0.0), 1.0, 0);
  assert_float_equal(bl_quantile_type7(x10, 10, 1.0), 10.0, 0);
  /* sorted 3,1,4,1,5,9,2,6 -> 1,1,2,3,4,5,6,9; p = 0.95: h = 6.65 -> 6 + 0.65 * 3 */
  double y[8] = {1, 1, 2, 3, 4, 5, 6, 9};
  assert_float_equal(bl_quantile_type7(y, 8, 0.95), 7.95, 1e-12);
  assert_float_equal(bl_quantile_type7(y, 8, 0.25), 1.75, 1e-12);
  /* a tie gives exactly the tied value */
  assert_true(bl_quantile_type7(y, 8, 1.0 / 7.0 * 0.5) == 1.0);
}

/* The empirical distribution function F(t) = #{x_i <= t}/n and type 7: at
 * p = k/(n-1) the quantile is exactly the (k+1)-th order statistic, and it
 * is monotone in p. */
static void test_quantile_type7_definition(void **state) {
  (void)state;
  enum { N = 37 };
  double x[N];
  for (int i = 0; i < N; i++) x[i] = bl_rand_uniform(99, 1, (uint64_t)i);
  for (int i = 1; i < N; i++) /* insertion sort: independent of qsort */
    for (int j = i; j > 0 && x[j - 1] > x[j]; j--) {
      double t = x[j];
      x[j] = x[j - 1];
      x[j - 1] = t;
    }
  for (int k = 0; k < N; k++) assert_true(bl_quantile_type7(x, N, (double)k / (N - 1)) == x[k]);
  double prev = -1;
  for (int i = 0; i <= 1000; i++) {
    double q = bl_quantile_type7(x, N, i / 1000.0);
    assert_true(q >= prev);
    prev = q;
  }
}

/* Mean and n-1 standard deviation against Welford's one-pass recurrence
 * (a different algorithm) in long double; fractiles against sort + formula. */
static void test_sample_stats_direct(void **state) {
  (void)state;
  enum { N = 25 };
  double x[N], work[N];
  for (int i = 0; i < N; i++) x[i] = 1e-3 * (1.0 + bl_rand_uniform(7, 3, (uint64_t)i)); /* like |w_b| in m */
  long double mean = 0, m2 = 0;
  for (int i = 0; i < N; i++) {
    long double d = x[i] - mean;
    mean += d / (i + 1);
    m2 += d * (x[i] - mean);
  }
  double sd = (double)sqrtl(m2 / (N - 1));
  double p[3] = {50, 95, 5};
  bl_mc_stat s;
  bl_error err;
  assert_int_equal(bl_mc_sample_stats(x, N, p, 3, work, &s, &err), 0);
  assert_float_equal(s.mean, (double)mean, 1e-15 * fabs((double)mean));
  assert_float_equal(s.std, sd, 1e-12 * sd);
  double sorted[N];
  memcpy(sorted, x, sizeof x);
  for (int i = 1; i < N; i++)
    for (int j = i; j > 0 && sorted[j - 1] > sorted[j]; j--) {
      double t = sorted[j];
      sorted[j] = sorted[j - 1];
      sorted[j - 1] = t;
    }
  assert_true(s.min == sorted[0] && s.max == sorted[N - 1]);
  assert_true(s.q[0] == sorted[12]); /* p = 0.5, n = 25: h = 12 exactly */
  double h = 24 * 0.95;               /* 22.8 */
  assert_float_equal(s.q[1], sorted[22] + (h - 22) * (sorted[23] - sorted[22]), 1e-18);
  /* the input is not reordered */
  assert_true(x[0] == 1e-3 * (1.0 + bl_rand_uniform(7, 3, 0)));
  /* bad input */
  assert_int_equal(bl_mc_sample_stats(x, 1, p, 1, work, &s, &err), BL_EINVAL);
  double bad = 101;
  assert_int_equal(bl_mc_sample_stats(x, N, &bad, 1, work, &s, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "101"));
  x[3] = NAN;
  assert_int_equal(bl_mc_sample_stats(x, N, p, 1, work, &s, &err), BL_ENUM);
}

/* ---------------------------------------------------------- work items */

static bl_model g_models[2];
static int g_have_model;

/* Paper Sect. 5.1 case (defaults) with the Table 2 two-DOF vehicle and a
 * German high-disturbance irregularity; few rail modes and a coarse step so
 * that a crossing is cheap (the test is about reproducibility, not accuracy). */
static void make_model(bl_model *m, bl_approach a) {
  bl_model_defaults(m);
  assert_int_equal(bl_train_init(&m->train.cars, "2dof", 1, NULL), 0);
  bl_car *c = &m->train.cars.cars[0];
  c->kind = BL_CAR_2DOF;
  c->ms = 15125;
  c->ma = 1800;
  c->ka = 1.764e6;
  c->ca = 4.8e4;
  assert_int_equal(bl_train_finish(&m->train.cars, NULL), 0);
  snprintf(m->train.name, sizeof m->train.name, "2dof");
  m->irregularity.kind = BL_IRR_PSD;
  snprintf(m->irregularity.psd, sizeof m->irregularity.psd, "german-high");
  assert_int_equal(bl_psd_builtin("german-high", &m->irregularity.psd_data, NULL), 0);
  m->irregularity.ncos = 200;
  m->solver.approach = a;
  m->solver.Nr = 30;
  m->solver.dt = 5e-4;
  m->study.points = 11;
}

static int setup(void **state) {
  (void)state;
  make_model(&g_models[0], BL_APPROACH_2);
  make_model(&g_models[1], BL_APPROACH_2);
  g_models[1].ballast.kx *= 10; /* a second parameter set */
  bl_error err;
  bl_model_validate(&g_models[0], &err, NULL, 0);
  g_have_model = 1;
  return 0;
}

static int teardown(void **state) {
  (void)state;
  if (g_have_model) {
    bl_model_free(&g_models[0]);
    bl_model_free(&g_models[1]);
  }
  return 0;
}

static void test_items_and_schedule(void **state) {
  (void)state;
  uint64_t seeds[3] = {5, 1, 9};
  double speeds[4] = {80, 20, 40, 20.5};
  bl_mc_job j = {.nsets = 2, .models = g_models, .nseeds = 3, .seeds = seeds, .nspeeds = 4, .speeds = speeds};
  bl_error err;
  assert_int_equal(bl_mc_job_check(&j, &err), 0);
  long n = bl_mc_item_count(&j);
  assert_int_equal(n, 24);
  /* canonical index = (set * nseeds + seed) * nspeeds + speed */
  for (long i = 0; i < n; i++) {
    bl_mc_item it;
    bl_mc_item_decode(&j, i, &it);
    assert_int_equal((it.set * 3 + it.seed) * 4 + it.speed, i);
  }
  long order[24];
  int seen[24] = {0};
  assert_int_equal(bl_mc_schedule(&j, order, &err), 0);
  for (long p = 0; p < n; p++) seen[order[p]]++;
  for (long i = 0; i < n; i++) assert_int_equal(seen[i], 1);
  /* longest first: cost never increases, ties in canonical order */
  for (long p = 1; p < n; p++) {
    bl_mc_item a, b;
    bl_mc_item_decode(&j, order[p - 1], &a);
    bl_mc_item_decode(&j, order[p], &b);
    double ca = bl_mc_item_cost(&g_models[a.set], speeds[a.speed]);
    double cb = bl_mc_item_cost(&g_models[b.set], speeds[b.speed]);
    assert_true(ca > cb || (ca == cb && order[p - 1] < order[p]));
  }
  bl_mc_item first;
  bl_mc_item_decode(&j, order[0], &first);
  assert_true(speeds[first.speed] == 20.0);
  /* the cost model: (Lr + train length)/v / dt steps; 2-DOF train length 0 */
  const bl_model *m = &g_models[0];
  double expect = (m->bridge.L + 2 * m->rail.L0 + bl_train_length(&m->train.cars)) / 40.0 / m->solver.dt;
  assert_float_equal(bl_mc_item_cost(m, 40.0), expect, 1e-9 * expect);
  /* bad jobs */
  uint64_t dup[3] = {4, 7, 4};
  j.seeds = dup;
  assert_int_equal(bl_mc_job_check(&j, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "seed 4"));
  j.seeds = seeds;
  speeds[2] = -3;
  assert_int_equal(bl_mc_job_check(&j, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "-3 m/s"));
}

/* Workers pulling random batch sizes in random order get every item
 * exactly once, always one of the longest pending ones (within 10 %), and
 * keep to few seeds each (affinity). */
static void test_queue_exactly_once(void **state) {
  (void)state;
  enum { NSEEDS = 12, NSPEEDS = 41, W = 3 };
  uint64_t seeds[NSEEDS];
  double speeds[NSPEEDS];
  for (int k = 0; k < NSEEDS; k++) seeds[k] = 100 + k;
  for (int v = 0; v < NSPEEDS; v++) speeds[v] = 10 + 2 * v;
  bl_mc_job j = {.nsets = 2, .models = g_models, .nseeds = NSEEDS, .seeds = seeds, .nspeeds = NSPEEDS,
                 .speeds = speeds};
  long n = bl_mc_item_count(&j);
  int *count = calloc((size_t)n, sizeof *count);
  unsigned char has[W][2 * NSEEDS] = {{0}};
  bl_mc_queue *q;
  bl_error err;
  assert_int_equal(bl_mc_queue_new(&j, W, &q, &err), 0);
  long taken = 0, items[8];
  uint64_t draw = 0;
  while (bl_mc_queue_pending(q) > 0) {
    int w = (int)(bl_rand_uniform(1, 2, draw++) * W);
    int max = 1 + (int)(bl_rand_uniform(1, 3, draw++) * 8);
    /* longest pending cost, by brute force over the items not yet given */
    double longest = 0;
    for (long i = 0; i < n; i++)
      if (!count[i]) {
        bl_mc_item it;
        bl_mc_item_decode(&j, i, &it);
        double c = bl_mc_item_cost(&g_models[it.set], speeds[it.speed]);
        if (c > longest) longest = c;
      }
    int k = bl_mc_queue_take(q, w, max, items);
    assert_true(k >= 1 && k <= max);
    for (int i = 0; i < k; i++) {
      assert_true(items[i] >= 0 && items[i] < n);
      count[items[i]]++;
      bl_mc_item it;
      bl_mc_item_decode(&j, items[i], &it);
      has[w][it.set * NSEEDS + it.seed] = 1;
      double c = bl_mc_item_cost(&g_models[it.set], speeds[it.speed]);
      /* within 10 % of the longest pending, or the tail filled in order */
      assert_true(c >= 0.9 * longest * (1 - 1e-12) || i > 0);
    }
    taken += k;
  }
  assert_int_equal(taken, n);
  for (long i = 0; i < n; i++) assert_int_equal(count[i], 1);
  assert_int_equal(bl_mc_queue_take(q, 0, 4, items), 0);
  /* affinity: a worker holds far fewer than all 24 (set, seed) solvers */
  for (int w = 0; w < W; w++) {
    int npairs = 0;
    for (int p = 0; p < 2 * NSEEDS; p++) npairs += has[w][p];
    assert_true(npairs < 2 * NSEEDS);
  }
  bl_mc_queue_free(q);
  free(count);
}

/* ---------------------------------------------------------------- runs */

static int rows_equal(const bl_spectrum_row *a, const bl_spectrum_row *b) {
  const bl_peak *pa[4] = {&a->pk[BL_QTY_DISP], &a->pk[BL_QTY_ACC], &a->pk[BL_QTY_ACC_FILTERED], &a->pk[BL_QTY_REL]}, *pb[4] = {&b->pk[BL_QTY_DISP], &b->pk[BL_QTY_ACC], &b->pk[BL_QTY_ACC_FILTERED], &b->pk[BL_QTY_REL]};
  for (int q = 0; q < 4; q++)
    if (memcmp(&pa[q]->value, &pb[q]->value, sizeof(double)) || memcmp(&pa[q]->x, &pb[q]->x, sizeof(double)) ||
        memcmp(&pa[q]->t, &pb[q]->t, sizeof(double)))
      return 0;
  return a->v == b->v && a->done && b->done;
}

/* One ordinary spectrum of model m with seed k (the direct computation). */
static void direct_spectrum(const bl_model *m0, uint64_t seed, const double *speeds, int n, bl_spectrum *sp) {
  bl_model m = *m0;
  m.irregularity.seed = seed;
  bl_solver *s;
  bl_error err;
  int rc = bl_solver_new(&m, &s, &err);
  if (rc) fail_msg("bl_solver_new: %s", err.msg);
  bl_spectrum_opts o = {.threads = 2};
  rc = bl_spectrum_run(s, speeds, n, &o, sp, &err);
  if (rc) fail_msg("bl_spectrum_run: %s", err.msg);
  bl_solver_free(s);
}

static void test_run_against_direct(void **state) {
  (void)state;
  enum { NS = 4, NV = 3 };
  uint64_t seeds[NS] = {3, 1, 4, 2};
  double speeds[NV] = {85, 60, 70};
  bl_mc_job j = {.nsets = 1, .models = g_models, .nseeds = NS, .seeds = seeds, .nspeeds = NV, .speeds = speeds,
                 .opts = {.threads = 2}};
  bl_mc_result r;
  bl_error err;
  assert_int_equal(bl_mc_result_init(&j, &r, &err), 0);
  int rc = bl_mc_run(&j, &r, &err);
  if (rc) fail_msg("bl_mc_run: %s", err.msg);
  assert_int_equal(r.ndone, NS * NV);
  assert_true(r.sets[0].known && r.sets[0].npoints == 11 && r.sets[0].cutoff_Hz > 0);
  /* every seed's rows are the bits of an ordinary spectrum of that seed */
  bl_spectrum sp[NS];
  for (int k = 0; k < NS; k++) {
    direct_spectrum(&g_models[0], seeds[k], speeds, NV, &sp[k]);
    const bl_spectrum_row *rows = bl_mc_spectrum_rows(&r, 0, k);
    for (int v = 0; v < NV; v++) assert_true(rows_equal(&rows[v], &sp[k].rows[v]));
    assert_true(sp[k].cutoff_Hz == r.sets[0].cutoff_Hz);
  }
  /* different seeds give different responses (the profiles differ) */
  assert_true(sp[0].rows[1].pk[BL_QTY_ACC_FILTERED].value != sp[1].rows[1].pk[BL_QTY_ACC_FILTERED].value);
  /* statistics against a direct computation from the ordinary spectra */
  double frac[2] = {50, 95};
  assert_int_equal(bl_mc_compute_stats(&r, frac, 2, &err), 0);
  for (int v = 0; v < NV; v++)
    for (int q = 0; q < BL_QTY_N; q++) {
      double x[NS], sum = 0, mx = -1, mn = INFINITY;
      for (int k = 0; k < NS; k++) {
        x[k] = sp[k].rows[v].pk[q].value;
        sum += x[k];
        mx = fmax(mx, x[k]);
        mn = fmin(mn, x[k]);
      }
      double mean = sum / NS, ss = 0;
      for (int k = 0; k < NS; k++) ss += (x[k] - mean) * (x[k] - mean);
      /* sort 4 values by hand; type 7 with n = 4: p50 -> h = 1.5, p95 -> h = 2.85 */
      for (int a = 0; a < NS; a++)
        for (int b = a + 1; b < NS; b++)
          if (x[b] < x[a]) {
            double t = x[a];
            x[a] = x[b];
            x[b] = t;
          }
      const bl_mc_stat *s = bl_mc_stat_at(&r, 0, v, q);
      double tol = 1e-14 * mx;
      assert_float_equal(s->mean, mean, tol);
      assert_float_equal(s->std, sqrt(ss / (NS - 1)), 1e-12 * mx);
      assert_float_equal(s->q[0], 0.5 * (x[1] + x[2]), tol);
      assert_float_equal(s->q[1], x[2] + 0.85 * (x[3] - x[2]), tol);
      assert_true(s->max == mx && s->min == mn);
      assert_true(s->std > 0);
    }
  for (int k = 0; k < NS; k++) bl_spectrum_free(&sp[k]);
  bl_mc_result_free(&r);
}

/* Seed 2 gives the same bits alone, among other seeds, in another order,
 * with one or two threads, and next to a second parameter set. */
static void test_seed_independence(void **state) {
  (void)state;
  double speeds[2] = {75, 90};
  uint64_t alone[2] = {2, 8}, mixed[4] = {11, 2, 5, 8};
  bl_mc_job a = {.nsets = 1, .models = g_models, .nseeds = 2, .seeds = alone, .nspeeds = 2, .speeds = speeds,
                 .opts = {.threads = 1}};
  bl_mc_job b = {.nsets = 2, .models = g_models, .nseeds = 4, .seeds = mixed, .nspeeds = 2, .speeds = speeds,
                 .opts = {.threads = 2}};
  bl_mc_result ra, rb;
  bl_error err;
  assert_int_equal(bl_mc_result_init(&a, &ra, &err), 0);
  assert_int_equal(bl_mc_result_init(&b, &rb, &err), 0);
  if (bl_mc_run(&a, &ra, &err)) fail_msg("%s", err.msg);
  /* b runs its items in reverse canonical order through one cache */
  long n = bl_mc_item_count(&b), *items = malloc((size_t)n * sizeof *items);
  for (long i = 0; i < n; i++) items[i] = n - 1 - i;
  bl_mc_cache *c;
  assert_int_equal(bl_mc_cache_new(&b, &c, &err), 0);
  if (bl_mc_run_items(&b, c, items, n, &rb, NULL, &err)) fail_msg("%s", err.msg);
  assert_int_equal(bl_mc_cache_count(c), 8); /* one solver per (set, seed) */
  bl_mc_cache_free(c);
  free(items);
  for (int v = 0; v < 2; v++) {
    assert_true(rows_equal(&bl_mc_spectrum_rows(&ra, 0, 0)[v], &bl_mc_spectrum_rows(&rb, 0, 1)[v]));
    assert_true(rows_equal(&bl_mc_spectrum_rows(&ra, 0, 1)[v], &bl_mc_spectrum_rows(&rb, 0, 3)[v]));
    /* the second parameter set (kx x 10) is a different system */
    assert_true(bl_mc_spectrum_rows(&rb, 1, 1)[v].pk[BL_QTY_DISP].value != bl_mc_spectrum_rows(&rb, 0, 1)[v].pk[BL_QTY_DISP].value);
  }
  bl_mc_result_free(&ra);
  bl_mc_result_free(&rb);
}

/* A failing item is named (seed, speed, index) and stops the run. */
static void test_failure_names_item(void **state) {
  (void)state;
  uint64_t seeds[2] = {1, 2};
  double speeds[2] = {80, 600}; /* 600 m/s is outside the solver's (0, 500] */
  bl_mc_job j = {.nsets = 1, .models = g_models, .nseeds = 2, .seeds = seeds, .nspeeds = 2, .speeds = speeds,
                 .opts = {.threads = 1}};
  bl_mc_result r;
  bl_error err;
  assert_int_equal(bl_mc_result_init(&j, &r, &err), 0);
  long items[4] = {0, 1, 2, 3}, failed = -7;
  bl_mc_cache *c;
  assert_int_equal(bl_mc_cache_new(&j, &c, &err), 0);
  assert_int_equal(bl_mc_run_items(&j, c, items, 4, &r, &failed, &err), BL_EINVAL);
  assert_int_equal(failed, 1);
  assert_non_null(strstr(err.msg, "work item 1 (seed 1, v = 600 m/s)"));
  assert_non_null(strstr(err.msg, "500"));
  assert_true(r.rows[0].done);
  assert_int_equal(bl_mc_compute_stats(&r, NULL, 0, &err), BL_EINVAL); /* not all done */
  bl_mc_cache_free(c);
  bl_mc_result_free(&r);
}

/* The seeds a fractile needs (issue 25 item 21): with fewer the type-7
 * p-fractile lies between the two largest samples, with that many it reaches
 * the third largest: checked against bl_quantile_type7 itself. */
static void test_fractile_seeds_needed(void **state) {
  (void)state;
  assert_int_equal(bl_mc_fractile_seeds_needed(95), 21);
  assert_int_equal(bl_mc_fractile_seeds_needed(90), 11);
  assert_int_equal(bl_mc_fractile_seeds_needed(99), 101);
  assert_int_equal(bl_mc_fractile_seeds_needed(50), 0);
  assert_int_equal(bl_mc_fractile_seeds_needed(100), 0);
  assert_int_equal(bl_mc_fractile_seeds_needed(0), 0);
  assert_int_equal(bl_mc_fractile_seeds_needed(1e300), 0);
  assert_int_equal(bl_mc_fractile_seeds_needed(100 - 1e-12), 1000000000);
  const double ps[] = {0.8, 0.9, 0.95};
  for (int k = 0; k < 3; k++) {
    const int need = bl_mc_fractile_seeds_needed(100 * ps[k]);
    double x[64];
    for (int n = 2; n <= need; n++) {
      for (int i = 0; i < n; i++) x[i] = i; /* sorted */
      const double q = bl_quantile_type7(x, n, ps[k]);
      if (n < need) assert_true(q > n - 2);  /* between the two largest */
      else assert_true(q <= n - 2 + 1e-9);   /* reaches the third largest */
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_quantile_type7_reference),
      cmocka_unit_test(test_fractile_seeds_needed),
      cmocka_unit_test(test_quantile_type7_definition),
      cmocka_unit_test(test_sample_stats_direct),
      cmocka_unit_test(test_items_and_schedule),
      cmocka_unit_test(test_queue_exactly_once),
      cmocka_unit_test(test_run_against_direct),
      cmocka_unit_test(test_seed_independence),
      cmocka_unit_test(test_failure_names_item),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
