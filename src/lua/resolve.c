/* resolve.c - turning names in a model into data: train.name into cars,
 * irregularity.psd into a spectrum, irregularity.file into samples; and
 * calling regression plugins.  After bl_plugins_resolve a model holds only
 * plain C data, so solvers never call Lua. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lauxlib.h>
#include "ballast/params.h"
#include "plugins_impl.h"

#define PSD_SAMPLES 400

static void list_names(const bl_plugins *reg, bl_plugin_kind kind, char *buf, size_t len) {
  size_t u = 0;
  buf[0] = '\0';
  int n = bl_plugins_count(reg, kind);
  for (int i = 0; i < n && u < len; i++)
    u += (size_t)snprintf(buf + u, len - u, "%s%s", i ? ", " : "",
                          bl_plugin_name(bl_plugins_get(reg, kind, i)));
  if (!n) snprintf(buf, len, "(none loaded)");
}

/* S(Omega) of a function plugin at n log-spaced points over [Om0, Om1]. */
static int sample_psd(const bl_plugins *reg, const bl_plugin *pl, double Om0, double Om1,
                      bl_psd *psd, bl_error *err) {
  lua_State *L = reg->L;
  *psd = pl->psd;
  psd->omega = malloc(PSD_SAMPLES * sizeof(double));
  psd->S = malloc(PSD_SAMPLES * sizeof(double));
  if (!psd->omega || !psd->S) {
    bl_psd_free(psd);
    return bl_error_set(err, BL_ENOMEM, "out of memory sampling PSD '%s'", pl->name);
  }
  psd->n = PSD_SAMPLES;
  int top = lua_gettop(L);
  lua_pushcfunction(L, bl_lua_traceback);
  lua_rawgeti(L, LUA_REGISTRYINDEX, pl->ref);
  lua_getfield(L, -1, "S");
  int fn = lua_gettop(L), h = top + 1;
  bl_lua_box_budget(L, PLUGIN_CALL_BUDGET);
  for (int i = 0; i < PSD_SAMPLES; i++) {
    double Om = Om0 * pow(Om1 / Om0, (double)i / (PSD_SAMPLES - 1));
    if (i == PSD_SAMPLES - 1) Om = Om1;
    lua_pushvalue(L, fn);
    lua_pushnumber(L, Om);
    if (lua_pcall(L, 1, 1, h) != LUA_OK) {
      bl_error_set(err, BL_ELUA, "irregularity.psd = \"%s\" (%s): S(%g) failed: %s", pl->name,
                   pl->file, Om, lua_tostring(L, -1));
      lua_settop(L, top);
      bl_psd_free(psd);
      return BL_ELUA;
    }
    double s = lua_tonumber(L, -1);
    int ok = lua_type(L, -1) == LUA_TNUMBER && isfinite(s) && s >= 0;
    lua_pop(L, 1);
    if (!ok) {
      lua_settop(L, top);
      bl_psd_free(psd);
      return bl_error_set(err, BL_EINVAL,
                          "irregularity.psd = \"%s\" (%s): S(%g rad/m) must return a finite number "
                          ">= 0 [m^2/(rad/m)]",
                          pl->name, pl->file, Om);
    }
    psd->omega[i] = Om;
    psd->S[i] = s;
  }
  lua_settop(L, top);
  return BL_OK;
}

int bl_plugins_psd(const bl_plugins *reg, const char *name, double lambda_min, double lambda_max,
                   bl_psd *psd, bl_error *err) {
  memset(psd, 0, sizeof *psd);
  const bl_plugin *pl = bl_plugins_find(reg, BL_PLUGIN_PSD, name);
  if (!pl) {
    if (bl_psd_builtin(name, psd, NULL) == BL_OK) return BL_OK;
    char names[600];
    list_names(reg, BL_PLUGIN_PSD, names, sizeof names);
    return bl_error_set(err, BL_EINVAL,
                        "irregularity.psd = \"%s\": no PSD of that name; available: %s (see "
                        "`ballast plugins`)",
                        name, names);
  }
  if (!pl->psd_fn) return bl_psd_copy(psd, &pl->psd, err);
  /* cover the model's band and the plugin's own */
  double lmin = pl->psd.lambda_min, lmax = pl->psd.lambda_max;
  if (lambda_min > 0 && lambda_min < lmin) lmin = lambda_min;
  if (lambda_max > lmax) lmax = lambda_max;
  return sample_psd(reg, pl, 2 * M_PI / lmax, 2 * M_PI / lmin, psd, err);
}

/* --- irregularity files ----------------------------------------------------------- */

/* Read the CSV of irregularity.file (at most BL_READ_MAX_DATA bytes); the
 * parser is the data layer's (irregularity.h). */
static int irregularity_csv(const char *path, double **xo, double **ro, int *no, bl_error *err) {
  *xo = *ro = NULL;
  *no = 0;
  char *src = NULL;
  size_t len = 0;
  int rc = bl_read_file_max(path, &src, &len, BL_READ_MAX_DATA, err);
  if (rc) {
    bl_error_prefix(err, "irregularity.file: ");
    return rc;
  }
  rc = bl_irregularity_csv_buffer(src, len, path, xo, ro, no, err);
  free(src);
  return rc;
}

/* A relative irregularity.file is looked up beside the model file first. */
static void file_path(const bl_model *m, char *out, size_t len) {
  const char *f = m->irregularity.file;
  const char *slash = strrchr(m->source, '/');
  if (f[0] != '/' && slash) {
    snprintf(out, len, "%.*s/%s", (int)(slash - m->source), m->source, f);
    FILE *t = fopen(out, "r");
    if (t) {
      fclose(t);
      return;
    }
  }
  snprintf(out, len, "%s", f);
}

/* --- resolution ------------------------------------------------------------------- */

/* what: how the name is introduced in messages ("train.name = ", "train ") */
static int train_lookup(const bl_plugins *reg, const char *what, const char *name, bl_train *out,
                        bl_error *err) {
  const bl_plugin *tp = bl_plugins_find(reg, BL_PLUGIN_TRAIN, name);
  if (tp) return bl_train_copy(out, &tp->train, err);
  /* a plugin of that name that failed to load (e.g. a train without axles) */
  char tag[BL_NAME_MAX + 16];
  snprintf(tag, sizeof tag, "train '%s'", name);
  for (int i = 0; i < bl_plugins_failure_count(reg); i++)
    if (strstr(bl_plugins_failure_msg(reg, i), tag))
      return bl_error_set(err, BL_EINVAL, "%s\"%s\": its plugin failed to load: %s", what, name,
                          bl_plugins_failure_msg(reg, i));
  char names[800];
  list_names(reg, BL_PLUGIN_TRAIN, names, sizeof names);
  /* a file named for the train that failed before it returned a name (an
   * error, the instruction budget) */
  for (int i = 0; i < bl_plugins_failure_count(reg); i++) {
    const char *f = bl_plugins_failure_file(reg, i), *base = strrchr(f, '/');
    base = base ? base + 1 : f;
    size_t nl = strlen(name);
    if (strncmp(base, name, nl) == 0 && strcmp(base + nl, ".lua") == 0)
      return bl_error_set(err, BL_EINVAL,
                          "%s\"%s\": no train plugin of that name (available: %s); the plugin file %s "
                          "failed to load: %s",
                          what, name, names, f, bl_plugins_failure_msg(reg, i));
  }
  return bl_error_set(err, BL_EINVAL,
                      "%s\"%s\": no train plugin of that name; available: %s (see `ballast plugins`)",
                      what, name, names);
}

int bl_plugins_train(const bl_plugins *reg, const char *name, bl_train *out, bl_error *err) {
  return train_lookup(reg, "train ", name, out, err);
}

int bl_plugins_resolve(const bl_plugins *reg, bl_model *m, bl_error *err) {
  int rc;
  /* train */
  bl_train cars;
  if ((rc = train_lookup(reg, "train.name = ", m->train.name, &cars, err))) return rc;
  bl_train_free(&m->train.cars);
  m->train.cars = cars;
  /* spectrum: resolved whenever the name is known, required for kind = psd */
  bl_psd psd;
  rc = bl_plugins_psd(reg, m->irregularity.psd, m->irregularity.lambda_min,
                      m->irregularity.lambda_max, &psd, err);
  if (rc && m->irregularity.kind == BL_IRR_PSD) return rc;
  bl_psd_free(&m->irregularity.psd_data);
  memset(&m->irregularity.psd_data, 0, sizeof m->irregularity.psd_data);
  if (!rc) m->irregularity.psd_data = psd;
  bl_error_clear(err);
  /* data file */
  free(m->irregularity.file_x);
  free(m->irregularity.file_r);
  m->irregularity.file_x = m->irregularity.file_r = NULL;
  m->irregularity.file_n = 0;
  if (m->irregularity.kind == BL_IRR_FILE) {
    if (!m->irregularity.file[0])
      return bl_error_set(err, BL_EINVAL,
                          "irregularity.kind = \"file\" needs irregularity.file (a CSV of x [m], r [m])");
    char path[1100];
    file_path(m, path, sizeof path);
    if ((rc = irregularity_csv(path, &m->irregularity.file_x, &m->irregularity.file_r,
                                  &m->irregularity.file_n, err)))
      return rc;
  }
  return BL_OK;
}

/* --- regressions ------------------------------------------------------------------ */

static int regression_eval(const bl_plugins *reg, const char *name, const bl_model *m, double input, int nopt,
                           const char *const *opt_names, const double *opt_values, double *value, double *cx,
                           bl_error *err);

static const bl_plugin *find_regression(const bl_plugins *reg, const char *name, bl_error *err) {
  const bl_plugin *pl = bl_plugins_find(reg, BL_PLUGIN_REGRESSION, name);
  if (!pl) {
    char names[600];
    list_names(reg, BL_PLUGIN_REGRESSION, names, sizeof names);
    bl_error_set(err, BL_EINVAL, "regression '%s': not found; available: %s", name ? name : "", names);
  }
  return pl;
}

int bl_plugins_regression(const bl_plugins *reg, const char *name, const bl_model *m, double input,
                          int nopt, const char *const *opt_names, const double *opt_values,
                          double *value, bl_error *err) {
  return regression_eval(reg, name, m, input, nopt, opt_names, opt_values, value, NULL, err);
}

/* kx(w_b0) regressions into a table (kx_rule.h): nodes 100 per decade over
 * w_b0 = 1e-6 .. 1 m, the contiguous range in which the regression gives a
 * positive kx (and cx, when its second result names one), containing the
 * most nodes. */
int bl_plugins_kx_rule(const bl_plugins *reg, const char *name, const bl_model *m, bl_kx_rule *out, bl_error *err) {
  memset(out, 0, sizeof *out);
  const bl_plugin *pl = find_regression(reg, name, err);
  if (!pl) return BL_EINVAL;
  if (strcmp(pl->target, "ballast.kx") || strcmp(pl->input, "w_b0"))
    return bl_error_set(err, BL_EINVAL, "kx rule '%s': the regression gives %s from %s; a kx rule needs ballast.kx "
                        "from w_b0 (the midspan deflection in m)", name, pl->target[0] ? pl->target : "(no target)",
                        pl->input[0] ? pl->input : "(no input)");
  enum { N = 601 };
  double *lw = malloc(sizeof(double) * N * 3), *kx = lw ? lw + N : NULL, *cx = lw ? lw + 2 * N : NULL;
  int *ok = calloc(N, sizeof(int));
  if (!lw || !ok) {
    free(lw), free(ok);
    return bl_error_set(err, BL_ENOMEM, "out of memory (kx rule)");
  }
  int any_cx = 0, all_cx = 1;
  for (int i = 0; i < N; i++) {
    lw[i] = log(10) * (-6.0 + 6.0 * i / (N - 1));
    bl_error e;
    ok[i] = regression_eval(reg, name, m, exp(lw[i]), 0, NULL, NULL, &kx[i], &cx[i], &e) == 0 && kx[i] > 0;
    if (ok[i]) any_cx |= isfinite(cx[i]), all_cx &= isfinite(cx[i]);
  }
  int best = -1, blen = 0;
  for (int i = 0; i < N;) {
    if (!ok[i]) { i++; continue; }
    int j = i;
    while (j < N && ok[j]) j++;
    if (j - i > blen) best = i, blen = j - i;
    i = j;
  }
  int rc = 0;
  if (blen < 2) rc = bl_error_set(err, BL_EINVAL, "kx rule '%s': the regression gives no positive kx for w_b0 in "
                                  "1e-6 .. 1 m", name);
  else if (any_cx && !all_cx) rc = bl_error_set(err, BL_EINVAL, "kx rule '%s': the regression gives cx for some "
                                                "deflections only", name);
  else if (!(rc = bl_kx_rule_init(out, name, blen, any_cx, err)))
    for (int i = 0; i < blen; i++) {
      out->ln_w[i] = lw[best + i], out->kx[i] = kx[best + i];
      if (any_cx) out->cx[i] = cx[best + i];
    }
  free(lw), free(ok);
  return rc;
}

static int regression_eval(const bl_plugins *reg, const char *name, const bl_model *m, double input, int nopt,
                           const char *const *opt_names, const double *opt_values, double *value, double *cx,
                           bl_error *err) {
  const bl_plugin *pl = find_regression(reg, name, err);
  if (!pl) return BL_EINVAL;
  if (!isfinite(input))
    return bl_error_set(err, BL_EINVAL, "regression '%s': input %s = %g %s is not finite", name,
                        pl->input, input, pl->input_unit);
  for (int i = 0; i < nopt; i++) {
    int known = 0;
    for (int j = 0; j < pl->nparams; j++) known |= strcmp(pl->params[j].name, opt_names[i]) == 0;
    if (!known)
      return bl_error_set(err, BL_EINVAL, "regression '%s': unknown option '%s'", name, opt_names[i]);
  }
  lua_State *L = reg->L;
  int top = lua_gettop(L);
  lua_pushcfunction(L, bl_lua_traceback);
  lua_rawgeti(L, LUA_REGISTRYINDEX, pl->ref);
  lua_getfield(L, -1, "eval");
  bl_lua_push_model(L, m);
  lua_pushnumber(L, input);
  lua_newtable(L);
  for (int j = 0; j < pl->nparams; j++) {
    lua_pushnumber(L, strtod(pl->params[j].def, NULL));
    lua_setfield(L, -2, pl->params[j].name);
  }
  for (int i = 0; i < nopt; i++) {
    lua_pushnumber(L, opt_values[i]);
    lua_setfield(L, -2, opt_names[i]);
  }
  bl_lua_box_budget(L, PLUGIN_CALL_BUDGET);
  if (lua_pcall(L, 3, 2, top + 1) != LUA_OK) {
    bl_error_set(err, BL_ELUA, "regression '%s' (%s): %s", name, pl->file, lua_tostring(L, -1));
    lua_settop(L, top);
    return BL_ELUA;
  }
  int isnum = lua_type(L, -2) == LUA_TNUMBER;
  double v = lua_tonumber(L, -2);
  if (cx) { /* the second result's cx, when it gives one */
    *cx = NAN;
    if (lua_type(L, -1) == LUA_TTABLE && lua_getfield(L, -1, "cx") == LUA_TNUMBER) *cx = lua_tonumber(L, -1);
  }
  lua_settop(L, top);
  if (!isnum || !isfinite(v))
    return bl_error_set(err, BL_ELUA, "regression '%s' (%s): eval returned %s, expected a finite number",
                        name, pl->file, isnum ? "a non-finite number" : "no number");
  *value = v;
  return BL_OK;
}
