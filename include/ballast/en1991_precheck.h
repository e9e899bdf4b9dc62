/* en1991_precheck.h - whether EN 1991-2:2003 requires a dynamic analysis
 * (6.4.4, the flow chart of Figure 6.9 and the limits of the fundamental
 * frequency n0 of Figure 6.10), and why.  Tested against hand values in
 * tests/test_en1991_factors.c; sources in share/doc/check.md.
 *
 * Figure 6.10 (4 m <= L <= 100 m; L the span, L_Phi for continuous beams):
 *   upper limit n0 = 94.76 L^-0.748,
 *   lower limit n0 = 80 / L for 4 m <= L <= 20 m, 23.58 L^-0.592 for
 *   20 m < L <= 100 m.
 * Figure 6.9, as coded here for a bridge the check models:
 *   V > 200 km/h                              -> dynamic analysis required;
 *   n0 outside the limits (or L outside 4..100 m, where the figure gives
 *   none)                                     -> required;
 *   continuous structure                      -> not required (static with Phi);
 *   simply supported, L >= 40 m               -> not required (static with Phi);
 *   nT > 1.2 n0 (torsional frequency known)   -> Annex F: v/n0 (v = V/3.6)
 *     against (v/n0)_lim of Table F.1 (bl_en_annex_f_lim; the mass per
 *     length and damping given) -> not required when below, subject to
 *     the validity conditions of Annex F, which the reason names; without
 *     mass and damping, or outside the table: required (safe side);
 *   otherwise (nT <= 1.2 n0 or nT unknown)     -> required. */
#ifndef BALLAST_EN1991_PRECHECK_H
#define BALLAST_EN1991_PRECHECK_H

#include <stddef.h>
#include "ballast/error.h"

typedef struct bl_en_precheck {
  int dynamic_required;     /* 1 required, 0 not required */
  int limits_defined;       /* 1 when 4 m <= L <= 100 m (Figure 6.10) */
  double n0_lower, n0_upper;/* Figure 6.10 limits [Hz] (NaN when not defined) */
  char reason[512];
} bl_en_precheck;

/* the cell of Annex F a limit was read from */
typedef struct bl_en_annex_f_cell {
  int table;               /* 1: F.1 (3.5 m/s^2), 2: F.2 (5.0 m/s^2) */
  double L, zeta, m;       /* span class [m], tabulated damping [%], mass column [kg/m] (NaN: none) */
} bl_en_annex_f_cell;

/* EN 1991-2:2003 Annex F (en1991_annexf.c): (v/n0)_lim [m] for span L [m],
 * mass per length m [kg/m], damping zeta [%], acceleration limit a_lim
 * [m/s^2] (< 5: Table F.1, >= 5: F.2); NaN outside the tables.  cell may
 * be NULL. */
double bl_en_annex_f_lim(double L_m, double m_kg_m, double zeta_pct, double a_lim, bl_en_annex_f_cell *cell);

/* Figure 6.10 limits at span L [m]; returns 1 when defined (4 <= L <= 100),
 * 0 otherwise (then NaN). */
int bl_en_n0_limits(double L_m, double *n0_lower, double *n0_upper);

/* Figure 6.9 for line speed V [km/h], span (or L_Phi) L [m], fundamental
 * frequency n0 [Hz], torsional frequency nT [Hz] (NaN: unknown, as for the
 * beam model), continuous (0: simply supported).  Refused: V, L, n0 not
 * positive finite. */
int bl_en_precheck_run(double V_kmh, double L_m, double n0_hz, double nT_hz, int continuous, bl_en_precheck *out,
                       bl_error *err);
/* the same with the mass per length m [kg/m] and damping zeta [%] for the
 * Annex F branch (NaN: not given, the branch answers "required") */
int bl_en_precheck_run_f(double V_kmh, double L_m, double n0_hz, double nT_hz, int continuous, double m_kg_m,
                         double zeta_pct, bl_en_precheck *out, bl_error *err);

#endif
