/* test_irregularity.c - PSDs, seeded realisations, tabulation, taper and
 * data splines (paper Sect. 4; share/doc/model.md "Corresponding assumption"). */
#include <complex.h>
#include <omp.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "ballast/irregularity.h"

/* Closed-form antiderivatives of the two families (partial fractions):
 * German: A Oc^2/(Oc^2 - Or^2) [atan(O/Or)/Or - atan(O/Oc)/Oc]
 * FRA:    k A [-1/O - atan(O/Oc)/Oc] */
static double psd_antideriv(const bl_psd *p, double O) {
  const double Oc = p->Omega_c, Or = p->Omega_r;
  if (p->kind == BL_PSD_GERMAN)
    return p->A * Oc * Oc / (Oc * Oc - Or * Or) * (atan(O / Or) / Or - atan(O / Oc) / Oc);
  return p->k * p->A * (-1.0 / O - atan(O / Oc) / Oc);
}
static double psd_integral(const bl_psd *p, double a, double b) {
  return psd_antideriv(p, b) - psd_antideriv(p, a);
}

static void test_builtin_values(void **state) {
  (void)state;
  bl_psd p;
  bl_error err;
  assert_int_equal(bl_psd_builtin("german-high", &p, &err), BL_OK);
  /* S at Omega_c: A Oc^2 / ((Oc^2 + Or^2) 2 Oc^2) */
  const double Oc = 0.8246, Or = 0.0206;
  assert_true(fabs(bl_psd_eval(&p, Oc) - 1.080e-6 / (2 * (Oc * Oc + Or * Or))) < 1e-15);
  assert_true(p.lambda_min == 1.0 && p.lambda_max == 80.0);
  /* FRA class 6 at 1 rad/m: 0.25 * 0.0339 cm^2 rad/m * Oc^2/(1 + Oc^2) cm^2/(rad/m) */
  assert_int_equal(bl_psd_builtin("fra6", &p, &err), BL_OK);
  const double Sf = 0.25 * 0.0339 * 0.8245 * 0.8245 / (1 + 0.8245 * 0.8245) * 1e-4;
  assert_true(fabs(bl_psd_eval(&p, 1.0) - Sf) < 1e-12 * Sf);
  assert_true(p.lambda_min == 1.524 && p.lambda_max == 304.8);
  const char *names[] = {"german-low", "fra1", "fra2", "fra3", "fra4", "fra5"};
  for (int i = 0; i < 6; i++) assert_int_equal(bl_psd_builtin(names[i], &p, NULL), BL_OK);
  assert_int_equal(bl_psd_builtin("fra7", &p, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "'fra7'"));
  assert_non_null(strstr(err.msg, "german-low"));
  assert_true(bl_psd_eval(&p, -1.0) == 0.0);
}

/* Log-log interpolation reproduces a power law exactly; 0 outside. */
static void test_table_psd(void **state) {
  (void)state;
  double om[3] = {0.1, 1.0, 10.0}, S[3];
  for (int i = 0; i < 3; i++) S[i] = 2e-7 * pow(om[i], -3.0);
  bl_psd p;
  memset(&p, 0, sizeof p);
  strcpy(p.name, "table");
  p.kind = BL_PSD_TABLE;
  p.n = 3;
  p.omega = om;
  p.S = S;
  for (double O = 0.13; O < 9.9; O *= 1.37)
    assert_true(fabs(bl_psd_eval(&p, O) - 2e-7 * pow(O, -3.0)) < 1e-12 * 2e-7 * pow(O, -3.0));
  assert_true(bl_psd_eval(&p, 0.05) == 0.0 && bl_psd_eval(&p, 11.0) == 0.0);
  bl_psd q;
  assert_int_equal(bl_psd_copy(&q, &p, NULL), BL_OK);
  assert_true(q.omega != om && q.omega[2] == 10.0 && q.S[1] == S[1]);
  bl_psd_free(&q);
  /* malformed table is rejected when a profile is made from it */
  om[1] = 0.05;
  bl_profile *pr;
  bl_error err;
  assert_int_equal(bl_profile_psd(&p, 1, 2, 20, 100, 0, 100, 0, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "table point 2"));
  assert_null(pr);
}

/* Variance of a realisation equals the integral of S over the band.  With
 * lambda = 1..81 m and 800 cosines the bin centres are odd multiples of
 * dO/2 = 2 pi/1620 m, so the profile is periodic over 1620 m and the mean of
 * r^2 over the tabulation nodes of one period is exactly sum a_i^2/2 (no
 * harmonic sum reaches the node count).  Tolerance 1e-9: quadrature of the
 * bins and rounding only. */
static void test_variance(void **state) {
  (void)state;
  const char *names[2] = {"german-high", "fra4"};
  for (int k = 0; k < 2; k++) {
    bl_psd p;
    assert_int_equal(bl_psd_builtin(names[k], &p, NULL), BL_OK);
    bl_profile *pr;
    const double L = 1620.0;
    assert_int_equal(bl_profile_psd(&p, 42, 1.0, 81.0, 800, 0.0, L, 0.0, &pr, NULL), BL_OK);
    const long N = 103680; /* ceil(L / (1/64)) nodes per period */
    double s2 = 0.0;
    for (long j = 0; j < N; j++) {
      double r;
      bl_profile_eval(pr, (double)j * (L / (double)N), &r, NULL, NULL);
      s2 += r * r;
    }
    s2 /= (double)N;
    const double var = psd_integral(&p, 2 * M_PI / 81.0, 2 * M_PI / 1.0);
    assert_true(fabs(s2 - var) < 1e-9 * var);
    bl_profile_free(pr);
  }
}

/* radix-2 complex FFT in place (test helper) */
static void fft(double complex *a, int n) {
  for (int i = 1, j = 0; i < n; i++) {
    int bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      double complex t = a[i];
      a[i] = a[j];
      a[j] = t;
    }
  }
  for (int len = 2; len <= n; len <<= 1) {
    const double complex wl = cexp(-2.0 * I * M_PI / len);
    for (int i = 0; i < n; i += len) {
      double complex w = 1.0;
      for (int j = 0; j < len / 2; j++) {
        const double complex u = a[i + j], v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

/* Welch estimate (Hann, 50 % overlap, segments of 1024 m sampled at 0.25 m)
 * of an 8192 m realisation of german-high over 2..80 m, integrated over the
 * octaves 64-32, 32-16, 16-8, 8-4, 4-2 m of wavelength and compared with the
 * integral of S.  The cosines have fixed amplitudes and random phases, so the
 * periodogram of a segment scatters like chi^2; 15 overlapping segments and
 * >= 16 frequency bins per octave give a relative standard deviation of
 * roughly 10 % in the longest octave and less below.  Shorter segments are
 * biased: the Hann main lobe leaks the steep low-frequency end upward (with
 * 256 m segments the longest octave came out +10..+23 % for seeds 7-9).
 * Band +-20 %; measured with seeds 7, 8, 9: at most +8.3 %, and for seed 7
 * +8.3, +3.2, +0.1, +3.6, +0.6 % from the longest octave down. */
static void test_welch_spectrum(void **state) {
  (void)state;
  bl_psd p;
  assert_int_equal(bl_psd_builtin("german-high", &p, NULL), BL_OK);
  const double L = 8192.0, dx = 0.25;
  bl_profile *pr;
  assert_int_equal(bl_profile_psd(&p, 7, 2.0, 80.0, 1000, 0.0, L, 0.0, &pr, NULL), BL_OK);
  const long n = (long)(L / dx);
  double *r = malloc(sizeof(double) * (size_t)n);
  for (long i = 0; i < n; i++) bl_profile_eval(pr, (double)i * dx, &r[i], NULL, NULL);
  const int ns = 4096;
  double *P = calloc((size_t)ns / 2 + 1, sizeof(double));
  double complex *buf = malloc(sizeof(double complex) * (size_t)ns);
  double U = 0.0;
  for (int i = 0; i < ns; i++) {
    const double w = 0.5 - 0.5 * cos(2 * M_PI * i / ns);
    U += w * w;
  }
  int nseg = 0;
  for (long s0 = 0; s0 + ns <= n; s0 += ns / 2, nseg++) {
    for (int i = 0; i < ns; i++) buf[i] = (0.5 - 0.5 * cos(2 * M_PI * i / ns)) * r[s0 + i];
    fft(buf, ns);
    for (int k = 0; k <= ns / 2; k++) {
      const double a2 = creal(buf[k]) * creal(buf[k]) + cimag(buf[k]) * cimag(buf[k]);
      /* one-sided density in Omega: 2 dx |X|^2 / (2 pi U) */
      P[k] += 2.0 * dx * a2 / (2 * M_PI * U);
    }
  }
  assert_true(nseg >= 14);
  const double dOm = 2 * M_PI / (ns * dx);
  for (double lam = 64.0; lam > 2.01; lam /= 2) {
    const double a = 2 * M_PI / lam, b = 2 * a;
    double est = 0.0;
    for (int k = 1; k <= ns / 2; k++) {
      const double O = k * dOm;
      if (O >= a && O < b) est += P[k] / nseg * dOm;
    }
    const double exact = psd_integral(&p, a, b);
    assert_true(fabs(est / exact - 1.0) < 0.20);
  }
  free(P);
  free(buf);
  free(r);
  bl_profile_free(pr);
}

static void test_seed_reproducible(void **state) {
  (void)state;
  bl_psd p;
  assert_int_equal(bl_psd_builtin("fra3", &p, NULL), BL_OK);
  bl_profile *a, *b, *c;
  /* built on one thread and on three (the node runs in parallel): the same bits */
  omp_set_num_threads(1);
  assert_int_equal(bl_profile_psd(&p, 123, 1.524, 304.8, 500, -30, 150, 5, &a, NULL), BL_OK);
  omp_set_num_threads(3);
  assert_int_equal(bl_profile_psd(&p, 123, 1.524, 304.8, 500, -30, 150, 5, &b, NULL), BL_OK);
  assert_int_equal(bl_profile_psd(&p, 124, 1.524, 304.8, 500, -30, 150, 5, &c, NULL), BL_OK);
  double dmax = 0, rms = 0;
  for (int i = 0; i < 5000; i++) {
    const double x = -40 + i * 0.037;
    double v1[3], v2[3], v3[3];
    bl_profile_eval(a, x, &v1[0], &v1[1], &v1[2]);
    bl_profile_eval(b, x, &v2[0], &v2[1], &v2[2]);
    bl_profile_eval(c, x, &v3[0], &v3[1], &v3[2]);
    assert_memory_equal(v1, v2, sizeof v1);
    dmax = fmax(dmax, fabs(v1[0] - v3[0]));
    rms += v1[0] * v1[0];
  }
  rms = sqrt(rms / 5000);
  assert_true(rms > 0 && dmax > 0.5 * rms);
  bl_profile_free(a);
  bl_profile_free(b);
  bl_profile_free(c);
}

/* The counter-based generator: values in [0,1), mean 1/2 and variance 1/12
 * within 4 standard errors over 10^6 draws, streams and seeds uncorrelated. */
static void test_rand(void **state) {
  (void)state;
  const int n = 1000000;
  double s = 0, s2 = 0, cross = 0;
  for (int i = 0; i < n; i++) {
    const double u = bl_rand_uniform(5, 0, (uint64_t)i), v = bl_rand_uniform(6, 0, (uint64_t)i);
    assert_true(u >= 0.0 && u < 1.0);
    s += u;
    s2 += u * u;
    cross += (u - 0.5) * (v - 0.5);
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  assert_true(fabs(mean - 0.5) < 4 * sqrt(1.0 / 12 / n));
  assert_true(fabs(var - 1.0 / 12) < 4 * sqrt(1.0 / 180 / n));
  assert_true(fabs(cross / n) < 4 * (1.0 / 12) / sqrt((double)n));
  assert_true(bl_rand_uniform(5, 0, 7) == bl_rand_uniform(5, 0, 7));
  assert_true(bl_rand_uniform(5, 1, 7) != bl_rand_uniform(5, 0, 7));
}

/* The tabulated interpolant against the cosine sum evaluated directly from
 * the documented construction (equal bins, amplitude sqrt(2 * integral of S
 * over the bin), phase 2 pi U(seed, 0, i)), relative to the maximum of each
 * quantity: < 1e-6 for r, r', r''. */
static void test_interpolation_error(void **state) {
  (void)state;
  bl_psd p;
  assert_int_equal(bl_psd_builtin("german-low", &p, NULL), BL_OK);
  const int nc = 300;
  const double lmin = 1.0, lmax = 80.0, x0 = -30.0, L = 120.0;
  bl_profile *pr;
  assert_int_equal(bl_profile_psd(&p, 99, lmin, lmax, nc, x0, L, 0.0, &pr, NULL), BL_OK);
  const double Omin = 2 * M_PI / lmax, Omax = 2 * M_PI / lmin, dO = (Omax - Omin) / nc;
  double amp[300], Om[300], ph[300];
  for (int i = 0; i < nc; i++) {
    amp[i] = sqrt(2 * psd_integral(&p, Omin + i * dO, Omin + (i + 1) * dO));
    Om[i] = Omin + (i + 0.5) * dO;
    ph[i] = 2 * M_PI * bl_rand_uniform(99, 0, (uint64_t)i);
  }
  double emax[3] = {0}, fmaxv[3] = {0};
  for (int k = 0; k < 3000; k++) {
    const double x = x0 + L * (k + 0.5 * bl_rand_uniform(1, 9, (uint64_t)k)) / 3000.0;
    double d[3] = {0}, v[3];
    for (int i = 0; i < nc; i++) {
      const double arg = Om[i] * (x - x0) + ph[i];
      d[0] += amp[i] * cos(arg);
      d[1] -= amp[i] * Om[i] * sin(arg);
      d[2] -= amp[i] * Om[i] * Om[i] * cos(arg);
    }
    bl_profile_eval(pr, x, &v[0], &v[1], &v[2]);
    for (int q = 0; q < 3; q++) {
      emax[q] = fmax(emax[q], fabs(v[q] - d[q]));
      fmaxv[q] = fmax(fmaxv[q], fabs(d[q]));
    }
  }
  for (int q = 0; q < 3; q++) assert_true(emax[q] < 1e-6 * fmaxv[q]);
  /* before x0 flat; after x0 + L held constant */
  double r, r1, r2, rend;
  bl_profile_eval(pr, x0 - 1e-3, &r, &r1, &r2);
  assert_true(r == 0 && r1 == 0 && r2 == 0);
  bl_profile_eval(pr, x0 + L, &rend, NULL, NULL);
  bl_profile_eval(pr, x0 + L + 50, &r, &r1, &r2);
  assert_true(r == rend && r1 == 0 && r2 == 0);
  bl_profile_free(pr);
}

/* Taper: r, r', r'' vanish at x0 and are continuous at x0 + taper; inside
 * the window the tapered profile equals w r of the untapered one, with its
 * derivatives by the product rule (w = t^3 (10 - 15 t + 6 t^2)). */
static void test_taper(void **state) {
  (void)state;
  bl_psd p;
  assert_int_equal(bl_psd_builtin("german-high", &p, NULL), BL_OK);
  const double x0 = -30.0, T = 12.0;
  bl_profile *tp, *up;
  assert_int_equal(bl_profile_psd(&p, 5, 1, 80, 400, x0, 200, T, &tp, NULL), BL_OK);
  assert_int_equal(bl_profile_psd(&p, 5, 1, 80, 400, x0, 200, 0, &up, NULL), BL_OK);
  double r, r1, r2;
  bl_profile_eval(tp, x0, &r, &r1, &r2);
  assert_true(r == 0.0 && r1 == 0.0 && r2 == 0.0);
  double scale[3] = {0};
  for (int i = 0; i < 2000; i++) {
    double v[3];
    bl_profile_eval(up, x0 + 0.1 * i, &v[0], &v[1], &v[2]);
    for (int q = 0; q < 3; q++) scale[q] = fmax(scale[q], fabs(v[q]));
  }
  for (int i = 1; i < 400; i++) {
    const double x = x0 + T * i / 400.3, t = (x - x0) / T;
    const double w = t * t * t * (10 - 15 * t + 6 * t * t);
    const double w1 = 30 * t * t * (1 - t) * (1 - t) / T;
    const double w2 = 60 * t * (1 - t) * (1 - 2 * t) / (T * T);
    double u[3], v[3];
    bl_profile_eval(up, x, &u[0], &u[1], &u[2]);
    bl_profile_eval(tp, x, &v[0], &v[1], &v[2]);
    assert_true(fabs(v[0] - w * u[0]) < 1e-6 * scale[0]);
    assert_true(fabs(v[1] - (w1 * u[0] + w * u[1])) < 1e-6 * scale[1]);
    assert_true(fabs(v[2] - (w2 * u[0] + 2 * w1 * u[1] + w * u[2])) < 1e-6 * scale[2]);
  }
  const double e = 1e-7;
  double a[3], b[3];
  bl_profile_eval(tp, x0 + T - e, &a[0], &a[1], &a[2]);
  bl_profile_eval(tp, x0 + T + e, &b[0], &b[1], &b[2]);
  for (int q = 0; q < 3; q++) assert_true(fabs(a[q] - b[q]) < 1e-5 * scale[q]);
  /* beyond the window the taper leaves the profile alone */
  bl_profile_eval(tp, x0 + T + 3.3, &a[0], &a[1], &a[2]);
  bl_profile_eval(up, x0 + T + 3.3, &b[0], &b[1], &b[2]);
  assert_memory_equal(a, b, sizeof a);
  bl_profile_free(tp);
  bl_profile_free(up);
}

/* The data spline reproduces any cubic exactly (non-uniform knots), with
 * r' and r'' (inside the data: at and beyond the end points r' = r'' = 0
 * because r is held constant there). */
static void test_spline_cubic(void **state) {
  (void)state;
  double x[9], y[9];
  for (int i = 0; i < 9; i++) {
    x[i] = -3.0 + i * 1.1 + 0.3 * sin(i);
    y[i] = 1e-3 * (0.5 + 0.2 * x[i] - 0.7 * x[i] * x[i] + 0.3 * x[i] * x[i] * x[i]);
  }
  bl_profile *pr;
  bl_error err;
  assert_int_equal(bl_profile_data(x, y, 9, &pr, &err), BL_OK);
  for (double t = x[0] + 0.005; t < x[8]; t += 0.0137) {
    double r, r1, r2;
    bl_profile_eval(pr, t, &r, &r1, &r2);
    assert_true(fabs(r - 1e-3 * (0.5 + 0.2 * t - 0.7 * t * t + 0.3 * t * t * t)) < 1e-15);
    assert_true(fabs(r1 - 1e-3 * (0.2 - 1.4 * t + 0.9 * t * t)) < 1e-14);
    assert_true(fabs(r2 - 1e-3 * (-1.4 + 1.8 * t)) < 1e-13);
  }
  double r, r1, r2;
  bl_profile_eval(pr, x[0] - 5, &r, &r1, &r2);
  assert_true(r == y[0] && r1 == 0 && r2 == 0);
  bl_profile_eval(pr, x[8] + 5, &r, &r1, &r2);
  assert_true(r == y[8] && r1 == 0 && r2 == 0);
  bl_profile_free(pr);
  /* 2 and 3 points: a line and a parabola; 4 points: the cubic */
  for (int n = 2; n <= 4; n++) {
    assert_int_equal(bl_profile_data(x, y, n, &pr, NULL), BL_OK);
    double yy[4];
    for (int i = 0; i < n; i++) yy[i] = y[i];
    bl_profile_eval(pr, 0.5 * (x[0] + x[1]), &r, NULL, NULL);
    assert_true(fabs(r) < 1.0);
    for (int i = 0; i < n; i++) {
      bl_profile_eval(pr, x[i], &r, NULL, NULL);
      assert_true(fabs(r - yy[i]) < 1e-15);
    }
    bl_profile_free(pr);
  }
}

static void test_errors(void **state) {
  (void)state;
  bl_profile *pr = (bl_profile *)1;
  bl_error err;
  double x[4] = {0, 1, 1, 2}, y[4] = {0, 0, 0, 0};
  assert_int_equal(bl_profile_data(x, y, 4, &pr, &err), BL_EINVAL);
  assert_null(pr);
  assert_non_null(strstr(err.msg, "row 3"));
  assert_non_null(strstr(err.msg, "x = 1 m"));
  x[2] = 0.5;
  assert_int_equal(bl_profile_data(x, y, 4, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "row 3"));
  x[2] = 1.5;
  y[1] = NAN;
  assert_int_equal(bl_profile_data(x, y, 4, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "row 2"));
  assert_int_equal(bl_profile_data(x, y, 1, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "at least 2"));
  bl_psd p;
  assert_int_equal(bl_psd_builtin("german-low", &p, NULL), BL_OK);
  assert_int_equal(bl_profile_psd(&p, 1, -1, 80, 100, 0, 100, 0, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "lambda_min = -1 m"));
  assert_int_equal(bl_profile_psd(&p, 1, 10, 5, 100, 0, 100, 0, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "lambda_max = 5 m"));
  assert_int_equal(bl_profile_psd(&p, 1, 1, 80, 0, 0, 100, 0, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "ncos = 0"));
  assert_int_equal(bl_profile_psd(&p, 1, 1, 80, 100, 0, 0, 0, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "length = 0 m"));
  assert_int_equal(bl_profile_psd(&p, 1, 1, 80, 100, 0, 100, -2, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "taper = -2 m"));
  assert_int_equal(bl_profile_psd(&p, 1, 1e-6, 80, 100, 0, 1e4, 0, &pr, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "nodes"));
  /* lambda 0,0 = the PSD's recommended band */
  assert_int_equal(bl_profile_psd(&p, 1, 0, 0, 100, 0, 100, 0, &pr, &err), BL_OK);
  bl_profile_free(pr);
  assert_int_equal(bl_profile_none(&pr, NULL), BL_OK);
  double r = 1, r1 = 1, r2 = 1;
  bl_profile_eval(pr, 3.0, &r, &r1, &r2);
  assert_true(r == 0 && r1 == 0 && r2 == 0);
  bl_profile_free(pr);
  bl_profile_eval(NULL, 3.0, &r, NULL, NULL);
  assert_true(r == 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_builtin_values),     cmocka_unit_test(test_table_psd),
      cmocka_unit_test(test_variance),           cmocka_unit_test(test_welch_spectrum),
      cmocka_unit_test(test_seed_reproducible),  cmocka_unit_test(test_rand),
      cmocka_unit_test(test_interpolation_error), cmocka_unit_test(test_taper),
      cmocka_unit_test(test_spline_cubic),       cmocka_unit_test(test_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
