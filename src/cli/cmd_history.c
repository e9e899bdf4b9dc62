/* cmd_history.c - `ballast history MODEL --speed V`: one crossing,
 * bridge displacement and acceleration at points and the axle contact
 * forces over time; a summary of the maxima at each point on stdout. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/output.h"
#include "ballast/plot.h"
#include "cli_common.h"
#include "commands.h"

static const cli_opt history_opts[] = {
    CLI_OPT_SET,
    {"speed", "V", "train speed in m/s, or with a suffix kmh or ms (250kmh) (default: the model's study.speed)", 0},
    {"approach", "A", "solver: 1, 2, fe or bridge (default: the model's solver.approach)", 0},
    {"at", "X1,X2,...", "points on the bridge in m, 0 <= x <= Lb (default: Lb/4,Lb/2)", 0},
    {"accel-cutoff", "HZ", "low-pass cutoff of the filtered accelerations in Hz (default: "
                           "solver.accel_cutoff, else the --cutoff rule)", 0},
    CLI_OPT_CUTOFF,
    {"csv", "FILE", "write the histories as CSV: t, w_b and a_b at each point, P_k of each axle; - for standard "
                     "output (the table then goes to stderr)", 0},
    {"json", "FILE", "write the maxima at each point (raw and filtered) as JSON; - for standard output", 0},
    {"png", "FILE", "plot the chosen quantity over time into a PNG image (gnuplot)", 0},
    {"dumb", NULL, "text plot of the chosen quantity over time on stdout", 0},
    {"quantity", "Q", "plotted quantity: disp (w_b in mm) or acc (a_b in m/s^2); default disp", 0},
    {NULL, NULL, NULL, 0}};

static const cli_cmd history_cmd = {
    "history", "MODEL --speed V [options]",
    "Time histories of one crossing: bridge displacement w_b and acceleration a_b at\n"
    "the points, and the contact force P_k of every axle.",
    "The run starts with the leading axle at A (x = -L0) and ends when the last axle\n"
    "leaves D (x = Lb + L0) plus solver.t_after of free vibration.  Ctrl-C writes what\n"
    "was computed so far and exits with status 130.",
    history_opts, 1, 1};

static int plot_history(const char *title, const bl_history *h, int acc, const char *png, int dumb) {
  if (!png && !dumb) return 0;
  if (!bl_gnuplot_available()) {
    fprintf(stderr, "ballast: gnuplot not found on PATH (install gnuplot-nox); no plot drawn\n");
    return CLI_FAIL;
  }
  int np = h->npoints < 16 ? h->npoints : 16;
  bl_series ser[16];
  char lab[16][64];
  double *y = malloc((size_t)(np * (h->nt > 0 ? h->nt : 1)) * sizeof *y);
  if (!y) return cli_usage("plot: out of memory");
  for (int i = 0; i < np; i++) {
    for (long s = 0; s < h->nt; s++)
      y[i * h->nt + s] = acc ? h->a[s * h->npoints + i] : 1e3 * h->w[s * h->npoints + i];
    snprintf(lab[i], sizeof lab[i], "x = %.4g m", h->x[i]);
    ser[i] = (bl_series){.label = lab[i], .n = (int)h->nt, .x = h->t, .y = y + i * h->nt};
  }
  bl_plot p = {.title = title, .xlabel = "time t [s]",
               .ylabel = acc ? "a_b [m/s^2] (raw)" : "w_b [mm] (positive downward)",
               .nseries = np, .series = ser};
  bl_error err;
  bl_error_clear(&err);
  int rc = 0;
  if (png && bl_plot_png(&p, png, &err) != 0) rc = cli_fail(&err);
  if (!rc && dumb && bl_plot_dumb(&p, NULL, 0, &err) != 0) rc = cli_fail(&err);
  free(y);
  return rc ? CLI_FAIL : 0;
}

int bl_cmd_history(int argc, char **argv) {
  cli_args a;
  int rc = cli_parse(&history_cmd, argc, argv, &a);
  if (rc >= 0) return rc;
  cli_run ro;
  if ((rc = cli_run_options(&a, 1, &ro))) return rc;
  double cutoff = ro.cutoff;
  bl_cutoff_rule rule = ro.rule;
  bl_approach app = ro.app[0];
  const int app_given = ro.napp;
  const char *q = cli_str(&a, "quantity");
  if (q && strcmp(q, "disp") != 0 && strcmp(q, "acc") != 0)
    return cli_usage("--quantity: '%s' is not a quantity (allowed: disp, acc)", q);
  int acc = q && strcmp(q, "acc") == 0;
  const char *csv = cli_str(&a, "csv"), *json = cli_str(&a, "json"), *png = cli_str(&a, "png");
  int dumb = cli_flag(&a, "dumb");

  cli_model cm;
  cli_sigint_install(); /* Ctrl-C in the set-up too, not only between speeds */
  if ((rc = cli_model_load(&a, a.pos[0], &cm))) {
    cli_model_free(&cm);
    return rc;
  }
  double v = cm.m.study.speed, *x = NULL;
  int npts = 0;
  bl_solver *s = NULL;
  bl_history h;
  bl_history_init(&h);
  bl_error err;
  bl_error_clear(&err);
  if ((rc = cli_speed(&a, "speed", &v))) goto out;
  if (v > 500) {
    rc = cli_usage("--speed %s m/s is out of range: expected (0, 500] m/s", bl_fmt_num(v, (char[BL_NUM_BUF]){0}));
    goto out;
  }
  if (!(v > 0)) {
    rc = cli_usage("history: no speed (give --speed V in m/s; the model's study.speed is %g)", v);
    goto out;
  }
  double L = bl_model_deck_length(&cm.m); /* a chain: the whole deck */
  if (cli_str(&a, "at")) {
    if ((rc = cli_parse_points(cli_str(&a, "at"), L, &x, &npts))) goto out;
  } else {
    x = malloc(2 * sizeof *x);
    if (!x) { rc = cli_usage("out of memory"); goto out; }
    x[0] = L / 4;
    x[1] = L / 2;
    npts = 2;
  }
  const char *outs[3] = {csv, json, png};
  if ((rc = cli_check_outputs(outs, 3))) goto out;
  if (dumb && cli_stdout_claimed) {
    rc = cli_usage("--dumb prints the plot on standard output, which an output '-' already takes");
    goto out;
  }
  FILE *tf = cli_table_stream(outs, 3); /* the table goes where no data go */
  char fname[48];
  if ((rc = cli_cutoff_named(&cm.m, cutoff, rule, &cutoff, fname, sizeof fname))) goto out;

  if (bl_solver_new_approach(&cm.m, app_given ? app : cm.m.solver.approach, &s, &err) != 0) {
    rc = cli_cancel ? cli_setup_check("preparing the solver") : cli_fail(&err);
    goto out;
  }
  if ((rc = cli_setup_check("preparing the solver"))) goto out;
  cli_sigint_install();
  bl_recorder rec = bl_history_recorder(&h);
  bl_run_opts opt = {.npoints = npts, .x = x, .cancel = &cli_cancel, .t_after = -1};
  bl_run_info ri;
  memset(&ri, 0, sizeof ri);
  double t0 = cli_now();
  int r = bl_solver_run(s, v, &opt, &rec, &ri, &err);
  double wall = cli_now() - t0;
  cli_sigint_restore();
  int run_status = 0;
  if (r == BL_ECANCEL && !cli_cancel && h.nt == 0) {
    /* no Ctrl-C: the recorder could not allocate the history: out of memory, not interrupted */
    fprintf(stderr,
            "ballast: out of memory: the history of %d points and %d axles over %ld time steps needs "
            "about %.3g GB; use fewer --at points, a higher speed or a larger solver.dt\n",
            npts, h.naxles, ri.nsteps, 8.0 * (double)(ri.nsteps + 1) * (2.0 * npts + h.naxles + 1) / 1e9);
    rc = CLI_FAIL;
    goto out;
  }
  if (r == BL_ECANCEL || cli_cancel) {
    run_status = CLI_INTERRUPTED;
    fprintf(stderr, "ballast: interrupted at t = %.4g s, writing the history so far\n",
            h.nt > 0 ? h.t[h.nt - 1] : 0.0);
  } else if (r != 0) {
    rc = cli_fail(&err);
    if (rc == CLI_USAGE) rc = CLI_FAIL;
    goto out;
  }
  if (ri.dt <= 0) ri.dt = h.dt;

  fprintf(tf, "%s, %s, v = %g m/s (%.1f km/h): %ld steps of %.4g s, t_end = %.4g s, %.3f s wall\n",
         cm.name, bl_solver_name(s), v, 3.6 * v, (long)h.nt, ri.dt, h.nt ? h.t[h.nt - 1] : 0.0,
         wall);
  fprintf(tf, "%10s %14s %10s %16s %16s %10s\n", "x [m]", "max|w_b| [mm]", "at t [s]", "max|a_b| [m/s2]",
         "filtered", "at t [s]");
  for (int i = 0; i < npts; i++) {
    bl_spectrum_row row;
    if (bl_history_point_peaks(&h, i, L, cutoff, &row) != 0) {
      bl_error_set(&err, BL_ENOMEM, "out of memory evaluating the peaks at x = %g m", h.x[i]);
      rc = cli_fail(&err);
      goto out;
    }
    fprintf(tf, "%10.4f %14.5f %10.4f %16.5f %16.5f %10.4f\n", h.x[i], 1e3 * row.pk[BL_QTY_DISP].value, row.pk[BL_QTY_DISP].t,
           row.pk[BL_QTY_ACC].value, row.pk[BL_QTY_ACC_FILTERED].value, row.pk[BL_QTY_ACC_FILTERED].t);
  }
  if (strncmp(fname, "filtered EN", 11) == 0)
    fprintf(tf, "filtered: zero-phase low-pass at %.1f Hz (EN: gain 0.995 at the frequency limit %.1f Hz, as `ballast "
            "check`)\n", cutoff, bl_response_freq_limit(&cm.m));
  else
    fprintf(tf, "filtered: zero-phase low-pass at %.1f Hz\n", cutoff);

  int out_status = 0;
  if (csv && bl_write_history_csv(csv, &h, &err) != 0) out_status = cli_fail(&err);
  if (json && bl_write_history_json(json, &h, &ri, L, cutoff, &err) != 0) out_status = cli_fail(&err);
  char title[640];
  snprintf(title, sizeof title, "%s: %s, v = %g m/s", cm.name, bl_solver_name(s), v);
  cli_writeout_begin();
  int prc = cli_writeout_end(plot_history(title, &h, acc, png, dumb));
  if (prc && !out_status) out_status = prc;
  if (out_status == CLI_USAGE) out_status = CLI_FAIL;
  if (prc == CLI_INTERRUPTED) out_status = prc;
  rc = run_status ? run_status : out_status;
out:
  if (s) bl_solver_free(s);
  bl_history_free(&h);
  free(x);
  cli_model_free(&cm);
  return rc;
}
