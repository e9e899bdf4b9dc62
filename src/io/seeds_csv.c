/* seeds_csv.c - the CSV files of `ballast spectrum --seeds` (Monte Carlo
 * over irregularity seeds): the statistics per speed and every seed's
 * spectrum; columns in share/doc/cluster.md.  Written through an atomic
 * file (temporary name, renamed on success). */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>

#include "atomic_file.h"
#include "ballast/output.h"
#include "ballast/response.h"

static void quantity_label(int q, const bl_mc_setinfo *set, char *buf, size_t len) {
  char filt[48];
  bl_quantity_label((bl_quantity)q, bl_filter_name_or(set->filtered, set->cutoff_Hz, filt, sizeof filt), buf, len);
}

int bl_write_seeds_stats_csv(const char *path, const bl_mc_result *r, const bl_mc_stat *st,
                             const int *complete, bl_error *err) {
  bl_afile a;
  int rc = bl_afile_open(&a, path, err);
  if (rc) return rc;
  FILE *f = a.f;
  fputs("v [m/s]", f);
  for (int q = 0; q < BL_QTY_N; q++) {
    char name[64];
    const char *u = bl_quantity_get((bl_quantity)q)->unit;
    quantity_label(q, &r->sets[0], name, sizeof name);
    fprintf(f, ",mean(%s) [%s],std(%s) [%s]", name, u, name, u);
    for (int k = 0; k < r->nfrac; k++) fprintf(f, ",p%g(%s) [%s]", r->fractiles_pct[k], name, u);
    fprintf(f, ",min(%s) [%s],max(%s) [%s]", name, u, name, u);
  }
  fputs(",seeds\n", f);
  for (int v = 0; v < r->nspeeds; v++) {
    if (!complete[v]) continue;
    fprintf(f, "%.12g", r->rows[v].v);
    for (int q = 0; q < BL_QTY_N; q++) {
      const bl_mc_stat *s = &st[v * BL_QTY_N + q];
      fprintf(f, ",%.12g,%.12g", s->mean, s->std);
      for (int k = 0; k < r->nfrac; k++) fprintf(f, ",%.12g", s->q[k]);
      fprintf(f, ",%.12g,%.12g", s->min, s->max);
    }
    fprintf(f, ",%d\n", r->nseeds);
  }
  return bl_afile_commit(&a, err);
}

static void peak_header(FILE *f, const char *name, const char *unit) {
  fprintf(f, ",%s [%s],x(%s) [m],t(%s) [s]", name, unit, name, name);
}

int bl_write_seeds_per_seed_csv(const char *path, const bl_mc_result *r, const uint64_t *seeds,
                                bl_error *err) {
  bl_afile a;
  int rc = bl_afile_open(&a, path, err);
  if (rc) return rc;
  FILE *f = a.f;
  fputs("seed,v [m/s]", f);
  for (int q = 0; q < BL_QTY_N; q++) {
    char name[64];
    quantity_label(q, &r->sets[0], name, sizeof name);
    peak_header(f, name, bl_quantity_get((bl_quantity)q)->unit);
  }
  fputc('\n', f);
  for (int k = 0; k < r->nseeds; k++) {
    const bl_spectrum_row *rows = bl_mc_spectrum_rows(r, 0, k);
    for (int v = 0; v < r->nspeeds; v++) {
      const bl_spectrum_row *row = &rows[v];
      if (!row->done) continue;
      const bl_peak *pk = row->pk;
      for (int q = 0; q < BL_QTY_N; q++)
        if (!isfinite(pk[q].value) || !isfinite(pk[q].x) || !isfinite(pk[q].t)) {
          bl_afile_abort(&a);
          return bl_error_set(err, BL_ENUM, "%s: non-finite peak for seed %" PRIu64
                              " at v = %g m/s; nothing written", path, seeds[k], row->v);
        }
      fprintf(f, "%" PRIu64 ",%.12g", seeds[k], row->v);
      for (int q = 0; q < BL_QTY_N; q++) fprintf(f, ",%.12g,%.12g,%.12g", pk[q].value, pk[q].x, pk[q].t);
      fputc('\n', f);
    }
  }
  return bl_afile_commit(&a, err);
}

