/* en1991_precheck.c - EN 1991-2:2003 6.4.4, Figures 6.9 and 6.10: is a
 * dynamic analysis required?  See include/ballast/en1991_precheck.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "ballast/en1991_precheck.h"

/* EN 1991-2:2003 6.4.4, Figure 6.10 */
int bl_en_n0_limits(double L, double *lo, double *hi) {
  if (!(L >= 4.0 && L <= 100.0)) {
    *lo = *hi = NAN;
    return 0;
  }
  *hi = 94.76 * pow(L, -0.748);
  *lo = L <= 20.0 ? 80.0 / L : 23.58 * pow(L, -0.592);
  return 1;
}

#define SAY(...) snprintf(o->reason, sizeof o->reason, __VA_ARGS__)

/* EN 1991-2:2003 6.4.4, Figure 6.9 */
int bl_en_precheck_run(double V, double L, double n0, double nT, int continuous, bl_en_precheck *o, bl_error *err) {
  return bl_en_precheck_run_f(V, L, n0, nT, continuous, NAN, NAN, o, err);
}

int bl_en_precheck_run_f(double V, double L, double n0, double nT, int continuous, double m, double zeta,
                         bl_en_precheck *o, bl_error *err) {
  memset(o, 0, sizeof *o);
  if (!isfinite(V) || V <= 0)
    return bl_error_set(err, BL_EINVAL, "EN 1991-2 Figure 6.9 (pre-check): line speed V = %g km/h must be > 0 km/h",
                        V);
  if (!isfinite(L) || L <= 0)
    return bl_error_set(err, BL_EINVAL, "EN 1991-2 Figure 6.9 (pre-check): span L = %g m must be > 0 m", L);
  if (!isfinite(n0) || n0 <= 0)
    return bl_error_set(err, BL_EINVAL, "EN 1991-2 Figure 6.9 (pre-check): n0 = %g Hz must be > 0 Hz", n0);
  o->limits_defined = bl_en_n0_limits(L, &o->n0_lower, &o->n0_upper);
  o->dynamic_required = 1;
  if (V > 200.0) {
    SAY("V = %g km/h > 200 km/h (EN 1991-2 6.4.4, Figure 6.9)", V);
    return 0;
  }
  if (!o->limits_defined) {
    SAY("L = %g m is outside 4 m .. 100 m, where Figure 6.10 gives no n0 limits: dynamic analysis required "
        "(EN 1991-2 6.4.4, Figure 6.9)", L);
    return 0;
  }
  if (n0 < o->n0_lower || n0 > o->n0_upper) {
    SAY("V = %g km/h <= 200 km/h but n0 = %.3f Hz is outside the limits %.3f .. %.3f Hz of Figure 6.10 for "
        "L = %g m (EN 1991-2 6.4.4)", V, n0, o->n0_lower, o->n0_upper, L);
    return 0;
  }
  if (continuous) {
    o->dynamic_required = 0;
    SAY("V = %g km/h <= 200 km/h, continuous structure, n0 = %.3f Hz within %.3f .. %.3f Hz (Figure 6.10): static "
        "analysis with Phi (EN 1991-2 6.4.4, Figure 6.9, note 5 to be checked)", V, n0, o->n0_lower, o->n0_upper);
    return 0;
  }
  if (L >= 40.0) {
    o->dynamic_required = 0;
    SAY("V = %g km/h <= 200 km/h, simple structure with L = %g m >= 40 m, n0 = %.3f Hz within %.3f .. %.3f Hz "
        "(Figure 6.10): static analysis with Phi (EN 1991-2 6.4.4, Figure 6.9)", V, L, n0, o->n0_lower,
        o->n0_upper);
    return 0;
  }
  if (isfinite(nT) && nT > 1.2 * n0) {
    bl_en_annex_f_cell c;
    const double lim = bl_en_annex_f_lim(L, m, zeta, 3.5, &c), r = V / 3.6 / n0;
    if (isnan(lim)) {
      SAY("V = %g km/h <= 200 km/h, L = %g m < 40 m, n0 within Figure 6.10, nT = %.3f Hz > 1.2 n0: Figure 6.9 "
          "leads to Annex F, but m = %g kg/m, zeta = %g %% are not given or outside Table F.1: dynamic analysis "
          "required (safe side)", V, L, nT, m, zeta);
      return 0;
    }
    o->dynamic_required = r > lim;
    SAY("V = %g km/h <= 200 km/h, L = %g m < 40 m, n0 within Figure 6.10, nT = %.3f Hz > 1.2 n0: Annex F, v/n0 = "
        "%.3f m %s (v/n0)_lim = %.2f m (Table F.1, span class %g m, zeta %g %%, m >= %g kg/m): dynamic analysis "
        "%s", V, L, nT, r, r > lim ? ">" : "<=", lim, c.L, c.zeta, c.m,
        r > lim ? "required" : "not required if Annex F's conditions hold (simply supported, carefully "
                               "maintained track: Phi2, alpha >= 1, axle loads spread over >= 2.5 m)");
    return 0;
  }
  SAY("V = %g km/h <= 200 km/h, L = %g m < 40 m, n0 within Figure 6.10, %s: dynamic analysis required "
      "(EN 1991-2 6.4.4, Figure 6.9)", V, L,
      isfinite(nT) ? "nT <= 1.2 n0" : "torsional frequency nT unknown (beam model; taken as nT <= 1.2 n0)");
  return 0;
}
