/* test_check_refine.c - the resonance refinement of the check
 * (check_refine.c) against dense speed sweeps: the refined maxima of max|a|
 * and max|w| (grid 0.5 m/s, golden section to 0.05 m/s) agree with the
 * maxima of a 0.02 m/s sweep within 0.1 %, for the bridge-only model (the
 * whole range 40 .. 100 m/s) and for Approach 2 (40 .. 46.7 m/s); a refined
 * peak is never below its grid value.  The trains are uniform rows of
 * 170 kN forces (the HSLM-B generator) whose spacing D puts the first
 * resonance v = n0 D inside the range: n0 = 6.75 Hz, D = 12 m: 81 m/s
 * (bridge-only); D = 6.6 m: 44.5 m/s (Approach 2, n0 slightly lower). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/check.h"
#include "ballast/en1991_hslmb.h"
#include "check_fixtures.h"

static void run(const bl_model *m, const bl_train *t, bl_approach s, double line, double step, int refine,
                bl_check_result *r) {
  bl_check_opts o = {.line_speed_kmh = line, .v_step = step, .solver = s, .material = -1};
  o.en.refine = refine;
  bl_error e;
  if (bl_check_run(m, t, 1, &o, r, &e)) fail_msg("%s", e.msg);
}

static void compare(const bl_model *m, const bl_train *t, bl_approach s, double line) {
  bl_check_result r, d;
  run(m, t, s, line, 0.5, BL_CHECK_REFINE_MAIN, &r);
  run(m, t, s, line, 0.02, BL_CHECK_REFINE_OFF, &d);
  assert_int_equal(r.en.refined, 1);
  assert_int_equal(d.en.refined, 0);
  const bl_check_train *a = &r.trains[0], *b = &d.trains[0];
  assert_true(a->ref.npeaks >= 2);
  for (int k = 0; k < a->ref.npeaks; k++) assert_true(a->ref.peak[k].value >= a->ref.peak[k].grid);
  printf("refined a %.6f at %.3f, dense %.6f at %.2f; w %.6e at %.3f, dense %.6e at %.2f (%d runs)\n", a->a_max,
         a->v_a_max, b->a_max, b->v_a_max, a->w_max, a->v_w_max, b->w_max, b->v_w_max, a->ref.evals);
  assert_true(fabs(a->a_max / b->a_max - 1) <= 1e-3);
  assert_true(fabs(a->w_max / b->w_max - 1) <= 1e-3);
  assert_true(fabs(a->v_a_max - b->v_a_max) <= 0.05);
  assert_true(r.a_env == a->a_max);
  bl_check_free(&r), bl_check_free(&d);
}

/* a uniform train of N forces at spacing d on the default bridge, compared on solver s */
static void uniform(int N, double d, int points, bl_approach s, double line) {
  bl_train t;
  bl_error e;
  assert_int_equal(bl_en_hslmb_train(N, d, "uniform", &t, &e), 0);
  bl_model m;
  model_with_points(&m, &t, points);
  m.solver.approach = s == BL_CHECK_EN_BEAM ? m.solver.approach : s;
  compare(&m, &t, s, line);
  bl_model_free(&m);
  bl_train_free(&t);
}

static void test_bridge_only(void **state) {
  (void)state;
  uniform(20, 12.0, 21, BL_CHECK_EN_BEAM, 300); /* 40 .. 100 m/s */
}

static void test_approach2(void **state) {
  (void)state;
  uniform(12, 6.6, 11, BL_APPROACH_2, 140); /* 40 .. 46.67 m/s */
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_bridge_only), cmocka_unit_test(test_approach2)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
