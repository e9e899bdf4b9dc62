/* test_en1991_factors.c - the dynamic factors (EN 1991-2:2003 6.4.5.2,
 * 6.4.5.3 Table 6.2, Annex C, 6.4.6.5(3)), the pre-check (6.4.4, Figures
 * 6.9 and 6.10) and HSLM-B (6.4.6.1.1, Figure 6.14, Table 6.4) against
 * values worked out by hand (the arithmetic is in the comments). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/en1991_factors.h"
#include "ballast/en1991_hslmb.h"
#include "ballast/en1991_precheck.h"

#define assert_close(a, b, tol) assert_true(fabs((a) - (b)) <= (tol))

static void test_determinant_length(void **state) {
  (void)state;
  bl_error err;
  double L = 0;
  /* one span: L_Phi = L */
  const double one[] = {17.5};
  assert_int_equal(bl_en_determinant_length(one, 1, &L, &err), 0);
  assert_true(L == 17.5);
  /* two spans 10 + 12 m: 1.2 x 11 = 13.2 m >= 12 m */
  const double two[] = {10.0, 12.0};
  assert_int_equal(bl_en_determinant_length(two, 2, &L, &err), 0);
  assert_close(L, 13.2, 1e-12);
  /* three spans 10 + 10 + 30 m: 1.3 x 50/3 = 21.67 m < 30 m: max L_i = 30 m */
  const double three[] = {10.0, 10.0, 30.0};
  assert_int_equal(bl_en_determinant_length(three, 3, &L, &err), 0);
  assert_close(L, 30.0, 1e-12);
  /* five equal spans of 20 m: 1.5 x 20 = 30 m */
  const double five[] = {20, 20, 20, 20, 20};
  assert_int_equal(bl_en_determinant_length(five, 5, &L, &err), 0);
  assert_close(L, 30.0, 1e-12);
  const double bad[] = {10.0, -1.0};
  assert_int_equal(bl_en_determinant_length(bad, 2, &L, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "Table 6.2"));
  assert_non_null(strstr(err.msg, "-1 m"));
  assert_int_equal(bl_en_determinant_length(one, 0, &L, &err), BL_EINVAL);
}

static void test_phi2_phi3(void **state) {
  (void)state;
  /* L_Phi = 4 m: sqrt(4) - 0.2 = 1.8; Phi2 = 1.44/1.8 + 0.82 = 0.8 + 0.82 = 1.62,
   * Phi3 = 2.16/1.8 + 0.73 = 1.2 + 0.73 = 1.93 */
  assert_close(bl_en_phi2(4.0), 1.62, 1e-14);
  assert_close(bl_en_phi3(4.0), 1.93, 1e-14);
  /* L_Phi = 16 m: 1.44/3.8 + 0.82 = 0.378947 + 0.82 = 1.198947 */
  assert_close(bl_en_phi2(16.0), 1.44 / 3.8 + 0.82, 1e-14);
  assert_close(bl_en_phi2(16.0), 1.198947, 1e-6);
  /* the paper's span 17.5 m: sqrt(17.5) - 0.2 = 3.983301; 1.44/3.983301 = 0.361509
   * -> Phi2 = 1.181509; 2.16/3.983301 = 0.542264 -> Phi3 = 1.272264 */
  assert_close(bl_en_phi2(17.5), 1.181509, 1e-6);
  assert_close(bl_en_phi3(17.5), 1.272264, 1e-6);
  /* bounds: L_Phi = 1 m: 1.44/0.8 + 0.82 = 2.62 -> 1.67; 2.16/0.8 + 0.73 = 3.43 -> 2.00 */
  assert_true(bl_en_phi2(1.0) == 1.67);
  assert_true(bl_en_phi3(1.0) == 2.0);
  /* L_Phi = 100 m: 1.44/9.8 + 0.82 = 0.9669 -> 1.00; 2.16/9.8 + 0.73 = 0.9504 -> 1.00 */
  assert_true(bl_en_phi2(100.0) == 1.0);
  assert_true(bl_en_phi3(100.0) == 1.0);
  /* L_Phi <= 0.04 m: denominator <= 0, the upper bounds */
  assert_true(bl_en_phi2(0.01) == 1.67);
  assert_true(bl_en_phi3(0.0) == 2.0);
  assert_true(isnan(bl_en_phi2(-1.0)));
  assert_true(isnan(bl_en_phi3(NAN)));
}

static void test_phi_pp(void **state) {
  (void)state;
  bl_error err;
  double p = -1;
  /* the paper's bridge, L_Phi = 17.5 m, n0 = 6.75 Hz, v = 80 m/s (alpha = 1):
   * 56 exp(-1.75^2) = 56 exp(-3.0625) = 56 x 0.0467706 = 2.619155;
   * L n0 / 80 - 1 = 118.125/80 - 1 = 0.4765625; exp(-0.875^2) = exp(-0.765625) = 0.465046;
   * 50 x 0.4765625 x 0.465046 = 11.081107; phi'' = (2.619155 + 11.081107)/100 = 0.137003;
   * 1 + phi''/2 = 1.068501 (the 1.0685) */
  assert_int_equal(bl_en_phi_pp(17.5, 6.75, 80.0, &p, &err), 0);
  assert_close(p, 0.137003, 1e-6);
  assert_close(1 + p / 2, 1.0685, 1e-4);
  /* v = 11 m/s <= 22 m/s: alpha = 0.5, half of it: 0.068501 */
  assert_int_equal(bl_en_phi_pp(17.5, 6.75, 11.0, &p, &err), 0);
  assert_close(p, 0.0685013, 1e-6);
  /* L = 4 m, n0 = 20 Hz: L n0/80 - 1 = 0, phi'' = 0.56 exp(-0.16) = 0.56 x 0.852144 = 0.477201 */
  assert_int_equal(bl_en_phi_pp(4.0, 20.0, 50.0, &p, &err), 0);
  assert_close(p, 0.56 * exp(-0.16), 1e-15);
  assert_close(p, 0.477201, 1e-6);
  /* L = 50 m, n0 = 1 Hz: 56 e^-25 + 50 (0.625 - 1) e^-6.25 = -0.036 < 0 -> 0 */
  assert_int_equal(bl_en_phi_pp(50.0, 1.0, 50.0, &p, &err), 0);
  assert_true(p == 0.0);
  /* refused, naming Annex C and the value with its unit */
  assert_int_equal(bl_en_phi_pp(0.0, 5.0, 50.0, &p, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "Annex C"));
  assert_non_null(strstr(err.msg, "0 m"));
  assert_int_equal(bl_en_phi_pp(10.0, -2.0, 50.0, &p, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "-2 Hz"));
  assert_int_equal(bl_en_phi_pp(10.0, 5.0, NAN, &p, &err), BL_EINVAL);
  /* 6.4.6.5(3): 1 + phi'dyn + phi''/2 = 1 + 0.3 + 0.05 = 1.35 */
  assert_close(bl_en_design_factor(0.3, 0.1), 1.35, 1e-15);
}

static void test_n0_limits(void **state) {
  (void)state;
  double lo, hi;
  /* L = 17.5 m: lower 80/17.5 = 4.571429 Hz; upper 94.76 x 17.5^-0.748 = 94.76 x 0.117547 = 11.138651 Hz */
  assert_int_equal(bl_en_n0_limits(17.5, &lo, &hi), 1);
  assert_close(lo, 4.571429, 1e-6);
  assert_close(hi, 11.138651, 1e-6);
  /* L = 50 m: lower 23.58 x 50^-0.592 = 2.326771 Hz; upper 94.76 x 50^-0.748 = 5.079202 Hz */
  assert_int_equal(bl_en_n0_limits(50.0, &lo, &hi), 1);
  assert_close(lo, 2.326771, 1e-6);
  assert_close(hi, 5.079202, 1e-6);
  /* L = 20 m on both branches: 80/20 = 4 Hz (the 20 < L branch would give 23.58 x 20^-0.592 = 4.0 Hz too) */
  assert_int_equal(bl_en_n0_limits(20.0, &lo, &hi), 1);
  assert_close(lo, 4.0, 1e-15);
  assert_close(23.58 * pow(20.0, -0.592), 4.0, 0.01);
  /* outside 4 .. 100 m: not defined */
  assert_int_equal(bl_en_n0_limits(3.0, &lo, &hi), 0);
  assert_true(isnan(lo) && isnan(hi));
  assert_int_equal(bl_en_n0_limits(120.0, &lo, &hi), 0);
}

static void test_precheck(void **state) {
  (void)state;
  bl_en_precheck pc;
  bl_error err;
  /* the paper's bridge at 300 km/h: V > 200 km/h -> required */
  assert_int_equal(bl_en_precheck_run(300, 17.5, 6.75, NAN, 0, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 1);
  assert_non_null(strstr(pc.reason, "200 km/h"));
  /* 160 km/h, n0 = 6.75 Hz within 4.57 .. 11.14 Hz, L < 40 m, nT unknown -> required */
  assert_int_equal(bl_en_precheck_run(160, 17.5, 6.75, NAN, 0, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 1);
  assert_non_null(strstr(pc.reason, "nT unknown"));
  /* 160 km/h, n0 = 3 Hz < 4.57 Hz -> required (outside Figure 6.10) */
  assert_int_equal(bl_en_precheck_run(160, 17.5, 3.0, NAN, 0, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 1);
  assert_non_null(strstr(pc.reason, "outside the limits"));
  /* 160 km/h, L = 50 m, n0 = 3 Hz within 2.33 .. 5.08 Hz, L >= 40 m -> not required */
  assert_int_equal(bl_en_precheck_run(160, 50.0, 3.0, NAN, 0, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 0);
  /* continuous, n0 within -> not required */
  assert_int_equal(bl_en_precheck_run(160, 17.5, 6.75, NAN, 1, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 0);
  /* nT = 9 Hz > 1.2 x 6.75 = 8.1 Hz: Annex F; without mass and damping -> required, said */
  assert_int_equal(bl_en_precheck_run(160, 17.5, 6.75, 9.0, 0, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 1);
  assert_non_null(strstr(pc.reason, "Annex F"));
  /* with the paper's mass 7830 kg/m and 1.343 %: Table F.1, span class 17.5 m, zeta 1 %, m >= 7 t/m: 6.33 m;
   * 160 km/h: v/n0 = 44.44/6.75 = 6.584 m > 6.33 -> required; 150 km/h: 41.67/6.75 = 6.173 m <= 6.33 -> not */
  assert_int_equal(bl_en_precheck_run_f(160, 17.5, 6.75, 9.0, 0, 7830, 1.343, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 1);
  assert_non_null(strstr(pc.reason, "6.33"));
  assert_int_equal(bl_en_precheck_run_f(150, 17.5, 6.75, 9.0, 0, 7830, 1.343, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 0);
  assert_non_null(strstr(pc.reason, "Annex F's conditions"));
  /* L = 3 m: Figure 6.10 gives no limits -> required */
  assert_int_equal(bl_en_precheck_run(160, 3.0, 30.0, NAN, 0, &pc, &err), 0);
  assert_int_equal(pc.dynamic_required, 1);
  assert_int_equal(pc.limits_defined, 0);
  assert_int_equal(bl_en_precheck_run(0, 17.5, 6.75, NAN, 0, &pc, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "0 km/h"));
}

/* Annex F, Tables F.1 / F.2 (the cells read by hand from the tables in en1991_annexf.c) */
static void test_annex_f(void **state) {
  (void)state;
  bl_en_annex_f_cell c;
  assert_true(bl_en_annex_f_lim(17.5, 7830, 1.343, 3.5, &c) == 6.33);
  assert_true(c.table == 1 && c.L == 17.5 && c.zeta == 1 && c.m == 7000);
  assert_true(bl_en_annex_f_lim(12.5, 10000, 2.0, 3.5, &c) == 5.24 && c.zeta == 2);
  assert_true(bl_en_annex_f_lim(12.5, 10000, 2.0, 5.0, &c) == 5.36 && c.table == 2);
  /* the safe side: span 14.9 m -> class 12.5 m, zeta 1.9 % -> 1 %, 9.9 t/m -> 9 t/m: 3.58 */
  assert_true(bl_en_annex_f_lim(14.9, 9900, 1.9, 3.5, NULL) == 3.58);
  /* the largest classes hold beyond: L = 60 m, m = 80 t/m -> 18.33 */
  assert_true(bl_en_annex_f_lim(60, 80000, 1.0, 3.5, NULL) == 18.33);
  /* outside: L < 5 m, m < 5 t/m, zeta below the tabulated, an empty cell */
  assert_true(isnan(bl_en_annex_f_lim(4.0, 10000, 2, 3.5, NULL)) && isnan(bl_en_annex_f_lim(10, 4000, 2, 3.5, NULL)));
  assert_true(isnan(bl_en_annex_f_lim(17.5, 10000, 0.5, 3.5, NULL)) && isnan(bl_en_annex_f_lim(30, 7000, 1, 3.5, NULL)));
  assert_true(isnan(bl_en_annex_f_lim(17.5, NAN, 1, 3.5, NULL)));
}

/* HSLM-B by its definition: N forces of 170 kN at spacing d */
static void check_hslmb(int N, double d) {
  bl_train t;
  bl_error err;
  assert_int_equal(bl_en_hslmb_train(N, d, "hslm-b", &t, &err), 0);
  bl_axles ax;
  assert_int_equal(bl_train_axles(&t, &ax, &err), 0);
  assert_int_equal(ax.n, N);
  for (int k = 0; k < N; k++) {
    assert_close(ax.d_m[k], k * d, 1e-12);
    assert_true(ax.load_N[k] == 170e3);
  }
  assert_string_equal(t.name, "hslm-b");
  bl_axles_free(&ax);
  bl_train_free(&t);
}

static void test_hslmb(void **state) {
  (void)state;
  bl_error err;
  int N[2], np;
  double d[2];
  /* three labelled spans of Figure 6.14: 2.5 m -> N = 10, d = 3.0 m (last force at 27 m);
   * 4.2 m -> 20, 3.25 m (61.75 m); 6.5 m -> 10, 3.5 m (31.5 m) */
  const double L[3] = {2.5, 4.2, 6.5};
  const int Nw[3] = {10, 20, 10};
  const double dw[3] = {3.0, 3.25, 3.5};
  for (int i = 0; i < 3; i++) {
    assert_int_equal(bl_en_hslmb_params(L[i], N, d, &np, &err), 0);
    assert_int_equal(np, 1);
    assert_int_equal(N[0], Nw[i]);
    assert_true(d[0] == dw[i]);
    check_hslmb(N[0], d[0]);
  }
  /* between 2.8 m (15, 3.0) and 3.2 m (15, 3.0): the same train once */
  assert_int_equal(bl_en_hslmb_params(3.0, N, d, &np, &err), 0);
  assert_int_equal(np, 1);
  assert_int_equal(N[0], 15);
  /* between 2.5 m (10, 3.0) and 2.8 m (15, 3.0): both */
  assert_int_equal(bl_en_hslmb_params(2.6, N, d, &np, &err), 0);
  assert_int_equal(np, 2);
  assert_int_equal(N[0], 10);
  assert_int_equal(N[1], 15);
  /* below the first label and above the last */
  assert_int_equal(bl_en_hslmb_params(0.5, N, d, &np, &err), 0);
  assert_true(np == 1 && N[0] == 10 && d[0] == 3.5);
  assert_int_equal(bl_en_hslmb_params(6.9, N, d, &np, &err), 0);
  assert_true(np == 1 && N[0] == 10 && d[0] == 3.5);
  /* refused: 7 m and more (HSLM-A), 0 */
  assert_int_equal(bl_en_hslmb_params(7.0, N, d, &np, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "7 m"));
  assert_int_equal(bl_en_hslmb_params(0.0, N, d, &np, &err), BL_EINVAL);
  /* 25 forces: 4 cars (8 + 8 + 8 + 1), still uniform */
  check_hslmb(25, 2.5);
  bl_train t;
  assert_int_equal(bl_en_hslmb_train(0, 3.0, NULL, &t, &err), BL_EINVAL);
  assert_int_equal(bl_en_hslmb_train(10, -3.0, NULL, &t, &err), BL_EINVAL);
  /* Table 6.4: 6.99 m -> HSLM-B, 7 m -> HSLM-A */
  bl_en_hslm_kind k;
  assert_int_equal(bl_en_hslm_select(6.99, &k, &err), 0);
  assert_int_equal(k, BL_EN_HSLM_B);
  assert_int_equal(bl_en_hslm_select(7.0, &k, &err), 0);
  assert_int_equal(k, BL_EN_HSLM_A);
  assert_int_equal(bl_en_hslm_select(-1, &k, &err), BL_EINVAL);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_determinant_length), cmocka_unit_test(test_phi2_phi3), cmocka_unit_test(test_phi_pp),
      cmocka_unit_test(test_n0_limits),          cmocka_unit_test(test_annex_f), cmocka_unit_test(test_precheck),  cmocka_unit_test(test_hslmb),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
