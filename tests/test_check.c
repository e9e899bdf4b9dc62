/* test_check.c - the EN 1991-2 check (check.h) against independent values:
 *  - static deflection of the modal solve on the bridge-only structure
 *    against the closed-form influence line of the simply supported beam,
 *    P b x (L^2 - b^2 - x^2) / (6 EI L), maximised over train positions by
 *    brute force (1e-4: 20 modes, truncation ~1e-5);
 *  - static deflection of Approach 1 and Approach 2 on the full track-bridge
 *    model against each other (0.5 %) and, with a nearly rigid ballast bed
 *    (kz = 1e11 N/m^2, kx = 0) and a limp rail (EI_r = 1e4 N m^2, whose end
 *    restraint over the joints would otherwise lower the midspan deflection
 *    by ~2 %), against the beam's influence line (1e-3, 20 bridge modes);
 *  - bl_check_run's bridge-only w_static against the same closed form;
 *  - the interaction low-pass: a single mode at the frequency limit (a
 *    resonant burst, Gaussian envelope of 0.2 s) keeps >= 99 % of its peak
 *    through bl_lowpass_design + bl_filtfilt,
 *    the gain formula agrees with a filtered steady sine (1e-3), and the
 *    -3 dB point is where the formula says;
 *  - speeds: 300 km/h gives 40 .. 100 m/s in 121 steps of 0.5 m/s, bad line
 *    speeds are refused;
 *  - the workbench key: the check's envelope becomes a run, the verdict is
 *    on the status line;
 *  - irregular track: the checked value per speed is the type-7 95 %
 *    fractile of the seeds' peaks, each seed run separately here;
 *  - phi'_dyn, envelope and verdict of a small Approach 2 check are
 *    consistent with its rows; seeds with moving loads are refused. */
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
#include "ballast/en1991.h"
#include "check_fixtures.h"
#include "engine.h"
#include "tui_app.h"

static void model_with(bl_model *m, const bl_train *t) { model_with_points(m, t, 101); }

/* Closed-form deflection at x of the simply supported beam under P at a. */
static double il(double L, double EI, double a, double x) {
  if (a < 0 || a > L) return 0;
  if (x > a) a = L - a, x = L - x; /* mirror so that x <= a */
  double b = L - a;
  return b * x * (L * L - b * b - x * x) / (6 * EI * L);
}

static double closed_form_static_max(const bl_model *m, const bl_train *t, int np) {
  bl_axles ax;
  assert_int_equal(bl_train_axles(t, &ax, NULL), 0);
  double L = m->bridge.L, EI = m->bridge.EI, best = 0;
  for (double xf = 0; xf <= L + ax.d_m[ax.n - 1]; xf += 0.005)
    for (int i = 0; i < np; i++) {
      double x = i * L / (np - 1), w = 0;
      for (int k = 0; k < ax.n; k++) w += ax.load_N[k] * il(L, EI, xf - ax.d_m[k], x);
      best = fmax(best, w);
    }
  bl_axles_free(&ax);
  return best;
}

static double static_of(const bl_model *m, bl_approach a) {
  bl_solver *s = NULL;
  bl_error e;
  if (bl_solver_new_approach(m, a, &s, &e)) fail_msg("%s", e.msg);
  int np = 101;
  double x[101], w, xa;
  for (int i = 0; i < np; i++) x[i] = i * m->bridge.L / (np - 1);
  if (bl_solver_static_max(s, np, x, &w, &xa, &e)) fail_msg("%s", e.msg);
  bl_solver_free(s);
  return w;
}

static void test_static_bridge_only(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t);
  bl_model m;
  model_with(&m, &t);
  m.solver.Nb = 20;
  double w = static_of(&m, BL_APPROACH_BRIDGE), ref = closed_form_static_max(&m, &t, 101);
  print_message("static, bridge-only modal %.8e m, closed form %.8e m (%.2e)\n", w, ref, fabs(w / ref - 1));
  assert_true(ref > 1e-3);
  assert_true(fabs(w / ref - 1) < 1e-4);
  bl_model_free(&m);
  bl_train_free(&t);
}

static void test_static_interaction(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t);
  bl_model m;
  model_with(&m, &t);
  m.solver.Nr = 100;
  double w1 = static_of(&m, BL_APPROACH_1), w2 = static_of(&m, BL_APPROACH_2);
  print_message("static, full model: Approach 1 %.6e m, Approach 2 %.6e m (%.3f %%)\n", w1, w2,
                100 * fabs(w1 / w2 - 1));
  assert_true(fabs(w1 / w2 - 1) < 0.005);
  /* nearly rigid bed, no longitudinal coupling: the bridge carries the loads as a beam */
  m.ballast.kz = 1e11, m.ballast.kx = 0, m.rail.EI = 1e4, m.solver.Nb = 20;
  double ref = closed_form_static_max(&m, &t, 101);
  w1 = static_of(&m, BL_APPROACH_1), w2 = static_of(&m, BL_APPROACH_2);
  print_message("static, rigid bed: Approach 1 %.6e, Approach 2 %.6e, beam %.6e m\n", w1, w2, ref);
  assert_true(fabs(w1 / ref - 1) < 1e-3);
  assert_true(fabs(w2 / ref - 1) < 1e-3);
  bl_model_free(&m);
  bl_train_free(&t);
}

static void test_check_bridge_static(void **st) {
  (void)st;
  bl_train t;
  loads_train(&t);
  bl_model m;
  model_with(&m, &t);
  bl_check_opts o = {.line_speed_kmh = 200, .v_step = 5, .solver = BL_CHECK_EN_BEAM, .material = -1};
  bl_check_result r;
  bl_error e;
  if (bl_check_run(&m, &t, 1, &o, &r, &e)) fail_msg("%s", e.msg);
  double ref = closed_form_static_max(&m, &t, 101);
  print_message("check bridge-only w_static %.8e m, closed form %.8e m\n", r.trains[0].w_static, ref);
  assert_true(fabs(r.trains[0].w_static / ref - 1) < 1e-4);
  assert_true(r.material_default && r.material == BL_EN_STEEL_COMPOSITE);
  assert_true(r.complete);
  assert_true(fabs(r.trains[0].phi_dyn - (r.trains[0].w_max / r.trains[0].w_static - 1)) < 1e-15);
  bl_check_free(&r);
  bl_model_free(&m);
  bl_train_free(&t);
}

/* Peak of |x| over the middle half (away from the filter's end effects). */
static double mid_peak(const double *x, long n) {
  double p = 0;
  for (long i = n / 4; i < 3 * n / 4; i++) p = fmax(p, fabs(x[i]));
  return p;
}

static void test_lowpass(void **st) {
  (void)st;
  double fs = 1000, f_lim = 60.75, fc, f3;
  bl_error e;
  assert_int_equal(bl_check_lowpass(f_lim, fs, &fc, &f3, &e), 0);
  assert_true(fabs(bl_check_lowpass_gain(fc, fs, f_lim) - BL_CHECK_DESIGN_GAIN) < 1e-12);
  assert_true(fabs(bl_check_lowpass_gain(fc, fs, f3) - M_SQRT1_2) < 1e-12);
  print_message("low-pass for f_lim = %g Hz at fs = %g Hz: fc = %.3f Hz, -3 dB at %.3f Hz\n", f_lim, fs, fc, f3);
  bl_lowpass lp;
  assert_int_equal(bl_lowpass_design(fc, fs, &lp), 0);
  long n = 8000;
  double *x = malloc(sizeof(double) * n), *y = malloc(sizeof(double) * n);
  /* a single mode at the limit, built up and decaying as under a passing train */
  double om = 2 * M_PI * f_lim;
  for (long i = 0; i < n; i++) {
    double t = (i - n / 2) / fs;
    x[i] = exp(-(t / 0.2) * (t / 0.2)) * sin(om * t + 0.3);
  }
  double raw = 0;
  for (long i = 0; i < n; i++) raw = fmax(raw, fabs(x[i]));
  memcpy(y, x, sizeof(double) * n);
  bl_filtfilt(&lp, y, n, 1);
  double filt = 0;
  for (long i = 0; i < n; i++) filt = fmax(filt, fabs(y[i]));
  print_message("mode at the limit: filtered peak / raw peak = %.4f\n", filt / raw);
  assert_true(filt / raw >= 0.99);
  /* steady sines: measured gain against the formula */
  static const double F[3] = {30, 60.75, 90};
  for (int k = 0; k < 3; k++) {
    for (long i = 0; i < n; i++) x[i] = sin(2 * M_PI * F[k] * i / fs);
    double a0 = mid_peak(x, n);
    bl_filtfilt(&lp, x, n, 1);
    double g = mid_peak(x, n) / a0, gf = bl_check_lowpass_gain(fc, fs, F[k]);
    print_message("sine %g Hz: gain %.5f, formula %.5f\n", F[k], g, gf);
    assert_true(fabs(g - gf) < 1e-3);
  }
  /* the spectra's cutoff at the limit halves the mode (the reason for this filter) */
  assert_true(fabs(bl_check_lowpass_gain(f_lim, fs, f_lim) - 0.5) < 1e-12);
  free(x), free(y);
}

static void test_speeds(void **st) {
  (void)st;
  bl_model m;
  bl_model_defaults(&m);
  m.study.v_min = 10;
  double *v;
  int n;
  bl_error e;
  assert_int_equal(bl_check_speeds(&m, 300, 0.5, &v, &n, &e), 0);
  assert_int_equal(n, 121);
  assert_true(v[0] == 40 && fabs(v[n - 1] - 100) < 1e-12);
  free(v);
  assert_int_equal(bl_check_speeds(&m, 300, 7, &v, &n, &e), 0); /* 40, 47, ... 96, then 100 */
  assert_int_equal(n, 10);
  assert_true(fabs(v[n - 1] - 100) < 1e-12 && fabs(v[n - 2] - 96) < 1e-12);
  free(v);
  m.study.v_min = 50;
  assert_int_equal(bl_check_speeds(&m, 300, 0.5, &v, &n, &e), 0);
  assert_true(v[0] == 50);
  free(v);
  assert_int_equal(bl_check_speeds(&m, 0, 0.5, &v, &n, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "km/h"));
  assert_int_equal(bl_check_speeds(&m, 1000, 0.5, &v, &n, &e), BL_EINVAL);
  assert_int_equal(bl_check_speeds(&m, 100, 0.5, &v, &n, &e), BL_EINVAL); /* 33 m/s < 50 m/s */
  assert_non_null(strstr(e.msg, "at least"));
}

static void test_check_a2(void **st) {
  (void)st;
  bl_train t[2];
  loads_train(&t[0]);
  loads_train(&t[1]);
  snprintf(t[1].name, sizeof t[1].name, "heavier");
  for (int c = 0; c < t[1].ncars; c++)
    for (int a = 0; a < t[1].cars[c].naxles; a++) t[1].cars[c].axle_load_N[a] *= 1.5;
  bl_model m;
  model_with(&m, &t[0]);
  m.solver.dt = 1e-3;
  bl_check_opts o = {.line_speed_kmh = 160, .v_step = 4, .solver = BL_APPROACH_2, .material = -1, .npoints = 21};
  o.en.refine = BL_CHECK_REFINE_OFF; /* the maxima of the rows themselves (refinement: test_check_refine.c) */
  bl_check_result r;
  bl_error e;
  if (bl_check_run(&m, t, 2, &o, &r, &e)) fail_msg("%s", e.msg);
  assert_int_equal(r.nspeeds, 5); /* 40, 44, 48, 52, then 1.2 x 160/3.6 = 53.3 */
  assert_true(r.complete && r.a_env_train == 1);
  assert_true(r.lp_gain_flim >= BL_CHECK_PASS_GAIN);
  for (int i = 0; i < 2; i++) {
    const bl_check_train *tr = &r.trains[i];
    double amax = 0, wmax = 0;
    for (int k = 0; k < tr->nspeeds; k++) amax = fmax(amax, tr->rows[k].a), wmax = fmax(wmax, tr->rows[k].w);
    assert_true(amax == tr->a_max && wmax == tr->w_max);
    assert_true(tr->w_static > 0 && tr->phi_dyn == tr->w_max / tr->w_static - 1);
  }
  /* linear: 1.5 x the loads, 1.5 x every response */
  assert_true(fabs(r.trains[1].w_static / r.trains[0].w_static - 1.5) < 1e-9);
  assert_true(fabs(r.trains[1].a_max / r.trains[0].a_max - 1.5) < 1e-6);
  assert_int_equal(r.pass, r.a_env <= bl_en_accel_limit(BL_TRACK_BALLASTED));
  bl_check_free(&r);
  /* seeds with moving constant loads: refused (irregularity has no effect) */
  uint64_t seeds[2] = {1, 2};
  o.nseeds = 2, o.seeds = seeds;
  assert_int_equal(bl_check_run(&m, t, 2, &o, &r, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "no effect"));
  bl_model_free(&m);
  bl_train_free(&t[0]);
  bl_train_free(&t[1]);
}

static int cmpd(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static void test_seeds_fractile(void **st) {
  (void)st;
  bl_model m;
  bl_model_defaults(&m);
  bl_error e;
  bl_train t;
  assert_int_equal(bl_train_init(&t, "msd2", 1, &e), 0);
  bl_car *c = &t.cars[0];
  c->kind = BL_CAR_2DOF, c->ms = 15125, c->ma = 1800, c->ka = 1.764e6, c->ca = 4.8e4, c->naxles = 1;
  assert_int_equal(bl_train_finish(&t, &e), 0);
  assert_int_equal(bl_train_copy(&m.train.cars, &t, &e), 0);
  assert_int_equal(bl_psd_builtin("german-high", &m.irregularity.psd_data, &e), 0);
  snprintf(m.irregularity.psd, sizeof m.irregularity.psd, "german-high");
  m.solver.dt = 1e-3;
  uint64_t seeds[5] = {1, 2, 3, 4, 5};
  bl_check_opts o = {.line_speed_kmh = 130, .v_step = 2, .solver = BL_APPROACH_2, .material = -1,
                     .vehicle = BL_VEHICLE_DYNAMIC, .npoints = 11, .nseeds = 5, .seeds = seeds};
  bl_check_result r;
  if (bl_check_run(&m, &t, 1, &o, &r, &e)) fail_msg("%s", e.msg);
  assert_true(r.complete && r.nseeds == 5 && r.fractile_pct == 95);
  /* each seed on its own */
  double w[5], a[5];
  for (int k = 0; k < r.nspeeds; k++) {
    for (int s = 0; s < 5; s++) {
      bl_model ms;
      assert_int_equal(bl_model_copy(&ms, &m, &e), 0);
      ms.train.vehicle = BL_VEHICLE_DYNAMIC, ms.irregularity.kind = BL_IRR_PSD, ms.irregularity.seed = seeds[s];
      bl_solver *sv;
      if (bl_solver_new_approach(&ms, BL_APPROACH_2, &sv, &e)) fail_msg("%s", e.msg);
      bl_spectrum sp;
      bl_spectrum_opts so = {.npoints = 11, .cutoff_Hz = r.lp_fc_Hz, .threads = 1};
      double v = r.trains[0].rows[k].v;
      if (bl_spectrum_run(sv, &v, 1, &so, &sp, &e)) fail_msg("%s", e.msg);
      w[s] = sp.rows[0].pk[BL_QTY_DISP].value, a[s] = sp.rows[0].pk[BL_QTY_ACC_FILTERED].value;
      bl_spectrum_free(&sp);
      bl_solver_free(sv);
      bl_model_free(&ms);
    }
    qsort(w, 5, sizeof *w, cmpd);
    qsort(a, 5, sizeof *a, cmpd);
    /* type 7, p = 0.95, n = 5: h = 3.8 -> x[3] + 0.8 (x[4] - x[3]) */
    double wq = w[3] + 0.8 * (w[4] - w[3]), aq = a[3] + 0.8 * (a[4] - a[3]);
    assert_true(a[4] > a[0]); /* the seeds differ */
    assert_true(fabs(r.trains[0].rows[k].w - wq) <= 1e-12 * wq);
    assert_true(fabs(r.trains[0].rows[k].a - aq) <= 1e-12 * aq);
  }
  bl_check_free(&r);
  bl_train_free(&t);
  bl_model_free(&m);
}

static void test_tui_key(void **st) {
  (void)st;
  tui_app a;
  bl_error e;
  if (tui_app_init(&a, "paper-application", &e)) fail_msg("%s", e.msg);
  a.model.study.v_step = 5;
  a.run_approach = BL_APPROACH_BRIDGE; /* the runs' solver: bridge-only */
  int n0 = a.runs.n;
  /* C asks for the line speed (default v_max / 1.2 = 270 km/h), Enter takes it */
  tui_event ev = {.action = TUI_A_CHECK};
  tui_app_handle(&a, &ev);
  assert_int_equal(a.mode, TUI_MODE_PROMPT);
  assert_string_equal(a.pline.buf, "270");
  ev.action = TUI_A_ENTER;
  tui_app_handle(&a, &ev);
  assert_non_null(strstr(a.status, "EN 1991-2 check running: bridge-only, line speed 270 km/h"));
  /* the first tick leaves the "running" status on screen, the second runs it */
  assert_int_equal(tui_app_tick(&a), 0);
  assert_int_equal(a.runs.n, n0);
  assert_int_equal(tui_app_tick(&a), 1);
  print_message("status: %s\n", a.status);
  assert_non_null(strstr(a.status, "EN 1991-2 check"));
  assert_true(strstr(a.status, "PASS") || strstr(a.status, "FAIL"));
  assert_int_equal(a.mode, TUI_MODE_CHECK);
  assert_true(a.check_nlines >= 5);
  assert_non_null(strstr(a.check_lines[1], "solver: bridge-only"));
  assert_non_null(strstr(a.check_lines[2], "line speed 270 km/h"));
  assert_non_null(strstr(a.check_lines[3], "steel, assumed"));
  assert_int_equal(a.runs.n, n0 + 1);
  const tui_run *r = tui_runs_last(&a.runs);
  assert_true(r->nrows == 11 && r->rows[0].v == 40 && fabs(r->rows[10].v - 90) < 1e-12); /* 40..90 m/s */
  tui_app_free(&a);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_static_bridge_only), cmocka_unit_test(test_static_interaction),
      cmocka_unit_test(test_check_bridge_static), cmocka_unit_test(test_lowpass),
      cmocka_unit_test(test_speeds),           cmocka_unit_test(test_check_a2),
      cmocka_unit_test(test_tui_key),          cmocka_unit_test(test_seeds_fractile),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
