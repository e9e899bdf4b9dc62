/* tui_actions.h - internal: the workbench actions that reach beyond the
 * field list (runs, prompts, exports, model files, plugins).  No curses. */
#ifndef BALLAST_TUI_ACTIONS_H
#define BALLAST_TUI_ACTIONS_H

#include "tui_app.h"

/* Copy of the current model with train and PSD resolved (validated when
 * validate); caller frees with bl_model_free. */
int tui_resolved_copy(tui_app *a, bl_model *out, int validate, bl_error *err);
/* Start a spectrum, a crossing at study.speed or the sweep. */
void tui_start_job(tui_app *a, tui_job_kind kind);
/* Take the finished job's runs into the run list. */
void tui_collect_job(tui_app *a);
void tui_prompt_done(tui_app *a);
const char *tui_default_save_path(tui_app *a);
/* Replace the model by name_or_path (force: even with unsaved edits). */
int tui_load_model(tui_app *a, const char *name_or_path, int force);
void tui_open_study_menu(tui_app *a);
/* Left/Right on train.name or irregularity.psd: the next/previous plugin
 * of that kind.  Returns 1 when p is such a field (done or refused). */
int tui_cycle_plugin(tui_app *a, const bl_param *p, int dir);
/* EN 1991-2 check of the current model as edited, with the runs' solver
 * and the model's bridge.material (tui_check.c): C asks for the line speed
 * (default study.v_max / 1.2), tui_check_prompt_done takes the answer,
 * tui_check_tick runs it one redraw later (1: something changed) and shows
 * the verdict in a panel; the envelope is added as a run. */
void tui_run_check(tui_app *a);
void tui_check_prompt_done(tui_app *a, const char *text);
int tui_check_tick(tui_app *a);
/* L in the check's panel: the ladder of the same check as a worker job;
 * tui_check_ladder_collect shows its rung table when it has finished. */
void tui_check_ladder_start(tui_app *a);
void tui_check_ladder_collect(tui_app *a);
int tui_export_png(tui_app *a, const char *path, bl_error *err);
int tui_export_csv(tui_app *a, const char *path, bl_error *err);

#endif
