/* validate.c - the whole-model check: the parameter checks of the data
 * layer and the solvers (bl_solver_check_model), and the warnings (suspicious but legal values)
 * that need the physics: the rail decay length, the step against the
 * acceleration cutoff, imported profiles, and the solver's own (its warn
 * operation: the RK4 stability margin, the FE mesh). */
#include <complex.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "ballast/rail.h"
#include "ballast/solver.h"
#include "ballast/spectrum.h"
#include "ballast/validate.h"

int bl_model_validate(const bl_model *m, bl_error *err, char *warn, size_t warn_len) {
  if (warn && warn_len) warn[0] = '\0';
  int rc = bl_solver_check_model(m, err);
  if (rc) return rc;
  /* warnings: suspicious but legal */
  double beta = bl_rail_beta(m);
  double decay = 2.0 * M_PI / beta;
  if (m->rail.L0 < decay)
    bl_warn_append(warn, warn_len,
          "rail.L0 = %g m is shorter than the rail's decay length 2 pi/beta = %.2f m: the artificial hinged ends "
          "may influence the response",
          m->rail.L0, decay);
  /* the highest frequency the results resolve: the acceleration filter cutoff */
  double fc = bl_response_freq_limit(m);
  if (m->solver.dt > 1.0 / (10.0 * fc))
    bl_warn_append(warn, warn_len,
          "solver.dt = %g s is coarse for the acceleration cutoff %.1f Hz: fewer than 10 steps per period "
          "(peaks may not be converged; check with `ballast converge`)",
          m->solver.dt, fc);
  bl_solver_warn(m, warn, warn_len); /* the solver's own: RK4 margin, FE mesh */
  if (m->irregularity.kind == BL_IRR_FILE && m->irregularity.file_n >= 2) {
    /* share/doc/model.md: imported profiles are used as given; one that is not flat
     * at A gives the axles a velocity jump at t = 0 */
    const double *x = m->irregularity.file_x, *r = m->irregularity.file_r;
    int n = m->irregularity.file_n, i = 0;
    double xa = -m->rail.L0, xd = bl_model_deck_length(m) + m->rail.L0, rA, slope;
    if (xa <= x[0] || xa >= x[n - 1]) { /* outside the data r is held constant */
      rA = xa <= x[0] ? r[0] : r[n - 1];
      slope = 0;
    } else {
      while (i + 2 < n && x[i + 1] < xa) i++;
      slope = (r[i + 1] - r[i]) / (x[i + 1] - x[i]);
      rA = r[i] + slope * (xa - x[i]);
    }
    if (fabs(rA) > 1e-6 || fabs(slope) > 1e-5)
      bl_warn_append(warn, warn_len,
            "irregularity.file = \"%s\" is not flat at A (x = %g m): r = %.3g m, r' = %.3g; the axles get a "
            "velocity jump at t = 0 (imported profiles are used as given)",
            m->irregularity.file, xa, rA, slope);
    if (x[0] > xa || x[n - 1] < xd)
      bl_warn_append(warn, warn_len,
            "irregularity.file = \"%s\" covers x = %g .. %g m, not the whole track %g .. %g m: outside the "
            "data r is held constant, so its slope jumps at the data ends",
            m->irregularity.file, x[0], x[n - 1], xa, xd);
  }
  return 0;
}

