/* test_solvers.c - the modal solvers against independent values:
 *  - Fryba's closed-form series for a moving constant force on the simply
 *    supported bridge alone (midspan history within 0.5 %);
 *  - the quasi-static limit (1 m/s) against static solves over the train's
 *    positions (1 %);
 *  - Approach 1 against Approach 2 with kx = cx = cob = 0 (displacement peaks
 *    within 1 %, filtered accelerations within 2 %: 1.4 % measured at 50 m/s);
 *  - Newmark against Runge-Kutta 4 (same peaks within 0.2 %);
 *  - time-step convergence (halving dt changes peaks < 0.5 %);
 *  - Nr convergence of Approach 1 (filtered acceleration < 1 % from 100 to 200);
 *  - discrete energy of an undamped free vibration (Newmark: constant to
 *    round-off; RK4: drift shrinking with dt^4);
 *  - the effect of the convective contact terms (share/doc/model.md). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/ballast.h"
#include "ballast/check.h"
#include "engine.h"
#include "solver_impl.h"

static void msd2(bl_model *m) {
  bl_model_defaults(m); /* Sect. 5.1 parameters */
  bl_error e;
  assert_int_equal(bl_train_init(&m->train.cars, "msd2", 1, &e), 0);
  bl_car *c = &m->train.cars.cars[0];
  c->kind = BL_CAR_2DOF, c->ms = 15125, c->ma = 1800, c->ka = 1.764e6, c->ca = 4.8e4, c->naxles = 1; /* Table 2 */
  assert_int_equal(bl_train_finish(&m->train.cars, &e), 0);
}

static void one_load(bl_model *m, double P) {
  bl_model_defaults(m);
  bl_error e;
  assert_int_equal(bl_train_init(&m->train.cars, "load", 1, &e), 0);
  bl_car *c = &m->train.cars.cars[0];
  c->kind = BL_CAR_LOADS, c->naxles = 1, c->axle_off_m[0] = 0, c->axle_load_N[0] = P;
  assert_int_equal(bl_train_finish(&m->train.cars, &e), 0);
}

static bl_history run(const bl_model *m, bl_approach a, double v, int np, const double *x, bl_run_info *ri) {
  bl_error e;
  bl_solver *s = NULL;
  int rc = bl_solver_new_approach(m, a, &s, &e);
  if (rc) fail_msg("%s", e.msg);
  bl_history h;
  bl_history_init(&h);
  bl_recorder r = bl_history_recorder(&h);
  bl_run_opts o = {np, x, NULL, -1, 0};
  rc = bl_solver_run(s, v, &o, &r, ri, &e);
  if (rc) fail_msg("%s", e.msg);
  bl_solver_free(s);
  return h;
}

static bl_spectrum_row peaks(const bl_model *m, bl_approach a, double v) {
  double x[3] = {0, m->bridge.L / 4, m->bridge.L / 2};
  bl_run_info ri;
  bl_history h = run(m, a, v, 3, x, &ri);
  bl_spectrum_row row;
  bl_history_peaks(&h, m->bridge.L, bl_response_freq_limit(m), &row);
  bl_history_free(&h);
  return row;
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

static void test_fryba(void **st) {
  (void)st;
  bl_model m;
  one_load(&m, 100e3);
  m.solver.Nb = 20;
  double v = 30, L = m.bridge.L, EI = m.bridge.EI, rA = m.bridge.rhoA, x = L / 2;
  bl_run_info ri;
  bl_history h = run(&m, BL_APPROACH_BRIDGE, v, 1, &x, &ri);
  double wmax = 0, dmax = 0;
  for (long k = 0; k < h.nt; k++) {
    double tau = h.t[k] - ri.tB;
    if (tau < 0 || tau > L / v) continue;
    double ref = 0;
    for (int n = 1; n <= 399; n++) {
      double wn = pow(n * M_PI / L, 2) * sqrt(EI / rA), On = n * M_PI * v / L;
      ref += 2 * 100e3 / (rA * L) / (wn * wn - On * On) * (sin(On * tau) - On / wn * sin(wn * tau)) * sin(n * M_PI * x / L);
    }
    wmax = fmax(wmax, fabs(ref));
    dmax = fmax(dmax, fabs(h.w[k] - ref));
  }
  print_message("Fryba: max|w| %.4e m, max deviation %.3e m (%.4f %%)\n", wmax, dmax, 100 * dmax / wmax);
  assert_true(wmax > 1e-4);
  assert_true(dmax < 0.005 * wmax);
  bl_history_free(&h);
  bl_model_free(&m);
}

static void test_quasistatic(void **st) {
  (void)st;
  bl_model m;
  msd2(&m);
  m.solver.dt = 2e-3, m.solver.Nr = 60;
  double x = m.bridge.L / 2;
  bl_run_info ri;
  bl_history h = run(&m, BL_APPROACH_1, 1.0, 1, &x, &ri);
  double wdyn = 0;
  for (long k = 0; k < h.nt; k++) wdyn = fmax(wdyn, fabs(h.w[k]));
  bl_history_free(&h);
  /* static solves K q = g(x_p) P with the same structure matrices */
  bl_error e;
  bl_solver *s;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_1, &s, &e), 0);
  const bl_structure *S = bl_modal_structure(s);
  int n = S->nq, nb = S->nb, nd = S->nd;
  double *K = calloc((size_t)n * n, sizeof(double)), *g = calloc((size_t)3 * n, sizeof(double));
  int *piv = calloc((size_t)n, sizeof(int));
  for (int i = 0; i < nb; i++)
    for (int j = 0; j < nb; j++) K[i * n + j] = S->K.Q[i * nb + j];
  for (int i = 0; i < nb; i++)
    for (int j = 0; j < nd; j++) K[i * n + nb + j] = S->K.U[i * nd + j], K[(nb + j) * n + i] = S->K.L[j * nb + i];
  for (int j = 0; j < nd; j++) K[(nb + j) * n + nb + j] = S->K.D[j];
  /* dense LU by hand (independent of the solver's arrowhead path) */
  for (int k = 0; k < n; k++) {
    int p = k;
    for (int i = k + 1; i < n; i++)
      if (fabs(K[i * n + k]) > fabs(K[p * n + k])) p = i;
    piv[k] = p;
    for (int j = 0; j < n; j++) {
      double t = K[k * n + j];
      K[k * n + j] = K[p * n + j], K[p * n + j] = t;
    }
    for (int i = k + 1; i < n; i++) {
      K[i * n + k] /= K[k * n + k];
      for (int j = k + 1; j < n; j++) K[i * n + j] -= K[i * n + k] * K[k * n + j];
    }
  }
  double wst = 0, phimid[64];
  for (int i = 0; i < nb; i++) bl_bridge_mode_eval(S->bm, i, x, &phimid[i], NULL, NULL);
  for (double xp = -5; xp <= m.bridge.L + 5; xp += 0.05) {
    S->contact(S, 0, xp, g, g + n, g + 2 * n);
    for (int i = 0; i < n; i++) g[i] *= s->axles.load_N[0];
    for (int k = 0; k < n; k++) {
      double t = g[k]; g[k] = g[piv[k]]; g[piv[k]] = t;
    }
    for (int i = 1; i < n; i++)
      for (int j = 0; j < i; j++) g[i] -= K[i * n + j] * g[j];
    for (int i = n - 1; i >= 0; i--) {
      for (int j = i + 1; j < n; j++) g[i] -= K[i * n + j] * g[j];
      g[i] /= K[i * n + i];
    }
    double w = 0;
    for (int i = 0; i < nb; i++) w += phimid[i] * g[i];
    wst = fmax(wst, fabs(w));
  }
  print_message("quasi-static: dynamic 1 m/s %.6e m, static %.6e m (%.3f %%)\n", wdyn, wst, 100 * rel(wdyn, wst));
  assert_true(rel(wdyn, wst) < 0.01);
  free(K), free(g), free(piv);
  bl_solver_free(s);
  bl_model_free(&m);
}

static void test_a1_a2(void **st) {
  (void)st;
  bl_model m;
  msd2(&m);
  m.ballast.kx = m.ballast.cx = m.ballast.cob = 0;
  double vs[3] = {50, 70, 90};
  for (int i = 0; i < 3; i++) {
    bl_spectrum_row r1 = peaks(&m, BL_APPROACH_1, vs[i]), r2 = peaks(&m, BL_APPROACH_2, vs[i]);
    print_message("v %.0f: w A1 %.5e A2 %.5e (%.3f %%); a_f A1 %.4f A2 %.4f (%.3f %%)\n", vs[i], r1.pk[BL_QTY_DISP].value, r2.pk[BL_QTY_DISP].value,
                  100 * rel(r2.pk[BL_QTY_DISP].value, r1.pk[BL_QTY_DISP].value), r1.pk[BL_QTY_ACC_FILTERED].value, r2.pk[BL_QTY_ACC_FILTERED].value, 100 * rel(r2.pk[BL_QTY_ACC_FILTERED].value, r1.pk[BL_QTY_ACC_FILTERED].value));
    assert_true(rel(r2.pk[BL_QTY_DISP].value, r1.pk[BL_QTY_DISP].value) < 0.01);
    assert_true(rel(r2.pk[BL_QTY_ACC_FILTERED].value, r1.pk[BL_QTY_ACC_FILTERED].value) < 0.02); /* achieved: <= 1.4 % (50 m/s) */
  }
  bl_model_free(&m);
}

static void test_newmark_rk4_dt(void **st) {
  (void)st;
  bl_model m;
  msd2(&m);
  m.solver.Nr = 60;
  bl_spectrum_row nm = peaks(&m, BL_APPROACH_1, 70);
  m.solver.integrator = BL_INTEG_RK4;
  bl_spectrum_row rk = peaks(&m, BL_APPROACH_1, 70);
  print_message("Newmark vs RK4 (dt 1e-4): w %.3f %%, a_f %.3f %%, a raw %.3f %%\n", 100 * rel(rk.pk[BL_QTY_DISP].value, nm.pk[BL_QTY_DISP].value),
                100 * rel(rk.pk[BL_QTY_ACC_FILTERED].value, nm.pk[BL_QTY_ACC_FILTERED].value), 100 * rel(rk.pk[BL_QTY_ACC].value, nm.pk[BL_QTY_ACC].value));
  assert_true(rel(rk.pk[BL_QTY_DISP].value, nm.pk[BL_QTY_DISP].value) < 0.002);
  assert_true(rel(rk.pk[BL_QTY_ACC_FILTERED].value, nm.pk[BL_QTY_ACC_FILTERED].value) < 0.002);
  m.solver.integrator = BL_INTEG_NEWMARK;
  m.solver.dt = 2e-4;
  bl_spectrum_row c2 = peaks(&m, BL_APPROACH_1, 70);
  m.solver.dt = 1e-4;
  print_message("dt 2e-4 -> 1e-4: w %.3f %%, a_f %.3f %%\n", 100 * rel(c2.pk[BL_QTY_DISP].value, nm.pk[BL_QTY_DISP].value),
                100 * rel(c2.pk[BL_QTY_ACC_FILTERED].value, nm.pk[BL_QTY_ACC_FILTERED].value));
  assert_true(rel(c2.pk[BL_QTY_DISP].value, nm.pk[BL_QTY_DISP].value) < 0.005);
  assert_true(rel(c2.pk[BL_QTY_ACC_FILTERED].value, nm.pk[BL_QTY_ACC_FILTERED].value) < 0.005);
  /* Approach 2 likewise */
  bl_spectrum_row b1 = peaks(&m, BL_APPROACH_2, 70);
  m.solver.dt = 2e-4;
  bl_spectrum_row b2 = peaks(&m, BL_APPROACH_2, 70);
  print_message("Approach 2 dt 2e-4 -> 1e-4: w %.3f %%, a_f %.3f %%\n", 100 * rel(b2.pk[BL_QTY_DISP].value, b1.pk[BL_QTY_DISP].value),
                100 * rel(b2.pk[BL_QTY_ACC_FILTERED].value, b1.pk[BL_QTY_ACC_FILTERED].value));
  assert_true(rel(b2.pk[BL_QTY_DISP].value, b1.pk[BL_QTY_DISP].value) < 0.005 && rel(b2.pk[BL_QTY_ACC_FILTERED].value, b1.pk[BL_QTY_ACC_FILTERED].value) < 0.005);
  bl_model_free(&m);
}

static void test_nr_convergence(void **st) {
  (void)st;
  bl_model m;
  msd2(&m);
  m.solver.Nr = 100;
  bl_spectrum_row a = peaks(&m, BL_APPROACH_1, 70);
  m.solver.Nr = 200;
  bl_spectrum_row b = peaks(&m, BL_APPROACH_1, 70);
  print_message("Nr 100 -> 200: w %.3f %%, a_f %.3f %%, a raw %.3f %%\n", 100 * rel(a.pk[BL_QTY_DISP].value, b.pk[BL_QTY_DISP].value),
                100 * rel(a.pk[BL_QTY_ACC_FILTERED].value, b.pk[BL_QTY_ACC_FILTERED].value), 100 * rel(a.pk[BL_QTY_ACC].value, b.pk[BL_QTY_ACC].value));
  assert_true(rel(a.pk[BL_QTY_ACC_FILTERED].value, b.pk[BL_QTY_ACC_FILTERED].value) < 0.01);
  assert_true(rel(a.pk[BL_QTY_DISP].value, b.pk[BL_QTY_DISP].value) < 0.01);
  bl_model_free(&m);
}

static void energy_run(bl_integrator integ, double dt, double *drift) {
  bl_model m;
  msd2(&m);
  m.ballast.cz = m.ballast.cx = m.ballast.cob = 0;
  m.bridge.zeta = 0;
  m.solver.Nr = 40, m.solver.dt = dt, m.solver.integrator = integ;
  bl_error e;
  bl_solver *s;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_1, &s, &e), 0);
  const bl_structure *S = bl_modal_structure(s);
  double *d0 = calloc((size_t)S->nq, sizeof(double));
  d0[0] = 1e-3, d0[1] = -4e-4, d0[S->nb + 2] = 2e-4;
  double v = 500; /* run length (2 L0 + Lb)/v = 0.155 s */
  long cap = (long)(0.2 / dt) + 10;
  double *E = calloc((size_t)cap, sizeof(double));
  bl_engine_extra xt = {d0, E, cap, 1, 0, 0, 0, NULL};
  bl_run_opts o = {0, NULL, NULL, 0, 0};
  bl_run_info ri;
  assert_int_equal(bl_engine_run_x(s, S, v, &o, NULL, &ri, &xt, &e), 0);
  double dm = 0;
  for (long k = 0; k <= ri.nsteps; k++) dm = fmax(dm, fabs(E[k] - E[0]) / E[0]);
  *drift = dm;
  free(d0), free(E);
  bl_solver_free(s);
  bl_model_free(&m);
}

static void test_energy(void **st) {
  (void)st;
  double dn, d1, d2;
  energy_run(BL_INTEG_NEWMARK, 1e-4, &dn);
  energy_run(BL_INTEG_RK4, 2e-4, &d1);
  energy_run(BL_INTEG_RK4, 1e-4, &d2);
  print_message("energy drift: Newmark %.2e, RK4 dt 2e-4 %.2e, dt 1e-4 %.2e (ratio %.1f, 4th order: ~16-32)\n", dn, d1, d2,
                d1 / d2);
  assert_true(dn < 1e-10);
  assert_true(d1 < 1e-3);
  assert_true(d1 / d2 > 12); /* O(dt^4) or better (RK4 dissipation is O(dt^5) per period) */
}

static void test_convective(void **st) {
  (void)st;
  bl_model m;
  msd2(&m);
  m.solver.Nr = 100;
  bl_error e;
  bl_solver *s;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_1, &s, &e), 0);
  double x = m.bridge.L / 2;
  bl_spectrum_row r[2];
  double pmax[2];
  for (int c = 0; c < 2; c++) {
    bl_history h;
    bl_history_init(&h);
    bl_recorder rec = bl_history_recorder(&h);
    bl_engine_extra xt = {NULL, NULL, 0, 0, c, 0, 0, NULL};
    bl_run_opts o = {1, &x, NULL, -1, 0};
    bl_run_info ri;
    assert_int_equal(bl_engine_run_x(s, bl_modal_structure(s), 70, &o, &rec, &ri, &xt, &e), 0);
    bl_history_peaks(&h, m.bridge.L, 30, &r[c]);
    pmax[c] = 0;
    /* on the bridge only: the artificial hinged track ends (A, D) give start/end transients */
    for (long k = 0; k < h.nt; k++)
      if (h.t[k] >= ri.tB && h.t[k] <= ri.tC) pmax[c] = fmax(pmax[c], fabs(h.P[k] - s->axles.load_N[0]));
    bl_history_free(&h);
  }
  print_message("convective terms: w %.4e kept, %.4e dropped (+%.1f %%); max dynamic contact force on the bridge "
                "%.1f kN kept, %.1f kN dropped\n",
                r[0].pk[BL_QTY_DISP].value, r[1].pk[BL_QTY_DISP].value, 100 * (r[1].pk[BL_QTY_DISP].value / r[0].pk[BL_QTY_DISP].value - 1), pmax[0] / 1e3, pmax[1] / 1e3);
  /* dropping them changes the response measurably (share/doc/model.md: 16-22 % in an FE model) */
  assert_true(fabs(r[1].pk[BL_QTY_DISP].value / r[0].pk[BL_QTY_DISP].value - 1) > 0.02 || fabs(pmax[1] - pmax[0]) > 5e3);
  bl_solver_free(s);
  bl_model_free(&m);
}

/* Approach 1 with moving masses is refused where Newmark is unstable
 * (v dt > 2 Lr / (4 Nr)), and runs just below that limit. */
static void test_stability_limit(void **st) {
  (void)st;
  bl_model m;
  msd2(&m);
  m.solver.dt = 5e-3;
  bl_error e;
  bl_solver *s;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_1, &s, &e), 0);
  double x = m.bridge.L / 2, vlim = 0.25 * 2 * 77.5 / 100 / 5e-3; /* 77.5 m/s */
  bl_run_opts o = {1, &x, NULL, -1, 0};
  bl_run_info ri;
  assert_int_equal(bl_solver_run(s, 1.01 * vlim, &o, NULL, &ri, &e), BL_EINVAL);
  assert_non_null(strstr(e.msg, "quarter of the shortest rail-mode wavelength"));
  assert_int_equal(bl_solver_run(s, 0.95 * vlim, &o, NULL, &ri, &e), 0);
  bl_solver_free(s);
  /* Approach 2 and moving loads have no such limit */
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_2, &s, &e), 0);
  assert_int_equal(bl_solver_run(s, 1.01 * vlim, &o, NULL, &ri, &e), 0);
  bl_solver_free(s);
  bl_model_free(&m);
}

/* Four 2-DOF cars (Table 2) of length len [m] on the German high-disturbance
 * track, dt = 1 ms. */
static void four_cars(bl_model *m, double len) {
  bl_model_defaults(m);
  bl_error e;
  assert_int_equal(bl_train_init(&m->train.cars, "msd2x4", 4, &e), 0);
  for (int j = 0; j < 4; j++) {
    bl_car *c = &m->train.cars.cars[j];
    c->kind = BL_CAR_2DOF, c->ms = 15125, c->ma = 1800, c->ka = 1.764e6, c->ca = 4.8e4, c->naxles = 1;
    c->front_m = len / 2, c->length_m = len;
  }
  assert_int_equal(bl_train_finish(&m->train.cars, &e), 0);
  m->irregularity.kind = BL_IRR_PSD;
  assert_int_equal(bl_psd_builtin("german-high", &m->irregularity.psd_data, &e), 0);
  m->solver.dt = 1e-3;
}

/* bl_run_opts.no_forces (spectra): the contact forces are not computed and
 * the cars that have left the track are not integrated, which leaves the
 * bridge response bit for bit unchanged (while in the full run those cars
 * still oscillate).  Four 2-DOF cars 30 m apart on an irregular track (the
 * cars move before they reach the bridge). */
static void test_no_forces(void **st) {
  (void)st;
  bl_model m;
  bl_error e;
  four_cars(&m, 30);
  for (int a = 1; a <= 2; a++) {
    bl_solver *s;
    assert_int_equal(bl_solver_new_approach(&m, a, &s, &e), 0);
    double x[2] = {m.bridge.L / 2, m.bridge.L / 4};
    bl_history h[2];
    bl_run_info ri;
    for (int nf = 0; nf < 2; nf++) {
      bl_history_init(&h[nf]);
      bl_recorder r = bl_history_recorder(&h[nf]);
      bl_run_opts o = {2, x, NULL, -1, nf};
      assert_int_equal(bl_solver_run(s, 40, &o, &r, &ri, &e), 0);
    }
    assert_int_equal(h[0].nt, h[1].nt);
    assert_memory_equal(h[0].w, h[1].w, sizeof(double) * 2 * (size_t)h[0].nt);
    assert_memory_equal(h[0].a, h[1].a, sizeof(double) * 2 * (size_t)h[0].nt);
    /* (with no_forces the contact forces are not computed: P is not compared) */
    const bl_axles *ax = &s->axles;
    int gone = 0, differ = 0;
    for (long k = 0; k < h[0].nt; k++)
      for (int i = 0; i < ax->n; i++) {
        double xk = bl_axle_x(s, i, 40, h[0].t[k]), P0 = h[0].P[k * ax->n + i];
        if (xk > m.bridge.L + m.rail.L0) gone++, differ += P0 != ax->load_N[i];
      }
    assert_true(gone > 1000);
    assert_true(differ > 0); /* the cars that left still oscillate in the full run */
    bl_history_free(&h[0]), bl_history_free(&h[1]);
    bl_solver_free(s);
  }
  bl_model_free(&m);
}

/* Approach 2: a car none of whose axles on the track is coupled to the bridge
 * (beyond the border table, 18/beta from the bridge) is solved without the
 * bridge block, and the products with the bridge parts that contact() and
 * border() report as exact zeros are skipped; the run is bit for bit the one
 * with the full elimination (no short cut, every product formed).
 * Four 2-DOF cars 30 m apart: most of the time one of them is out there. */
static void test_decoupled_cars(void **st) {
  (void)st;
  bl_model m;
  bl_error e;
  four_cars(&m, 30);
  bl_solver *s;
  assert_int_equal(bl_solver_new_approach(&m, BL_APPROACH_2, &s, &e), 0);
  double x[2] = {m.bridge.L / 2, m.bridge.L / 4};
  bl_history h[2];
  long ndec[2] = {0, 0};
  for (int c = 0; c < 2; c++) {
    bl_history_init(&h[c]);
    bl_recorder r = bl_history_recorder(&h[c]);
    bl_engine_extra xt = {NULL, NULL, 0, 0, 0, 0, c, &ndec[c]};
    bl_run_opts o = {2, x, NULL, -1, 0};
    bl_run_info ri;
    assert_int_equal(bl_engine_run_x(s, bl_modal_structure(s), 40, &o, &r, &ri, &xt, &e), 0);
  }
  assert_int_equal(h[0].nt, h[1].nt);
  assert_memory_equal(h[0].w, h[1].w, sizeof(double) * 2 * (size_t)h[0].nt);
  assert_memory_equal(h[0].a, h[1].a, sizeof(double) * 2 * (size_t)h[0].nt);
  assert_memory_equal(h[0].P, h[1].P, sizeof(double) * (size_t)h[0].naxles * (size_t)h[0].nt);
  print_message("car blocks solved without the bridge block: %ld of the run's steps x cars\n", ndec[0]);
  assert_true(ndec[0] > h[0].nt / 2 && ndec[1] == 0); /* the short cut was taken, and not with full_elimination */
  bl_history_free(&h[0]), bl_history_free(&h[1]);
  bl_solver_free(s);
  bl_model_free(&m);
}

/* The contract of bl_structure.contact and .border (engine.h) that the
 * engine's zero skipping relies on: a return of 1 means the bridge parts are
 * exact zeros.  Approach 2 over the whole track (1 cm steps): 1 is returned
 * exactly beyond the border table (18/beta = 15.1 m from the bridge for the
 * default track), and both functions agree on where that is; the Approach 1
 * and bridge-only contacts never return 1. */
static void test_zero_flags(void **st) {
  (void)st;
  bl_model m;
  bl_error e;
  four_cars(&m, 30);
  for (int a = 1; a <= 3; a++) {
    bl_solver *s;
    bl_approach ap = a == 1 ? BL_APPROACH_1 : a == 2 ? BL_APPROACH_2 : BL_APPROACH_BRIDGE;
    assert_int_equal(bl_solver_new_approach(&m, ap, &s, &e), 0);
    const bl_structure *str = bl_modal_structure(s);
    int nb = str->nb, nq = str->nq;
    double *g = calloc((size_t)3 * nq, sizeof(double)), bc[3 * 64];
    assert_non_null(g);
    assert_true(nb <= 64);
    double pad = 18.0 / bl_rail_beta(&m), near_lo = -pad + 0.2, near_hi = m.bridge.L + pad - 0.2;
    long n1 = 0, n0 = 0;
    for (double x = str->x_lo; x <= str->x_hi; x += 0.01) {
      int zc = str->contact(str, 0, x, g, g + nq, g + 2 * nq);
      if (ap != BL_APPROACH_2) {
        assert_int_equal(zc, 0);
        continue;
      }
      int zb = str->border(str, x, bc, bc + nb, bc + 2 * nb);
      assert_int_equal(zc, zb);
      if (zc) {
        n1++;
        for (int i = 0; i < nb; i++) {
          assert_true(g[i] == 0 && g[nq + i] == 0 && g[2 * nq + i] == 0);
          assert_true(bc[i] == 0 && bc[nb + i] == 0 && bc[2 * nb + i] == 0);
        }
        assert_true(x < near_lo || x > near_hi); /* only far from the bridge */
      } else {
        n0++;
        assert_true(x > -pad - 0.2 && x < m.bridge.L + pad + 0.2);
      }
    }
    if (ap == BL_APPROACH_2) {
      print_message("Approach 2: %ld of %ld positions reported as uncoupled\n", n1, n1 + n0);
      assert_true(n1 > 0 && n0 > 0);
    }
    free(g);
    bl_solver_free(s);
  }
  bl_model_free(&m);
}

/* The spectrum's modal-space peaks (bl_recorder.push_modal: modal histories,
 * filter on the modal series, pruned reduction over the points) against the
 * peaks of the point histories of the same run (bl_history_peaks: every
 * point's history, filtered point by point): max|w_b|, max|a_b| and
 * max|w_rel| identical (value, place, time), the filtered peak within 1e-12
 * (filtering the modal series and combining them equals combining and
 * filtering up to rounding; 1e-16 to 1e-15 measured).  Rigid and soil supports (w_rel != w_b), Approach 1,
 * 2 and the bridge model, on an irregular track. */
static void test_modal_peaks(void **st) {
  (void)st;
  bl_model m;
  bl_error e;
  four_cars(&m, 14);
  int np = 21;
  double x[23];
  for (int i = 0; i < np; i++) x[i] = i * m.bridge.L / (np - 1);
  x[np] = 0, x[np + 1] = m.bridge.L;
  const bl_approach ap[3] = {BL_APPROACH_1, BL_APPROACH_2, BL_APPROACH_BRIDGE};
  for (int sup = 0; sup < 2; sup++)
    for (int a = 0; a < 3; a++) {
      m.bridge.supports = sup ? BL_SUPPORT_SOIL : BL_SUPPORT_RIGID;
      bl_solver *s;
      assert_int_equal(bl_solver_new_approach(&m, ap[a], &s, &e), 0);
      double v = 45, cut = bl_response_freq_limit(&m);
      bl_spectrum_opts so = {.npoints = np, .cutoff_Hz = cut, .threads = 1};
      bl_spectrum sp;
      assert_int_equal(bl_spectrum_run(s, &v, 1, &so, &sp, &e), 0);
      bl_history h;
      bl_history_init(&h);
      bl_recorder r = bl_history_recorder(&h);
      bl_run_opts o = {np + 2, x, NULL, -1, 0};
      bl_run_info ri;
      assert_int_equal(bl_solver_run(s, v, &o, &r, &ri, &e), 0);
      bl_spectrum_row hr;
      assert_int_equal(bl_history_peaks(&h, m.bridge.L, cut, &hr), 0);
      const bl_spectrum_row *mr = &sp.rows[0];
      const bl_peak *pm[3] = {&mr->pk[BL_QTY_DISP], &mr->pk[BL_QTY_ACC], &mr->pk[BL_QTY_REL]}, *ph[3] = {&hr.pk[BL_QTY_DISP], &hr.pk[BL_QTY_ACC], &hr.pk[BL_QTY_REL]};
      for (int q = 0; q < 3; q++) {
        assert_true(pm[q]->value == ph[q]->value && pm[q]->value > 0);
        assert_true(pm[q]->x == ph[q]->x);
        assert_true(fabs(pm[q]->t - ph[q]->t) < 1e-9);
      }
      if (sup) assert_true(rel(mr->pk[BL_QTY_REL].value, mr->pk[BL_QTY_DISP].value) > 1e-3);
      print_message("modal peaks %s %s: w %.6e a %.6e wrel %.6e equal; a_f %.9e vs %.9e (%.1e)\n", bl_solver_name(s),
                    sup ? "soil" : "rigid", mr->pk[BL_QTY_DISP].value, mr->pk[BL_QTY_ACC].value, mr->pk[BL_QTY_REL].value, mr->pk[BL_QTY_ACC_FILTERED].value, hr.pk[BL_QTY_ACC_FILTERED].value,
                    rel(mr->pk[BL_QTY_ACC_FILTERED].value, hr.pk[BL_QTY_ACC_FILTERED].value));
      assert_true(rel(mr->pk[BL_QTY_ACC_FILTERED].value, hr.pk[BL_QTY_ACC_FILTERED].value) < 1e-12);
      bl_history_free(&h);
      bl_spectrum_free(&sp);
      bl_solver_free(s);
    }
  bl_model_free(&m);
}

/* One record per solver (solver_info.h): every record has its operations
 * (solver_new finds them and the solver names its record's key), its name
 * and tag parse back to it through the one parser and through the parameter
 * table (solver.approach, as --set does), and the check takes exactly the
 * standard's beam and the solvers flagged BL_SOLVER_CHECK. */
static void test_solver_records(void **st) {
  (void)st;
  bl_model m;
  one_load(&m, 1e5);
  bl_error e;
  assert_true(bl_solver_count >= 4);
  for (int i = 0; i < bl_solver_count; i++) {
    const bl_solver_info *si = &bl_solver_infos[i];
    assert_int_equal((int)si->approach, i + 1); /* consecutive from 1: the parameter table's order */
    assert_string_equal(bl_solver_names[i], si->name);
    assert_ptr_equal(bl_solver_info_of(si->approach), si);
    assert_ptr_equal(bl_solver_info_find(si->name), si);
    assert_ptr_equal(bl_solver_info_find(si->tag), si);
    assert_ptr_equal(bl_solver_info_key(si->key), si);
    bl_approach a = 0;
    assert_int_equal(bl_approach_parse(si->tag, &a), 0);
    assert_int_equal(a, si->approach);
    assert_int_equal(bl_param_set_string(&m, "solver.approach", si->tag, &e), 0);
    assert_int_equal(m.solver.approach, si->approach);
    char buf[32];
    assert_int_equal(bl_param_get_string(&m, "solver.approach", buf, sizeof buf, &e), 0);
    assert_string_equal(buf, si->name);
    bl_solver *s = NULL;
    if (bl_solver_new_approach(&m, si->approach, &s, &e)) fail_msg("%s: %s", si->name, e.msg);
    assert_string_equal(bl_solver_name(s), si->key);
    bl_solver_free(s);
    bl_approach c = 0;
    assert_int_equal(bl_check_solver_parse(si->name, &c) == 0 && c == si->approach, (si->flags & BL_SOLVER_CHECK) != 0);
  }
  bl_approach a = BL_APPROACH_1;
  assert_int_equal(bl_approach_parse("a3", &a), -1);
  assert_int_equal(a, BL_APPROACH_1);
  assert_null(bl_solver_info_of(BL_CHECK_EN_BEAM)); /* the check's beam is no solver */
  assert_int_not_equal(bl_param_set_string(&m, "solver.approach", "approach1", &e), 0);
  char names[96];
  assert_string_equal(bl_solver_list_names(0, ", ", names, sizeof names), "1, 2, fe, bridge");
  assert_string_equal(bl_check_solver_names(", ", names, sizeof names), "bridge, 1, 2");
  assert_int_equal(bl_check_solver_parse("bridge", &a), 0);
  assert_int_equal(a, BL_CHECK_EN_BEAM);
  assert_string_equal(bl_check_solver_tag(BL_CHECK_EN_BEAM), "bridge");
  assert_string_equal(bl_check_solver_tag(BL_APPROACH_2), "a2");
  assert_int_equal(bl_check_solver_parse("fe", &a), -1);
  assert_false(bl_check_solver_ok(BL_APPROACH_FE));
  bl_model_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_fryba),       cmocka_unit_test(test_quasistatic),   cmocka_unit_test(test_a1_a2),
      cmocka_unit_test(test_newmark_rk4_dt), cmocka_unit_test(test_nr_convergence), cmocka_unit_test(test_energy),
      cmocka_unit_test(test_convective),    cmocka_unit_test(test_stability_limit),
      cmocka_unit_test(test_no_forces), cmocka_unit_test(test_decoupled_cars), cmocka_unit_test(test_zero_flags),     cmocka_unit_test(test_modal_peaks),
      cmocka_unit_test(test_solver_records),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
