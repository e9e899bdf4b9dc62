/* tui_check.c - the workbench's EN 1991-2 check (key C):
 * the check (check.h) of the current model as edited, with the solver of
 * the runs (bridge-only, Approach 1 or 2; the FE reference is no check
 * solver, the bridge-only model stands in and says so), the deck material
 * of bridge.material (steel assumed and said when unknown) and the line
 * speed asked for (default study.v_max / 1.2).  It runs in place, one
 * redraw after the answer so "running" is on screen; its envelope over the
 * trains is added as a spectrum run and the verdict goes to a panel that
 * fits the terminal.  No curses. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ballast/check.h"
#include "tui_actions.h"

/* interaction solvers: ten trains at every speed take a while in place */
#define TUI_CHECK_STEP_INTERACTION 2.0 /* [m/s] */

static double default_line_kmh(const tui_app *a) { return 3.6 * a->model.study.v_max / 1.2; }

void tui_run_check(tui_app *a) {
  char def[32], title[64];
  snprintf(def, sizeof def, "%.0f", default_line_kmh(a));
  snprintf(title, sizeof title, "EN check: line speed km/h (default %.8s = v_max/1.2)", def);
  tui_open_prompt(a, TUI_PROMPT_CHECK, title, def);
}

/* The check's model for the runs' solver: that solver when the check runs it
 * (BL_SOLVER_CHECK), else the standard's beam; *other: the runs' solver is
 * neither (the FE reference: said in the panel). */
static bl_approach check_solver(const tui_app *a, int *other) {
  bl_approach s = a->run_approach ? (bl_approach)a->run_approach : a->model.solver.approach;
  const bl_solver_info *si = bl_solver_info_of(s);
  int check = si && (si->flags & BL_SOLVER_CHECK);
  *other = !check && s != BL_APPROACH_BRIDGE;
  return check ? s : BL_CHECK_EN_BEAM;
}

void tui_check_prompt_done(tui_app *a, const char *text) {
  char *end = NULL;
  double v = text && *text ? strtod(text, &end) : default_line_kmh(a);
  if (end && (end == text || *end)) {
    tui_app_status(a, 1, "check: '%s' is not a line speed in km/h (e.g. %.0f); C asks again", text,
                   default_line_kmh(a));
    return;
  }
  if (!(v > 0 && v <= BL_CHECK_LINE_KMH_MAX)) {
    tui_app_status(a, 1, "check: line speed %g km/h is not allowed (0 < line speed <= %g km/h); C asks again", v,
                   BL_CHECK_LINE_KMH_MAX);
    return;
  }
  int fe;
  bl_approach s = check_solver(a, &fe);
  a->check_line_kmh = v;
  a->check_pending = 1;
  tui_app_status(a, 0, "EN 1991-2 check running: %s, line speed %.0f km/h, HSLM-A1..A10 (the workbench waits)...",
                 s == BL_CHECK_EN_BEAM ? "bridge-only" : bl_approach_title(s), v);
}

static void line(tui_app *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void line(tui_app *a, const char *fmt, ...) {
  if (a->check_nlines >= TUI_CHECK_LINES) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(a->check_lines[a->check_nlines++], sizeof a->check_lines[0], fmt, ap);
  va_end(ap);
}

static void run_check(tui_app *a) {
  bl_model m;
  bl_error err;
  bl_error_clear(&err);
  if (tui_resolved_copy(a, &m, 1, &err)) {
    tui_app_status(a, 1, "check: %s", err.msg);
    return;
  }
  int fe;
  bl_approach solver = check_solver(a, &fe);
  double step = solver == BL_CHECK_EN_BEAM ? m.study.v_step : fmax(m.study.v_step, TUI_CHECK_STEP_INTERACTION);
  bl_train *trains = NULL;
  int ntrains = 0;
  bl_check_result r;
  memset(&r, 0, sizeof r);
  bl_check_opts o = {.line_speed_kmh = a->check_line_kmh, .v_step = step, .solver = solver, .material = -1};
  int rc = bl_check_trains_for_span(a->plugins, NULL, m.bridge.L, &trains, &ntrains, &err);
  if (!rc) rc = bl_check_run(&m, trains, ntrains, &o, &r, &err);
  tui_run *run = rc ? NULL : tui_run_new(TUI_RUN_SPECTRUM, &m);
  if (run) {
    run->rows = calloc((size_t)r.nspeeds, sizeof *run->rows);
    if (run->rows) {
      for (int k = 0; k < r.nspeeds; k++) {
        bl_spectrum_row *row = &run->rows[run->nrows++];
        row->v = r.trains[0].rows[k].v, row->done = 1;
        for (int i = 0; i < r.ntrains; i++) {
          const bl_check_speed *s = &r.trains[i].rows[k];
          if (s->w > row->pk[BL_QTY_DISP].value) row->pk[BL_QTY_DISP] = (bl_peak){s->w, s->x_w, NAN};
          if (s->a > row->pk[BL_QTY_ACC_FILTERED].value) row->pk[BL_QTY_ACC_FILTERED] = row->pk[BL_QTY_ACC] = (bl_peak){s->a, s->x_a, NAN};
        }
      }
      run->complete = 1, run->L = m.bridge.L, run->npoints = r.npoints;
      run->cutoff_Hz = solver == BL_CHECK_EN_BEAM ? r.f_lim_Hz : r.lp_fc_Hz;
      snprintf(run->solver, sizeof run->solver, "EN check");
      snprintf(run->tag, sizeof run->tag, "EN HSLM envelope");
      tui_runs_add(&a->runs, run);
      a->quantity = BL_QTY_ACC_FILTERED;
      a->plot_valid = 0;
    } else {
      tui_run_free(run);
    }
  }
  a->check_nlines = 0;
  if (rc) {
    tui_app_status(a, 1, "check: %s", err.msg);
  } else {
    char mat[160];
    bl_check_material_text(&r, mat, sizeof mat);
    line(a, "EN 1991-2 check: %s", r.pass ? "PASS" : "FAIL");
    bl_approach run_s = a->run_approach ? (bl_approach)a->run_approach : a->model.solver.approach;
    line(a, "solver: %s%s%s%s; the model as edited (ballast.kx = %.4g N/m^2)", r.solver_name,
         fe ? " (the runs' " : "", fe ? bl_approach_title(run_s) : "", fe ? " is no check solver)" : "",
         m.ballast.kx);
    line(a, "line speed %.0f km/h: speeds %.1f..%.1f m/s (%.0f..%.0f km/h), step %g m/s, %d trains", r.line_speed_kmh,
         r.v_min, r.v_max_checked, 3.6 * r.v_min, 3.6 * r.v_max_checked, r.v_step, r.ntrains);
    if (solver == BL_CHECK_EN_BEAM)
      line(a, "damping %.4f %% + delta zeta %.4f %%, material %s", 100 * r.zeta_bridge, 100 * r.delta_zeta, mat);
    else
      line(a, "damping: the model's bridge.zeta %.4f %% and dashpots (bridge.material %s: the bridge-only "
              "solver's Table 6.6 row)", 100 * m.bridge.zeta, mat);
    line(a, "max a = %.3f m/s^2 (%s at %.1f m/s = %.0f km/h), limit %.1f m/s^2: %s", r.a_env,
         r.a_env_train >= 0 ? r.trains[r.a_env_train].name : "-", r.a_env_v, 3.6 * r.a_env_v, r.limit_a,
         r.pass ? "PASS" : "FAIL");
    if (solver != BL_CHECK_EN_BEAM && step > 0.5)
      line(a, "(speed step %g m/s here; `ballast check --solver %s` checks every 0.5 m/s)", step,
           bl_approach_name(solver));
    line(a, "the envelope over the trains is in the plot; any key closes this panel");
    a->mode = TUI_MODE_CHECK;
    tui_app_status(a, !r.pass, "EN 1991-2 check: %s (max a %.2f m/s^2, limit %.1f); C again for another line speed",
                   r.pass ? "PASS" : "FAIL", r.a_env, r.limit_a);
  }
  bl_check_free(&r);
  bl_check_trains_free(trains, ntrains);
  bl_model_free(&m);
}

int tui_check_tick(tui_app *a) {
  if (a->check_pending == 1) { /* the "running" status is drawn first */
    a->check_pending = 2;
    return 0;
  }
  if (a->check_pending != 2) return 0;
  a->check_pending = 0;
  run_check(a);
  return 1;
}
