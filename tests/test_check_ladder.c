/* test_check_ladder.c - the check's decomposition ladder and the per-speed
 * kx rule (issue 20) against independent runs:
 *  - ladder invariants on the paper's bridge (bl_model_defaults) with a
 *    two-car load train: rung 1 >= rung 0 for every train; rung 0 equals the
 *    bridge-only check; rungs 2, 3, 5 equal separate checks with the options
 *    they name (kx = cx = cob = 0; delta zeta off; on), bit for bit; rung 6
 *    without vehicle models is rung 3;
 *  - the equivalent damping fed back to the bridge-only check gives rung 3's
 *    envelope to 0.5 % (the root finding stops at 1e-5), and lies between
 *    Table 6.6 and Table 6.6 + delta zeta when rung 3 lies between rungs 0, 1;
 *  - kx rule: a constant regression gives exactly the run with that kx
 *    fixed (bit for bit); Stollwitzer's regression (eq. 47 with u0,eq of
 *    eq. 48, written out here independently of the plugin) converges at every
 *    speed and each speed's kx lies between the regression's values at the
 *    smallest and largest deflection of the run; the table the Lua layer
 *    builds from plugins/regressions/stollwitzer-kx.lua agrees with the
 *    formula to 1e-9;
 *  - the seeds a fractile needs (the check's and spectrum --fractiles' warning). */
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
#include "ballast/check.h"
#include "ballast/check_ladder.h"
#include "ballast/en1991.h"
#include "ballast/kx_rule.h"
#include "ballast/montecarlo.h"
#include "ballast_lua.h"
#include "plugins_api.h"

static void loads_train(bl_train *t, const char *name, double f) {
  bl_error e;
  assert_int_equal(bl_train_init(t, name, 2, &e), 0);
  static const double off[4] = {0, 3, 14, 17};
  static const double P[4] = {170e3, 170e3, 200e3, 200e3};
  for (int c = 0; c < 2; c++) {
    bl_car *car = &t->cars[c];
    car->kind = BL_CAR_LOADS, car->naxles = 4, car->length_m = c == 0 ? 20.5 : 17;
    for (int a = 0; a < 4; a++) car->axle_off_m[a] = off[a] * f, car->axle_load_N[a] = P[a];
  }
  assert_int_equal(bl_train_finish(t, &e), 0);
}

static void paper_model(bl_model *m, const bl_train *t) {
  bl_model_defaults(m);
  bl_error e;
  assert_int_equal(bl_train_copy(&m->train.cars, t, &e), 0);
  snprintf(m->train.name, sizeof m->train.name, "%s", t->name);
  m->train.vehicle = BL_VEHICLE_LOADS;
  m->bridge.zeta = 0.008125; /* Table 6.6, steel, L = 17.5 m */
  m->solver.dt = 1e-3;
  m->study.points = 21;
}

static bl_check_opts base_opts(void) {
  return (bl_check_opts){.line_speed_kmh = 300, .v_step = 10, .solver = BL_APPROACH_2, .material = -1, .npoints = 21,
                         .vehicle = BL_VEHICLE_LOADS};
}

static void same_result(const bl_check_result *a, const bl_check_result *b) {
  assert_int_equal(a->ntrains, b->ntrains);
  assert_true(a->a_env == b->a_env && a->a_env_v == b->a_env_v);
  for (int i = 0; i < a->ntrains; i++)
    for (int k = 0; k < a->nspeeds; k++) {
      assert_true(a->trains[i].rows[k].a == b->trains[i].rows[k].a);
      assert_true(a->trains[i].rows[k].w == b->trains[i].rows[k].w);
    }
}

static void run(const bl_model *m, const bl_train *t, int nt, bl_check_opts o, bl_check_result *r) {
  bl_error e;
  if (bl_check_run(m, t, nt, &o, r, &e)) fail_msg("%s", e.msg);
}

static void test_ladder(void **st) {
  (void)st;
  bl_train t[2];
  loads_train(&t[0], "short", 1.0);
  loads_train(&t[1], "dense", 0.8);
  bl_model m;
  paper_model(&m, &t[0]);
  bl_check_opts o = base_opts();
  bl_check_ladder l;
  bl_error e;
  if (bl_check_ladder_run(&m, t, 2, &o, &l, &e)) fail_msg("%s", e.msg);
  assert_true(l.rungs[0].applies && l.rungs[1].applies && l.rungs[2].applies && l.rungs[3].applies &&
              l.rungs[5].applies && !l.rungs[4].applies && !l.rungs[6].applies);
  for (int i = 0; i < 2; i++) assert_true(l.rungs[1].res.trains[i].a_max >= l.rungs[0].res.trains[i].a_max);
  assert_true(l.rungs[1].res.a_env >= l.rungs[0].res.a_env);
  bl_check_result r;
  bl_check_opts q = o;
  q.solver = BL_CHECK_EN_BEAM; /* today's bridge-only check */
  run(&m, t, 2, q, &r);
  same_result(&l.rungs[0].res, &r);
  assert_true(r.delta_zeta > 0);
  bl_check_free(&r);
  q.delta_zeta = BL_CHECK_DZ_OFF;
  run(&m, t, 2, q, &r);
  same_result(&l.rungs[1].res, &r);
  bl_check_free(&r);
  q = o, q.delta_zeta = BL_CHECK_DZ_OFF; /* solver 2 at the model's damping */
  run(&m, t, 2, q, &r);
  same_result(&l.rungs[3].res, &r);
  bl_check_free(&r);
  q.delta_zeta = BL_CHECK_DZ_AUTO; /* moving loads: auto is on */
  run(&m, t, 2, q, &r);
  same_result(&l.rungs[5].res, &r);
  assert_true(r.delta_zeta == l.rungs[0].res.delta_zeta);
  bl_check_free(&r);
  bl_model m0;
  assert_int_equal(bl_model_copy(&m0, &m, &e), 0);
  m0.ballast.kx = m0.ballast.cx = m0.ballast.cob = 0;
  q.delta_zeta = BL_CHECK_DZ_OFF;
  run(&m0, t, 2, q, &r);
  same_result(&l.rungs[2].res, &r);
  bl_check_free(&r);
  bl_model_free(&m0);
  /* the equivalent damping, fed back */
  double z = l.zeta_eq[3];
  print_message("ladder: rungs 0..3, 5: %.4f %.4f %.4f %.4f %.4f m/s2, zeta_eq %.4f %% (%d evaluations)\n",
                l.rungs[0].res.a_env, l.rungs[1].res.a_env, l.rungs[2].res.a_env, l.rungs[3].res.a_env,
                l.rungs[5].res.a_env, 100 * z, l.zeta_eq_evals[3]);
  assert_true(z > 0);
  q = o, q.solver = BL_CHECK_EN_BEAM, q.delta_zeta = BL_CHECK_DZ_OFF, q.zeta = z;
  run(&m, t, 2, q, &r);
  assert_true(fabs(r.a_env / l.rungs[3].res.a_env - 1) < 5e-3);
  assert_true(fabs(r.a_env - l.a_zeta_eq[3]) <= 1e-12 * r.a_env);
  bl_check_free(&r);
  double a0 = l.rungs[0].res.a_env, a1 = l.rungs[1].res.a_env, a3 = l.rungs[3].res.a_env;
  if (a3 < a1 && a3 > a0) assert_true(z > l.zeta && z < l.zeta + l.delta_zeta);
  bl_check_ladder_free(&l);
  /* vehicle dynamic with loads-only trains: rung 6 is rung 3, not run again */
  o.vehicle = BL_VEHICLE_DYNAMIC;
  if (bl_check_ladder_run(&m, t, 2, &o, &l, &e)) fail_msg("%s", e.msg);
  assert_true(l.rungs[6].applies && l.rungs[6].reused == 3);
  same_result(&l.rungs[6].res, &l.rungs[3].res);
  bl_check_ladder_free(&l);
  bl_model_free(&m);
  bl_train_free(&t[0]);
  bl_train_free(&t[1]);
}

/* Stollwitzer, eq. (47) with u0,eq of eq. (48) (eb = 0): kx [N/m^2] from w_b0 [m]. */
static double stollwitzer(const bl_model *m, double w) {
  double u0_mm = M_PI * w * (m->ballast.rr + m->ballast.rb) / (sqrt(2) * m->bridge.L) * 1e3;
  return (-9.03 * log(u0_mm) + 23.92) * 1e6;
}

static void table_rule(bl_kx_rule *r, const bl_model *m, double constant) {
  bl_error e;
  int n = 401;
  assert_int_equal(bl_kx_rule_init(r, constant > 0 ? "constant" : "stollwitzer", n, 0, &e), 0);
  for (int i = 0; i < n; i++) {
    r->ln_w[i] = log(1e-4) + i * (log(5e-2) - log(1e-4)) / (n - 1);
    r->kx[i] = constant > 0 ? constant : stollwitzer(m, exp(r->ln_w[i]));
  }
}

static void test_kx_rule(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t, "short", 1.0);
  bl_model m;
  paper_model(&m, &t);
  double v[4] = {45, 60, 75, 90};
  bl_spectrum_opts so = {.npoints = 21};
  bl_error e;
  /* a constant regression: exactly the fixed-kx run */
  bl_kx_rule c;
  table_rule(&c, &m, 20e6);
  bl_spectrum sp, ref;
  bl_kx_speeds ks;
  if (bl_spectrum_run_kx(&m, BL_APPROACH_2, &c, v, 4, &so, NULL, &sp, &ks, &e)) fail_msg("%s", e.msg);
  bl_model mf;
  assert_int_equal(bl_model_copy(&mf, &m, &e), 0);
  mf.ballast.kx = 20e6;
  bl_solver *s = NULL;
  assert_int_equal(bl_solver_new_approach(&mf, BL_APPROACH_2, &s, &e), 0);
  assert_int_equal(bl_spectrum_run(s, v, 4, &so, &ref, &e), 0);
  for (int i = 0; i < 4; i++) {
    assert_true(ks.converged[i] && ks.iter[i] == 1 && ks.kx[i] == 20e6);
    assert_memory_equal(&sp.rows[i], &ref.rows[i], sizeof sp.rows[i]);
  }
  bl_solver_free(s);
  bl_spectrum_free(&sp);
  bl_spectrum_free(&ref);
  bl_kx_speeds_free(&ks);
  /* constant = the model's kx: no extra run */
  c.kx[0] = c.kx[c.n - 1] = m.ballast.kx;
  for (int i = 0; i < c.n; i++) c.kx[i] = m.ballast.kx;
  if (bl_spectrum_run_kx(&m, BL_APPROACH_2, &c, v, 4, &so, NULL, &sp, &ks, &e)) fail_msg("%s", e.msg);
  for (int i = 0; i < 4; i++) assert_true(ks.iter[i] == 0 && ks.converged[i]);
  bl_spectrum_free(&sp);
  bl_kx_speeds_free(&ks);
  bl_kx_rule_free(&c);
  /* Stollwitzer: converges, kx within the regression's values at the run's extreme deflections */
  bl_kx_rule r;
  table_rule(&r, &m, 0);
  if (bl_spectrum_run_kx(&m, BL_APPROACH_2, &r, v, 4, &so, NULL, &sp, &ks, &e)) fail_msg("%s", e.msg);
  assert_int_equal(ks.nconverged, 4);
  double wmin = INFINITY, wmax = 0;
  for (int i = 0; i < 4; i++) wmin = fmin(wmin, sp.rows[i].pk[BL_QTY_DISP].value), wmax = fmax(wmax, sp.rows[i].pk[BL_QTY_DISP].value);
  double klo = stollwitzer(&m, wmax), khi = stollwitzer(&m, wmin);
  for (int i = 0; i < 4; i++) {
    print_message("kx rule: v = %g m/s: w = %.4f mm, kx = %.4e N/m^2 (%d iterations); regression at this w %.4e\n",
                  v[i], 1e3 * sp.rows[i].pk[BL_QTY_DISP].value, ks.kx[i], ks.iter[i], stollwitzer(&m, sp.rows[i].pk[BL_QTY_DISP].value));
    assert_true(ks.iter[i] >= 1 && ks.iter[i] <= BL_KX_RULE_MAXIT);
    /* the accepted kx is the regression's at the run's own deflection to the stopping tolerance */
    assert_true(fabs(ks.kx[i] / stollwitzer(&m, sp.rows[i].pk[BL_QTY_DISP].value) - 1) < 2 * BL_KX_RULE_TOL);
    assert_true(ks.kx[i] >= klo * (1 - BL_KX_RULE_TOL) && ks.kx[i] <= khi * (1 + BL_KX_RULE_TOL));
  }
  bl_spectrum_free(&sp);
  bl_kx_speeds_free(&ks);
  /* outside the table: an error naming the deflection */
  double kx, cx;
  assert_int_equal(bl_kx_rule_eval(&r, 1.0, &kx, &cx, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "w_b0 = 1 m"));
  assert_int_equal(bl_kx_rule_eval(&r, 6e-3, &kx, &cx, &e), 0);
  assert_true(fabs(kx / stollwitzer(&m, 6e-3) - 1) < 1e-9 && isnan(cx));
  bl_kx_rule_free(&r);
  bl_model_free(&mf);
  bl_model_free(&m);
  bl_train_free(&t);
}

/* bl_solver_set_ballast_x: a prepared Approach 2 solver changed in place to
 * (kx, cx) runs bit for bit like a solver prepared with them (the spectrum
 * rows compared with memcmp), and back again like the original; bad values
 * and solvers without the operation are refused and leave the solver as it
 * was; the kx rule's result does not depend on the number of threads. */
static void spectrum_of(const bl_solver *s, const double *v, int n, bl_spectrum *sp) {
  bl_spectrum_opts so = {.npoints = 21, .threads = 1};
  bl_error e;
  if (bl_spectrum_run(s, v, n, &so, sp, &e)) fail_msg("%s", e.msg);
}

static void same_rows(const bl_spectrum *a, const bl_spectrum *b) {
  assert_int_equal(a->n, b->n);
  for (int i = 0; i < a->n; i++) assert_memory_equal(&a->rows[i], &b->rows[i], sizeof a->rows[i]);
}

static void test_ballast_x(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t, "short", 1.0);
  bl_model m;
  paper_model(&m, &t);
  double v[3] = {50, 70, 90};
  bl_error e;
  bl_solver *s = NULL, *f = NULL;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_2, &s, &e), 0);
  assert_true(bl_solver_has_ballast_x(s));
  bl_spectrum s0, s1, f1, back;
  spectrum_of(s, v, 3, &s0);
  assert_int_equal(bl_solver_set_ballast_x(s, 20e6, 80e3, &e), 0);
  assert_true(bl_solver_model(s)->ballast.kx == 20e6 && bl_solver_model(s)->ballast.cx == 80e3);
  spectrum_of(s, v, 3, &s1);
  bl_model mf;
  assert_int_equal(bl_model_copy(&mf, &m, &e), 0);
  mf.ballast.kx = 20e6, mf.ballast.cx = 80e3;
  assert_int_equal(bl_solver_new_approach(&mf, BL_APPROACH_2, &f, &e), 0);
  spectrum_of(f, v, 3, &f1);
  same_rows(&s1, &f1);
  /* the change is not empty: kx moves the response (the test could fail) */
  assert_true(fabs(s1.rows[2].pk[BL_QTY_ACC].value / s0.rows[2].pk[BL_QTY_ACC].value - 1) > 1e-3);
  print_message("in place: v = 90 m/s a = %.6f m/s2 at the model's kx, %.6f at 20e6 N/m2 (fresh: %.6f)\n",
                s0.rows[2].pk[BL_QTY_ACC].value, s1.rows[2].pk[BL_QTY_ACC].value, f1.rows[2].pk[BL_QTY_ACC].value);
  /* bad values: refused, naming the parameter; the solver keeps 20e6 */
  assert_int_equal(bl_solver_set_ballast_x(s, -1, 80e3, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "ballast.kx"));
  assert_int_equal(bl_solver_set_ballast_x(s, 20e6, NAN, &e), BL_EINVAL);
  assert_true(bl_solver_model(s)->ballast.kx == 20e6 && bl_solver_model(s)->ballast.cx == 80e3);
  bl_spectrum_free(&s1);
  spectrum_of(s, v, 3, &s1);
  same_rows(&s1, &f1);
  /* and back to the model's values: the original runs */
  assert_int_equal(bl_solver_set_ballast_x(s, m.ballast.kx, m.ballast.cx, &e), 0);
  spectrum_of(s, v, 3, &back);
  same_rows(&back, &s0);
  /* a reseeded solver shares its set-up: refused */
  bl_solver *rs = NULL;
  assert_int_equal(bl_solver_reseed(s, 7, &rs, &e), 0);
  assert_false(bl_solver_has_ballast_x(rs));
  assert_int_equal(bl_solver_set_ballast_x(rs, 20e6, 80e3, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "reseeded"));
  bl_solver_free(rs);
  bl_solver_free(f);
  /* Approach 1 has no in-place change: refused with the solver's name */
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_1, &f, &e), 0);
  assert_false(bl_solver_has_ballast_x(f));
  assert_int_equal(bl_solver_set_ballast_x(f, 20e6, 80e3, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "approach1"));
  bl_solver_free(f);
  bl_solver_free(s);
  bl_spectrum_free(&s0), bl_spectrum_free(&s1), bl_spectrum_free(&f1), bl_spectrum_free(&back);
  /* the kx rule over two blocks of speeds: the same with 1 and 2 threads */
  bl_kx_rule r;
  table_rule(&r, &m, 0);
  double vs[BL_KX_RULE_BLOCK + 3];
  int n = BL_KX_RULE_BLOCK + 3;
  for (int i = 0; i < n; i++) vs[i] = 80 + i;
  bl_spectrum k1, k2;
  bl_kx_speeds q1, q2;
  bl_spectrum_opts o1 = {.npoints = 21, .threads = 1}, o2 = {.npoints = 21, .threads = 2};
  if (bl_spectrum_run_kx(&m, BL_APPROACH_2, &r, vs, n, &o1, NULL, &k1, &q1, &e)) fail_msg("%s", e.msg);
  if (bl_spectrum_run_kx(&m, BL_APPROACH_2, &r, vs, n, &o2, NULL, &k2, &q2, &e)) fail_msg("%s", e.msg);
  same_rows(&k1, &k2);
  int runs = 0;
  for (int i = 0; i < n; i++) {
    assert_true(q1.kx[i] == q2.kx[i] && q1.iter[i] == q2.iter[i] && q1.converged[i]);
    runs += q1.iter[i];
  }
  print_message("kx rule over %d speeds: %d runs beyond the start (%.2f per speed)\n", n, runs, (double)runs / n);
  bl_spectrum_free(&k1), bl_spectrum_free(&k2);
  bl_kx_speeds_free(&q1), bl_kx_speeds_free(&q2);
  bl_kx_rule_free(&r);
  bl_model_free(&mf);
  bl_model_free(&m);
  bl_train_free(&t);
}

/* rung 4 (kx per speed, started from rung 3's deflections) equals a separate
 * check with the kx rule; rung 5 stays rung 3 + delta zeta */
static void test_ladder_kx(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t, "short", 1.0);
  bl_model m;
  paper_model(&m, &t);
  bl_kx_rule rule;
  table_rule(&rule, &m, 0);
  bl_check_opts o = base_opts();
  o.line_speed_kmh = 200, o.kx_rule = &rule;
  bl_check_ladder l;
  bl_error e;
  if (bl_check_ladder_run(&m, &t, 1, &o, &l, &e)) fail_msg("%s", e.msg);
  assert_true(l.rungs[4].applies && l.rungs[4].res.kx_rule);
  print_message("ladder with kx rule: rung 3 %.4f, rung 4 %.4f m/s2, zeta_eq 3: %.4f %%, 4: %.4f %%\n", l.rungs[3].res.a_env,
                l.rungs[4].res.a_env, 100 * l.zeta_eq[3], 100 * l.zeta_eq[4]);
  bl_check_result r;
  bl_check_opts q = o;
  q.delta_zeta = BL_CHECK_DZ_OFF;
  run(&m, &t, 1, q, &r);
  same_result(&l.rungs[4].res, &r);
  for (int k = 0; k < r.nspeeds; k++) assert_true(r.trains[0].rows[k].kx == l.rungs[4].res.trains[0].rows[k].kx);
  bl_check_free(&r);
  q.delta_zeta = BL_CHECK_DZ_ON, q.kx_rule = NULL;
  run(&m, &t, 1, q, &r);
  same_result(&l.rungs[5].res, &r);
  bl_check_free(&r);
  bl_check_ladder_free(&l);
  bl_kx_rule_free(&rule);
  bl_model_free(&m);
  bl_train_free(&t);
}

static void test_plugin_table(void **st) {
  (void)st;
  bl_plugins *p = NULL;
  bl_error e;
  unsetenv("BALLAST_PLUGIN_PATH");
  assert_int_equal(bl_plugins_load(&p, &e), 0);
  bl_model m;
  bl_model_defaults(&m);
  bl_kx_rule r;
  if (bl_plugins_kx_rule(p, "stollwitzer-kx", &m, &r, &e)) fail_msg("%s", e.msg);
  assert_null(r.cx);
  for (double w = 1e-4; w < 5e-2; w *= 1.37) {
    double kx;
    assert_int_equal(bl_kx_rule_eval(&r, w, &kx, NULL, &e), 0);
    assert_true(fabs(kx / stollwitzer(&m, w) - 1) < 1e-9);
  }
  bl_kx_rule_free(&r);
  /* a regression of another target is refused */
  assert_int_equal(bl_plugins_kx_rule(p, "cob-frequency", &m, &r, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "ballast.kx"));
  assert_int_equal(bl_plugins_kx_rule(p, "no-such", &m, &r, &e), BL_EINVAL);
  bl_model_free(&m);
  bl_plugins_free(p);
}

static void test_seeds_needed(void **st) {
  (void)st;
  assert_int_equal(bl_mc_fractile_seeds_needed(95), 21); /* (2 - p) / (1 - p) */
  assert_int_equal(bl_mc_fractile_seeds_needed(90), 11);
  assert_int_equal(bl_mc_fractile_seeds_needed(50), 0);
  assert_int_equal(bl_mc_fractile_seeds_needed(100), 0);
}

static void test_options(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t, "short", 1.0);
  bl_model m;
  paper_model(&m, &t);
  bl_check_opts o = base_opts();
  o.solver = BL_CHECK_EN_BEAM;
  bl_check_result r;
  bl_error e;
  o.zeta = 0.3;
  assert_int_equal(bl_check_run(&m, &t, 1, &o, &r, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "zeta = 30 %"));
  o.zeta = 0.02, o.limit_a = 7.5, o.delta_zeta = BL_CHECK_DZ_OFF;
  run(&m, &t, 1, o, &r);
  assert_true(r.zeta_bridge == 0.02 && r.zeta_given && r.delta_zeta == 0 && r.limit_a == 7.5 && r.limit_given);
  assert_non_null(strstr(r.note, "--zeta"));
  bl_check_free(&r);
  o.limit_a = -1;
  assert_int_equal(bl_check_run(&m, &t, 1, &o, &r, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "m/s^2"));
  /* study.v_min above 40 m/s: said, with both values */
  o.limit_a = 0, m.study.v_min = 50;
  run(&m, &t, 1, o, &r);
  assert_true(r.v_min == 50);
  assert_non_null(strstr(r.note, "study.v_min = 50 m/s"));
  assert_non_null(strstr(r.note, "40 m/s"));
  bl_check_free(&r);
  bl_model_free(&m);
  bl_train_free(&t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_seeds_needed), cmocka_unit_test(test_options), cmocka_unit_test(test_plugin_table),
      cmocka_unit_test(test_kx_rule),      cmocka_unit_test(test_ladder),
      cmocka_unit_test(test_ladder_kx),    cmocka_unit_test(test_ballast_x),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
