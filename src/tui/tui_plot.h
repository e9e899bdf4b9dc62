/* tui_plot.h - the plot pane's content: a bl_plot of the visible runs for
 * the chosen quantity, with resonance-speed markers (eq. 45, from
 * the coupled f1) and the 3.5 m/s^2 line (EN 1990 A2 ballasted-deck limit),
 * rendered by gnuplot's dumb terminal at the pane's size.  No curses. */
#ifndef BALLAST_TUI_PLOT_H
#define BALLAST_TUI_PLOT_H

#include <stddef.h>
#include "ballast/info.h"
#include "ballast/plot.h"
#include "tui_runs.h"

/* The quantities are the rows of the quantity table (bl_quantity,
 * response.h); the view key cycles them in its order.  A crossing shows the
 * midspan history of the same quantity. */
const char *tui_quantity_name(bl_quantity q);
/* Axis label with symbol and unit into buf: "max |w_b| [mm]" (spectrum) or
 * "w_b(L/2, t) [mm]" (crossing); returns buf. */
const char *tui_quantity_axis(bl_quantity q, int crossing, char *buf, size_t len);

#define TUI_PLOT_SERIES 16
#define TUI_PLOT_MARKS 8

typedef struct tui_plotdata {
  bl_plot plot;
  bl_series series[TUI_PLOT_SERIES];
  double *xy[TUI_PLOT_SERIES][2];   /* owned x and y of each series */
  double marks[TUI_PLOT_MARKS];
  const char *mark_labels[TUI_PLOT_MARKS];
  char mark_text[TUI_PLOT_MARKS][32];
  char mark_key[160];               /* legend entry of the markers (PNG export) */
  char title[160], ylabel[64];
} tui_plotdata;

/* Build the plot of runs[0..n) (all of one kind) for q.  v_res (may be
 * NULL) gives the four resonance speeds of the first mode, eq. (45), that
 * spectrum plots mark.
 * width, height: characters (dumb) or pixels (png).  0 or BL_ENOMEM. */
int tui_plot_build(tui_plotdata *pd, const tui_run *const *runs, int n, bl_quantity q,
                   const double *v_res, int width, int height, bl_error *err);
void tui_plot_free(tui_plotdata *pd);

/* Render into buf (NUL-terminated lines) with gnuplot dumb, through the
 * long-lived session s when given (NULL: a gnuplot per call). */
int tui_plot_text(const tui_plotdata *pd, bl_plot_session *s, char *buf, size_t len, bl_error *err);

#endif
