/* test_rail_kernel.c - the tabulated rail-mode sums of Approach 1
 * (src/physics/rail_kernel.c) against the direct sums over the Nr modes,
 * and the engine's Woodbury step with the tables against the direct step
 * (one ICE 3 crossing of the paper's application bridge on the German
 * high-disturbance track, Newmark and RK4). */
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
#include "ballast_lua.h"
#include "engine.h"
#include "rail_kernel.h"

static bl_plugins *plugins;

static void load(bl_model *m, bl_integrator integ) {
  bl_error e;
  if (bl_model_load("paper-application", m, &e) || bl_model_ready(plugins, m, NULL, 0, &e)) fail_msg("%s", e.msg);
  m->solver.approach = BL_APPROACH_1;
  m->solver.Nb = 6, m->solver.Nr = 100, m->solver.dt = integ == BL_INTEG_RK4 ? 5e-4 : 1e-3;
  m->solver.integrator = integ;
  if (bl_param_set_string(m, "irregularity.kind", "psd", &e) || bl_param_set_string(m, "irregularity.psd", "german-high", &e) ||
      bl_param_set_string(m, "irregularity.seed", "1", &e))
    fail_msg("%s", e.msg);
}

/* the Approach 1 solver of load() and its modal structure */
static const bl_structure *prepare(bl_model *m, bl_integrator integ, bl_solver **s) {
  bl_error e;
  load(m, integ);
  if (bl_solver_new(m, s, &e)) fail_msg("%s", e.msg);
  const bl_structure *st = bl_modal_structure(*s);
  assert_non_null(st);
  return st;
}

/* Tables vs direct sums at 2000 pseudo-random arguments: errors relative to
 * the sum of the magnitudes of the terms (the scale of the sum). */
static void test_tables(void **state) {
  (void)state;
  bl_model m;
  bl_solver *s;
  const bl_structure *st = prepare(&m, BL_INTEG_NEWMARK, &s);
  int nb = st->nb, nd = st->nd;
  double Lr = st->x_hi - st->x_lo, k1 = M_PI / Lr;
  double cgs[2] = {0, 5e-4}, cbs[2] = {0, 2.5e-7};
  for (int c = 0; c < 2; c++) {
    bl_rail_kernel k;
    assert_int_equal(bl_rail_kernel_build(&k, st, k1, st->x_lo, cgs[c], cbs[c]), 0);
    double *D = malloc(sizeof(double) * (size_t)nd), *f0 = malloc(sizeof(double) * 3 * (size_t)nb);
    for (int n = 0; n < nd; n++) D[n] = st->M.D[n] + cgs[c] * st->C.D[n] + cbs[c] * st->K.D[n];
    double ek[3] = {0, 0, 0}, ef[3] = {0, 0, 0};
    unsigned long long r = 12345;
    for (int t = 0; t < 2000; t++) {
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      double u = (double)(r >> 11) / 9007199254740992.0;
      double phi = -M_PI + 3 * M_PI * u, th = M_PI * u;
      double out[3], sum[3] = {0, 0, 0}, mag[3] = {0, 0, 0};
      bl_rail_kernel_kc(&k, phi, out);
      for (int n = 0; n < nd; n++) {
        double q = n + 1, cs = cos(q * phi), sn = sin(q * phi), e0 = 0.5 / D[n];
        sum[0] += e0 * cs, sum[1] -= e0 * q * sn, sum[2] -= e0 * q * q * cs;
        mag[0] += fabs(e0), mag[1] += fabs(e0) * q, mag[2] += fabs(e0) * q * q;
      }
      for (int j = 0; j < 3; j++) ek[j] = fmax(ek[j], fabs(out[j] - sum[j]) / mag[j]);
      bl_rail_kernel_f(&k, th, f0, f0 + nb, f0 + 2 * nb);
      for (int i = 0; i < nb; i++) {
        double fs[3] = {0, 0, 0}, fm[3] = {0, 0, 0};
        for (int n = 0; n < nd; n++) {
          double kn = (n + 1) * k1, a = (st->M.U[(size_t)i * nd + n] + cgs[c] * st->C.U[(size_t)i * nd + n] +
                                         cbs[c] * st->K.U[(size_t)i * nd + n]) / D[n];
          double sn = sin((n + 1) * th), cs = cos((n + 1) * th);
          fs[0] += a * sn, fs[1] += a * kn * cs, fs[2] -= a * kn * kn * sn;
          fm[0] += fabs(a), fm[1] += fabs(a) * kn, fm[2] += fabs(a) * kn * kn;
        }
        for (int j = 0; j < 3; j++) ef[j] = fmax(ef[j], fabs(f0[j * nb + i] - fs[j]) / fm[j]);
      }
    }
    print_message("cg %g cb %g: Kc, Kc', Kc'' errors %.2e %.2e %.2e; F, F', F'' %.2e %.2e %.2e (of the scale)\n",
                  cgs[c], cbs[c], ek[0], ek[1], ek[2], ef[0], ef[1], ef[2]);
    /* cubic Hermite bounds (rail_kernel.h): (pi/64)^4/384 = 1.5e-8, (pi/32)^4/384 = 2.4e-7 */
    for (int j = 0; j < 3; j++) assert_true(ek[j] < 1.5e-8 && ef[j] < 2.4e-7);
    free(D), free(f0);
    bl_rail_kernel_free(&k);
  }
  bl_solver_free(s);
  bl_model_free(&m);
}

/* One crossing with and without the tables: the point histories agree to
 * the interpolation level, and the tables are in use (the runs differ). */
static void crossing(bl_integrator integ, double v) {
  bl_model m;
  bl_error e;
  bl_solver *s;
  const bl_structure *st = prepare(&m, integ, &s);
  double cg[BL_STEP_NCOEF], cb[BL_STEP_NCOEF];
  int ks = bl_step_coefs(integ, m.solver.dt, cg, cb) - 1; /* the set every step solves with */
  assert_non_null(st->kernel[ks]);
  double x[3] = {m.bridge.L / 4, m.bridge.L / 2, 0.6 * m.bridge.L};
  bl_history h[2];
  for (int c = 0; c < 2; c++) {
    bl_history_init(&h[c]);
    bl_recorder rec = bl_history_recorder(&h[c]);
    bl_engine_extra xt = {NULL, NULL, 0, 0, 0, c, 0, NULL};
    bl_run_opts o = {3, x, NULL, -1, 0};
    bl_run_info ri;
    if (bl_engine_run_x(s, st, v, &o, &rec, &ri, &xt, &e)) fail_msg("%s", e.msg);
  }
  assert_int_equal(h[0].nt, h[1].nt);
  double wmax = 0, amax = 0, pmax = 0, dw = 0, da = 0, dp = 0;
  for (long t = 0; t < h[0].nt; t++) {
    for (int i = 0; i < 3; i++) {
      size_t j = (size_t)t * 3 + i;
      wmax = fmax(wmax, fabs(h[1].w[j])), amax = fmax(amax, fabs(h[1].a[j]));
      dw = fmax(dw, fabs(h[0].w[j] - h[1].w[j])), da = fmax(da, fabs(h[0].a[j] - h[1].a[j]));
    }
    for (int k = 0; k < h[0].naxles; k++) {
      size_t j = (size_t)t * h[0].naxles + k;
      pmax = fmax(pmax, fabs(h[1].P[j])), dp = fmax(dp, fabs(h[0].P[j] - h[1].P[j]));
    }
  }
  print_message("%s at %g m/s: tables vs direct step, max difference / max value: w %.2e, a %.2e, contact force "
                "%.2e\n",
                integ == BL_INTEG_RK4 ? "RK4" : "Newmark", v, dw / wmax, da / amax, dp / pmax);
  assert_true(dw / wmax < 1e-7 && da / amax < 1e-6 && dp / pmax < 1e-6);
  assert_true(dw > 0 || da > 0); /* the tables were used */
  bl_history_free(&h[0]), bl_history_free(&h[1]);
  bl_solver_free(s);
  bl_model_free(&m);
}

static void test_crossing_newmark(void **state) {
  (void)state;
  crossing(BL_INTEG_NEWMARK, 55.5);
  crossing(BL_INTEG_NEWMARK, 80);
}

static void test_crossing_rk4(void **state) {
  (void)state;
  crossing(BL_INTEG_RK4, 60);
}

int main(void) {
  bl_error e;
  if (bl_plugins_load(&plugins, &e)) {
    fprintf(stderr, "plugins: %s\n", e.msg);
    return 1;
  }
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_tables), cmocka_unit_test(test_crossing_newmark),
                                     cmocka_unit_test(test_crossing_rk4)};
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  bl_plugins_free(plugins);
  return rc;
}
