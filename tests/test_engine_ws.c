/* test_engine_ws.c - the integrator workspace of a long train (issue 25
 * item 12): the arrays indexed by slot have the size of the axles on the
 * track at one time, so the workspace of Approach 2 and of the bridge-only
 * model grows linearly with the number of cars (the increment from 100 to
 * 200 cars is twice the one from 50 to 100, within 2 %; a quadratic
 * workspace gives four times), while Approach 1's rail-mode tables of every
 * axle pair keep it quadratic, and a train past the limit is refused before
 * anything of its size is allocated.  A train whose axles all stand on the
 * track at once (dense loads) still runs: the slot count is never too small
 * (the engine refuses a step with more axles on the track than it has
 * slots, which would fail the run). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/ballast.h"
#include "engine.h"
#include "engine_impl.h"
#include "solver_impl.h"

/* n 2-DOF cars (Table 2 of the paper) of length len [m] */
static void cars(bl_model *m, int n, double len) {
  bl_model_defaults(m);
  bl_error e;
  assert_int_equal(bl_train_init(&m->train.cars, "msd2-n", n, &e), 0);
  for (int j = 0; j < n; j++) {
    bl_car *c = &m->train.cars.cars[j];
    c->kind = BL_CAR_2DOF, c->ms = 15125, c->ma = 1800, c->ka = 1.764e6, c->ca = 4.8e4, c->naxles = 1;
    c->front_m = len / 2, c->length_m = len;
  }
  assert_int_equal(bl_train_finish(&m->train.cars, &e), 0);
}

static double ws_bytes(bl_approach a, int n) {
  bl_model m;
  cars(&m, n, 20.0);
  bl_error e;
  bl_solver *s = NULL;
  if (bl_solver_new_approach(&m, a, &s, &e)) fail_msg("%s", e.msg);
  double b = (double)bl_eng_ws_bytes(s, bl_modal_structure(s), 3);
  bl_solver_free(s);
  bl_model_free(&m);
  return b;
}

static void test_linear(void **st) {
  (void)st;
  const bl_approach lin[] = {BL_APPROACH_2, BL_APPROACH_BRIDGE};
  for (int i = 0; i < 2; i++) {
    double b50 = ws_bytes(lin[i], 50), b100 = ws_bytes(lin[i], 100), b200 = ws_bytes(lin[i], 200);
    double r = (b200 - b100) / (b100 - b50);
    print_message("approach %d: workspace %.0f, %.0f, %.0f bytes for 50, 100, 200 cars: increment ratio %.4f\n",
                  (int)lin[i], b50, b100, b200, r);
    assert_true(fabs(r - 2) < 0.04);
  }
  double b50 = ws_bytes(BL_APPROACH_1, 50), b100 = ws_bytes(BL_APPROACH_1, 100), b200 = ws_bytes(BL_APPROACH_1, 200);
  double r = (b200 - b100) / (b100 - b50);
  print_message("approach 1: workspace %.0f, %.0f, %.0f bytes: increment ratio %.4f (rail-mode tables of axle pairs)\n",
                b50, b100, b200, r);
  assert_true(r > 2.5);
}

/* 20 000 cars: Approach 1 is refused at preparation, naming the limit;
 * Approach 2 fits (linear) */
static void test_refused(void **st) {
  (void)st;
  bl_model m;
  cars(&m, 20000, 20.0);
  bl_error e;
  bl_solver *s = NULL;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_1, &s, &e), BL_EINVAL);
  assert_null(s);
  assert_non_null(strstr(e.msg, "20000 cars, 20000 axles) is too long for the time integration"));
  assert_non_null(strstr(e.msg, "more than the limit of 2 GiB"));
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_2, &s, &e), 0);
  assert_true(bl_eng_ws_bytes(s, bl_modal_structure(s), 0) < BL_ENG_WS_MAX_BYTES / 4);
  bl_solver_free(s);
  bl_model_free(&m);
}

/* 40 loads 0.25 m apart: all on the track at once; every modal solver
 * runs the crossing (a slot count too small makes the engine refuse the
 * step, which fails the run).  The numbers themselves are those of before
 * the slot-sized workspace: tests/golden stays byte-identical. */
static void test_dense(void **st) {
  (void)st;
  const int n = 40;
  const double gap = 0.25, v = 20, P = 1e5;
  bl_model m;
  bl_model_defaults(&m);
  bl_error e;
  assert_int_equal(bl_train_init(&m.train.cars, "dense", n, &e), 0);
  for (int j = 0; j < n; j++) {
    bl_car *c = &m.train.cars.cars[j];
    c->kind = BL_CAR_LOADS, c->naxles = 1, c->axle_off_m[0] = 0, c->axle_load_N[0] = P;
    c->front_m = 0, c->length_m = gap;
  }
  assert_int_equal(bl_train_finish(&m.train.cars, &e), 0);
  double x = m.bridge.L / 2;
  const bl_approach apps[] = {BL_APPROACH_1, BL_APPROACH_2, BL_APPROACH_BRIDGE};
  for (int i = 0; i < 3; i++) {
    bl_solver *s = NULL;
    if (bl_solver_new_approach(&m, apps[i], &s, &e)) fail_msg("%s", e.msg);
    bl_history h;
    bl_history_init(&h);
    bl_recorder r = bl_history_recorder(&h);
    bl_run_opts o = {1, &x, NULL, -1, 0};
    bl_run_info ri;
    if (bl_solver_run(s, v, &o, &r, &ri, &e)) fail_msg("approach %d: %s", (int)apps[i], e.msg);
    assert_true(h.nt > 10);
    bl_history_free(&h);
    bl_solver_free(s);
  }
  bl_model_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_linear),
      cmocka_unit_test(test_refused),
      cmocka_unit_test(test_dense),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
