/* test_validate.c - whole-model validation: cross-checks and the warnings
 * for suspicious but legal models (share/doc/model.md: an imported profile that is
 * not flat at A; L0 shorter than the rail's decay length; dt coarse for the
 * acceleration cutoff). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/ballast.h"

static void with_train(bl_model *m) {
  bl_model_defaults(m);
  bl_error e;
  assert_int_equal(bl_train_init(&m->train.cars, "msd2", 1, &e), 0);
  bl_car *c = &m->train.cars.cars[0];
  c->kind = BL_CAR_2DOF, c->ms = 15125, c->ma = 1800, c->ka = 1.764e6, c->ca = 4.8e4, c->naxles = 1;
  assert_int_equal(bl_train_finish(&m->train.cars, &e), 0);
}

static void set_profile(bl_model *m, double r0) {
  static double x[3] = {-40, 0, 100};
  double *xs = malloc(sizeof x), *rs = malloc(sizeof x);
  memcpy(xs, x, sizeof x);
  rs[0] = r0, rs[1] = r0, rs[2] = 0.0;
  m->irregularity.kind = BL_IRR_FILE;
  m->irregularity.file_x = xs, m->irregularity.file_r = rs, m->irregularity.file_n = 3;
  snprintf(m->irregularity.file, sizeof m->irregularity.file, "p.csv");
}

static void test_file_flatness(void **st) {
  (void)st;
  bl_model m;
  char warn[2048];
  bl_error e;
  with_train(&m);
  set_profile(&m, 0.0); /* flat at A (r = 0 from -40 to 0 m) */
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_null(strstr(warn, "not flat at A"));
  bl_model_free(&m);
  with_train(&m);
  set_profile(&m, 2e-3); /* 2 mm at A */
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_non_null(strstr(warn, "not flat at A"));
  bl_model_free(&m);
}

static void test_cross_checks(void **st) {
  (void)st;
  bl_model m;
  bl_error e;
  char warn[2048];
  with_train(&m);
  m.rail.L0 = 3; /* shorter than 2 pi / beta = 5.27 m */
  m.solver.dt = 5e-3;
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_non_null(strstr(warn, "rail.L0 = 3 m"));
  assert_non_null(strstr(warn, "solver.dt = 0.005 s"));
  m.study.v_min = 80, m.study.v_max = 20;
  assert_int_equal(bl_model_validate(&m, &e, NULL, 0), BL_EINVAL);
  assert_non_null(strstr(e.msg, "reversed"));
  m.study.v_min = 10;
  m.rail.sleeper_mass = 9000; /* above the bridge's 7830 kg/m */
  assert_int_equal(bl_model_validate(&m, &e, NULL, 0), BL_EINVAL);
  assert_non_null(strstr(e.msg, "rail.sleeper_mass"));
  bl_model_free(&m);
  bl_model_defaults(&m); /* no train resolved */
  assert_int_equal(bl_model_validate(&m, &e, NULL, 0), BL_EINVAL);
  assert_non_null(strstr(e.msg, "not resolved"));
}

static void test_param_errors(void **st) {
  (void)st;
  bl_model m;
  bl_error e;
  bl_model_defaults(&m);
  assert_int_equal(bl_param_set_string(&m, "ballast.kz", "-5", &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "ballast.kz = -5 N/m^2"));
  assert_int_equal(bl_param_set_string(&m, "ballast.kx", "nan", &e), BL_EINVAL);
  assert_int_equal(bl_param_set_string(&m, "bridge.L", "17.5m", &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "trailing"));
  assert_int_equal(bl_param_set_string(&m, "ballast.kq", "1", &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "ballast.kx")); /* suggests the group's parameters */
  assert_int_equal(bl_param_set_string(&m, "solver.approach", "3", &e), BL_EINVAL);
  assert_int_equal(bl_param_set_number(&m, "solver.approach", 2, &e), 0);
  assert_int_equal(m.solver.approach, BL_APPROACH_2);
  assert_int_equal(bl_param_set_string(&m, "solver.Nr", "2.5", &e), BL_EINVAL);
  assert_true(m.ballast.kz == 104e6); /* nothing changed by the refused sets */
}

/* The solver's own warnings come from its warn operation: the FE reference
 * says that it ignores rk4 (it steps with Newmark), the modal solvers take
 * it without that line; Approach 1 warns near the RK4 stability limit
 * (|s| dt > 2.5 on the highest rail mode). */
static void test_solver_warnings(void **st) {
  (void)st;
  bl_model m;
  char warn[4096];
  bl_error e;
  with_train(&m);
  m.solver.integrator = BL_INTEG_RK4;
  m.solver.approach = BL_APPROACH_FE;
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_non_null(strstr(warn, "solver.integrator = rk4 is ignored by the FE reference"));
  m.solver.integrator = BL_INTEG_NEWMARK;
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_null(strstr(warn, "rk4"));
  m.solver.integrator = BL_INTEG_RK4;
  for (int i = 0; i < bl_solver_count; i++) {
    if (bl_solver_infos[i].approach == BL_APPROACH_FE) continue;
    m.solver.approach = bl_solver_infos[i].approach;
    assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
    assert_null(strstr(warn, "is ignored"));
  }
  /* Approach 1, rk4: dt |s_Nr| well above 2.5 at dt = 1 ms with 100 rail modes */
  m.solver.approach = BL_APPROACH_1;
  m.solver.dt = 1e-3;
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_non_null(strstr(warn, "with rk4 is near the stability limit of rail mode 100"));
  m.solver.approach = BL_APPROACH_2; /* no rail modes: no such line */
  assert_int_equal(bl_model_validate(&m, &e, warn, sizeof warn), 0);
  assert_null(strstr(warn, "stability limit"));
  bl_model_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_file_flatness), cmocka_unit_test(test_cross_checks),
                                     cmocka_unit_test(test_param_errors), cmocka_unit_test(test_solver_warnings)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
