/* test_tui_worker.c - the workbench's background runs against the same
 * runs made directly through the public API: a spectrum gives the same
 * rows, a crossing the same peaks (and its filtered midspan trace the
 * filtered peak), Esc keeps the finished speeds, a sweep gives one
 * labelled spectrum per multiplier and refuses a member out of range, and
 * the prepared solver is reused only while nothing but the speed changes;
 * the check's ladder as a job gives the rungs of a direct ladder run. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cmocka.h>

#include "ballast/ballast.h"
#include "ballast_lua.h"
#include "tui_worker.h"

static bl_plugins *plugins;

static int setup(void **state) {
  (void)state;
  bl_error err;
  if (bl_plugins_load(&plugins, &err) != 0) {
    fprintf(stderr, "plugins: %s\n", err.msg);
    return -1;
  }
  return 0;
}

static int teardown(void **state) {
  (void)state;
  bl_plugins_free(plugins);
  return 0;
}

/* paper-verification with Approach 2 and a short speed range */
static void small_model(bl_model *m, double vmin, double vmax, double step) {
  bl_error err;
  if (bl_model_load("paper-verification", m, &err) != 0 || bl_model_ready(plugins, m, NULL, 0, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(bl_param_set_string(m, "solver.approach", "2", &err), 0);
  m->study.v_min = vmin, m->study.v_max = vmax, m->study.v_step = step;
  assert_int_equal(bl_model_validate(m, &err, NULL, 0), 0);
}

static int wait_done(tui_worker *w, double limit_s) {
  double t0 = tui_now();
  while (!tui_worker_poll(w, NULL)) {
    if (tui_now() - t0 > limit_s) return 0;
    struct timespec ts = {0, 2 * 1000 * 1000};
    nanosleep(&ts, NULL);
  }
  return 1;
}

/* w initialised and running a spectrum job of model m */
static void start_spectrum(tui_worker *w, const bl_model *m) {
  bl_error err;
  tui_worker_init(w);
  tui_job job;
  memset(&job, 0, sizeof job);
  job.kind = TUI_JOB_SPECTRUM;
  assert_int_equal(bl_model_copy(&job.model, m, &err), 0);
  assert_int_equal(tui_worker_start(w, &job, &err), 0);
}

static void test_spectrum_matches_direct_run(void **state) {
  (void)state;
  static bl_model m;
  small_model(&m, 60, 64, 2);
  /* direct */
  bl_solver *s;
  bl_error err;
  assert_int_equal(bl_solver_new(&m, &s, &err), 0);
  double *speeds;
  int n;
  assert_int_equal(bl_speed_list(60, 64, 2, &speeds, &n, &err), 0);
  assert_int_equal(n, 3);
  bl_spectrum sp;
  bl_spectrum_opts o = {0};
  assert_int_equal(bl_spectrum_run(s, speeds, n, &o, &sp, &err), 0);
  /* worker */
  static tui_worker w;
  start_spectrum(&w, &m);
  /* a second job while one runs is refused, and its model still freed */
  tui_job again;
  memset(&again, 0, sizeof again);
  assert_int_equal(bl_model_copy(&again.model, &m, &err), 0);
  assert_int_equal(tui_worker_start(&w, &again, &err), BL_EINVAL);
  assert_true(wait_done(&w, 120));
  tui_progress pr;
  tui_worker_poll(&w, &pr);
  assert_int_equal(pr.done, 3);
  assert_int_equal(pr.total, 3);
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  assert_int_equal(tui_worker_collect(&w, 0, runs, &nr, &err), 0);
  assert_int_equal(nr, 1);
  tui_run *r = runs[0];
  assert_int_equal(r->kind, TUI_RUN_SPECTRUM);
  assert_int_equal(r->nrows, 3);
  assert_true(r->complete);
  for (int i = 0; i < 3; i++) {
    assert_true(r->rows[i].v == sp.rows[i].v);
    assert_true(r->rows[i].pk[BL_QTY_DISP].value == sp.rows[i].pk[BL_QTY_DISP].value);
    assert_true(r->rows[i].pk[BL_QTY_ACC_FILTERED].value == sp.rows[i].pk[BL_QTY_ACC_FILTERED].value);
    assert_true(r->rows[i].pk[BL_QTY_REL].value == sp.rows[i].pk[BL_QTY_REL].value);
    assert_true(r->rows[i].pk[BL_QTY_DISP].value > 0);
  }
  tui_run_free(r);
  tui_worker_destroy(&w);
  bl_spectrum_free(&sp);
  free(speeds);
  bl_solver_free(s);
  bl_model_free(&m);
}

static void test_crossing_and_solver_reuse(void **state) {
  (void)state;
  static bl_model m;
  small_model(&m, 60, 64, 2);
  bl_error err;
  /* direct crossing at the three points the workbench records */
  bl_solver *s;
  assert_int_equal(bl_solver_new(&m, &s, &err), 0);
  double x[3] = {0, 0.5 * m.bridge.L, m.bridge.L};
  bl_history h;
  bl_history_init(&h);
  bl_recorder rec = bl_history_recorder(&h);
  bl_run_opts o = {0};
  o.npoints = 3, o.x = x, o.t_after = -1;
  bl_run_info ri;
  assert_int_equal(bl_solver_run(s, m.study.speed, &o, &rec, &ri, &err), 0);
  double cutoff = bl_response_cutoff(&m, 0); /* the spectra's default (EN) low-pass */
  bl_spectrum_row row;
  assert_int_equal(bl_history_peaks(&h, m.bridge.L, cutoff, &row), 0);

  static tui_worker w;
  tui_worker_init(&w);
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  double speeds[3] = {m.study.speed, m.study.speed + 5, m.study.speed};
  double kx[3] = {m.ballast.kx, m.ballast.kx, 2 * m.ballast.kx};
  int hits[3] = {0, 1, 1}; /* new speed: reused; new kx: prepared again */
  for (int k = 0; k < 3; k++) {
    tui_job job;
    memset(&job, 0, sizeof job);
    job.kind = TUI_JOB_HISTORY;
    assert_int_equal(bl_model_copy(&job.model, &m, &err), 0);
    job.model.study.speed = speeds[k];
    job.model.ballast.kx = kx[k];
    assert_int_equal(tui_worker_start(&w, &job, &err), 0);
    assert_true(wait_done(&w, 120));
    assert_int_equal(tui_worker_collect(&w, 0, runs, &nr, &err), 0);
    assert_int_equal(nr, 1);
    assert_int_equal(w.cache_hits, hits[k]);
    tui_run *r = runs[0];
    assert_int_equal(r->kind, TUI_RUN_HISTORY);
    assert_true(r->speed == speeds[k]);
    if (k == 0) {
      assert_int_equal(r->nt, h.nt);
      assert_true(r->peaks.pk[BL_QTY_DISP].value == row.pk[BL_QTY_DISP].value);
      assert_true(r->peaks.pk[BL_QTY_ACC_FILTERED].value == row.pk[BL_QTY_ACC_FILTERED].value);
      for (long i = 0; i < h.nt; i += 97) assert_true(r->w3[3 * i + 1] == h.w[3 * i + 1]);
      /* the filtered midspan trace drawn in the plot peaks where the
       * spectrum's filtered peak does (rigid supports: the ends are still) */
      double amax = 0;
      for (long i = 0; i < r->nt; i++) amax = fmax(amax, fabs(r->af_mid[i]));
      assert_true(fabs(amax - row.pk[BL_QTY_ACC_FILTERED].value) <= 1e-9 * row.pk[BL_QTY_ACC_FILTERED].value);
    } else {
      assert_true(r->peaks.pk[BL_QTY_DISP].value != row.pk[BL_QTY_DISP].value);
    }
    tui_run_free(r);
  }
  tui_worker_destroy(&w);
  bl_history_free(&h);
  bl_solver_free(s);
  bl_model_free(&m);
}

static void test_cancel_keeps_finished_speeds(void **state) {
  (void)state;
  static bl_model m;
  small_model(&m, 20, 90, 0.5); /* 141 speeds: far longer than the cancel */
  bl_error err;
  static tui_worker w;
  start_spectrum(&w, &m);
  tui_progress pr;
  double t0 = tui_now();
  do {
    tui_worker_poll(&w, &pr);
    struct timespec ts = {0, 2 * 1000 * 1000};
    nanosleep(&ts, NULL);
  } while (pr.done < 2 && tui_now() - t0 < 120);
  assert_true(pr.left_s >= 0); /* a time-left estimate once work is done */
  tui_worker_cancel(&w);
  assert_true(wait_done(&w, 120));
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  int rc = tui_worker_collect(&w, 0, runs, &nr, &err);
  assert_int_equal(rc, BL_ECANCEL);
  assert_int_equal(nr, 1);
  tui_run *r = runs[0];
  assert_false(r->complete);
  assert_true(r->nrows >= 2 && r->nrows < 141);
  for (int i = 0; i < r->nrows; i++) {
    assert_true(r->rows[i].done);
    assert_true(r->rows[i].pk[BL_QTY_DISP].value > 0);
    if (i) assert_true(r->rows[i].v > r->rows[i - 1].v);
  }
  tui_run_free(r);
  tui_worker_destroy(&w);
  bl_model_free(&m);
}

static void test_sweep_family(void **state) {
  (void)state;
  static bl_model m;
  small_model(&m, 60, 62, 2);
  bl_error err;
  static tui_worker w;
  tui_worker_init(&w);
  tui_job job;
  memset(&job, 0, sizeof job);
  job.kind = TUI_JOB_SWEEP;
  job.sweep_p = bl_param_find("ballast.kx");
  job.mult[0] = 0.5, job.mult[1] = 1e6, job.mult[2] = 2; /* 1e6 x kx is beyond its range */
  job.nmult = 3;
  job.sweep_id = 7;
  assert_int_equal(bl_model_copy(&job.model, &m, &err), 0);
  assert_int_equal(tui_worker_start(&w, &job, &err), 0);
  tui_progress pr;
  tui_worker_poll(&w, &pr);
  assert_int_equal(pr.total, 3 * 2);
  assert_true(wait_done(&w, 300));
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  int rc = tui_worker_collect(&w, 0, runs, &nr, &err);
  assert_int_equal(rc, BL_EINVAL);               /* the refused member is reported */
  assert_non_null(strstr(err.msg, "kx x1e+06")); /* by name */
  assert_non_null(strstr(err.msg, "ballast.kx"));
  assert_int_equal(nr, 2);                        /* the others ran */
  /* legends give the value with its unit */
  assert_string_equal(runs[0]->tag, "kx = 5.2e+06 N/m^2");
  assert_string_equal(runs[1]->tag, "kx = 2.08e+07 N/m^2");
  for (int i = 0; i < nr; i++) {
    assert_int_equal(runs[i]->sweep, 7);
    assert_int_equal(runs[i]->nrows, 2);
  }
  /* each member ran with its own kx */
  assert_true(runs[1]->rows[0].pk[BL_QTY_DISP].value != runs[0]->rows[0].pk[BL_QTY_DISP].value);
  const char *want[2] = {"5.2e+06", "2.08e+07"};
  for (int i = 0; i < nr; i++) {
    int found = 0;
    for (int k = 0; k < runs[i]->nsnap; k++)
      if (strcmp(runs[i]->snap_path[k], "ballast.kx") == 0) assert_string_equal(runs[i]->snap_val[k], want[i]), found = 1;
    assert_true(found);
  }
  for (int i = 0; i < nr; i++) tui_run_free(runs[i]);
  tui_worker_destroy(&w);
  bl_model_free(&m);
}

/* Factors apply to the base value given with the job (the model as
 * loaded), not to the edited value; a member given a finished spectrum of
 * its model reuses it instead of running again. */
static void test_sweep_base_and_reuse(void **state) {
  (void)state;
  static bl_model m;
  small_model(&m, 60, 62, 2);
  bl_error err;
  m.ballast.kx = 1.04e8; /* edited: ten times the base */
  static tui_worker w;
  tui_worker_init(&w);
  tui_job job;
  memset(&job, 0, sizeof job);
  job.kind = TUI_JOB_SWEEP;
  job.sweep_p = bl_param_find("ballast.kx");
  job.has_base = 1, job.sweep_base = 1.04e7;
  job.mult[0] = 1, job.mult[1] = 2;
  job.nmult = 2;
  job.sweep_id = 3;
  /* a stand-in spectrum for the x1 member: recognisable values */
  tui_run *old = tui_run_new(TUI_RUN_SPECTRUM, &m);
  old->rows = calloc(2, sizeof *old->rows);
  old->nrows = 2;
  old->rows[0].v = 60, old->rows[1].v = 62, old->rows[0].pk[BL_QTY_DISP].value = 123, old->rows[1].pk[BL_QTY_DISP].value = 456;
  old->rows[0].done = old->rows[1].done = 1;
  job.reuse[0] = old;
  assert_int_equal(bl_model_copy(&job.model, &m, &err), 0);
  assert_int_equal(tui_worker_start(&w, &job, &err), 0);
  /* finished members are handed over while the sweep runs (the reused one
   * at once), the rest at the end, in order */
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  double t0 = tui_now();
  while (!tui_worker_poll(&w, NULL) && tui_now() - t0 < 300) {
    nr += tui_worker_take_finished(&w, runs + nr);
    struct timespec ts = {0, 1000 * 1000};
    nanosleep(&ts, NULL);
  }
  assert_true(nr >= 1); /* the reused x1 member came before the end */
  tui_run *rest[TUI_WORKER_RESULTS];
  int nrest = 0;
  assert_int_equal(tui_worker_collect(&w, 0, rest, &nrest, &err), 0);
  for (int i = 0; i < nrest; i++) runs[nr++] = rest[i];
  assert_int_equal(nr, 2);
  assert_string_equal(runs[0]->tag, "kx = 1.04e+07 N/m^2");
  assert_true(runs[0] == old && runs[0]->rows[1].pk[BL_QTY_DISP].value == 456); /* not run again */
  assert_int_equal(runs[0]->sweep, 3);
  assert_string_equal(runs[1]->tag, "kx = 2.08e+07 N/m^2"); /* 2 x base, not 2 x 1.04e8 */
  assert_true(runs[1]->rows[0].pk[BL_QTY_DISP].value > 0 && runs[1]->rows[0].pk[BL_QTY_DISP].value < 1);
  for (int i = 0; i < nr; i++) tui_run_free(runs[i]);
  tui_worker_destroy(&w);
  bl_model_free(&m);
}

/* The check's ladder as a worker job (L in the check's panel) gives the
 * rungs of bl_check_ladder_run called directly with the same options, bit
 * for bit, and hands the ladder over once. */
static void test_ladder_job(void **state) {
  (void)state;
  bl_model m;
  small_model(&m, 40, 50, 5);
  bl_error err;
  bl_train *trains = NULL;
  int nt = 0;
  if (bl_check_trains_for_span(plugins, "hslm-a1", m.bridge.L, &trains, &nt, &err)) fail_msg("%s", err.msg);
  bl_check_opts o = {.line_speed_kmh = 150, .v_step = 5, .solver = BL_APPROACH_2, .material = -1,
                     .vehicle = BL_VEHICLE_LOADS};
  o.en.refine = BL_CHECK_REFINE_OFF; /* the dense sweeps around the peaks take 10 x the ladder here */
  bl_check_ladder ref;
  if (bl_check_ladder_run(&m, trains, nt, &o, &ref, &err)) fail_msg("%s", err.msg);
  tui_worker w;
  tui_worker_init(&w);
  tui_job job;
  memset(&job, 0, sizeof job);
  job.kind = TUI_JOB_LADDER;
  job.check = o;
  assert_int_equal(bl_model_copy(&job.model, &m, &err), 0);
  if (bl_check_trains_for_span(plugins, "hslm-a1", m.bridge.L, &job.trains, &job.ntrains, &err)) fail_msg("%s", err.msg);
  assert_int_equal(tui_worker_start(&w, &job, &err), 0);
  assert_null(job.trains); /* the worker owns them */
  assert_true(wait_done(&w, 300));
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  assert_int_equal(tui_worker_collect(&w, 0, runs, &nr, &err), 0);
  assert_int_equal(nr, 0);
  bl_check_ladder *l = tui_worker_take_ladder(&w);
  assert_non_null(l);
  assert_null(tui_worker_take_ladder(&w));
  int nrung = 0;
  for (int k = 0; k < BL_LADDER_RUNGS; k++) {
    assert_int_equal(l->rungs[k].applies, ref.rungs[k].applies);
    if (!ref.rungs[k].applies) continue;
    assert_true(l->rungs[k].computed && l->rungs[k].res.complete);
    assert_true(l->rungs[k].res.a_env == ref.rungs[k].res.a_env);
    nrung++;
  }
  assert_int_equal(nrung, 5); /* 0-3 and 5: no kx rule, moving loads */
  assert_true(l->zeta_eq[3] == ref.zeta_eq[3] && isfinite(l->zeta_eq[3]));
  bl_check_ladder_free(l);
  free(l);
  bl_check_ladder_free(&ref);
  bl_check_trains_free(trains, nt);
  tui_worker_destroy(&w);
  bl_model_free(&m);
}

/* Progressive order: a coarse grid over the whole range first, each stage
 * halving the spacing, every speed exactly once. */
static void test_progressive_stages(void **state) {
  (void)state;
  int st[161];
  int nst = tui_progressive_stages(161, st);
  assert_int_equal(nst, 6);
  int count[8] = {0};
  for (int i = 0; i < 161; i++) {
    assert_true(st[i] >= 0 && st[i] < nst);
    count[st[i]]++;
  }
  assert_int_equal(count[0], 6); /* 10, 26, 42, 58, 74, 90 m/s of 10:90:0.5 */
  assert_true(st[0] == 0 && st[160] == 0 && st[32] == 0 && st[16] == 1 && st[1] == 5);
  assert_int_equal(count[1] + count[2] + count[3] + count[4] + count[5], 155);
  assert_int_equal(tui_progressive_stages(3, st), 1); /* too few to refine */
  assert_true(st[0] == 0 && st[1] == 0 && st[2] == 0);
}

/* A progressive spectrum shows the coarse curve first; the final one is
 * the same as a direct run of all speeds. */
static void test_progressive_preview(void **state) {
  (void)state;
  static bl_model m;
  small_model(&m, 60, 72, 1); /* 13 speeds: 7 coarse, then 6 */
  bl_error err;
  static tui_worker w;
  start_spectrum(&w, &m);
  int gen = 0, npre = 0;
  tui_run *pre = NULL;
  double t0 = tui_now();
  while (!tui_worker_poll(&w, NULL) && tui_now() - t0 < 300) {
    tui_run *p = tui_worker_take_preview(&w, &gen);
    if (p) tui_run_free(pre), pre = p, npre++;
    struct timespec ts = {0, 1000 * 1000};
    nanosleep(&ts, NULL);
  }
  tui_run *p = tui_worker_take_preview(&w, &gen);
  if (p) tui_run_free(pre), pre = p, npre++;
  assert_int_equal(npre, 1);
  assert_int_equal(pre->nrows, 7);
  assert_false(pre->complete);
  for (int i = 0; i < 7; i++) assert_true(pre->rows[i].v == 60 + 2 * i);
  tui_run *runs[TUI_WORKER_RESULTS];
  int nr = 0;
  assert_int_equal(tui_worker_collect(&w, 0, runs, &nr, &err), 0);
  assert_int_equal(nr, 1);
  assert_int_equal(runs[0]->nrows, 13);
  assert_true(runs[0]->complete);
  /* direct run of all 13 speeds at once */
  bl_solver *s;
  assert_int_equal(bl_solver_new(&m, &s, &err), 0);
  double *speeds;
  int n;
  assert_int_equal(bl_speed_list(60, 72, 1, &speeds, &n, &err), 0);
  bl_spectrum sp;
  bl_spectrum_opts o = {0};
  assert_int_equal(bl_spectrum_run(s, speeds, n, &o, &sp, &err), 0);
  for (int i = 0; i < n; i++) {
    assert_true(runs[0]->rows[i].v == speeds[i]);
    assert_true(fabs(runs[0]->rows[i].pk[BL_QTY_DISP].value - sp.rows[i].pk[BL_QTY_DISP].value) <= 1e-12 * sp.rows[i].pk[BL_QTY_DISP].value);
    assert_true(fabs(runs[0]->rows[i].pk[BL_QTY_ACC_FILTERED].value - sp.rows[i].pk[BL_QTY_ACC_FILTERED].value) <= 1e-12 * sp.rows[i].pk[BL_QTY_ACC_FILTERED].value);
    if (i % 2 == 0) assert_true(pre->rows[i / 2].pk[BL_QTY_DISP].value == runs[0]->rows[i].pk[BL_QTY_DISP].value);
  }
  bl_spectrum_free(&sp);
  bl_solver_free(s);
  free(speeds);
  tui_run_free(pre);
  tui_run_free(runs[0]);
  tui_worker_destroy(&w);
  bl_model_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_spectrum_matches_direct_run),
      cmocka_unit_test(test_crossing_and_solver_reuse),
      cmocka_unit_test(test_cancel_keeps_finished_speeds),
      cmocka_unit_test(test_sweep_family),
      cmocka_unit_test(test_sweep_base_and_reuse),
      cmocka_unit_test(test_progressive_stages),
      cmocka_unit_test(test_ladder_job),
      cmocka_unit_test(test_progressive_preview),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
