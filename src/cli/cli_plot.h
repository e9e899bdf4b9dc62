/* cli_plot.h - spectrum and history plots of the command line (gnuplot). */
#ifndef BALLAST_CLI_PLOT_H
#define BALLAST_CLI_PLOT_H

#include "ballast/ballast.h"
#include "ballast/info.h"
#include "cli_common.h"

/* --markers coupled|rigid|none of the spectrum plots. */
#define CLI_OPT_MARKERS                                                                           \
  {"markers", "WHICH", "resonance-speed markers v_i = d_c f1/i (eq. 45) in plots: coupled (f1 of the "  \
                       "track-bridge system, as `ballast modes`; default), rigid (bridge alone, eq. 46, "  \
                       "as in the paper) or none", 0}
/* The --markers value (default coupled); 2 after a message for a bad one. */
int cli_markers(const cli_args *a, bl_res_basis *out);
/* The resonance speeds of model m solved with approach ap for the markers;
 * on failure a warning and no markers (the plot is still drawn). */
void cli_resonance(const bl_model *m, bl_approach ap, bl_res_basis b, bl_resonance *out);

/* --quantity: a name or alias of the quantity table (response.h; NULL: disp).
 * Accelerations plot the filtered one (the quantity EN 1990 A2 limits), with
 * the raw one beside it for a single spectrum. */
int cli_parse_quantity(const char *s, bl_quantity *q);

/* Plot n spectra (labels[i] for the legend) of one quantity, with markers
 * at the resonance speeds of eq. (45), the peak marked with its value and,
 * for accelerations, the 3.5 m/s^2 line (raw and filtered of one spectrum
 * as one curve when they coincide).  kmh: speed axis in km/h.  png: file name or NULL; dumb: text plot on stdout.  Returns 0 or
 * an exit status after printing one line. */
int cli_plot_spectra(const char *title, const bl_spectrum *const *sp, const char *const *labels,
                     int n, bl_quantity q, const bl_resonance *res, const char *png, int dumb, int kmh);
/* Vertical markers at the resonance speeds v_i = d_c f1 / i of eq. (45),
 * i = 1..4, labelled "v3 = 56.1 m/s", x in the speed unit scale (1: m/s,
 * 3.6: km/h), and the legend entry naming f1 into key.  res may be NULL.
 * Returns the count (at most max). */
int cli_resonance_marks(const bl_resonance *res, double scale, double *x, char (*text)[32], const char **labels,
                        int max, char *key, size_t keylen);
/* The plotted value of a row: plot_scale x the peak (max |w_b| or |w_b,rel|
 * in mm, max |a_b| in m/s^2). */
double cli_row_value(const bl_spectrum_row *row, bl_quantity q);

#endif
