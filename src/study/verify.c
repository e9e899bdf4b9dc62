/* verify.c - the verification set (verify.h): cases of Sect. 5.1 (Figs.
 * 7-9) and Sect. 5.4.3, their runs with the three solvers, and the metrics
 * compared against the acceptance bounds. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ballast/filter.h"
#include "ballast/response.h"
#include "ballast/verify.h"

static const bl_verify_case CASES[] = {
    {"a-smooth", "(a) base kx, cx, smooth", "paper-verification", {NULL}, 1},
    {"a-irregular", "(a) base kx, cx, irregular", "paper-verification", {"irregularity.kind=psd", NULL}, 1},
    {"b-smooth", "(b) 10 kx, smooth", "paper-verification", {"ballast.kx=104e6", NULL}, 0},
    {"b-irregular", "(b) 10 kx, irregular", "paper-verification", {"ballast.kx=104e6", "irregularity.kind=psd", NULL}, 0},
    {"c-smooth", "(c) 10 cx, smooth", "paper-verification", {"ballast.cx=500e3", NULL}, 0},
    {"c-irregular", "(c) 10 cx, irregular", "paper-verification", {"ballast.cx=500e3", "irregularity.kind=psd", NULL}, 0},
    {"d-smooth", "(d) cob = 8.7 kN s/m^2, smooth", "paper-verification", {"ballast.cob=8.7e3", NULL}, 0},
    {"d-irregular", "(d) cob = 8.7 kN s/m^2, irregular", "paper-verification",
     {"ballast.cob=8.7e3", "irregularity.kind=psd", NULL}, 0},
    {"e-smooth", "(e) soil (Sect. 5.4.3), smooth", "paper-full", {"train.name=msd2", "irregularity.kind=none", "solver.dt=1e-4", "solver.fe_h=0.06125", NULL}, 1},
    {"e-irregular", "(e) soil (Sect. 5.4.3), irregular", "paper-full", {"train.name=msd2", "irregularity.kind=psd", "solver.dt=1e-4", "solver.fe_h=0.06125", NULL}, 1},
};
#define NCASES ((int)(sizeof CASES / sizeof CASES[0]))
_Static_assert(NCASES == BL_VERIFY_NCASES, "BL_VERIFY_NCASES");

const bl_approach bl_verify_solvers[BL_VERIFY_NSOLVERS] = {BL_APPROACH_1, BL_APPROACH_2, BL_APPROACH_FE};
const char *const bl_verify_solver_label[BL_VERIFY_NSOLVERS] = {"Approach 1", "Approach 2", "FE"};
const char *const bl_verify_point_label[2] = {"Lb/4", "Lb/2"};

int bl_verify_ncases(void) { return NCASES; }

const bl_verify_case *bl_verify_case_at(int i) { return i >= 0 && i < NCASES ? &CASES[i] : NULL; }

int bl_verify_case_find(const char *id) {
  for (int i = 0; i < NCASES; i++)
    if (id && strcmp(CASES[i].id, id) == 0) return i;
  return -1;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void run_job(bl_verify_job *j, volatile const int *cancel) {
  bl_history_init(&j->h);
  bl_error_clear(&j->err);
  bl_solver *s = NULL;
  double t0 = now_s();
  j->rc = bl_solver_new_approach(j->m, j->a, &s, &j->err);
  double t1 = now_s();
  j->prep_s = t1 - t0;
  if (j->rc) return;
  const double L = bl_model_deck_length(j->m), x[2] = {0.25 * L, 0.5 * L}; /* a chain: the whole deck */
  bl_run_opts o = {2, x, cancel, -1.0, 0};
  bl_recorder rec = bl_history_recorder(&j->h);
  j->rc = bl_solver_run(s, j->v, &o, &rec, &j->info, &j->err);
  j->run_s = now_s() - t1;
  bl_solver_free(s);
}

void bl_verify_run_jobs(bl_verify_job *jobs, int n, volatile const int *cancel) {
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < n; i++) run_job(&jobs[i], cancel);
}

void bl_verify_jobs_free(bl_verify_job *jobs, int n) {
  for (int i = 0; i < n; i++) bl_history_free(&jobs[i].h);
}

/* column p of a history (w or a), optionally filtered; caller frees */
static double *column(const bl_history *h, int p, int acc, const bl_lowpass *lp) {
  double *c = malloc(sizeof(double) * (size_t)(h->nt > 0 ? h->nt : 1));
  if (!c) return NULL;
  for (long k = 0; k < h->nt; k++) c[k] = (acc ? h->a : h->w)[(size_t)k * h->npoints + p];
  if (lp && h->nt > 0) bl_filtfilt(lp, c, h->nt, 1);
  return c;
}

static double maxabs(const double *y, long n) {
  double m = 0;
  for (long i = 0; i < n; i++) m = fmax(m, fabs(y[i]));
  return m;
}

static double nrmse(const double *y, const double *ref, long n) {
  double d = 0, r = 0;
  for (long i = 0; i < n; i++) {
    d += (y[i] - ref[i]) * (y[i] - ref[i]);
    r += ref[i] * ref[i];
  }
  return r > 0 ? sqrt(d / r) : (d > 0 ? INFINITY : 0.0);
}

double bl_verify_rel(double y, double ref) { return ref != 0 ? y / ref - 1 : 0.0; }

void bl_verify_cols_free(bl_verify_cols *cols) {
  if (!cols) return;
  for (int s = 0; s < 3; s++)
    for (int p = 0; p < 2; p++)
      for (int q = 0; q < 3; q++) {
        free(cols->y[s][p][q]);
        cols->y[s][p][q] = NULL;
      }
}

int bl_verify_metrics(const bl_verify_job *const jb[3], double fc, bl_verify_point pm[2], bl_verify_cols *out,
                      bl_error *err) {
  bl_verify_cols local, *cols = out ? out : &local;
  memset(cols, 0, sizeof *cols);
  bl_lowpass lp;
  const double fs = 1.0 / jb[0]->h.dt;
  const int filt = fc > 0 && fc < BL_CUTOFF_MAX_FRACTION * fs && bl_lowpass_design(fc, fs, &lp) == 0;
  long n = jb[0]->h.nt;
  for (int s = 1; s < 3; s++) n = jb[s]->h.nt < n ? jb[s]->h.nt : n;
  int rc = 0;
  for (int p = 0; p < 2 && !rc; p++) {
    double *(*y)[2][3] = cols->y;
    for (int s = 0; s < 3; s++) {
      y[s][p][0] = column(&jb[s]->h, p, 0, NULL);
      y[s][p][1] = column(&jb[s]->h, p, 1, NULL);
      y[s][p][2] = column(&jb[s]->h, p, 1, filt ? &lp : NULL);
      if (!y[s][p][0] || !y[s][p][1] || !y[s][p][2]) {
        rc = bl_error_set(err, BL_ENOMEM, "verify: out of memory");
        break;
      }
      pm[p].w[s] = maxabs(y[s][p][0], jb[s]->h.nt);
      pm[p].a[s] = maxabs(y[s][p][1], jb[s]->h.nt);
      pm[p].af[s] = maxabs(y[s][p][2], jb[s]->h.nt);
    }
    if (rc) break;
    /* A1 vs FE (reference FE), A2 vs A1 (reference A1) */
    pm[p].nr_w[0] = nrmse(y[0][p][0], y[2][p][0], n);
    pm[p].nr_a[0] = nrmse(y[0][p][1], y[2][p][1], n);
    pm[p].nr_af[0] = nrmse(y[0][p][2], y[2][p][2], n);
    pm[p].nr_w[1] = nrmse(y[1][p][0], y[0][p][0], n);
    pm[p].nr_a[1] = nrmse(y[1][p][1], y[0][p][1], n);
    pm[p].nr_af[1] = nrmse(y[1][p][2], y[0][p][2], n);
    pm[p].dw = bl_verify_rel(pm[p].w[0], pm[p].w[2]);
    pm[p].daf = bl_verify_rel(pm[p].af[0], pm[p].af[2]);
    pm[p].pass = fabs(pm[p].dw) <= BL_VERIFY_BOUND_W_MAX && pm[p].nr_w[0] <= BL_VERIFY_BOUND_W_NRMSE &&
                 fabs(pm[p].daf) <= BL_VERIFY_BOUND_A_MAX && pm[p].nr_af[0] <= BL_VERIFY_BOUND_A_NRMSE;
  }
  if (rc || !out) bl_verify_cols_free(cols);
  return rc;
}

int bl_verify_decimate(const double *t, const double *y, long n, double scale, double *to, double *yo) {
  const long nb = 2000;
  if (n <= 2 * nb) {
    for (long k = 0; k < n; k++) { to[k] = t[k]; yo[k] = scale * y[k]; }
    return (int)n;
  }
  int m = 0;
  for (long b = 0; b < nb; b++) {
    const long i0 = b * n / nb, i1 = (b + 1) * n / nb;
    long imin = i0, imax = i0;
    for (long k = i0; k < i1; k++) {
      if (y[k] < y[imin]) imin = k;
      if (y[k] > y[imax]) imax = k;
    }
    const long first = imin < imax ? imin : imax, second = imin < imax ? imax : imin;
    to[m] = t[first]; yo[m++] = scale * y[first];
    if (second != first) { to[m] = t[second]; yo[m++] = scale * y[second]; }
  }
  return m;
}

/* NRMSE of y (times t, n samples) against yr (times tr at step dtr) over the
 * samples whose times coincide (runs with dt = k dtr or dtr = k dt) */
static double nrmse_common(const double *t, const double *y, long n, const double *yr, long nr, double dtr) {
  double d = 0, r = 0;
  for (long i = 0; i < n; i++) {
    const double q = t[i] / dtr;
    const long k = lround(q);
    if (k >= nr || fabs(q - k) > 1e-6) continue;
    d += (y[i] - yr[k]) * (y[i] - yr[k]);
    r += yr[k] * yr[k];
  }
  return r > 0 ? sqrt(d / r) : NAN;
}

void bl_verify_conv_from(const bl_verify_job *j, const bl_verify_job *ref, double fc, bl_verify_conv *r) {
  r->rc = j->rc;
  r->run_s = j->run_s;
  r->nr_w = r->nr_af_q = r->nr_af_m = NAN;
  if (j->rc) return;
  bl_lowpass lp, lpr;
  const double fs = 1.0 / j->h.dt, fsr = 1.0 / ref->h.dt;
  /* each history filtered on its own grid, then compared at common times */
  const int filt = fc > 0 && fc < BL_CUTOFF_MAX_FRACTION * fs && fc < BL_CUTOFF_MAX_FRACTION * fsr &&
                   bl_lowpass_design(fc, fs, &lp) == 0 && bl_lowpass_design(fc, fsr, &lpr) == 0;
  double *w = column(&j->h, 1, 0, NULL), *aq = column(&j->h, 0, 1, NULL), *am = column(&j->h, 1, 1, NULL);
  double *fq = column(&j->h, 0, 1, filt ? &lp : NULL), *fm = column(&j->h, 1, 1, filt ? &lp : NULL);
  double *rw = column(&ref->h, 1, 0, NULL);
  double *rq = column(&ref->h, 0, 1, filt ? &lpr : NULL), *rm = column(&ref->h, 1, 1, filt ? &lpr : NULL);
  if (w && aq && am && fq && fm && rw && rq && rm) {
    r->w_mid = maxabs(w, j->h.nt);
    r->a_q = maxabs(aq, j->h.nt);
    r->a_m = maxabs(am, j->h.nt);
    r->af_q = maxabs(fq, j->h.nt);
    r->af_m = maxabs(fm, j->h.nt);
    r->nr_w = nrmse_common(j->h.t, w, j->h.nt, rw, ref->h.nt, ref->h.dt);
    r->nr_af_q = nrmse_common(j->h.t, fq, j->h.nt, rq, ref->h.nt, ref->h.dt);
    r->nr_af_m = nrmse_common(j->h.t, fm, j->h.nt, rm, ref->h.nt, ref->h.dt);
  } else {
    r->rc = BL_ENOMEM;
  }
  free(w); free(aq); free(am); free(fq); free(fm); free(rw); free(rq); free(rm);
}
