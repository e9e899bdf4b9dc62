/* plugins_api.h - the plugin registry's C interface, exported by the Lua
 * layer (BALLAST_EXPORT_lua in cmake/layers.cmake) to the layers above it:
 * the Lua module's plugin calls, the workbench's study list, the CLI's
 * check, spectrum and provenance.  A registry holds one lua_State in which
 * every plugin file ran; the tables they returned stay referenced there so
 * that PSD functions, regressions and studies can be called later.
 *
 * Threads: a registry (and its lua_State) must be used from one thread at a
 * time; bl_plugins_resolve and the calls below run Lua.  Solvers never see
 * the registry: a resolved model holds plain C data (train cars, a PSD
 * table), so Lua is never called inside the time loop. */
#ifndef BALLAST_PLUGINS_API_H
#define BALLAST_PLUGINS_API_H

#include <lua.h>
#include "ballast/kx_rule.h"
#include "ballast_lua.h"

typedef enum {
  BL_PLUGIN_TRAIN = 0,
  BL_PLUGIN_PSD = 1,
  BL_PLUGIN_REGRESSION = 2,
  BL_PLUGIN_STUDY = 3,
  BL_PLUGIN_NKINDS = 4
} bl_plugin_kind;

typedef struct bl_plugin bl_plugin;

/* "train", "psd", "regression", "study" and back (-1 when unknown). */
const char *bl_plugin_kind_name(bl_plugin_kind k);
int bl_plugin_kind_parse(const char *s);

/* Loaded plugins of a kind in load order (after overriding: one per name). */
int bl_plugins_count(const bl_plugins *reg, bl_plugin_kind kind);
const bl_plugin *bl_plugins_get(const bl_plugins *reg, bl_plugin_kind kind, int i);
const bl_plugin *bl_plugins_find(const bl_plugins *reg, bl_plugin_kind kind, const char *name);
/* Failures: file and message (with line and traceback) of each one. */
int bl_plugins_failure_count(const bl_plugins *reg);
const char *bl_plugins_failure_file(const bl_plugins *reg, int i);
const char *bl_plugins_failure_msg(const bl_plugins *reg, int i);

const char *bl_plugin_name(const bl_plugin *pl);
bl_plugin_kind bl_plugin_kind_of(const bl_plugin *pl);
const char *bl_plugin_file(const bl_plugin *pl);
const char *bl_plugin_description(const bl_plugin *pl);   /* "" when none */
const char *bl_plugin_overrides(const bl_plugin *pl);     /* file it replaced, "" */
/* Train plugins: the finished composition (owned by the registry). */
const bl_train *bl_plugin_train(const bl_plugin *pl);

/* Push the plugin's table onto L.  When L is the registry's own state the
 * stored table is pushed; for any other state the plugin file is run again
 * in L (its globals visible through _ENV) and the entry of the same kind and
 * name is pushed, so its functions are native to L. */
int bl_plugin_push(const bl_plugins *reg, const bl_plugin *pl, lua_State *L, bl_error *err);
lua_State *bl_plugins_state(const bl_plugins *reg);

/* Study parameters ({name, default, unit, help}); default as text. */
typedef struct bl_study_param {
  char name[64], def[128], unit[32], help[256];
} bl_study_param;
const bl_study_param *bl_plugin_study_params(const bl_plugin *pl, int *n);

/* Regressions: the parameter path they set (e.g. "ballast.kx"), the name and
 * unit of their input quantity, and their options (the plugin's `params`
 * list {name, default, unit, help}, same struct as study parameters; the
 * defaults are numbers). */
const char *bl_plugin_regression_target(const bl_plugin *pl);
const char *bl_plugin_regression_input(const bl_plugin *pl, const char **unit);
const bl_study_param *bl_plugin_regression_options(const bl_plugin *pl, int *n);
/* Evaluate regression `name`: value = eval(model, input, opts) where opts
 * holds the defaults overridden by the nopt given names/values.  The value
 * must be a finite number (in the target's unit). */
int bl_plugins_regression(const bl_plugins *reg, const char *name, const bl_model *m, double input,
                          int nopt, const char *const *opt_names, const double *opt_values,
                          double *value, bl_error *err);
/* The regression `name` (target ballast.kx, input w_b0 [m]) resolved into a
 * table for the core (kx_rule.h: spectrum --kx-rule, the check's rung 4). */
int bl_plugins_kx_rule(const bl_plugins *reg, const char *name, const bl_model *m, bl_kx_rule *out,
                       bl_error *err);

/* Resolve a PSD by name into psd (caller frees with bl_psd_free): a family
 * plugin is copied; a function plugin S(Omega) is sampled at nsample
 * log-spaced points covering [lambda_min, lambda_max] and the plugin's own
 * band into a BL_PSD_TABLE; names without a plugin fall back to
 * bl_psd_builtin. */
int bl_plugins_psd(const bl_plugins *reg, const char *name, double lambda_min, double lambda_max,
                   bl_psd *psd, bl_error *err);


#endif
