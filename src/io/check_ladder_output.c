/* check_ladder_output.c - text, JSON and report section of the check's
 * decomposition ladder (check_ladder_output.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ballast/check_ladder_output.h"
#include "ballast/check_output.h"
#include "ballast/plot.h"

static double pct_change(double a, double ref) { return 100 * (a / ref - 1); }

static int prev_rung(const bl_check_ladder *l, int k) { return bl_check_ladder_prev(l, k); }

static double rung_zeta(const bl_check_ladder *l, int k) { return l->rungs[k].res.zeta_bridge; }

void bl_write_ladder_text(FILE *f, const bl_check_ladder *l) {
  const bl_check_result *r0 = &l->rungs[0].res;
  fprintf(f, "# decomposition ladder: the same %d trains and %d speeds, one change per rung (interaction rungs: %s)\n",
          r0->ntrains, r0->nspeeds, bl_approach_name(l->solver));
  fprintf(f, "%-4s %-50s %8s %8s %11s %-10s %8s %8s %9s\n", "rung", "model", "zeta[%]", "dzeta[%]", "a_env[m/s2]",
          "train", "v[m/s]", "vs prev", "vs rung0");
  for (int k = 0; k < BL_LADDER_RUNGS; k++) {
    const bl_ladder_rung *g = &l->rungs[k];
    if (!g->applies || !g->computed) continue;
    const bl_check_result *r = &g->res;
    int p = prev_rung(l, k);
    char vs[16] = "", v0[16] = "";
    if (p >= 0) snprintf(vs, sizeof vs, "%+.1f%%", pct_change(r->a_env, l->rungs[p].res.a_env));
    if (k) snprintf(v0, sizeof v0, "%+.1f%%", pct_change(r->a_env, r0->a_env));
    fprintf(f, "%-4d %-50s %8.4f %8.4f %11.4f %-10s %8.2f %8s %9s%s\n", k, g->model, 100 * rung_zeta(l, k),
            100 * r->delta_zeta, r->a_env, r->a_env_train >= 0 ? r->trains[r->a_env_train].name : "-", r->a_env_v, vs,
            v0, r->complete ? "" : " (incomplete)");
  }
  fprintf(f, "# a_max per train and rung [m/s2]\n%-14s", "train");
  for (int k = 0; k < BL_LADDER_RUNGS; k++)
    if (l->rungs[k].applies && l->rungs[k].computed) fprintf(f, " %9s%d", "rung ", k);
  fputc('\n', f);
  for (int i = 0; i < r0->ntrains; i++) {
    fprintf(f, "%-14s", r0->trains[i].name);
    for (int k = 0; k < BL_LADDER_RUNGS; k++)
      if (l->rungs[k].applies && l->rungs[k].computed) fprintf(f, " %10.4f", l->rungs[k].res.trains[i].a_max);
    fputc('\n', f);
  }
  for (int k = 3; k <= 4; k++) {
    if (!l->rungs[k].applies) continue;
    if (isfinite(l->zeta_eq[k]))
      fprintf(f, "equivalent damping (rung %d): the bridge-only model without delta zeta needs zeta = %.4f %% to give "
                 "rung %d's envelope %.4f m/s2 (fed back: %.4f m/s2, %d bridge-only checks); the standard gives "
                 "%.4f %% + delta zeta %.4f %% = %.4f %%\n",
              k, 100 * l->zeta_eq[k], k, l->rungs[k].res.a_env, l->a_zeta_eq[k], l->zeta_eq_evals[k], 100 * l->zeta,
              100 * l->delta_zeta, 100 * (l->zeta + l->delta_zeta));
    else
      fprintf(f, "equivalent damping (rung %d): not found\n", k);
  }
  if (l->note[0]) fprintf(f, "# note: %s\n", l->note);
  fprintf(f, "verdict (rung 0): %s. %s\n", !r0->complete ? "INCOMPLETE" : r0->pass ? "PASS" : "FAIL",
          BL_LADDER_VERDICT_NOTE);
}

void bl_check_json_ladder(bl_json *j, const bl_check_ladder *l) {
  bl_json_arr(j, "ladder");
  for (int k = 0; k < BL_LADDER_RUNGS; k++) {
    const bl_ladder_rung *g = &l->rungs[k];
    if (!g->applies || !g->computed) continue;
    const bl_check_result *r = &g->res;
    bl_json_obj(j, NULL);
    bl_json_int(j, "rung", k);
    bl_json_str(j, "model", g->model);
    bl_json_num(j, "zeta", r->zeta_bridge);
    bl_json_num(j, "delta_zeta", r->delta_zeta);
    bl_json_obj(j, "envelope");
    bl_json_num(j, "a_max", r->a_env);
    if (r->a_env_train >= 0) bl_json_str(j, "train", r->trains[r->a_env_train].name);
    else bl_json_num(j, "train", NAN);
    bl_json_num(j, "v", r->a_env_v);
    bl_json_end(j);
    bl_json_arr(j, "trains");
    for (int i = 0; i < r->ntrains; i++) {
      bl_json_obj(j, NULL);
      bl_json_str(j, "name", r->trains[i].name);
      bl_json_num(j, "a_max", r->trains[i].a_max);
      bl_json_num(j, "v_a_max", r->trains[i].v_a_max);
      bl_json_end(j);
    }
    bl_json_end(j);
    bl_json_end(j);
  }
  bl_json_end(j);
  bl_json_obj(j, "zeta_eq");
  if (l->rungs[3].applies) bl_json_num(j, "3", l->zeta_eq[3]);
  if (l->rungs[4].applies) bl_json_num(j, "4", l->zeta_eq[4]);
  bl_json_end(j);
}


int bl_md_check_ladder(FILE *f, const char *dir, const char *model_name, const bl_check_ladder *l, bl_error *err) {
  const bl_check_result *r0 = &l->rungs[0].res;
  fprintf(f, "## What the ballast interaction is worth, step by step\n\nOne ladder of models on the same trains "
             "and speeds; each rung changes one thing (interaction rungs: %s). Rungs 1 to 4 and 6 have the same "
             "structural damping, EN 1991-2 Table 6.6 (or the given zeta); rungs 0 and 5 add the additional "
             "damping delta zeta of EN 1991-2 6.4.6.3.1(3), eq. (6.13), which stands in for the vehicle-bridge "
             "interaction that a moving-force model leaves out. The change of the envelope from one rung to the "
             "next is what that rung's change is worth.\n\n",
          bl_approach_name(l->solver));
  fprintf(f, "| rung | model | ζ [%%] | Δζ [%%] | envelope max a [m/s²] | train | at v [m/s] | vs rung before | vs "
             "rung 0 |\n|---:|---|---:|---:|---:|---|---:|---:|---:|\n");
  for (int k = 0; k < BL_LADDER_RUNGS; k++) {
    const bl_ladder_rung *g = &l->rungs[k];
    if (!g->applies || !g->computed) continue;
    const bl_check_result *r = &g->res;
    int p = prev_rung(l, k);
    char vs[400] = "", v0[24] = ""; /* %+.1f of any double fits */
    if (p >= 0) snprintf(vs, sizeof vs, "%+.1f %% (rung %d)", pct_change(r->a_env, l->rungs[p].res.a_env), p);
    if (k) snprintf(v0, sizeof v0, "%+.1f %%", pct_change(r->a_env, r0->a_env));
    fprintf(f, "| %d | %s%s | %.4f | %.4f | %.3f | %s | %.1f | %s | %s |\n", k, g->model,
            r->complete ? "" : " (incomplete)", 100 * r->zeta_bridge, 100 * r->delta_zeta, r->a_env,
            r->a_env_train >= 0 ? r->trains[r->a_env_train].name : "-", r->a_env_v, vs, v0);
  }
  fprintf(f, "\nmax a per train and rung [m/s²]:\n\n| train |");
  int nr = 0;
  for (int k = 0; k < BL_LADDER_RUNGS; k++)
    if (l->rungs[k].applies && l->rungs[k].computed) fprintf(f, " rung %d |", k), nr++;
  fprintf(f, "\n|---|");
  for (int k = 0; k < nr; k++) fprintf(f, "---:|");
  fputc('\n', f);
  for (int i = 0; i < r0->ntrains; i++) {
    fprintf(f, "| %s |", r0->trains[i].name);
    for (int k = 0; k < BL_LADDER_RUNGS; k++)
      if (l->rungs[k].applies && l->rungs[k].computed) fprintf(f, " %.3f |", l->rungs[k].res.trains[i].a_max);
    fputc('\n', f);
  }
  fputc('\n', f);
  for (int k = 3; k <= 4; k++) {
    if (!l->rungs[k].applies) continue;
    if (isfinite(l->zeta_eq[k]))
      fprintf(f, "**Equivalent damping (rung %d):** the bridge-only model without Δζ gives rung %d's envelope "
                 "%.3f m/s² with ζ = %.4f %% (root finding on ζ; fed back: %.3f m/s²). The standard's model uses "
                 "%.4f %% + Δζ %.4f %% = %.4f %%.\n\n",
              k, k, l->rungs[k].res.a_env, 100 * l->zeta_eq[k], l->a_zeta_eq[k], 100 * l->zeta, 100 * l->delta_zeta,
              100 * (l->zeta + l->delta_zeta));
    else
      fprintf(f, "**Equivalent damping (rung %d):** not found (no bridge-only ζ in 0.001 … 19 %% gives it).\n\n", k);
  }
  if (l->note[0]) fprintf(f, "Note: %s\n\n", l->note);
  fprintf(f, "**Verdict: %s.** %s\n\n", !r0->complete ? "INCOMPLETE" : r0->pass ? "PASS" : "FAIL",
          BL_LADDER_VERDICT_NOTE);
  if (!dir) return 0; /* the report goes to standard output: no plot */
  /* one plot: the envelope of every rung over speed with the limit */
  int nsp = r0->nspeeds, ns = 0;
  double *buf = malloc(sizeof(double) * (size_t)nsp * (BL_LADDER_RUNGS + 1));
  bl_series ser[BL_LADDER_RUNGS];
  char lab[BL_LADDER_RUNGS][48];
  if (!buf) {
    fprintf(f, "*Ladder plot: not drawn (out of memory)*\n\n");
    bl_error_set(err, BL_ENOMEM, "out of memory (ladder plot)");
    return 1;
  }
  double *v = buf + (size_t)BL_LADDER_RUNGS * nsp;
  for (int s = 0; s < nsp; s++) v[s] = r0->trains[0].rows[s].v;
  for (int k = 0; k < BL_LADDER_RUNGS; k++) {
    const bl_ladder_rung *g = &l->rungs[k];
    if (!g->applies || !g->computed) continue;
    double *a = buf + (size_t)ns * nsp;
    for (int s = 0; s < nsp; s++) {
      a[s] = NAN;
      for (int i = 0; i < g->res.ntrains; i++) {
        const bl_check_speed *sp = &g->res.trains[i].rows[s];
        if (sp->done && (isnan(a[s]) || sp->a > a[s])) a[s] = sp->a;
      }
    }
    snprintf(lab[ns], sizeof lab[ns], "rung %d%s", k, k == 0 ? " (EN check)" : k == 3 ? " (paper's model)" : "");
    ser[ns] = (bl_series){.label = lab[ns], .n = nsp, .x = v, .y = a};
    ns++;
  }
  char title[600], hl[64], path[4200];
  snprintf(title, sizeof title, "%s: acceleration envelope over the trains, rung by rung", model_name);
  snprintf(hl, sizeof hl, "limit %.1f m/s^2", r0->limit_a);
  bl_plot p = {.title = title, .xlabel = "train speed v [m/s]", .ylabel = "max |a| [m/s^2]", .nseries = ns,
               .series = ser, .has_hline = 1, .hline = r0->limit_a, .hline_label = hl, .x2_factor = 3.6,
               .x2label = "v [km/h]"};
  snprintf(path, sizeof path, "%s/ladder.png", dir);
  int failed = 0;
  bl_error e;
  if (bl_plot_png(&p, path, &e) == 0) {
    fprintf(f, "![The envelopes of all rungs over speed with the limit](ladder.png)\n\n*The envelopes of all rungs "
               "over speed with the limit*\n\n");
  } else {
    fprintf(f, "*Ladder plot: not drawn (%s)*\n\n", e.msg);
    if (err) *err = e;
    failed = 1;
  }
  free(buf);
  return failed;
}
