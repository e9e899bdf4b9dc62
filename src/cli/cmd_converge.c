/* cmd_converge.c - `ballast converge MODEL --speed V`: the peaks
 * for Nr in {25, 50, 100, 200} (Approach 1) and for dt and dt/2, with the
 * relative change from the previous row, so a user sees when a model is
 * converged.  Each case is one crossing evaluated like a spectrum row. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli_common.h"
#include "commands.h"

static const cli_opt converge_opts[] = {
    CLI_OPT_SET,
    {"speed", "V", "train speed in m/s, or with a suffix kmh or ms (250kmh) (default: the model's study.speed)", 0},
    {"approach", "A", "solver: 1, 2, fe or bridge (default: the model's solver.approach); "
                      "the Nr rows need Approach 1", 0},
    {"points", "N", "number of equally spaced output points (default: study.points, 101)", 0},
    {"accel-cutoff", "HZ", "low-pass cutoff of the filtered accelerations in Hz (default: EN "
                           "1991-2 rule)", 0},
    {NULL, NULL, NULL, 0}};

static const cli_cmd converge_cmd = {
    "converge", "MODEL --speed V [options]",
    "Peaks of one crossing for Nr = 25, 50, 100, 200 rail modes (Approach 1) and for the time\n"
    "step dt and dt/2, with the relative change from the row before.",
    "Raw accelerations depend on how finely high frequencies are resolved; compare the\n"
    "filtered ones.  Rows that fail (e.g. a divergent integration) say why.",
    converge_opts, 1, 1};

typedef struct conv_case {
  char label[48];
  const char *path; double value; /* parameter changed, NULL for none */
} conv_case;

static int run_case(const bl_model *base, bl_approach app, const conv_case *c, double v,
                    int npoints, double cutoff, bl_spectrum_row *row, double *dt_used,
                    double *wall, char *msg, size_t msglen) {
  bl_model m;
  bl_error err;
  bl_error_clear(&err);
  if (bl_model_copy(&m, base, &err) != 0) {
    snprintf(msg, msglen, "%s", err.msg);
    return err.code;
  }
  int rc = 0;
  bl_solver *s = NULL;
  if (c->path && (rc = bl_param_set_number(&m, c->path, c->value, &err)) != 0) goto fail;
  if ((rc = bl_solver_new_approach(&m, app, &s, &err)) != 0) goto fail;
  bl_spectrum sp;
  memset(&sp, 0, sizeof sp);
  bl_spectrum_opts o = {.npoints = npoints, .cutoff_Hz = cutoff, .threads = 1, .cancel = &cli_cancel};
  double t0 = cli_now();
  rc = bl_spectrum_run(s, &v, 1, &o, &sp, &err);
  *wall = cli_now() - t0;
  if (rc == 0 && sp.n == 1 && sp.rows[0].done) *row = sp.rows[0];
  else if (rc == 0) rc = bl_error_set(&err, BL_ENUM, "no result");
  bl_spectrum_free(&sp);
  *dt_used = m.solver.dt;
fail:
  if (rc) snprintf(msg, msglen, "%s", err.msg);
  if (s) bl_solver_free(s);
  bl_model_free(&m);
  return rc;
}

static void print_change(double now, double before, int have_before) {
  if (have_before && before != 0 && isfinite(now) && isfinite(before))
    printf(" %+8.3f%%", 100 * (now - before) / before);
  else
    printf(" %9s", "");
}

int bl_cmd_converge(int argc, char **argv) {
  cli_args a;
  int rc = cli_parse(&converge_cmd, argc, argv, &a);
  if (rc >= 0) return rc;
  cli_run ro;
  if ((rc = cli_run_options(&a, 1, &ro))) return rc;
  double cutoff = ro.cutoff;
  bl_cutoff_rule rule = ro.rule;
  int npoints = ro.points;
  bl_approach app = ro.app[0];
  const int app_given = ro.napp;
  cli_model cm;
  if ((rc = cli_model_load(&a, a.pos[0], &cm))) {
    cli_model_free(&cm);
    return rc;
  }
  if (!app_given) app = cm.m.solver.approach;
  double v = cm.m.study.speed;
  if ((rc = cli_speed(&a, "speed", &v))) goto out;
  if (v > 500) {
    rc = cli_usage("--speed %s m/s is out of range: expected (0, 500] m/s", bl_fmt_num(v, (char[BL_NUM_BUF]){0}));
    goto out;
  }
  if (!(v > 0)) {
    rc = cli_usage("converge: no speed (give --speed V in m/s; the model's study.speed is %g)", v);
    goto out;
  }
  if ((rc = cli_cutoff(&cm.m, cutoff, rule, &cutoff))) goto out;
  /* the step the solver really uses: ask it once (dt = 0 may mean automatic) */
  double dt = cm.m.solver.dt;
  conv_case cases[8];
  int nc = 0, first_dt;
  if (app == BL_APPROACH_1) {
    static const int nr[4] = {25, 50, 100, 200};
    for (int i = 0; i < 4; i++) {
      snprintf(cases[nc].label, sizeof cases[nc].label, "Nr = %d", nr[i]);
      cases[nc].path = "solver.Nr";
      cases[nc].value = nr[i];
      nc++;
    }
  }
  first_dt = nc;
  snprintf(cases[nc].label, sizeof cases[nc].label, "dt = %.4g s", dt);
  cases[nc].path = NULL;
  nc++;
  snprintf(cases[nc].label, sizeof cases[nc].label, "dt/2 = %.4g s", dt / 2);
  cases[nc].path = "solver.dt";
  cases[nc].value = dt / 2;
  nc++;

  printf("Convergence of %s, %s, v = %g m/s, %d points, filter %.1f Hz\n", cm.name,
         bl_approach_title(app), v, npoints > 0 ? npoints : cm.m.study.points, cutoff);
  if (app != BL_APPROACH_1) printf("(Nr is used by Approach 1 only: --approach 1 for the Nr rows)\n");
  printf("%-18s %13s %9s %15s %9s %15s %9s %8s\n", "case", "max|w_b| [mm]", "change",
         "max|a_b| [m/s2]", "change", "filtered", "change", "wall [s]");
  cli_sigint_install();
  bl_spectrum_row prev;
  memset(&prev, 0, sizeof prev);
  int have_prev = 0, failures = 0;
  for (int i = 0; i < nc && !cli_cancel; i++) {
    if (i == first_dt) have_prev = 0; /* the dt rows compare with each other */
    bl_spectrum_row row;
    memset(&row, 0, sizeof row);
    double dt_used = 0, wall = 0;
    char msg[1024];
    int r = run_case(&cm.m, app, &cases[i], v, npoints, cutoff, &row, &dt_used, &wall, msg,
                     sizeof msg);
    if (r == BL_ECANCEL || cli_cancel) break;
    if (r != 0) {
      printf("%-18s failed: %s\n", cases[i].label, msg);
      failures++;
      have_prev = 0;
      continue;
    }
    printf("%-18s %13.5f", cases[i].label, 1e3 * row.pk[BL_QTY_DISP].value);
    print_change(row.pk[BL_QTY_DISP].value, prev.pk[BL_QTY_DISP].value, have_prev);
    printf(" %15.5f", row.pk[BL_QTY_ACC].value);
    print_change(row.pk[BL_QTY_ACC].value, prev.pk[BL_QTY_ACC].value, have_prev);
    printf(" %15.5f", row.pk[BL_QTY_ACC_FILTERED].value);
    print_change(row.pk[BL_QTY_ACC_FILTERED].value, prev.pk[BL_QTY_ACC_FILTERED].value, have_prev);
    printf(" %8.2f\n", wall);
    fflush(stdout);
    prev = row;
    have_prev = 1;
  }
  cli_sigint_restore();
  if (cli_cancel) {
    fprintf(stderr, "ballast: interrupted\n");
    rc = CLI_INTERRUPTED;
  } else {
    rc = failures ? CLI_FAIL : 0;
  }
out:
  cli_model_free(&cm);
  return rc;
}
