/* en1991_lm71.c - LM71 and SW/0 (EN 1991-2:2003 6.3.2, 6.3.3) on the simply
 * supported beam by closed-form influence lines (en1991_lm71.h). */
#include <math.h>
#include "ballast/en1991_lm71.h"

double bl_en_point_deflection(double L, double EI, double x, double P, double a) {
  if (a <= 0 || a >= L) return 0.0;
  if (a > x) a = L - a, x = L - x; /* mirror so that a <= x */
  return P * a * (L - x) * (2.0 * L * x - x * x - a * a) / (6.0 * EI * L);
}

double bl_en_point_end_rotation(double L, double EI, double P, double a) {
  if (a <= 0 || a >= L) return 0.0;
  const double b = L - a;
  return P * b * (L * L - b * b) / (6.0 * EI * L);
}

/* antiderivative over a (a <= x) of a (L - x)(2 L x - x^2 - a^2) / (6 EI L) */
static double F_left(double L, double EI, double x, double a) {
  return (L - x) / (6.0 * EI * L) * ((2.0 * L * x - x * x) * a * a / 2.0 - a * a * a * a / 4.0);
}

double bl_en_udl_deflection(double L, double EI, double x, double q, double a1, double a2) {
  a1 = fmax(a1, 0.0), a2 = fmin(a2, L);
  if (!(a2 > a1)) return 0.0;
  double s = 0;
  if (a1 < x) s += F_left(L, EI, x, fmin(a2, x)) - F_left(L, EI, x, a1);
  if (a2 > x) { /* mirrored: a' = L - a, x' = L - x */
    const double xm = L - x, lo = L - a2, hi = L - fmax(a1, x);
    s += F_left(L, EI, xm, hi) - F_left(L, EI, xm, lo);
  }
  return q * s;
}

double bl_en_udl_end_rotation(double L, double EI, double q, double a1, double a2) {
  a1 = fmax(a1, 0.0), a2 = fmin(a2, L);
  if (!(a2 > a1)) return 0.0;
  /* b = L - a: integral of b (L^2 - b^2) / (6 EI L) db */
  const double b1 = L - a2, b2 = L - a1;
#define H(b) ((L * L * (b) * (b) / 2.0 - (b) * (b) * (b) * (b) / 4.0) / (6.0 * EI * L))
  return q * (H(b2) - H(b1));
#undef H
}

/* bending moment at midspan under P at a: influence line a/2 (a <= L/2),
 * (L - a)/2 beyond; support reaction at x = 0: (L - a)/L */
double bl_en_point_moment_mid(double L, double P, double a) {
  if (a <= 0 || a >= L) return 0.0;
  return P * 0.5 * (a <= 0.5 * L ? a : L - a);
}

double bl_en_point_reaction0(double L, double P, double a) {
  if (a <= 0 || a >= L) return 0.0;
  return P * (L - a) / L;
}

/* the exact integrals of those influence lines over [a1, a2] */
static double G_mid(double L, double a) { return a <= 0.5 * L ? 0.25 * a * a : 0.125 * L * L - 0.25 * (L - a) * (L - a); }

double bl_en_udl_moment_mid(double L, double q, double a1, double a2) {
  a1 = fmax(a1, 0.0), a2 = fmin(a2, L);
  return a2 > a1 ? q * (G_mid(L, a2) - G_mid(L, a1)) : 0.0;
}

double bl_en_udl_reaction0(double L, double q, double a1, double a2) {
  a1 = fmax(a1, 0.0), a2 = fmin(a2, L);
  return a2 > a1 ? q * ((a2 - a1) - (a2 * a2 - a1 * a1) / (2.0 * L)) : 0.0;
}

/* the effects of the load models: deflection at x, end rotation, M(L/2), R(0) */
enum { EFF_W, EFF_THETA, EFF_M, EFF_R };

static double point_eff(int kind, double L, double EI, double x, double P, double a) {
  switch (kind) {
  case EFF_W: return bl_en_point_deflection(L, EI, x, P, a);
  case EFF_THETA: return bl_en_point_end_rotation(L, EI, P, a);
  case EFF_M: return bl_en_point_moment_mid(L, P, a);
  default: return bl_en_point_reaction0(L, P, a);
  }
}

static double udl_eff(int kind, double L, double EI, double x, double q, double a1, double a2) {
  switch (kind) {
  case EFF_W: return bl_en_udl_deflection(L, EI, x, q, a1, a2);
  case EFF_THETA: return bl_en_udl_end_rotation(L, EI, q, a1, a2);
  case EFF_M: return bl_en_udl_moment_mid(L, q, a1, a2);
  default: return bl_en_udl_reaction0(L, q, a1, a2);
  }
}

/* effect `kind` (at x for the deflection) of the load model at position s */
static double effect(double L, double EI, int sw0, double s, int kind, double x) {
  static const double off[4] = {-2.4, -0.8, 0.8, 2.4};
  double f = 0;
  if (!sw0) { /* LM71: forces at s + off, 80 kN/m outside [s - 3.2, s + 3.2] */
    f = udl_eff(kind, L, EI, x, 80e3, 0, s - 3.2) + udl_eff(kind, L, EI, x, 80e3, s + 3.2, L);
    for (int k = 0; k < 4; k++) f += point_eff(kind, L, EI, x, 250e3, s + off[k]);
  } else { /* SW/0: 133 kN/m on [s, s + 15] and [s + 20.3, s + 35.3] */
    f = udl_eff(kind, L, EI, x, 133e3, s, s + 15) + udl_eff(kind, L, EI, x, 133e3, s + 20.3, s + 35.3);
  }
  return f;
}

/* the maximum over s of effect(., x): a scan at step h, then golden section
 * around the best scanned position to 1e-9 L */
static double max_over_s(double L, double EI, int sw0, int kind, double x, double s0, double s1, double h) {
  double best = -INFINITY, sb = s0;
  for (double s = s0; s <= s1 + 1e-12; s += h) {
    const double f = effect(L, EI, sw0, s, kind, x);
    if (f > best) best = f, sb = s;
  }
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double a = sb - h, b = sb + h, c1 = b - g * (b - a), c2 = a + g * (b - a);
  double f1 = effect(L, EI, sw0, c1, kind, x), f2 = effect(L, EI, sw0, c2, kind, x);
  while (b - a > 1e-9 * L) {
    if (f1 >= f2) b = c2, c2 = c1, f2 = f1, c1 = b - g * (b - a), f1 = effect(L, EI, sw0, c1, kind, x);
    else a = c1, c1 = c2, f1 = f2, c2 = a + g * (b - a), f2 = effect(L, EI, sw0, c2, kind, x);
  }
  return fmax(best, fmax(f1, f2));
}

void bl_en_lm71_max(double L, double EI, int np, int sw0, double *w_max, double *theta_max) {
  if (np < 2) np = 2;
  const double h = L / 200.0, s0 = sw0 ? -35.3 : -3.2, s1 = sw0 ? L : L + 3.2;
  double wm = 0;
  for (int i = 0; i < np; i++) wm = fmax(wm, max_over_s(L, EI, sw0, EFF_W, L * i / (np - 1), s0, s1, h));
  *w_max = wm;
  *theta_max = max_over_s(L, EI, sw0, EFF_THETA, 0, s0, s1, h);
}

void bl_en_lm71_forces(double L, int sw0, double *M_mid, double *R_0) {
  const double h = L / 200.0, s0 = sw0 ? -35.3 : -3.2, s1 = sw0 ? L : L + 3.2;
  *M_mid = max_over_s(L, 1.0, sw0, EFF_M, 0, s0, s1, h);
  *R_0 = max_over_s(L, 1.0, sw0, EFF_R, 0, s0, s1, h);
}
