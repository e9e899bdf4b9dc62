/* cmd_verify.c - `ballast verify [--quick] [--out DIR]`: the
 * verification set of Sect. 5.1 (Figs. 7-9) plus the soil-supported bridge of
 * Sect. 5.4.3, run with Approach 1, Approach 2 and the independent FE
 * reference; a table of maxima, relative differences and NRMSE, PNG
 * overlays of the histories and the Markdown report DIR/verification.md.
 *
 * Acceptance (share/doc/verification.md): Approach 1 vs FE displacement maxima within 2 % and
 * NRMSE within 3 %; accelerations low-pass filtered at the EN 1991-2 cutoff
 * within 5 % in maxima and 8 % in NRMSE.  Approach 2 vs 1 is reported only.
 * NRMSE = RMS(y - y_ref) / RMS(y_ref) over the common time range.
 * A front end: the cases, runs and metrics are the study module's
 * (verify.h), the report the io layer's (verify_report.h); this file parses
 * the options, loads the case models, creates the directories, prints the
 * table and draws the figures. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ballast/plot.h"
#include "ballast/validate.h"
#include "ballast/verify.h"
#include "ballast/verify_report.h"
#include "cli_common.h"
#include "commands.h"


#define BOUND_W_MAX BL_VERIFY_BOUND_W_MAX
#define BOUND_W_NRMSE BL_VERIFY_BOUND_W_NRMSE
#define BOUND_A_MAX BL_VERIFY_BOUND_A_MAX
#define BOUND_A_NRMSE BL_VERIFY_BOUND_A_NRMSE

static const cli_opt verify_opts[] = {
    {"quick", NULL, "reduced set (cases a and e, smooth and irregular) for the test suite, about a minute", 0},
    {"out", "DIR", "directory of verification.md and figures/verification/ (default: the source tree's share/doc)", 0},
    {"no-plots", NULL, "skip the PNG figures", 0},
    {"case", "ID", "run only this case (repeatable): a-smooth, a-irregular, b-..., c-..., d-..., e-smooth, e-irregular", 1},
    {"fe-set", "PATH=VALUE", "change the FE models only (repeatable; a self-test of the acceptance check: a "
     "perturbed reference must break a bound)", 1},
    {NULL, NULL, NULL, 0}};

static const cli_cmd verify_cmd = {
    "verify", "[--quick] [--out DIR] [--no-plots] [--case ID]... [--fe-set PATH=VALUE]...",
    "Run the paper's verification (Sect. 5.1, Figs. 7-9, and the soil case of Sect. 5.4.3) with\n"
    "Approach 1, Approach 2 and the FE reference; print maxima, differences and NRMSE; write\n"
    "DIR/verification.md and PNG overlays.  Exit status 1 when an acceptance bound is broken.",
    "Cases: (a) base kx, cx; (b) 10 kx; (c) 10 cx; (d) cob = 8.7 kN s/m^2; (e) soil-supported\n"
    "bridge of Sect. 5.4.3 with the 2-DOF vehicle; each on smooth track and on the German\n"
    "high-disturbance irregularity (seed 1).  Bounds, Approach 1 vs FE: |w| maxima 2 %, NRMSE 3 %;\n"
    "filtered |a| maxima 5 %, NRMSE 8 %.  NRMSE = RMS(y - y_ref) / RMS(y_ref).",
    verify_opts, 0, 0};

typedef bl_verify_case vcase;
typedef bl_verify_job vjob;
#define CASES (bl_verify_case_at(0))
#define NCASES BL_VERIFY_NCASES
#define SOLVERS bl_verify_solvers
#define SOLVER_LABEL bl_verify_solver_label
#define rel bl_verify_rel
#define decimate bl_verify_decimate

static double cutoff_of(const bl_model *m) {
  return bl_response_cutoff(m, 0);
}

/* ---- files ------------------------------------------------------------------- */
static int mkdir_p(const char *path) {
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", path);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = 0;
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
    *p = '/';
  }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
  return 0;
}

static int plot_case(const char *dir, const vcase *c, const vjob *const jb[3], double *const cols[3][2][3], double fc) {
  static const char *const pname[2] = {"Lb/4", "Lb/2"}, *const pfile[2] = {"quarter", "mid"};
  const double vm[2] = {jb[0]->info.tB, jb[0]->info.tC};
  const char *const vml[2] = {"tB", "tC"};
  int rc = 0;
  for (int p = 0; p < 2 && !rc; p++)
    for (int q = 0; q < 2 && !rc; q++) {
      bl_series ser[3];
      double *ys[3] = {NULL, NULL, NULL}, *ts[3] = {NULL, NULL, NULL};
      for (int s = 0; s < 3; s++) {
        const long n = jb[s]->h.nt;
        ys[s] = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
        ts[s] = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
        if (!ys[s] || !ts[s]) { rc = -1; break; }
        /* displacement in mm, acceleration (filtered) in m/s^2 */
        ser[s].n = decimate(jb[s]->h.t, q == 0 ? cols[s][p][0] : cols[s][p][2], n, q == 0 ? 1e3 : 1.0, ts[s], ys[s]);
        ser[s].label = SOLVER_LABEL[s];
        ser[s].x = ts[s];
        ser[s].y = ys[s];
        ser[s].ylo = ser[s].yhi = NULL;
      }
      char title[256], ylabel[96], path[1200];
      snprintf(title, sizeof title, "%s: %s at x = %s", c->title, q == 0 ? "bridge displacement" : "bridge acceleration",
               pname[p]);
      if (q == 0) snprintf(ylabel, sizeof ylabel, "w_b [mm]");
      else snprintf(ylabel, sizeof ylabel, "a_b low-pass %.1f Hz [m/s^2]", fc);
      snprintf(path, sizeof path, "%s/figures/verification/%s-%s-%s.png", dir, c->id, q == 0 ? "w" : "a", pfile[p]);
      bl_plot pl = {title, "t [s]", ylabel, 3, ser, 2, vm, vml, 0, 0, NULL, 1000, 500, 0, NULL, BL_KEY_BELOW, 0, NULL, NULL, NULL, NULL, 0, 0, 0};
      bl_error err;
      if (!rc && bl_plot_png(&pl, path, &err) != 0) {
        cli_message("ballast: verify: ", err.msg);
        rc = -1;
      }
      for (int s = 0; s < 3; s++) { free(ys[s]); free(ts[s]); }
    }
  return rc;
}

/* ---- convergence (full set only) ------------------------------------------------- */
/* ---- the command ------------------------------------------------------------------- */
static int load_case(const bl_plugins *pl, const vcase *c, bl_model *m) {
  bl_error err;
  bl_error_clear(&err);
  if (bl_model_load(c->preset, m, &err) != 0) { /* load -> the case's overrides -> ready */
    bl_error_prefix(&err, "verify case %s: ", c->id);
    return cli_fail(&err);
  }
  for (int k = 0; c->sets[k]; k++)
    if (bl_model_apply_set(m, c->sets[k], &err) != 0) {
      bl_error_prefix(&err, "verify case %s, %s: ", c->id, c->sets[k]);
      return cli_fail(&err);
    }
  if (bl_model_ready(pl, m, NULL, 0, &err) != 0) {
    bl_error_prefix(&err, "verify case %s: ", c->id);
    return cli_fail(&err);
  }
  return 0;
}

/* the runs go in parallel threads; OpenBLAS threads inside them would only
 * oversubscribe the cores */
extern void openblas_set_num_threads(int);

int bl_cmd_verify(int argc, char **argv) {
  cli_args a;
  int rc = cli_parse(&verify_cmd, argc, argv, &a);
  if (rc >= 0) return rc;
  openblas_set_num_threads(1);
  const int quick = cli_flag(&a, "quick"), plots = !cli_flag(&a, "no-plots") && bl_gnuplot_available();
  const char *out = cli_str(&a, "out");
  if (out && !strcmp(out, "-")) return cli_usage("--out: verify writes a folder of files; '-' is not one");
  if (out && (rc = cli_check_outdir(out))) return rc;
  char outdir[1024];
  if (out)
    snprintf(outdir, sizeof outdir, "%s", out);
  else
    snprintf(outdir, sizeof outdir, "%s/../doc", bl_data_dir());
  char figdir[1100];
  snprintf(figdir, sizeof figdir, "%s/figures/verification", outdir);
  if (mkdir_p(outdir) != 0 || (plots && mkdir_p(figdir) != 0))
    return cli_usage("--out %s: cannot create the directory (%s)", outdir, strerror(errno));
  char report[1200];
  snprintf(report, sizeof report, "%s/verification.md", outdir);
  const char *outs[1] = {report};
  if ((rc = cli_check_outputs(outs, 1))) return rc;

  bl_plugins *pl = NULL;
  bl_error err;
  bl_error_clear(&err);
  if (bl_plugins_load(&pl, &err) != 0) return cli_fail(&err);

  int idx[NCASES], nc = 0;
  int icase = -1, ifes = -1;
  for (int k = 0; verify_opts[k].name; k++) {
    if (strcmp(verify_opts[k].name, "case") == 0) icase = k;
    if (strcmp(verify_opts[k].name, "fe-set") == 0) ifes = k;
  }
  const int nsel = a.nval[icase], nfes = a.nval[ifes];
  for (int k = 0; k < nsel; k++) {
    int found = 0;
    for (int i = 0; i < NCASES; i++) found |= strcmp(CASES[i].id, a.val[icase][k]) == 0;
    if (!found) {
      bl_plugins_free(pl);
      return cli_usage("--case %s: unknown case; allowed a-smooth, a-irregular, b-smooth, b-irregular, c-smooth, "
                       "c-irregular, d-smooth, d-irregular, e-smooth, e-irregular", a.val[icase][k]);
    }
  }
  for (int i = 0; i < NCASES; i++) {
    int sel = nsel == 0 ? (!quick || CASES[i].quick) : 0;
    for (int k = 0; k < nsel; k++) sel |= strcmp(CASES[i].id, a.val[icase][k]) == 0;
    if (sel) idx[nc++] = i;
  }
  bl_model models[NCASES];
  int nloaded = 0;
  for (int i = 0; i < nc; i++, nloaded++)
    if ((rc = load_case(pl, &CASES[idx[i]], &models[i]))) {
      bl_model_free(&models[i]);
      break;
    }
  /* FE models: the case models, or copies changed by --fe-set */
  bl_model femodels[NCASES];
  int nfem = 0;
  for (int i = 0; i < nc && !rc && nfes > 0; i++, nfem++) {
    if (bl_model_copy(&femodels[i], &models[i], &err) != 0) { rc = cli_fail(&err); break; }
    for (int k = 0; k < nfes && !rc; k++) {
      const char *set = a.val[ifes][k];
      if (!strchr(set, '=') || bl_model_apply_set(&femodels[i], set, &err) != 0) {
        char msg[sizeof err.msg + 512];
        snprintf(msg, sizeof msg, "--fe-set %s: %s", set, strchr(set, '=') ? err.msg : "not PATH=VALUE");
        cli_message("ballast: ", msg);
        rc = CLI_USAGE;
      }
    }
    if (!rc && bl_model_ready(pl, &femodels[i], NULL, 0, &err) != 0)
      rc = cli_fail(&err);
  }
  if (rc) {
    for (int i = 0; i < nloaded; i++) bl_model_free(&models[i]);
    for (int i = 0; i < nfem; i++) bl_model_free(&femodels[i]);
    bl_plugins_free(pl);
    return rc;
  }
  /* convergence: mesh and dt of the FE, Nr of Approach 1 on case (a) irregular */
  const double conv_h[3] = {0.1225, 0.06125, 0.030625}, conv_dt[3] = {2e-4, 1e-4, 5e-5};
  const int conv_nr[3] = {50, 100, 200};
  const int nconv = (quick || nsel > 0 || nfes > 0) ? 0 : 9;
  bl_model cmodels[9];
  int ncm = 0, ia_conv = -1;
  if (nconv) {
    int ia = -1;
    for (int i = 0; i < nc; i++)
      if (strcmp(CASES[idx[i]].id, "a-irregular") == 0) ia = i;
    for (int k = 0; k < 9 && ia >= 0; k++) {
      if (bl_model_copy(&cmodels[k], &models[ia], &err) != 0) { rc = cli_fail(&err); break; }
      ncm++;
      if (k < 3) cmodels[k].solver.fe_h = conv_h[k];
      else if (k < 6) cmodels[k].solver.dt = conv_dt[k - 3];
      else cmodels[k].solver.Nr = conv_nr[k - 6];
    }
    ia_conv = ia;
  }
  const int njobs = 3 * nc + (rc ? 0 : ncm);
  vjob *jobs = calloc((size_t)(njobs > 0 ? njobs : 1), sizeof(vjob));
  if (!jobs || rc) {
    free(jobs);
    for (int i = 0; i < nc; i++) bl_model_free(&models[i]);
    for (int i = 0; i < nfem; i++) bl_model_free(&femodels[i]);
    for (int k = 0; k < ncm; k++) bl_model_free(&cmodels[k]);
    bl_plugins_free(pl);
    return rc ? rc : cli_usage("verify: out of memory");
  }
  for (int i = 0; i < nc; i++)
    for (int s = 0; s < 3; s++) {
      vjob *j = &jobs[3 * i + s];
      j->m = (s == 2 && nfem > 0) ? &femodels[i] : &models[i];
      j->a = SOLVERS[s];
      j->v = models[i].study.speed;
    }
  for (int k = 0; k < ncm; k++) {
    vjob *j = &jobs[3 * nc + k];
    j->m = &cmodels[k];
    j->a = k < 6 ? BL_APPROACH_FE : BL_APPROACH_1;
    j->v = cmodels[k].study.speed;
  }
  cli_sigint_install();
  fprintf(stderr, "verify: %d cases x 3 solvers%s ...\n", nc, ncm ? " + 9 convergence runs" : "");
  const double t0 = cli_now();
  bl_verify_run_jobs(jobs, njobs, &cli_cancel);
  const double wall = cli_now() - t0;
  cli_sigint_restore();

  int failed = 0, broken = 0;
  for (int i = 0; i < njobs; i++)
    if (jobs[i].rc) {
      fprintf(stderr, "ballast: verify: %s on %s: %s\n", bl_approach_title(jobs[i].a),
              i < 3 * nc ? CASES[idx[i / 3]].id : "convergence", jobs[i].err.msg);
      failed = jobs[i].rc == BL_ECANCEL ? 130 : 1;
    }

  printf("%-36s %-5s %10s %10s %10s | %8s %8s %8s %8s | %8s %8s\n", "case", "x", "w A1 [mm]", "w FE [mm]", "af FE",
         "dw 1-FE", "nr_w", "daf 1-FE", "nr_af", "dw 2-1", "daf 2-1");
  double worst[4] = {0, 0, 0, 0}, cutoff[NCASES];
  bl_verify_point pms[NCASES][2];
  const bl_verify_case *rcases[NCASES];
  for (int i = 0; i < nc && !failed; i++) {
    const vjob *jb[3] = {&jobs[3 * i], &jobs[3 * i + 1], &jobs[3 * i + 2]};
    const double fc = cutoff[i] = cutoff_of(&models[i]);
    bl_verify_point *pm = pms[i];
    bl_verify_cols vc;
    rcases[i] = &CASES[idx[i]];
    if (bl_verify_metrics(jb, fc, pm, &vc, &err) != 0) {
      fprintf(stderr, "ballast: verify: out of memory\n");
      failed = 1;
    }
    for (int p = 0; p < 2 && !failed; p++) {
      const double dw = pm[p].dw, daf = pm[p].daf;
      const int ok = pm[p].pass;
      if (!ok) broken++;
      worst[0] = fmax(worst[0], fabs(dw));
      worst[1] = fmax(worst[1], pm[p].nr_w[0]);
      worst[2] = fmax(worst[2], fabs(daf));
      worst[3] = fmax(worst[3], pm[p].nr_af[0]);
      printf("%-36s %-5s %10.5f %10.5f %10.4f | %+7.2f%% %7.2f%% %+7.2f%% %7.2f%% | %+7.2f%% %+7.2f%%%s\n",
             CASES[idx[i]].title, p ? "Lb/2" : "Lb/4", 1e3 * pm[p].w[0], 1e3 * pm[p].w[2], pm[p].af[2], 100 * dw,
             100 * pm[p].nr_w[0], 100 * daf, 100 * pm[p].nr_af[0], 100 * rel(pm[p].w[1], pm[p].w[0]),
             100 * rel(pm[p].af[1], pm[p].af[0]), ok ? "" : "  BOUND BROKEN");
    }
    if (!failed && plots && plot_case(outdir, &CASES[idx[i]], jb, vc.y, fc) != 0) failed = 1;
    bl_verify_cols_free(&vc);
  }
  if (!failed) {
    bl_verify_conv cr[9];
    if (ncm == 9) {
      const double fc = cutoff_of(&cmodels[0]);
      for (int k = 0; k < 9; k++) {
        if (k < 3) snprintf(cr[k].label, sizeof cr[k].label, "FE h = %.5g m", conv_h[k]);
        else if (k < 6) snprintf(cr[k].label, sizeof cr[k].label, "FE dt = %.3g s", conv_dt[k - 3]);
        else snprintf(cr[k].label, sizeof cr[k].label, "Approach 1 Nr = %d", conv_nr[k - 6]);
        bl_verify_conv_from(&jobs[3 * nc + k], &jobs[3 * ia_conv + 2], fc, &cr[k]);
      }
    }
    const bl_verify_report vr = {quick, models[0].study.speed, (const char *const *)a.val[ifes], nfes, nc, rcases,
                                 cutoff, (const bl_verify_point(*)[2])pms, jobs, wall, ncm == 9 ? cr : NULL,
                                 ncm == 9 ? cutoff_of(&cmodels[0]) : 0.0, plots};
    if (bl_write_verify_report(report, &vr, &err) != 0) {
      cli_message("ballast: ", err.msg);
      failed = 1;
    }
  }
  if (!failed) {
    printf("worst A1 vs FE: |dw| %.2f %%, NRMSE w %.2f %%, |daf| %.2f %%, NRMSE af %.2f %%; report %s\n", 100 * worst[0],
           100 * worst[1], 100 * worst[2], 100 * worst[3], report);
    if (broken) fprintf(stderr, "ballast: verify: %d acceptance bound(s) broken (see the table)\n", broken);
  }
  bl_verify_jobs_free(jobs, njobs);
  free(jobs);
  for (int i = 0; i < nc; i++) bl_model_free(&models[i]);
  for (int i = 0; i < nfem; i++) bl_model_free(&femodels[i]);
  for (int k = 0; k < ncm; k++) bl_model_free(&cmodels[k]);
  bl_plugins_free(pl);
  if (failed) return failed;
  return broken ? CLI_FAIL : 0;
}
