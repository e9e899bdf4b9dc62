/* cmd_seeds.c - `ballast spectrum MODEL --seeds A:B`: one response
 * spectrum per irregularity seed A..B, then per speed the mean, sample
 * standard deviation, fractiles, minimum and maximum over the seeds of each
 * response quantity, as CSV and as an envelope-band plot.  The work items
 * (seed x speed) run through bl_mpi_mc_run: over MPI ranks in the
 * MPI build under a launcher, else over OpenMP threads, with bit-identical
 * results either way. */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/montecarlo.h"
#include "ballast/output.h"
#include "ballast/plot.h"
#include "cli_common.h"
#include "cli_plot.h"
#include "mpi_api.h"

static const cli_opt seeds_opts[] = {
    CLI_OPT_SET,
    {"seeds", "A:B", "irregularity seeds A..B (integers, at least 2 seeds): one spectrum per seed; "
                     "needs irregularity.kind = psd", 0},
    {"fractiles", "P1,P2,...", "fractiles in percent of each quantity over the seeds (linear "
                               "interpolation, Hyndman-Fan type 7; default 50,95; at most 8)", 0},
    {"approach", "A", "solver: 1, 2, fe or bridge (default: the model's solver.approach)", 0},
    {"speeds", "VMIN:VMAX:STEP", "train speeds in the unit of --units (m/s by default), inclusive, or a list "
                                 "V1,V2,...; a suffix kmh or ms sets the unit (200:300:10kmh) (default: the "
                                 "model's study.v_min:v_max:v_step)", 0},
    {"units", "U", "speed unit of --speeds, the table, the plot axis and the summary: ms (m/s, default) "
                   "or kmh (km/h); CSV files stay in m/s", 0},
    {"points", "N", "number of equally spaced output points (default: study.points)", 0},
    {"accel-cutoff", "HZ", "low-pass cutoff of the filtered accelerations in Hz (default: "
                           "solver.accel_cutoff, else the --cutoff rule)", 0},
    CLI_OPT_CUTOFF,
    {"threads", "N", "threads per process, i.e. per MPI rank under mpirun (default: OMP_NUM_THREADS)", 0},
    {"csv", "FILE", "write the statistics per speed as CSV (columns: share/doc/cluster.md); - for standard "
                     "output", 0},
    {"per-seed", "FILE", "write every seed's spectrum as CSV: a seed column, then the columns "
                         "of a spectrum CSV", 0},
    {"png", "FILE", "plot the envelope band into a PNG image (gnuplot pngcairo)", 0},
    {"dumb", NULL, "text plot of the envelope band on stdout", 0},
    {"quantity", "Q", "plotted quantity: disp (max |w_b| in mm), acc (filtered max |a_b| in "
                      "m/s^2), rel (max |w_b,rel| in mm); default disp", 0},
    CLI_OPT_MARKERS,
    {NULL, NULL, NULL, 0}};

static const cli_cmd seeds_cmd = {
    "spectrum", "MODEL --seeds A:B [options]",
    "Monte Carlo response spectra over irregularity realisations: one spectrum per seed,\n"
    "then per speed the mean, standard deviation (n - 1), fractiles, min and max over\n"
    "the seeds of max |w_b|, max |a_b| (raw and filtered) and max |w_b,rel|.",
    "Seed k always gives the same profile, whatever else runs.  Under mpirun (MPI build)\n"
    "the work items seed x speed are distributed over the ranks and the files are the\n"
    "same bytes as those of a serial run (share/doc/cluster.md).  Without --csv,\n"
    "--per-seed, --png or --dumb a table is printed on stdout.",
    seeds_opts, 1, 1};

static int parse_fractiles(const char *spec, double *p, int *n) {
  *n = 0;
  if (!spec) {
    p[0] = 50.0;
    p[1] = 95.0;
    *n = 2;
    return 0;
  }
  char buf[256];
  snprintf(buf, sizeof buf, "%s", spec);
  for (char *save = NULL, *s = buf, *tok; (tok = strtok_r(s, ",", &save)); s = NULL) {
    if (*n == BL_MC_MAX_FRACTILES)
      return cli_usage("--fractiles: more than %d fractiles in '%s'", BL_MC_MAX_FRACTILES, spec);
    double v;
    int rc = cli_parse_double("--fractiles", tok, "%", &v);
    if (rc) return rc;
    if (!(v >= 0.0 && v <= 100.0))
      return cli_usage("--fractiles: %g %% is not allowed (0 to 100 %%)", v);
    p[(*n)++] = v;
  }
  if (*n == 0) return cli_usage("--fractiles: empty list (e.g. 50,95)");
  return 0;
}

/* Statistics of the speeds whose seeds all finished (all of them unless
 * the run was interrupted).  st: nspeeds * BL_QTY_N. */
static int speed_stats(const bl_mc_result *r, const double *frac, int nfrac, bl_mc_stat *st,
                       int *complete, bl_error *err) {
  double *x = malloc(2 * (size_t)r->nseeds * sizeof *x);
  if (!x) return bl_error_set(err, BL_ENOMEM, "out of memory for the statistics");
  int rc = 0;
  for (int v = 0; v < r->nspeeds && !rc; v++) {
    complete[v] = 1;
    for (int k = 0; k < r->nseeds; k++) complete[v] &= r->rows[(long)k * r->nspeeds + v].done;
    for (int q = 0; q < BL_QTY_N && complete[v] && !rc; q++) {
      for (int k = 0; k < r->nseeds; k++)
        x[k] = r->rows[(long)k * r->nspeeds + v].pk[q].value;
      rc = bl_mc_sample_stats(x, r->nseeds, frac, nfrac, x + r->nseeds, &st[v * BL_QTY_N + q], err);
      if (rc) bl_error_prefix(err, "v = %g m/s, %s: ", r->rows[v].v, bl_quantity_get((bl_quantity)q)->name);
    }
  }
  free(x);
  return rc;
}

static void print_table(const bl_mc_result *r, const bl_mc_stat *st, const int *complete, const char *solver,
                        int kmh) {
  char name[48];
  bl_filter_name_or(r->sets[0].filtered, r->sets[0].cutoff_Hz, name, sizeof name);
  printf("# %d seeds, %d points, filter cutoff %.1f Hz%s, %s; w in mm, af (filtered max|a_b|, the quantity "
         "EN 1990 A2 limits) in m/s^2\n", r->nseeds, r->sets[0].npoints, r->sets[0].cutoff_Hz,
         strncmp(name, "filtered EN", 11) == 0 ? " (EN: gain 0.995 at the frequency limit, as `ballast check`)" : "",
         solver);
  printf("%8s %9s %9s", kmh ? "v [km/h]" : "v [m/s]", "mean w", "std w");
  for (int k = 0; k < r->nfrac; k++) {
    char h[40];
    snprintf(h, sizeof h, "p%g w", r->fractiles_pct[k]);
    printf(" %9s", h);
  }
  printf(" %9s %9s %9s", "max w", "mean af", "std af");
  for (int k = 0; k < r->nfrac; k++) {
    char h[40];
    snprintf(h, sizeof h, "p%g af", r->fractiles_pct[k]);
    printf(" %9s", h);
  }
  printf(" %9s\n", "max af");
  for (int v = 0; v < r->nspeeds; v++) {
    if (!complete[v]) continue;
    const bl_mc_stat *w = &st[v * BL_QTY_N + BL_QTY_DISP], *af = &st[v * BL_QTY_N + BL_QTY_ACC_FILTERED];
    printf("%8.2f %9.4f %9.4f", (kmh ? 3.6 : 1) * r->rows[v].v, 1e3 * w->mean, 1e3 * w->std);
    for (int k = 0; k < r->nfrac; k++) printf(" %9.4f", 1e3 * w->q[k]);
    printf(" %9.4f %9.4f %9.4f", 1e3 * w->max, af->mean, af->std);
    for (int k = 0; k < r->nfrac; k++) printf(" %9.4f", af->q[k]);
    printf(" %9.4f\n", af->max);
  }
}

/* One line after a run, as for a single spectrum: the largest value over
 * the speeds of the highest requested fractile (the characteristic value a
 * check uses, e.g. 95 %) of max|w_b| and of the filtered max|a_b|, with its
 * speed, against the 3.5 m/s^2 of EN 1990 A2. */
static void print_summary(FILE *f, const bl_mc_result *r, const bl_mc_stat *st, const int *complete,
                          const char *solver, int kmh) {
  int k = 0;
  for (int j = 1; j < r->nfrac; j++)
    if (r->fractiles_pct[j] > r->fractiles_pct[k]) k = j;
  int vw = -1, va = -1, ndone = 0;
  for (int v = 0; v < r->nspeeds; v++) {
    if (!complete[v]) continue;
    ndone++;
    if (vw < 0 || st[v * BL_QTY_N + BL_QTY_DISP].q[k] > st[vw * BL_QTY_N + BL_QTY_DISP].q[k]) vw = v;
    if (va < 0 || st[v * BL_QTY_N + BL_QTY_ACC_FILTERED].q[k] > st[va * BL_QTY_N + BL_QTY_ACC_FILTERED].q[k]) va = v;
  }
  if (vw < 0 || r->nfrac == 0) return;
  double w = st[vw * BL_QTY_N + BL_QTY_DISP].q[k], a = st[va * BL_QTY_N + BL_QTY_ACC_FILTERED].q[k];
  double p = r->fractiles_pct[k], v1 = r->rows[vw].v, v2 = r->rows[va].v;
  char t1[64], t2[64];
  cli_speed_text(t1, sizeof t1, v1, kmh);
  cli_speed_text(t2, sizeof t2, v2, kmh);
  fprintf(f, "summary (%s, %d seeds): p%g of max|w_b| %.3f mm at %s; p%g of max|a_b| filtered "
             "%.3f m/s^2 at %s: %s the 3.5 m/s^2 limit of EN 1990 A2 (ballasted)%s\n",
          solver, r->nseeds, p, 1e3 * w, t1, p, a, t2, a > 3.5 ? "EXCEEDS" : "below",
          ndone < r->nspeeds ? " [partial]" : "");
}

/* The fractiles that need more seeds (bl_mc_fractile_seeds_needed). */
static void warn_fractiles(const double *frac, int nfrac, int nseeds) {
  for (int k = 0; k < nfrac; k++) {
    const int need = bl_mc_fractile_seeds_needed(frac[k]);
    if (nseeds < need)
      fprintf(stderr, "warning: --fractiles %g with %d seeds: the %g %% fractile needs at least %d seeds to mean "
                      "more than the largest values (it interpolates between the two largest here)\n",
              frac[k], nseeds, frac[k], need);
  }
}

/* Envelope band min..max over the seeds around the mean, and one line per
 * fractile. */
static int plot_band(const char *title, const bl_mc_result *r, const bl_mc_stat *st,
                     const int *complete, bl_quantity q, const bl_spectrum *smooth, const bl_resonance *res,
                     const char *png, int dumb, int kmh) {
  if (!png && !dumb) return 0;
  double vs = kmh ? 3.6 : 1; /* speed axis unit */
  if (!bl_gnuplot_available()) {
    fprintf(stderr, "ballast: gnuplot not found on PATH (install gnuplot-nox); no plot drawn\n");
    return CLI_FAIL;
  }
  const bl_quantity_info *qi = bl_quantity_get(q);
  double scale = qi->plot_scale;
  int n = r->nspeeds, ns = 1 + r->nfrac;
  double *buf = malloc((size_t)(6 + r->nfrac) * (size_t)n * sizeof *buf);
  if (!buf) return cli_usage("plot: out of memory");
  double *x = buf, *mean = buf + n, *lo = buf + 2 * n, *hi = buf + 3 * n, *fr = buf + 4 * n;
  int m = 0;
  for (int v = 0; v < n; v++) {
    if (!complete[v]) continue;
    const bl_mc_stat *s = &st[v * BL_QTY_N + q];
    x[m] = vs * r->rows[v].v;
    mean[m] = scale * s->mean;
    lo[m] = scale * s->min;
    hi[m] = scale * s->max;
    for (int k = 0; k < r->nfrac; k++) fr[k * n + m] = scale * s->q[k];
    m++;
  }
  bl_series ser[2 + BL_MC_MAX_FRACTILES];
  char lab[2 + BL_MC_MAX_FRACTILES][96];
  snprintf(lab[0], sizeof lab[0], "mean; band: min..max of %d seeds", r->nseeds);
  ser[0] = (bl_series){.label = lab[0], .n = m, .x = x, .y = mean, .ylo = lo, .yhi = hi};
  for (int k = 0; k < r->nfrac; k++) {
    snprintf(lab[1 + k], sizeof lab[1 + k], "%g %% fractile", r->fractiles_pct[k]);
    ser[1 + k] = (bl_series){.label = lab[1 + k], .n = m, .x = x, .y = fr + (size_t)k * n};
  }
  /* the smooth track for reference: what the irregularities add */
  if (smooth && smooth->ndone > 0) {
    double *sx = buf + (size_t)(4 + r->nfrac) * n, *sy = sx + n;
    int k = 0;
    for (int v = 0; v < smooth->n && k < n; v++) {
      const bl_spectrum_row *row = &smooth->rows[v];
      if (!row->done) continue;
      sx[k] = vs * row->v;
      sy[k] = cli_row_value(row, q);
      k++;
    }
    snprintf(lab[ns], sizeof lab[ns], "smooth track (irregularity.kind = none)");
    ser[ns] = (bl_series){.label = lab[ns], .n = k, .x = sx, .y = sy, .style = BL_STYLE_DASHED};
    ns++;
  }
  /* resonance speeds of eq. (45), labelled as in the other spectrum plots */
  double vm[BL_RES_SPEEDS];
  char vml[BL_RES_SPEEDS][32], vkey[160];
  const char *vmlp[BL_RES_SPEEDS];
  int nvm = cli_resonance_marks(res, vs, vm, vml, vmlp, BL_RES_SPEEDS, vkey, sizeof vkey);
  char ylabel[96];
  if (qi->flags & BL_QTY_FILTERED)
    snprintf(ylabel, sizeof ylabel, "max |%s| filtered %.1f Hz [%s]", qi->symbol, r->sets[0].cutoff_Hz, qi->plot_unit);
  else
    snprintf(ylabel, sizeof ylabel, "max |%s| [%s]", qi->symbol, qi->plot_unit);
  bl_plot p = {.title = title, .xlabel = kmh ? "train speed v [km/h]" : "train speed v [m/s]", .ylabel = ylabel, .nseries = ns,
               .series = ser, .has_hline = (qi->flags & BL_QTY_ACCEL) != 0, .hline = 3.5,
               .hline_label = "EN 1990 A2 limit 3.5 m/s^2 (ballasted)", .nvmarks = nvm, .vmarks = vm,
               .vmark_labels = vmlp, .vmark_key = nvm > 0 ? vkey : NULL};
  bl_error err;
  bl_error_clear(&err);
  int rc = 0;
  if (png && bl_plot_png(&p, png, &err) != 0) rc = cli_fail(&err);
  if (!rc && dumb && bl_plot_dumb(&p, NULL, 0, &err) != 0) rc = cli_fail(&err);
  free(buf);
  return rc == CLI_USAGE ? CLI_FAIL : rc;
}

int bl_cmd_spectrum_seeds(int argc, char **argv) {
  cli_args a;
  int rc = cli_parse(&seeds_cmd, argc, argv, &a);
  if (rc >= 0) return rc;
  uint64_t s0 = 0, s1 = 0;
  double frac[BL_MC_MAX_FRACTILES];
  int nfrac = 0;
  if ((rc = cli_parse_seeds(cli_str(&a, "seeds"), &s0, &s1))) return rc;
  if ((rc = parse_fractiles(cli_str(&a, "fractiles"), frac, &nfrac))) return rc;
  bl_quantity cq;
  if ((rc = cli_parse_quantity(cli_str(&a, "quantity"), &cq))) return rc;
  bl_res_basis markers;
  if ((rc = cli_markers(&a, &markers))) return rc;
  cli_run ro;
  if ((rc = cli_run_options(&a, 1, &ro))) return rc;
  double cutoff = ro.cutoff;
  bl_cutoff_rule rule = ro.rule;
  int threads = ro.threads, npoints = ro.points;
  cli_unit unit = ro.unit;
  bl_approach app = ro.app[0];
  const int app_given = ro.napp;
  const char *csv = cli_str(&a, "csv"), *per = cli_str(&a, "per-seed"), *png = cli_str(&a, "png");
  int dumb = cli_flag(&a, "dumb");

  cli_model cm;
  cli_sigint_install(); /* Ctrl-C in the set-up too, not only between speeds */
  if ((rc = cli_model_load(&a, a.pos[0], &cm))) {
    cli_model_free(&cm);
    return rc;
  }
  double *speeds = NULL;
  int nspeeds = 0;
  uint64_t *seeds = NULL;
  bl_mc_stat *st = NULL;
  int *complete = NULL;
  bl_mc_result r;
  memset(&r, 0, sizeof r);
  char *csv_p = NULL, *per_p = NULL, *png_p = NULL; /* the names written to */
  bl_error err;
  bl_error_clear(&err);
  if (cm.m.irregularity.kind != BL_IRR_PSD) {
    rc = cli_usage("--seeds: the model has irregularity.kind = %s; seeds need a random profile, "
                   "e.g. --set irregularity.kind=psd --set irregularity.psd=german-high",
                   cm.m.irregularity.kind == BL_IRR_NONE ? "none" : "file");
    goto out;
  }
  if (app_given) cm.m.solver.approach = app;
  if ((rc = cli_speeds(&a, &cm.m, unit, &speeds, &nspeeds))) goto out;
  const char *outs[3] = {csv, per, png};
  if ((rc = cli_check_outputs(outs, 3))) goto out;
  if (dumb && cli_stdout_claimed) {
    rc = cli_usage("--dumb prints the plot on standard output, which an output '-' already takes");
    goto out;
  }
  csv_p = csv ? strdup(csv) : NULL, per_p = per ? strdup(per) : NULL, png_p = png ? strdup(png) : NULL;

  int nseeds = (int)(s1 - s0 + 1);
  seeds = malloc((size_t)nseeds * sizeof *seeds);
  st = calloc((size_t)nspeeds * BL_QTY_N, sizeof *st);
  complete = calloc((size_t)nspeeds, sizeof *complete);
  if (!seeds || !st || !complete) {
    fprintf(stderr, "ballast: out of memory for %d seeds\n", nseeds);
    rc = CLI_FAIL;
    goto out;
  }
  for (int k = 0; k < nseeds; k++) seeds[k] = s0 + (uint64_t)k;
  warn_fractiles(frac, nfrac, nseeds);
  bl_mc_job job = {.nsets = 1, .models = &cm.m, .nseeds = nseeds, .seeds = seeds,
                   .nspeeds = nspeeds, .speeds = speeds};
  cli_progress pr;
  cli_progress_init(&pr, "Monte Carlo spectrum");
  job.opts = (bl_spectrum_opts){.npoints = npoints, .cutoff_Hz = cutoff, .cutoff_rule = rule, .threads = threads,
                                .cancel = &cli_cancel, .progress = cli_progress_cb,
                                .progress_ctx = &pr};
  if (bl_mc_result_init(&job, &r, &err) != 0) {
    rc = cli_fail(&err);
    goto out;
  }
  r.nfrac = nfrac;
  memcpy(r.fractiles_pct, frac, sizeof frac);
  cli_sigint_install();
  int run = bl_mpi_mc_run(&job, &r, &err);
  cli_sigint_restore();
  cli_progress_end(&pr);
  int run_status = 0;
  long total = bl_mc_item_count(&job);
  if (run == BL_ECANCEL || cli_cancel) {
    run_status = CLI_INTERRUPTED;
    fprintf(stderr, "ballast: interrupted: %ld of %ld work items (seed x speed) computed; writing "
            "the speeds all seeds finished\n", r.ndone, total);
  } else if (run != 0) {
    run_status = cli_fail(&err);
    if (run_status == CLI_USAGE) run_status = CLI_FAIL;
    /* the output rule (output-formats.md): after a failure what finished goes to NAME.partial.EXT */
    int nd = (int)r.ndone;
    cli_partial_outputs(&csv_p, nd, "work items");
    cli_partial_outputs(&per_p, nd, "work items");
    cli_partial_outputs(&png_p, nd, "work items");
    csv = csv_p, per = per_p, png = png_p;
  }

  int out_status = 0;
  if (speed_stats(&r, frac, nfrac, st, complete, &err) != 0) {
    out_status = cli_fail(&err);
    memset(complete, 0, (size_t)nspeeds * sizeof *complete);
  }
  if (csv && !out_status && bl_write_seeds_stats_csv(csv, &r, st, complete, &err) != 0) out_status = cli_fail(&err);
  if (per && bl_write_seeds_per_seed_csv(per, &r, seeds, &err) != 0) out_status = cli_fail(&err);
  const char *solver = bl_approach_title(cm.m.solver.approach);
  if (!csv && !per && !png && !dumb && !out_status) print_table(&r, st, complete, solver, unit.kmh);
  if ((png || dumb) && !out_status) {
    char title[700];
    snprintf(title, sizeof title, "%s: %s over seeds %" PRIu64 "..%" PRIu64 ", %s", cm.name,
             bl_quantity_get(cq)->words, s0, s1, solver); /* "Approach 2", as the other plots */
    /* the smooth-track spectrum and the resonance speeds for reference */
    bl_spectrum smooth;
    memset(&smooth, 0, sizeof smooth);
    int have_smooth = 0;
    bl_model ms;
    if (bl_model_copy(&ms, &cm.m, &err) == 0) {
      ms.irregularity.kind = BL_IRR_NONE;
      bl_solver *sv = NULL;
      if (bl_solver_new(&ms, &sv, &err) == 0) {
        bl_spectrum_opts so = {.npoints = npoints, .cutoff_Hz = cutoff, .cutoff_rule = rule, .threads = threads,
                               .cancel = &cli_cancel};
        have_smooth = bl_mpi_spectrum_run(sv, speeds, nspeeds, &so, &smooth, &err) == 0;
        bl_solver_free(sv);
      }
      bl_model_free(&ms);
    }
    if (!have_smooth) fprintf(stderr, "warning: no smooth-track curve in the plot: %s\n", err.msg);
    bl_resonance res;
    cli_resonance(&cm.m, app ? app : cm.m.solver.approach, markers, &res);
    cli_writeout_begin();
    int prc = cli_writeout_end(plot_band(title, &r, st, complete, cq, have_smooth ? &smooth : NULL, &res, png, dumb,
                                         unit.kmh));
    bl_spectrum_free(&smooth);
    if (prc) out_status = prc;
  }
  /* the summary goes where no data go */
  if (!out_status && !(run_status && run_status != CLI_INTERRUPTED)) {
    print_summary(cli_table_stream(outs, 3), &r, st, complete, solver, unit.kmh);
  }
  rc = run_status ? run_status : out_status;
out:
  free(csv_p), free(per_p), free(png_p);
  bl_mc_result_free(&r);
  free(complete);
  free(st);
  free(seeds);
  free(speeds);
  cli_model_free(&cm);
  return rc;
}
