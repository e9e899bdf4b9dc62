/* moving_loads_forces.c - static forces of the bridge-only moving-load
 * model (moving_loads.h): the bending moment at midspan and the support
 * reaction at x = 0 of the axles on the simply supported span, from the
 * influence lines M(L/2) = P a / 2 (a <= L/2), P (L - a) / 2 (a > L/2) and
 * R(0) = P (L - a) / L; used by the mode-acceleration correction of
 * bl_ml_run_forces and for the static maxima of phi'dyn per load effect. */
#include <math.h>
#include "ballast/moving_loads.h"
#include "moving_loads_impl.h"

/* the axles k0 <= k < k1 that are on the span at s */
static void forces_of(const bl_ml_plan *p, double s, int k0, int k1, double *M_mid, double *R_0) {
  const double L = p->L;
  double M = 0, R = 0;
  for (int k = k0; k < k1; k++) {
    const double a = s - p->d[k];
    if (a <= 0 || a >= L) continue;
    M += p->P[k] * (a <= 0.5 * L ? 0.5 * a : 0.5 * (L - a));
    R += p->P[k] * (L - a) / L;
  }
  *M_mid = M, *R_0 = R;
}

void bl_ml_static_forces_at(const bl_ml_plan *p, double s, double *M_mid, double *R_0) {
  forces_of(p, s, 0, p->na, M_mid, R_0);
}

/* The axles (sorted by d) on the span at s are those with s - L < d_k < s,
 * on its first half (a_k = s - d_k <= L/2) those with d_k >= s - L/2.
 * With S = sum P_k and D = sum P_k d_k over each half, the influence lines
 * give M(L/2) = (s S1 - D1)/2 + ((L - s) S2 + D2)/2 and R(0) = ((L - s)
 * (S1 + S2) + D1 + D2)/L: O(1) per position; the sums are formed again only
 * when an axle crosses an end or midspan (the window only moves forward). */
void bl_ml_static_forces_win(const bl_ml_plan *p, double s, bl_ml_win *w, double *M_mid, double *R_0) {
  const double L = p->L;
  const int k0 = w->k0, kh = w->kh, k1 = w->k1;
  while (w->k1 < p->na && p->d[w->k1] < s) w->k1++;
  while (w->kh < w->k1 && p->d[w->kh] < s - 0.5 * L) w->kh++;
  while (w->k0 < w->kh && p->d[w->k0] <= s - L) w->k0++;
  if (w->k0 != k0 || w->kh != kh || w->k1 != k1) {
    w->S1 = w->D1 = w->S2 = w->D2 = 0;
    for (int k = w->kh; k < w->k1; k++) w->S1 += p->P[k], w->D1 += p->P[k] * p->d[k];
    for (int k = w->k0; k < w->kh; k++) w->S2 += p->P[k], w->D2 += p->P[k] * p->d[k];
  }
  *M_mid = 0.5 * (s * w->S1 - w->D1) + 0.5 * ((L - s) * w->S2 + w->D2);
  *R_0 = ((L - s) * (w->S1 + w->S2) + w->D1 + w->D2) / L;
}

/* the sums are piecewise linear in s with kinks where an axle is at an
 * end or (for M) at midspan: their maxima are at such positions */
void bl_ml_static_forces(const bl_ml_plan *p, double *M_max, double *R_max) {
  double Mm = 0, Rm = 0, M, R;
  const double eps = 1e-9 * p->L;
  for (int k = 0; k < p->na; k++) {
    bl_ml_static_forces_at(p, p->d[k] + 0.5 * p->L, &M, &R);
    Mm = fmax(Mm, M);
    bl_ml_static_forces_at(p, p->d[k] + eps, &M, &R); /* axle k just on the span at the support */
    Rm = fmax(Rm, R), Mm = fmax(Mm, M);
    bl_ml_static_forces_at(p, p->d[k] + p->L - eps, &M, &R);
    Rm = fmax(Rm, R), Mm = fmax(Mm, M);
  }
  *M_max = Mm, *R_max = Rm;
}
