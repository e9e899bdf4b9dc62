/* kx_rule.c - per-speed equivalent-linear ballast kx from a tabulated kx(w_b0)
 * regression by fixed-point iteration (kx_rule.h; Koenig & Adam 2024,
 * eqs. (47), (48) through the regression plugin). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/kx_rule.h"
#include "ballast/solver.h"

int bl_kx_rule_init(bl_kx_rule *r, const char *name, int n, int with_cx, bl_error *err) {
  memset(r, 0, sizeof *r);
  if (n < 2) return bl_error_set(err, BL_EINVAL, "kx rule '%s': %d nodes, at least 2 needed", name, n);
  snprintf(r->name, sizeof r->name, "%s", name ? name : "");
  r->ln_w = calloc((size_t)n, sizeof(double));
  r->kx = calloc((size_t)n, sizeof(double));
  if (with_cx) r->cx = calloc((size_t)n, sizeof(double));
  if (!r->ln_w || !r->kx || (with_cx && !r->cx)) {
    bl_kx_rule_free(r);
    return bl_error_set(err, BL_ENOMEM, "out of memory (kx rule)");
  }
  r->n = n;
  return 0;
}

void bl_kx_rule_free(bl_kx_rule *r) {
  if (!r) return;
  free(r->ln_w), free(r->kx), free(r->cx);
  memset(r, 0, sizeof *r);
}

int bl_kx_rule_eval(const bl_kx_rule *r, double w, double *kx, double *cx, bl_error *err) {
  double lw = w > 0 ? log(w) : -INFINITY;
  if (!(lw >= r->ln_w[0] && lw <= r->ln_w[r->n - 1]))
    return bl_error_set(err, BL_EINVAL,
                        "kx rule '%s': midspan deflection w_b0 = %.6g m is outside the range the regression "
                        "gives a kx for, %.6g .. %.6g m", r->name, w, exp(r->ln_w[0]), exp(r->ln_w[r->n - 1]));
  int lo = 0, hi = r->n - 1; /* bisection for the segment */
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (r->ln_w[mid] <= lw) lo = mid;
    else hi = mid;
  }
  double t = (lw - r->ln_w[lo]) / (r->ln_w[hi] - r->ln_w[lo]);
  /* t = 0 at a node gives the node's value exactly (a constant table gives the constant) */
  *kx = t == 0 ? r->kx[lo] : r->kx[lo] + t * (r->kx[hi] - r->kx[lo]);
  if (cx) *cx = !r->cx ? NAN : t == 0 ? r->cx[lo] : r->cx[lo] + t * (r->cx[hi] - r->cx[lo]);
  return 0;
}

void bl_kx_speeds_free(bl_kx_speeds *k) {
  if (!k) return;
  free(k->kx), free(k->cx), free(k->iter), free(k->converged);
  memset(k, 0, sizeof *k);
}

/* One speed with kx, cx (cx NAN: the model's): the row.  *s is the block's
 * solver: prepared on first use, then changed in place
 * (bl_solver_set_ballast_x, which gives the runs of a solver prepared with
 * these values bit for bit) when the solver provides it, else prepared anew. */
static int run_one(bl_model *mk, bl_approach a, bl_solver **s, double kx, double cx, double v,
                   const bl_spectrum_opts *o, bl_spectrum_row *row, bl_error *err) {
  if (!isfinite(cx)) cx = mk->ballast.cx;
  int rc = 0;
  if (*s && bl_solver_has_ballast_x(*s)) {
    rc = bl_solver_set_ballast_x(*s, kx, cx, err);
  } else {
    bl_solver_free(*s);
    *s = NULL;
    mk->ballast.kx = kx, mk->ballast.cx = cx;
    rc = bl_solver_new_approach(mk, a, s, err);
  }
  if (rc) return rc;
  bl_spectrum_opts so = *o;
  so.threads = 1, so.progress = NULL, so.progress_ctx = NULL;
  bl_spectrum sp;
  rc = bl_spectrum_run(*s, &v, 1, &so, &sp, err);
  if (!rc && sp.n == 1 && sp.rows[0].done) *row = sp.rows[0];
  else if (!rc) rc = bl_error_set(err, BL_ECANCEL, "cancelled");
  bl_spectrum_free(&sp);
  return rc;
}

int bl_spectrum_run_kx(const bl_model *m, bl_approach a, const bl_kx_rule *r, const double *speeds, int n,
                       const bl_spectrum_opts *o, const bl_spectrum *start, bl_spectrum *out, bl_kx_speeds *k,
                       bl_error *err) {
  memset(out, 0, sizeof *out);
  memset(k, 0, sizeof *k);
  if (!r || r->n < 2) return bl_error_set(err, BL_EINVAL, "kx rule: no table");
  const bl_solver_info *si = bl_solver_info_of(a);
  if (!si || !(si->flags & BL_SOLVER_BALLAST)) {
    char names[64];
    return bl_error_set(err, BL_EINVAL, "kx rule '%s': needs the track-bridge model (approach %s), not %s",
                        r->name, bl_solver_list_names(BL_SOLVER_BALLAST, " or ", names, sizeof names),
                        bl_approach_name(a));
  }
  if (start && start->n != n) return bl_error_set(err, BL_EINVAL, "kx rule: start spectrum of %d speeds, not %d", start->n, n);
  bl_spectrum_opts oo = o ? *o : (bl_spectrum_opts){0};
  int rc = 0;
  bl_spectrum own;
  memset(&own, 0, sizeof own);
  if (!start) { /* iteration 0: the model's kx */
    bl_solver *s = NULL;
    if ((rc = bl_solver_new_approach(m, a, &s, err))) return rc;
    bl_spectrum_opts s0 = oo;
    s0.progress = NULL;
    rc = bl_spectrum_run(s, speeds, n, &s0, &own, err);
    bl_solver_free(s);
    if (rc) {
      bl_spectrum_free(&own);
      return rc;
    }
    start = &own;
  }
  /* the result starts as a copy of the start spectrum's bookkeeping */
  out->rows = calloc((size_t)n + 1, sizeof *out->rows);
  k->kx = malloc(sizeof(double) * (size_t)(n + 1));
  k->cx = malloc(sizeof(double) * (size_t)(n + 1));
  k->iter = calloc((size_t)n + 1, sizeof(int));
  k->converged = calloc((size_t)n + 1, sizeof(int));
  if (!out->rows || !k->kx || !k->cx || !k->iter || !k->converged) {
    bl_spectrum_free(&own);
    bl_spectrum_free(out);
    bl_kx_speeds_free(k);
    return bl_error_set(err, BL_ENOMEM, "out of memory (kx rule)");
  }
  out->n = n, out->npoints = start->npoints, out->cutoff_Hz = start->cutoff_Hz;
  snprintf(out->solver, sizeof out->solver, "%s", start->solver);
  k->n = n;
  for (int i = 0; i < n; i++) out->rows[i].v = speeds[i], k->kx[i] = k->cx[i] = NAN;
  int threads = oo.threads > 0 ? oo.threads : omp_get_max_threads(), first_rc = 0, ndone = 0;
  int nblocks = (n + BL_KX_RULE_BLOCK - 1) / BL_KX_RULE_BLOCK;
  bl_error first_err;
  bl_error_clear(&first_err);
  /* blocks of BL_KX_RULE_BLOCK consecutive speeds, fixed by the speed list
   * alone: within a block the speeds run in order, each starting from the
   * kx extrapolated from the speeds before it, so the result does not
   * depend on the number of threads (kx_rule.h) */
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < nblocks; b++) {
    bl_error e;
    bl_error_clear(&e);
    bl_model mk;
    memset(&mk, 0, sizeof mk);
    int rcb = bl_model_copy(&mk, m, &e), nprev = 0;
    double kx_prev[2] = {NAN, NAN}; /* the block's last two speeds: R(w) of their accepted runs */
    bl_solver *s = NULL;
    for (int i = b * BL_KX_RULE_BLOCK; i < n && i < (b + 1) * BL_KX_RULE_BLOCK; i++) {
      int stop;
#pragma omp atomic read
      stop = first_rc;
      if (rcb || stop || (oo.cancel && *oo.cancel)) break;
      if (!start->rows[i].done) {
        nprev = 0;
        continue;
      }
      bl_spectrum_row row = start->rows[i];
      double kx = m->ballast.kx, cx = r->cx ? m->ballast.cx : NAN;
      double kp = NAN, Fp = NAN; /* the point before of F(kx) = R(w(kx)) - kx */
      int it = 0, conv = 0, rci = 0;
      double kbest = NAN;
      while (!rci) {
        double kn, cn;
        if ((rci = bl_kx_rule_eval(r, row.pk[BL_QTY_DISP].value, &kn, &cn, &e))) break;
        double F = kn - kx, dF = NAN;
        if (isfinite(Fp) && kx != kp) dF = (F - Fp) / (kx - kp);
        if (fabs(F) < BL_KX_RULE_TOL * fabs(kx)) {
          conv = 1, kbest = kn; /* R(w): closer to the fixed point than kx (a contraction) */
          break;
        }
        if (it == BL_KX_RULE_MAXIT) break;
        /* the secant step on F through the last two points; the plain
         * fixed-point step R(w) at the first run and when the slope is not
         * that of a contraction */
        double kx_next = kn;
        if (isfinite(dF) && dF < -BL_KX_RULE_SLOPE_MIN && dF > -1 / BL_KX_RULE_SLOPE_MIN) {
          double ks = kx - F / dF;
          if (isfinite(ks) && ks > 0) kx_next = ks;
        }
        /* the first run: at the kx of the speeds before (extrapolated
         * linearly from the two before, when both are in the block) */
        if (it == 0 && nprev > 0) {
          double ke = nprev > 1 ? 2 * kx_prev[0] - kx_prev[1] : kx_prev[0];
          kx_next = isfinite(ke) && ke > 0 ? ke : kx_prev[0];
        }
        kp = kx, Fp = F;
        kx = kx_next, cx = cn, it++;
        rci = run_one(&mk, a, &s, kx, cx, speeds[i], &oo, &row, &e);
      }
      if (rci) bl_error_prefix(&e, "v = %g m/s: ", speeds[i]);
      if (!rci && conv) kx_prev[1] = kx_prev[0], kx_prev[0] = kbest, nprev = nprev < 2 ? nprev + 1 : 2;
      else nprev = 0;
#pragma omp critical(bl_kx_rule)
      {
        if (!rci) {
          out->rows[i] = row;
          k->kx[i] = kx, k->cx[i] = cx, k->iter[i] = it, k->converged[i] = conv;
          k->nconverged += conv;
          ndone++;
          if (oo.progress) oo.progress(oo.progress_ctx, ndone, n);
        } else if (!first_rc) {
          first_rc = rci, first_err = e;
        }
      }
      if (rci) break;
    }
    if (rcb) {
#pragma omp critical(bl_kx_rule)
      if (!first_rc) first_rc = rcb, first_err = e;
    }
    bl_solver_free(s);
    bl_model_free(&mk);
  }
  out->ndone = ndone;
  bl_spectrum_free(&own);
  if (first_rc) {
    if (err) *err = first_err;
    return first_rc;
  }
  if (oo.cancel && *oo.cancel) return bl_error_set(err, BL_ECANCEL, "cancelled");
  return 0;
}
