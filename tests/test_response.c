/* test_response.c - the response policy (response.h): the cutoff rule and
 * its refusal, the quantity and approach name tables, per-point peaks. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/ballast.h"
#include "ballast/response.h"

/* 0.45/dt is the limit: accepted just below, refused at it, with the message
 * every front end shows. */
static void test_cutoff_rule(void **state) {
  (void)state;
  bl_error e;
  bl_error_clear(&e);
  const double dt = 1e-3; /* 0.45/dt = 450 Hz */
  assert_int_equal(bl_response_cutoff_check(449.9, dt, &e), 0);
  assert_int_equal(bl_response_cutoff_check(450.0, dt, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "not below 0.45/dt = 450 Hz (solver.dt = 0.001 s)"));
  assert_int_equal(bl_response_cutoff_check(0, dt, &e), BL_EINVAL);
  bl_lowpass lp;
  assert_int_equal(bl_response_lowpass(449.9, dt, &lp), 1);
  assert_int_equal(bl_response_lowpass(450.0, dt, &lp), 0);
  assert_int_equal(bl_response_lowpass(30, 0, &lp), 0);
}

/* Which cutoff: the request, else solver.accel_cutoff, else EN 1991-2
 * max(30 Hz, 1.5 f1, f3) with f1, f3 of eq. (46): f_n = n^2 f1 for the
 * rigidly supported beam, so f3 = 9 f1. */
static void test_cutoff_choice(void **state) {
  (void)state;
  bl_model m;
  bl_model_defaults(&m);
  assert_true(bl_response_cutoff(&m, 77) == 77);
  m.solver.accel_cutoff = 55;
  assert_true(bl_response_cutoff(&m, 0) == 55);
  m.solver.accel_cutoff = 0;
  double f1 = M_PI / (2 * m.bridge.L * m.bridge.L) * sqrt(m.bridge.EI / m.bridge.rhoA);
  double expect = fmax(30, fmax(1.5 * f1, 9 * f1));
  /* the frequency limit, and the paper's cutoff at it */
  assert_true(fabs(bl_response_freq_limit(&m) - expect) < 1e-6 * expect);
  assert_true(fabs(bl_response_cutoff_rule(&m, 0, BL_CUTOFF_PAPER) - expect) < 1e-6 * expect);
  /* the EN (default) low-pass: the zero-phase gain of the bilinear 4th-order
   * Butterworth, G = 1/(1 + (tan(pi f/fs)/tan(pi fc/fs))^8), is 0.995 at the
   * limit (written out here, not through check.c) */
  double fc = bl_response_cutoff(&m, 0), fs = 1 / m.solver.dt;
  assert_true(fc == bl_response_cutoff_rule(&m, 0, BL_CUTOFF_EN) && fc > expect);
  double g = 1 / (1 + pow(tan(M_PI * expect / fs) / tan(M_PI * fc / fs), 8));
  assert_true(fabs(g - 0.995) < 1e-9);
  /* an explicit cutoff is the cutoff under either rule */
  assert_true(bl_response_cutoff_rule(&m, 77, BL_CUTOFF_EN) == 77);
  m.solver.accel_cutoff = 55;
  assert_true(bl_response_cutoff_rule(&m, 0, BL_CUTOFF_EN) == 55);
  char name[48];
  double c;
  assert_int_equal(bl_response_cutoff_rule_find(&m, 0, BL_CUTOFF_EN, &c, name, sizeof name, NULL), 0);
  assert_string_equal(name, "filtered@55.0Hz");
  assert_true(c == 55);
  m.solver.accel_cutoff = 0;
  assert_int_equal(bl_response_cutoff_rule_find(&m, 0, BL_CUTOFF_EN, &c, name, sizeof name, NULL), 0);
  char want[48];
  snprintf(want, sizeof want, "filtered EN f_lim=%.1fHz", expect);
  assert_string_equal(name, want);
  assert_true(c == fc);
  assert_int_equal(bl_response_cutoff_rule_find(&m, 0, BL_CUTOFF_PAPER, &c, name, sizeof name, NULL), 0);
  snprintf(want, sizeof want, "filtered@%.1fHz", expect);
  assert_string_equal(name, want);
  bl_cutoff_rule r;
  assert_int_equal(bl_cutoff_rule_parse("paper", &r), 0);
  assert_int_equal(r, BL_CUTOFF_PAPER);
  assert_int_equal(bl_cutoff_rule_parse("EN", &r), -1);
  bl_model_free(&m);
}

static void test_names(void **state) {
  (void)state;
  const char *names[] = {"w", "a", "af", "wrel"}, *alias[] = {"disp", "acc", "acc_filtered", "rel"};
  for (int q = 0; q < BL_QTY_N; q++) {
    assert_int_equal(bl_quantity_find(names[q])->q, q);
    assert_int_equal(bl_quantity_find(alias[q])->q, q);
    assert_string_equal(bl_quantity_get((bl_quantity)q)->name, names[q]);
  }
  assert_null(bl_quantity_find("speed"));
  /* the table's rows in enum order, with the column labels the CSV writers
   * print (output-formats.md: max|w_b| ... max|a_b| <filter> ... max|w_rel|) */
  const char *labels[] = {"max|w_b|", "max|a_b|", "max|a_b| filtered@60Hz", "max|w_rel|"};
  for (int q = 0; q < BL_QTY_N; q++) {
    char lab[64];
    assert_int_equal(bl_quantity_get((bl_quantity)q)->q, q);
    bl_quantity_label((bl_quantity)q, "filtered@60Hz", lab, sizeof lab);
    assert_string_equal(lab, labels[q]);
  }
  assert_null(bl_quantity_get(BL_QTY_N));
  assert_true(bl_quantity_get(BL_QTY_ACC_FILTERED)->flags & BL_QTY_FILTERED);
  assert_true(bl_quantity_get(BL_QTY_REL)->flags & BL_QTY_SPAN);
  bl_spectrum_row row;
  memset(&row, 0, sizeof row);
  row.pk[BL_QTY_ACC_FILTERED].value = 3;
  assert_true(bl_row_peak(&row, BL_QTY_ACC_FILTERED)->value == 3);
  const char *app[] = {"1", "2", "fe", "bridge"}, *tag[] = {"a1", "a2", "fe", "bridge"};
  for (int i = 0; i < 4; i++) {
    bl_approach a = 0, b = 0;
    assert_int_equal(bl_approach_parse(app[i], &a), 0);
    assert_int_equal(bl_approach_parse(tag[i], &b), 0);
    assert_int_equal(a, BL_APPROACH_1 + i);
    assert_int_equal(b, a);
    assert_string_equal(bl_approach_name(a), app[i]);
    assert_string_equal(bl_approach_tag(a), tag[i]);
  }
  bl_approach a;
  assert_int_equal(bl_approach_parse("a3", &a), -1);
  bl_model m;
  bl_model_defaults(&m);
  bl_error e;
  assert_int_equal(bl_param_set_string(&m, "solver.approach", "a2", &e), 0);
  assert_int_equal(m.solver.approach, BL_APPROACH_2);
  bl_model_free(&m);
}

/* Per-point peaks equal those of a one-point history evaluated directly:
 * a two-point history with known samples (a 40 Hz sine at point 1 filtered
 * at 30 Hz is damped). */
static void test_point_peaks(void **state) {
  (void)state;
  bl_history h;
  bl_history_init(&h);
  const long n = 2000;
  double x[2] = {1, 2};
  h.npoints = 2, h.naxles = 0, h.nt = n, h.dt = 1e-3, h.x = x;
  h.t = malloc(sizeof(double) * n), h.w = malloc(sizeof(double) * 2 * n), h.a = malloc(sizeof(double) * 2 * n);
  for (long k = 0; k < n; k++) {
    h.t[k] = k * h.dt;
    h.w[2 * k] = sin(0.01 * k), h.w[2 * k + 1] = -2 * sin(0.01 * k);
    h.a[2 * k] = sin(2 * M_PI * 5 * h.t[k]), h.a[2 * k + 1] = sin(2 * M_PI * 40 * h.t[k]);
  }
  bl_spectrum_row r0, r1;
  assert_int_equal(bl_history_point_peaks(&h, 0, 10, 30, &r0), 0);
  assert_int_equal(bl_history_point_peaks(&h, 1, 10, 30, &r1), 0);
  assert_true(fabs(r0.pk[BL_QTY_DISP].value - 1) < 1e-6 && r0.pk[BL_QTY_DISP].x == 1);
  assert_true(fabs(r1.pk[BL_QTY_DISP].value - 2) < 1e-6 && r1.pk[BL_QTY_DISP].x == 2);
  assert_true(fabs(r0.pk[BL_QTY_ACC_FILTERED].value - 1) < 0.01); /* 5 Hz passes */
  assert_true(r1.pk[BL_QTY_ACC_FILTERED].value < 0.5);             /* 40 Hz is damped (|H|^2 = 0.09 away from the ends) */
  assert_true(isnan(r0.pk[BL_QTY_REL].value));
  /* the same numbers as the whole-history evaluation of that point alone */
  double w1[2000], a1[2000];
  for (long k = 0; k < n; k++) w1[k] = h.w[2 * k + 1], a1[k] = h.a[2 * k + 1];
  bl_history one = h;
  one.npoints = 1, one.x = &x[1], one.w = w1, one.a = a1;
  bl_spectrum_row direct;
  assert_int_equal(bl_history_peaks(&one, 10, 30, &direct), 0);
  assert_true(direct.pk[BL_QTY_ACC_FILTERED].value == r1.pk[BL_QTY_ACC_FILTERED].value && direct.pk[BL_QTY_ACC_FILTERED].t == r1.pk[BL_QTY_ACC_FILTERED].t && direct.pk[BL_QTY_ACC].value == r1.pk[BL_QTY_ACC].value);
  free(h.t), free(h.w), free(h.a);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_cutoff_rule), cmocka_unit_test(test_cutoff_choice),
      cmocka_unit_test(test_names), cmocka_unit_test(test_point_peaks)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
