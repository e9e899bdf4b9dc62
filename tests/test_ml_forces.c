/* test_ml_forces.c - the forces of the bridge-only moving-load model
 * (moving_loads_forces.c, bl_ml_run_forces) against closed forms:
 *  - one load P = 100 kN on the paper's span L = 17.5 m: static maxima
 *    M(L/2) = P L / 4 = 437 500 N m and R(0) = P = 100 000 N;
 *  - the same load crossing at 1 m/s (quasi-static): the mode-acceleration
 *    forces with 3 modes are P L / 4 and P within 0.5 %;
 *  - at 60 m/s the mode-acceleration moment with 3 modes agrees with the
 *    plain modal sum of 100 modes (truncation ~0.4 %) within 1 %, and much
 *    closer to it than the plain sum of 3 modes (what the correction is for);
 *  - the reaction converges more slowly (EI k^3 terms): at 60 m/s the
 *    corrected R(0) with 3 modes is within 1.5 % (max; measured 0.94 %) and
 *    4 % (min; measured 2.8 %) of 50 corrected modes, while the plain sum of
 *    50 modes is still 8 % off (the correction is what makes 3 modes enough);
 *  - a train of 8 axles (two cars, bogies 3 m apart) at 0.5 m/s: the
 *    mode-acceleration forces (the static part from running sums over the
 *    half spans) agree with the direct static maxima within 0.5 %, and the
 *    static maxima with a brute-force scan of the influence lines. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <cmocka.h>
#include "ballast/model.h"
#include "ballast/moving_loads.h"

static void one_load(bl_train *t) {
  bl_error e;
  assert_int_equal(bl_train_init(t, "one", 1, &e), 0);
  t->cars[0].kind = BL_CAR_LOADS, t->cars[0].naxles = 1, t->cars[0].axle_load_N[0] = 100e3;
  assert_int_equal(bl_train_finish(t, &e), 0);
}

static void test_forces(void **state) {
  (void)state;
  bl_model m;
  bl_model_defaults(&m);
  bl_train t;
  one_load(&t);
  bl_error e;
  bl_ml_plan *p3 = NULL, *p100 = NULL;
  const double L = m.bridge.L, P = 100e3;
  assert_int_equal(bl_ml_plan_new(&m, &t, 61.0, 0.0134, 11, &p3, &e), 0); /* 3 modes: 6.75, 27, 60.75 Hz */
  assert_int_equal(bl_ml_nmodes(p3), 3);
  double Ms, Rs;
  bl_ml_static_forces(p3, &Ms, &Rs);
  assert_true(fabs(Ms - P * L / 4) < 1e-6 * Ms);
  assert_true(fabs(Rs - P) < 1e-6 * P);
  bl_ml_peaks pk;
  bl_ml_forces fo;
  assert_int_equal(bl_ml_run_forces(p3, 1.0, 0, 1, &pk, &fo, &e), 0);
  printf("v = 1 m/s: M %.6g (PL/4 %.6g), R %.6g .. %.6g\n", fo.M_mid, P * L / 4, fo.R_min, fo.R_max);
  assert_true(fabs(fo.M_mid / (P * L / 4) - 1) < 5e-3);
  assert_true(fabs(fo.R_max / P - 1) < 5e-3);
  /* 100 modes: f_100 = 10^4 x 6.75 Hz */
  assert_int_equal(bl_ml_plan_new(&m, &t, 1e4 * 6.76, 0.0134, 11, &p100, &e), 0);
  assert_int_equal(bl_ml_nmodes(p100), 100);
  bl_ml_forces a3, m100, m3;
  assert_int_equal(bl_ml_run_forces(p3, 60.0, 0, 1, &pk, &a3, &e), 0);
  assert_int_equal(bl_ml_run_forces(p100, 60.0, 0, 0, &pk, &m100, &e), 0);
  assert_int_equal(bl_ml_run_forces(p3, 60.0, 0, 0, &pk, &m3, &e), 0);
  printf("v = 60 m/s: M mode-acceleration (3) %.6g, modal (100) %.6g, modal (3) %.6g\n", a3.M_mid, m100.M_mid,
         m3.M_mid);
  assert_true(fabs(a3.M_mid / m100.M_mid - 1) < 0.01);
  /* measured: corrected 3 modes 0.004 % from the 100-mode sum, the plain 3-mode sum 0.65 % */
  assert_true(fabs(m3.M_mid - m100.M_mid) > 10 * fabs(a3.M_mid - m100.M_mid));
  bl_ml_plan *p50 = NULL;
  assert_int_equal(bl_ml_plan_new(&m, &t, 2500 * 6.76, 0.0134, 11, &p50, &e), 0);
  assert_int_equal(bl_ml_nmodes(p50), 50);
  bl_ml_forces a50, m50;
  assert_int_equal(bl_ml_run_forces(p50, 60.0, 0, 1, &pk, &a50, &e), 0);
  assert_int_equal(bl_ml_run_forces(p50, 60.0, 0, 0, &pk, &m50, &e), 0);
  printf("v = 60 m/s: R corrected (3) %.6g .. %.6g, corrected (50) %.6g .. %.6g, plain (50) max %.6g\n", a3.R_min,
         a3.R_max, a50.R_min, a50.R_max, m50.R_max);
  assert_true(fabs(a3.R_max / a50.R_max - 1) < 0.015);
  assert_true(fabs(a3.R_min / a50.R_min - 1) < 0.04);
  assert_true(fabs(m50.R_max - a50.R_max) > 5 * fabs(a3.R_max - a50.R_max));
  bl_ml_plan_free(p50);
  bl_ml_plan_free(p3), bl_ml_plan_free(p100);
  bl_train_free(&t);
  bl_model_free(&m);
}

static void test_train_quasi_static(void **state) {
  (void)state;
  bl_error e;
  bl_train t;
  assert_int_equal(bl_train_init(&t, "two", 2, &e), 0);
  static const double off[4] = {0, 3, 14, 17}, P[4] = {170e3, 170e3, 200e3, 200e3};
  for (int c = 0; c < 2; c++) {
    bl_car *car = &t.cars[c];
    car->kind = BL_CAR_LOADS, car->naxles = 4, car->length_m = c == 0 ? 20.5 : 17;
    for (int a = 0; a < 4; a++) car->axle_off_m[a] = off[a], car->axle_load_N[a] = P[a] * (c ? 0.9 : 1.0);
  }
  assert_int_equal(bl_train_finish(&t, &e), 0);
  bl_model m;
  bl_model_defaults(&m);
  bl_ml_plan *p = NULL;
  assert_int_equal(bl_ml_plan_new(&m, &t, 61.0, 0.02, 11, &p, &e), 0);
  double Ms, Rs;
  bl_ml_static_forces(p, &Ms, &Rs);
  /* brute force over train positions at 1 mm: the influence lines a/2 | (L - a)/2 and (L - a)/L */
  bl_axles ax;
  assert_int_equal(bl_train_axles(&t, &ax, &e), 0);
  const double L = m.bridge.L;
  double Mb = 0, Rb = 0;
  for (double s = 0; s < L + ax.d_m[ax.n - 1]; s += 1e-3) {
    double M = 0, R = 0;
    for (int k = 0; k < ax.n; k++) {
      const double a = s - ax.d_m[k];
      if (a <= 0 || a >= L) continue;
      M += ax.load_N[k] * 0.5 * (a <= L / 2 ? a : L - a), R += ax.load_N[k] * (L - a) / L;
    }
    Mb = fmax(Mb, M), Rb = fmax(Rb, R);
  }
  printf("static M %.6g (scan %.6g), R %.6g (scan %.6g)\n", Ms, Mb, Rs, Rb);
  assert_true(Ms >= Mb * (1 - 1e-8) && Ms - Mb < 1e-3 * Ms && Rs >= Rb * (1 - 1e-8) && Rs - Rb < 1e-3 * Rs);
  bl_ml_peaks pk;
  bl_ml_forces fo;
  assert_int_equal(bl_ml_run_forces(p, 0.5, 0, 1, &pk, &fo, &e), 0);
  printf("0.5 m/s: M %.6g, R %.6g .. %.6g\n", fo.M_mid, fo.R_min, fo.R_max);
  assert_true(fabs(fo.M_mid / Ms - 1) < 5e-3 && fabs(fo.R_max / Rs - 1) < 5e-3);
  assert_true(fo.R_min > -5e-3 * Rs); /* no uplift when crawling */
  bl_axles_free(&ax);
  bl_ml_plan_free(p);
  bl_train_free(&t);
  bl_model_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_forces), cmocka_unit_test(test_train_quasi_static)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
