/* montecarlo_stats.c - statistics of a response quantity over irregularity
 * realisations: mean, sample standard deviation, fractiles, extremes.
 *
 * The fractile rule is Hyndman & Fan's type 7 (linear interpolation between
 * order statistics, h = (n - 1) p), the default of R and NumPy, because it
 * is the one an engineer checking our numbers in a spreadsheet or a script
 * most likely uses.  It returns the sample minimum at p = 0 and the maximum
 * at p = 1 and is monotone in p.  With 20 seeds the 95 % fractile lies
 * between the 19th and 20th largest values of the sample. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/montecarlo.h"

int bl_mc_fractile_seeds_needed(double fractile_pct) {
  const double p = fractile_pct / 100;
  if (!(p > 0.5 && p < 1)) return 0;
  const double need = ceil((2 - p) / (1 - p) - 1e-9);
  return need > 1e9 ? 1000000000 : (int)need;
}

double bl_quantile_type7(const double *sorted, int n, double p) {
  if (n <= 0) return NAN;
  if (n == 1 || p <= 0.0) return sorted[0];
  if (p >= 1.0) return sorted[n - 1];
  double h = (n - 1) * p;
  int j = (int)floor(h);
  if (j >= n - 1) return sorted[n - 1];
  double frac = h - j;
  /* written as a convex combination so that equal neighbours give exactly
   * that value (no rounding drift away from a tie) */
  return frac == 0.0 ? sorted[j] : (1.0 - frac) * sorted[j] + frac * sorted[j + 1];
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int bl_mc_sample_stats(const double *x, int n, const double *fractiles_pct, int nfrac,
                       double *work, bl_mc_stat *out, bl_error *err) {
  if (n < 2)
    return bl_error_set(err, BL_EINVAL,
                        "statistics over %d realisation(s): the sample standard deviation needs "
                        "at least 2 seeds", n);
  if (nfrac < 0 || nfrac > BL_MC_MAX_FRACTILES)
    return bl_error_set(err, BL_EINVAL, "%d fractiles asked for; allowed 0..%d", nfrac,
                        BL_MC_MAX_FRACTILES);
  for (int k = 0; k < nfrac; k++)
    if (!(fractiles_pct[k] >= 0.0 && fractiles_pct[k] <= 100.0))
      return bl_error_set(err, BL_EINVAL, "fractile %g %%: allowed 0..100 %%", fractiles_pct[k]);
  double sum = 0.0;
  for (int i = 0; i < n; i++) {
    if (!isfinite(x[i]))
      return bl_error_set(err, BL_ENUM, "non-finite value in realisation %d of %d", i + 1, n);
    sum += x[i];
  }
  memset(out, 0, sizeof *out);
  out->mean = sum / n;
  /* two-pass: the squared deviations from the mean, not sum x^2 - n mean^2,
   * which cancels catastrophically when the spread is small against the mean */
  double ss = 0.0;
  for (int i = 0; i < n; i++) {
    double d = x[i] - out->mean;
    ss += d * d;
  }
  out->std = sqrt(ss / (n - 1));
  memcpy(work, x, (size_t)n * sizeof *work);
  qsort(work, (size_t)n, sizeof *work, cmp_double);
  out->min = work[0];
  out->max = work[n - 1];
  for (int k = 0; k < nfrac; k++) out->q[k] = bl_quantile_type7(work, n, fractiles_pct[k] / 100.0);
  return 0;
}

int bl_mc_compute_stats(bl_mc_result *r, const double *fractiles_pct, int nfrac, bl_error *err) {
  if (nfrac < 0 || nfrac > BL_MC_MAX_FRACTILES)
    return bl_error_set(err, BL_EINVAL, "%d fractiles asked for; allowed 0..%d", nfrac,
                        BL_MC_MAX_FRACTILES);
  if (r->nseeds < 2)
    return bl_error_set(err, BL_EINVAL,
                        "%d seed(s): statistics over realisations need at least 2 seeds", r->nseeds);
  long total = (long)r->nsets * r->nseeds * r->nspeeds;
  for (long i = 0; i < total; i++)
    if (!r->rows[i].done)
      return bl_error_set(err, BL_EINVAL, "statistics asked for with work item %ld not computed", i);
  size_t ns = (size_t)r->nsets * (size_t)r->nspeeds * BL_QTY_N;
  bl_mc_stat *st = calloc(ns, sizeof *st);
  double *x = malloc(2 * (size_t)r->nseeds * sizeof *x);
  if (!st || !x) {
    free(st);
    free(x);
    return bl_error_set(err, BL_ENOMEM, "out of memory for the statistics of %d seeds", r->nseeds);
  }
  int rc = 0;
  for (int set = 0; set < r->nsets && !rc; set++)
    for (int v = 0; v < r->nspeeds && !rc; v++)
      for (int q = 0; q < BL_QTY_N && !rc; q++) {
        for (int k = 0; k < r->nseeds; k++)
          x[k] = r->rows[((long)set * r->nseeds + k) * r->nspeeds + v].pk[q].value;
        rc = bl_mc_sample_stats(x, r->nseeds, fractiles_pct, nfrac, x + r->nseeds,
                                &st[((size_t)set * r->nspeeds + v) * BL_QTY_N + q], err);
        if (rc)
          bl_error_prefix(err, "%s at v = %g m/s: ", bl_quantity_get((bl_quantity)q)->name,
                          r->rows[(long)set * r->nseeds * r->nspeeds + v].v);
      }
  free(x);
  if (rc) {
    free(st);
    return rc;
  }
  free(r->stats);
  r->stats = st;
  r->nfrac = nfrac;
  for (int k = 0; k < nfrac; k++) r->fractiles_pct[k] = fractiles_pct[k];
  return 0;
}

const bl_mc_stat *bl_mc_stat_at(const bl_mc_result *r, int set, int speed, int q) {
  if (!r->stats) return NULL;
  return &r->stats[((size_t)set * r->nspeeds + speed) * BL_QTY_N + q];
}
