/* en1991_annexf.c - EN 1991-2:2003 Annex F, Tables F.1 (peak deck
 * acceleration 3.5 m/s^2, ballasted track) and F.2 (5.0 m/s^2): the limit
 * (v/n0)_lim [m] below which a simply supported bridge needs no dynamic
 * analysis (Figure 6.9), by span class, damping and mass per length.  The
 * values as one public coding read them from the printed standard
 * (share/doc/check.md, source 7; no second public source was found).
 * Lookup on the safe side: the span class of the largest tabulated span <=
 * L, the largest tabulated damping <= zeta, the largest tabulated mass <= m
 * (each lowers the limit); outside the tables (L < 5 m, m < 5 t/m, zeta
 * below the smallest tabulated, an empty cell): NaN. */
#include <math.h>
#include "ballast/en1991_precheck.h"

#define NM 12
static const double MASS_T[NM] = {5, 7, 9, 10, 13, 15, 18, 20, 25, 30, 40, 50}; /* [1e3 kg/m] */
#define X NAN /* an empty cell */

typedef struct {
  double L;          /* span class [m]: L <= span < the next class */
  double z[2];       /* the two tabulated dampings [%] (z[1] = NAN: one) */
  double v[2][NM];   /* (v/n0)_lim [m] per damping and mass column */
} annexf_row;

static const annexf_row F1[] = {
    {5, {2, 4}, {{1.71, 1.78, 1.88, 1.88, 1.93, 1.93, 2.13, 2.13, 3.08, 3.08, 3.54, 3.59},
                 {1.71, 1.83, 1.93, 1.93, 2.13, 2.24, 3.03, 3.08, 3.38, 3.54, 4.31, 4.31}}},
    {7.5, {2, 4}, {{1.94, 2.08, 2.64, 2.64, 2.77, 2.77, 3.06, 5.00, 5.14, 5.20, 5.35, 5.42},
                   {2.15, 2.64, 2.77, 2.98, 4.93, 5.00, 5.14, 5.21, 5.35, 5.62, 6.39, 6.53}}},
    {10, {1, 2}, {{2.40, 2.50, 2.50, 2.50, 2.71, 6.15, 6.25, 6.36, 6.36, 6.45, 6.45, 6.57},
                  {2.50, 2.71, 2.71, 5.83, 6.15, 6.25, 6.36, 6.36, 6.45, 6.45, 7.19, 7.29}}},
    {12.5, {1, 2}, {{2.50, 2.50, 3.58, 3.58, 5.24, 5.24, 5.36, 5.36, 7.86, 9.14, 9.14, 9.14},
                    {3.45, 5.12, 5.24, 5.24, 5.36, 5.36, 7.86, 8.22, 9.53, 9.76, 10.36, 10.48}}},
    {15, {1, 2}, {{3.00, 5.33, 5.33, 5.33, 6.33, 6.33, 6.50, 6.50, 6.50, 7.80, 7.80, 7.80},
                  {5.33, 5.33, 6.33, 6.33, 6.50, 6.50, 10.17, 10.33, 10.33, 10.50, 10.67, 12.40}}},
    {17.5, {1, X}, {{3.50, 6.33, 6.33, 6.33, 6.50, 6.50, 7.17, 7.17, 10.67, 12.80, 12.80, 12.80}}},
    {20, {1, X}, {{5.21, 5.21, 5.42, 7.08, 7.50, 7.50, 13.54, 13.54, 13.96, 14.17, 14.38, 14.38}}},
    {25, {1, X}, {{6.25, 6.46, 6.46, 10.21, 10.21, 10.21, 10.63, 10.63, 12.75, 12.75, 12.75, 12.75}}},
    {30, {1, X}, {{X, X, X, 10.56, 18.33, 18.33, 18.61, 18.61, 18.89, 19.17, 19.17, 19.17}}},
    {40, {1, X}, {{X, X, X, 14.73, 15.00, 15.56, 15.56, 15.83, 18.33, 18.33, 18.33, 18.33}}},
};

static const annexf_row F2[] = {
    {5, {2, 4}, {{1.78, 1.88, 1.93, 1.93, 2.13, 2.13, 3.08, 3.08, 3.44, 3.54, 3.59, 4.13},
                 {1.88, 1.93, 2.13, 2.13, 3.08, 3.13, 3.44, 3.54, 3.59, 4.31, 4.31, 4.31}}},
    {7.5, {2, 4}, {{2.08, 2.64, 2.78, 2.78, 3.06, 5.07, 5.21, 5.21, 5.28, 5.35, 6.33, 6.33},
                   {2.64, 2.98, 4.86, 4.93, 5.14, 5.21, 5.35, 5.42, 6.32, 6.46, 6.67, 6.67}}},
    {10, {1, 2}, {{2.50, 2.50, 2.71, 6.15, 6.25, 6.36, 6.36, 6.46, 6.46, 6.46, 7.19, 7.19},
                  {2.71, 5.83, 6.15, 6.15, 6.36, 6.46, 6.46, 6.46, 7.19, 7.19, 7.75, 7.75}}},
    {12.5, {1, 2}, {{2.50, 3.58, 5.24, 5.24, 5.36, 5.36, 7.86, 8.33, 9.14, 9.14, 9.14, 9.14},
                    {5.12, 5.24, 5.36, 5.36, 7.86, 8.22, 9.53, 9.64, 10.36, 10.36, 10.48, 10.48}}},
    {15, {1, 2}, {{5.33, 5.33, 6.33, 6.33, 6.50, 6.50, 6.50, 7.80, 7.80, 7.80, 7.80, 7.80},
                  {5.33, 6.33, 6.50, 6.50, 10.33, 10.33, 10.50, 10.50, 10.67, 10.67, 12.40, 12.40}}},
    {17.5, {1, X}, {{6.33, 6.33, 6.50, 6.50, 7.17, 10.67, 10.67, 12.80, 12.80, 12.80, 12.80, 12.80}}},
    {20, {1, X}, {{5.21, 7.08, 7.50, 7.50, 13.54, 13.75, 13.96, 14.17, 14.38, 14.38, 14.38, 14.38}}},
    {25, {1, X}, {{6.46, 10.20, 10.42, 10.42, 10.63, 10.63, 12.75, 12.75, 12.75, 12.75, 12.75, 12.75}}},
    {30, {1, X}, {{X, X, X, 18.33, 18.61, 18.89, 18.89, 19.17, 19.17, 19.17, 19.17, 19.17}}},
    {40, {1, X}, {{X, X, X, 15.00, 15.56, 15.83, 18.33, 18.33, 18.33, 18.33, 18.33, 18.33}}},
};

double bl_en_annex_f_lim(double L, double m_kg_m, double zeta_pct, double a_lim, bl_en_annex_f_cell *cell) {
  const annexf_row *T = a_lim >= 5.0 ? F2 : F1;
  const int nr = (int)(sizeof F1 / sizeof *F1);
  const double m = m_kg_m / 1e3;
  if (cell) *cell = (bl_en_annex_f_cell){a_lim >= 5.0 ? 2 : 1, NAN, NAN, NAN};
  if (!(L >= T[0].L) || !(m >= MASS_T[0]) || !isfinite(zeta_pct)) return NAN;
  int i = nr - 1, j = NM - 1;
  while (i > 0 && L < T[i].L) i--;
  while (j > 0 && m < MASS_T[j]) j--;
  int k = -1;
  for (int q = 0; q < 2; q++)
    if (!isnan(T[i].z[q]) && T[i].z[q] <= zeta_pct + 1e-9) k = q; /* the largest tabulated damping <= zeta */
  if (k < 0) return NAN;
  if (cell) cell->L = T[i].L, cell->zeta = T[i].z[k], cell->m = MASS_T[j] * 1e3;
  return T[i].v[k][j];
}
