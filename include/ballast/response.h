/* response.h - the response policy every front end shares: which
 * acceleration cutoff a run uses and whether it can be applied, the names
 * of the reported quantities, and the peaks of a history point by point.
 * A rule that decides a result lives here once, below the CLI, the Lua API
 * and the workbench that show it. */
#ifndef BALLAST_RESPONSE_H
#define BALLAST_RESPONSE_H

#include "ballast/bridge.h"
#include "ballast/error.h"
#include "ballast/filter.h"
#include "ballast/model.h"
#include "ballast/solver.h"

/* ---- acceleration cutoff ------------------------------------------------ */

/* The largest cutoff the zero-phase low-pass accepts, as a fraction of the
 * sampling rate 1/dt (below Nyquist 0.5/dt, where the bilinear design of
 * the 4th-order Butterworth still has its prewarped -3 dB point). */
#define BL_CUTOFF_MAX_FRACTION 0.45

/* EN 1991-2 6.4.6.5(3) cutoff max(30 Hz, 1.5 f1, f3) from the first and
 * third natural frequencies of bridge(-soil) modes, not counting the heavily
 * damped foundation modes (zeta > 0.2) of soil supports. */
double bl_en_cutoff_of_modes(const bl_bridge_modes *bm);
/* The cutoff of a run: requested_Hz when > 0 (a front end's option), else
 * solver.accel_cutoff when set (> 0), else the EN 1991-2 6.4.6.5(3)
 * frequency limit f_lim for its bridge.  0, or the error of the bridge
 * modes (out of memory) with *cutoff_Hz = 0.  The paper's cutoff: the
 * low-pass cutoff at f_lim itself, where the zero-phase filter halves a mode
 * (gain 0.5). */
int bl_response_cutoff_find(const bl_model *m, double requested_Hz, double *cutoff_Hz, bl_error *err);
/* The same without a request and without the error: solver.accel_cutoff
 * when set, else the frequency limit f_lim (not the EN rule's design
 * cutoff below it); 0 when the bridge modes fail (bl_response_cutoff_check
 * then refuses it). */
double bl_response_freq_limit(const bl_model *m);

/* Which low-pass the filtered accelerations get when no cutoff is asked for
 * and solver.accel_cutoff is 0 (share/doc/output-formats.md):
 *  EN     the check's (bl_check_lowpass, check.h): the design cutoff whose
 *         zero-phase gain at the frequency limit f_lim is 0.995, so every
 *         mode up to f_lim counts in full, as EN 1991-2 6.4.6.5(3) asks;
 *         `ballast check` and the spectra then report the same numbers;
 *  PAPER  the cutoff at f_lim itself (the paper's figures, gain 0.5 there).
 * An explicit cutoff (an option, or solver.accel_cutoff) is the design
 * cutoff under either rule. */
typedef enum { BL_CUTOFF_EN = 0, BL_CUTOFF_PAPER = 1 } bl_cutoff_rule;
/* "en", "paper" -> 0 and *rule; -1 when unknown. */
int bl_cutoff_rule_parse(const char *s, bl_cutoff_rule *rule);
#define BL_CUTOFF_RULE_NAMES "en, paper"
/* The cutoff of a run: requested_Hz when > 0 (a front end's option), else
 * solver.accel_cutoff when > 0, else the rule's cutoff for f_lim at the
 * model's solver.dt, and (name not NULL) the filtered column's name:
 * "filtered EN f_lim=60.7Hz" (the EN rule's low-pass for the limit 60.7 Hz),
 * else "filtered@60.7Hz" (the cutoff itself: the paper's rule or an explicit
 * cutoff).  The error of the bridge modes as
 * bl_response_cutoff_find. */
int bl_response_cutoff_rule_find(const bl_model *m, double requested_Hz, bl_cutoff_rule rule, double *cutoff_Hz,
                                 char *name, size_t name_len, bl_error *err);
/* The same without the error (0 when the bridge modes fail).  bl_response_cutoff is the EN rule. */
double bl_response_cutoff_rule(const bl_model *m, double requested_Hz, bl_cutoff_rule rule);
double bl_response_cutoff(const bl_model *m, double requested_Hz);
/* name when set (a run's), else "filtered@<cutoff>Hz" (results built by hand); returns buf. */
const char *bl_filter_name_or(const char *name, double cutoff_Hz, char *buf, size_t len);
/* 0 when a low-pass at cutoff_Hz can be applied to samples dt_s apart
 * (0 < cutoff < 0.45/dt); else BL_EINVAL with a message naming the cutoff,
 * 0.45/dt and solver.dt.  Every front end refuses with this message. */
int bl_response_cutoff_check(double cutoff_Hz, double dt_s, bl_error *err);
/* Design the low-pass into lp; 1 when it can be applied (the rule above),
 * 0 when the samples are left unfiltered. */
int bl_response_lowpass(double cutoff_Hz, double dt_s, bl_lowpass *lp);

/* ---- quantities -------------------------------------------------------------- */

typedef enum {
  BL_QTY_DISP = 0,        /* max |w_b| [m] */
  BL_QTY_ACC = 1,         /* max |a_b| raw [m/s^2] */
  BL_QTY_ACC_FILTERED = 2,/* max |a_b| low-pass filtered [m/s^2] */
  BL_QTY_REL = 3,         /* max |w_b,rel| of eq. (49) [m] */
  BL_QTY_N = 4
} bl_quantity;

/* What a quantity is (flags of its row in the quantity table). */
#define BL_QTY_FILTERED 1 /* low-pass filtered: its columns carry the filter's name */
#define BL_QTY_ACCEL 2    /* an acceleration: the EN 1990 A2.4.4.2.1 deck limit applies */
#define BL_QTY_SPAN 4     /* needs both supports (eq. 49): NaN at a point alone, not in a history's maxima */

/* One row of the quantity table: everything a writer, a plot or a front end
 * says about a quantity.  Writers and plots loop over the table
 * (bl_quantity_get(q) for q < BL_QTY_N); a spectrum row holds the peaks
 * indexed by bl_quantity (bl_spectrum_row.pk). */
typedef struct bl_quantity_info {
  bl_quantity q;
  const char *name;       /* "w", "a", "af", "wrel": Lua fields, --quantity, seeds statistics */
  const char *alias;      /* the long forms "disp", "acc", "acc_filtered", "rel" */
  const char *unit;       /* SI unit of the peak value */
  const char *column;     /* "w_b": CSV columns max|w_b| (+ the filter's name when filtered) */
  const char *json_key;   /* "w_b", "a_b", "a_b_filtered", "w_rel": JSON objects */
  const char *json_value; /* "value_m", "value_mps2": the value's JSON key */
  const char *words;      /* "displacement", "acceleration (filtered)": plot titles */
  const char *symbol;     /* "w_b", "a_b", "w_b,rel": axis labels max |symbol|note [unit] */
  const char *note;       /* "", ", raw", ", low-pass filtered", " (eq. 49)" */
  double plot_scale;      /* plotted value = plot_scale * value (1e3: mm) */
  const char *plot_unit;  /* "mm", "m/s^2" */
  int flags;              /* BL_QTY_* */
} bl_quantity_info;

/* The quantity of a name or alias; NULL when unknown. */
const bl_quantity_info *bl_quantity_find(const char *name);
const bl_quantity_info *bl_quantity_get(bl_quantity q);

/* ---- peaks ------------------------------------------------------------------- */

struct bl_spectrum_row;
struct bl_peak;
/* The column label of a quantity: "max|w_b|", or with the filter's name
 * (bl_filter_name_or) for a filtered one: "max|a_b| filtered@60.7Hz". */
void bl_quantity_label(bl_quantity q, const char *filter_name, char *buf, size_t len);
/* The peak of a quantity in a spectrum row. */
const struct bl_peak *bl_row_peak(const struct bl_spectrum_row *row, bl_quantity q);
/* Peaks of point i of a history alone (w, a, af; wrel needs both supports
 * and is NaN): the same evaluation as bl_history_peaks, so filtered values
 * agree exactly with a spectrum's.  BL_ENOMEM when out of memory. */
int bl_history_point_peaks(const bl_history *h, int i, double L, double cutoff_Hz,
                           struct bl_spectrum_row *row);

#endif
