/* tui_plot.c - series of the visible runs for the plot pane and exports. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tui_plot.h"

/* EN 1990 Annex A2 (A2.4.4.2.1): peak deck acceleration limit for
 * ballasted track, drawn in the acceleration views. */
#define TUI_ACCEL_LIMIT 3.5

const char *tui_quantity_name(bl_quantity q) {
  const bl_quantity_info *qi = bl_quantity_get(q);
  return qi ? qi->words : "?";
}

const char *tui_quantity_axis(bl_quantity q, int crossing, char *buf, size_t len) {
  const bl_quantity_info *qi = bl_quantity_get(q);
  if (!qi) snprintf(buf, len, "?");
  else if (crossing) snprintf(buf, len, "%s(L/2, t)%s [%s]", qi->symbol, qi->note, qi->plot_unit);
  else snprintf(buf, len, "max |%s|%s [%s]", qi->symbol, qi->note, qi->plot_unit);
  return buf;
}

static double row_value(const bl_spectrum_row *row, bl_quantity q) {
  return bl_quantity_get(q)->plot_scale * row->pk[q].value;
}

/* The midspan history of a crossing (the workbench keeps w, a at 0, L/2, L
 * and the filtered a at L/2) in the plot unit of q. */
static double trace_value(const tui_run *r, long k, bl_quantity q) {
  const double *w = r->w3 + 3 * k, *a = r->a3 + 3 * k;
  double v;
  switch (q) {
  case BL_QTY_DISP: v = w[1]; break;
  case BL_QTY_ACC_FILTERED: v = r->af_mid[k]; break;
  case BL_QTY_ACC: v = a[1]; break;
  /* eq. (49) at midspan: deflection measured from the straight line
   * through the deflected ends */
  case BL_QTY_REL: v = w[1] - 0.5 * (w[0] + w[2]); break;
  default: return NAN; /* a quantity the workbench does not keep over time */
  }
  return bl_quantity_get(q)->plot_scale * v;
}

static double point_x(const tui_run *r, int hist, long k) { return hist ? r->t[k] : r->rows[k].v; }
static double point_y(const tui_run *r, int hist, long k, bl_quantity q) {
  return hist ? trace_value(r, k, q) : row_value(&r->rows[k], q);
}

void tui_plot_free(tui_plotdata *pd) {
  for (int i = 0; i < TUI_PLOT_SERIES; i++) free(pd->xy[i][0]), free(pd->xy[i][1]);
  memset(pd, 0, sizeof *pd);
}

int tui_plot_build(tui_plotdata *pd, const tui_run *const *runs, int n, bl_quantity q,
                   const double *v_res, int width, int height, bl_error *err) {
  memset(pd, 0, sizeof *pd);
  if (n > TUI_PLOT_SERIES) n = TUI_PLOT_SERIES;
  int hist = n > 0 && runs[0]->kind == TUI_RUN_HISTORY;
  double xmin = INFINITY, xmax = -INFINITY;
  int ns = 0;
  for (int i = 0; i < n; i++) {
    const tui_run *r = runs[i];
    long np = hist ? r->nt : r->nrows;
    if (np <= 0) continue;
    double *x = malloc(sizeof(double) * (size_t)np), *y = malloc(sizeof(double) * (size_t)np);
    if (!x || !y) {
      free(x), free(y);
      tui_plot_free(pd);
      return bl_error_set(err, BL_ENOMEM, "out of memory building the plot");
    }
    /* A chart w columns wide shows at most w distinct x positions: the
     * lowest and highest value of each of w bins (in x order) draw the
     * same picture, peaks included, and keep the data sent to gnuplot
     * small (gnuplot reads data blocks in time growing faster than their
     * length: a crossing's 10^4 samples would take most of a second). */
    long m = 0, bins = width > 0 && (hist || np > 2L * width) ? width : np;
    for (long b = 0; b < bins; b++) {
      long k0 = np * b / bins, k1 = np * (b + 1) / bins;
      if (k1 <= k0) continue;
      long lo = k0, hi = k0;
      for (long j = k0 + 1; j < k1; j++) {
        double v = point_y(r, hist, j, q);
        if (v < point_y(r, hist, lo, q)) lo = j;
        if (v > point_y(r, hist, hi, q)) hi = j;
      }
      long first = lo < hi ? lo : hi, second = lo < hi ? hi : lo;
      x[m] = point_x(r, hist, first), y[m] = point_y(r, hist, first, q), m++;
      if (second != first) x[m] = point_x(r, hist, second), y[m] = point_y(r, hist, second, q), m++;
    }
    for (long k = 0; k < m; k++) xmin = fmin(xmin, x[k]), xmax = fmax(xmax, x[k]);
    pd->xy[ns][0] = x, pd->xy[ns][1] = y;
    pd->series[ns] = (bl_series){.label = r->label, .n = (int)m, .x = x, .y = y};
    ns++;
  }
  pd->plot.nseries = ns;
  pd->plot.series = pd->series;
  int accel = (bl_quantity_get(q)->flags & BL_QTY_ACCEL) != 0;
  if (hist) {
    snprintf(pd->title, sizeof pd->title, "midspan %s", tui_quantity_name(q));
    pd->plot.xlabel = "t [s]";
  } else {
    snprintf(pd->title, sizeof pd->title, "max %s", tui_quantity_name(q));
    pd->plot.xlabel = "v [m/s]";
  }
  snprintf(pd->ylabel, sizeof pd->ylabel, "[%s]", bl_quantity_get(q)->plot_unit);
  pd->plot.title = pd->title;
  pd->plot.ylabel = pd->ylabel;
  if (accel) {
    pd->plot.has_hline = 1;
    pd->plot.hline = TUI_ACCEL_LIMIT;
    pd->plot.hline_label = "3.5 m/s^2";
  }
  /* resonance speeds of the first mode, eq. (45): v_i = f_1 d_c / i */
  if (!hist && v_res && ns > 0) {
    int nm = 0;
    for (int i = 0; i < 4 && nm < TUI_PLOT_MARKS; i++) {
      double v = v_res[i];
      if (!(isfinite(v) && v >= xmin && v <= xmax)) continue;
      pd->marks[nm] = v;
      snprintf(pd->mark_text[nm], sizeof pd->mark_text[nm], "v%d", i + 1);
      pd->mark_labels[nm] = pd->mark_text[nm];
      nm++;
    }
    pd->plot.nvmarks = nm;
    pd->plot.vmarks = pd->marks;
    pd->plot.vmark_labels = pd->mark_labels;
  }
  pd->plot.width = width;
  pd->plot.height = height;
  return 0;
}

int tui_plot_text(const tui_plotdata *pd, bl_plot_session *s, char *buf, size_t len, bl_error *err) {
  return s ? bl_plot_session_dumb(s, &pd->plot, buf, len, err) : bl_plot_dumb(&pd->plot, buf, len, err);
}
