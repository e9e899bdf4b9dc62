/* api_plugins.c - plugins seen from a script: ballast.regression(name), a
 * callable object evaluating a regression plugin (e.g. stollwitzer-kx,
 * eq. 47 with u0eq of eq. 48), and ballast.plugins(), what was found and
 * what failed to load.  Regressions run in the plugin registry's own state
 * (plugins_api.h), so the script sees numbers, never the plugin's
 * internals. */
#include <string.h>
#include "ballast/params.h"
#include "plugins_api.h"
#include "api_internal.h"

#define MAX_REG_OPTS 32

static const bl_plugins *need_plugins(lua_State *L) {
  const bl_plugins *reg = bl_api_plugins(L);
  if (!reg) luaL_error(L, "no plugins are loaded in this session");
  return reg;
}

/* Evaluate: self at 1 (the regression table), model at 2, input at 3,
 * options table at 4 (optional).  Messages count the arguments as the
 * caller wrote them (self not counted). */
static double regression_eval(lua_State *L, const bl_model **mout) {
  lua_settop(L, 4);
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_getfield(L, 1, "name");
  const char *name = lua_tostring(L, -1);
  if (!name) luaL_error(L, "not a regression object");
  const char *fn = lua_pushfstring(L, "regression '%s'", name);
  if (!luaL_testudata(L, 2, BL_API_MODEL))
    luaL_error(L, "bad argument #1 to %s (ballast.model expected, got %s)", fn, luaL_typename(L, 2));
  if (lua_type(L, 3) != LUA_TNUMBER)
    luaL_error(L, "bad argument #2 to %s (number expected, got %s)", fn, luaL_typename(L, 3));
  double input = lua_tonumber(L, 3);
  const char *names[MAX_REG_OPTS];
  double values[MAX_REG_OPTS];
  int nopt = 0;
  if (!lua_isnoneornil(L, 4)) {
    if (!lua_istable(L, 4))
      luaL_error(L, "bad argument #3 to %s (table of options expected, got %s)", fn, luaL_typename(L, 4));
    lua_pushnil(L);
    while (lua_next(L, 4)) {
      if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TNUMBER)
        luaL_error(L, "bad argument #3 to %s (options must be name = number)", fn);
      if (nopt == MAX_REG_OPTS) luaL_error(L, "bad argument #3 to %s (at most %d options)", fn, MAX_REG_OPTS);
      names[nopt] = lua_tostring(L, -2);   /* anchored by the options table */
      values[nopt++] = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
  }
  const bl_model *m = bl_api_ready_model(L, 2);
  double value = 0;
  bl_error err;
  bl_error_clear(&err);
  if (bl_plugins_regression(need_plugins(L), name, m, input, nopt, names, values, &value, &err))
    bl_api_raise(L, &err);
  if (mout) *mout = m;
  return value;
}

/* r(m, input [, opts]) -> value */
static int regression_call(lua_State *L) {
  double v = regression_eval(L, NULL);
  lua_pushnumber(L, v);
  return 1;
}

/* r:apply(m, input [, opts]) -> value, after m:set(r.target, value) */
static int regression_apply(lua_State *L) {
  double v = regression_eval(L, NULL);
  lua_getfield(L, 1, "target");
  const char *target = lua_tostring(L, -1);
  bl_api_model *um = bl_api_check_model(L, 2);
  bl_error err;
  bl_error_clear(&err);
  if (!target || !target[0]) return luaL_error(L, "this regression names no target parameter");
  if (bl_param_set_number(&um->m, target, v, &err)) return bl_api_raise(L, &err);
  um->resolved = 0;
  lua_pushnumber(L, v);
  return 1;
}

static void push_params(lua_State *L, const bl_study_param *ps, int n) {
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_createtable(L, 0, 4);
    lua_pushstring(L, ps[i].name);
    lua_setfield(L, -2, "name");
    lua_pushstring(L, ps[i].def);
    lua_setfield(L, -2, "default");
    lua_pushstring(L, ps[i].unit);
    lua_setfield(L, -2, "unit");
    lua_pushstring(L, ps[i].help);
    lua_setfield(L, -2, "help");
    lua_rawseti(L, -2, i + 1);
  }
}

/* ballast.regression(name) -> object: r(m, input [, opts]), r:apply(...),
 * fields name, target, input, input_unit, options, file, description. */
static int api_regression(lua_State *L) {
  const char *name = luaL_checkstring(L, 1);
  const bl_plugins *reg = need_plugins(L);
  const bl_plugin *pl = bl_plugins_find(reg, BL_PLUGIN_REGRESSION, name);
  if (!pl) {
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    int n = bl_plugins_count(reg, BL_PLUGIN_REGRESSION);
    for (int i = 0; i < n; i++) {
      if (i) luaL_addstring(&b, ", ");
      luaL_addstring(&b, bl_plugin_name(bl_plugins_get(reg, BL_PLUGIN_REGRESSION, i)));
    }
    if (!n) luaL_addstring(&b, "none loaded; see `ballast plugins`");
    luaL_pushresult(&b);
    return luaL_argerror(L, 1, lua_pushfstring(L, "unknown regression '%s' (available: %s)", name,
                                               lua_tostring(L, -1)));
  }
  lua_createtable(L, 0, 8);
  lua_pushstring(L, bl_plugin_name(pl));
  lua_setfield(L, -2, "name");
  const char *target = bl_plugin_regression_target(pl);
  lua_pushstring(L, target ? target : "");
  lua_setfield(L, -2, "target");
  const char *unit = NULL, *input = bl_plugin_regression_input(pl, &unit);
  lua_pushstring(L, input ? input : "");
  lua_setfield(L, -2, "input");
  lua_pushstring(L, unit ? unit : "");
  lua_setfield(L, -2, "input_unit");
  lua_pushstring(L, bl_plugin_file(pl));
  lua_setfield(L, -2, "file");
  lua_pushstring(L, bl_plugin_description(pl));
  lua_setfield(L, -2, "description");
  int nopt = 0;
  const bl_study_param *opts = bl_plugin_regression_options(pl, &nopt);
  push_params(L, opts, nopt);
  lua_setfield(L, -2, "options");
  lua_pushcfunction(L, regression_apply);
  lua_setfield(L, -2, "apply");
  if (luaL_newmetatable(L, "ballast.regression")) {
    lua_pushcfunction(L, regression_call);
    lua_setfield(L, -2, "__call");
  }
  lua_setmetatable(L, -2);
  return 1;
}

/* ballast.plugins() -> list of {name, kind, file, description, overrides},
 * list of failures {file, error}. */
static int api_plugins(lua_State *L) {
  const bl_plugins *reg = bl_api_plugins(L);
  lua_newtable(L);
  int k = 0;
  for (int kind = 0; reg && kind < BL_PLUGIN_NKINDS; kind++) {
    int n = bl_plugins_count(reg, (bl_plugin_kind)kind);
    for (int i = 0; i < n; i++) {
      const bl_plugin *pl = bl_plugins_get(reg, (bl_plugin_kind)kind, i);
      lua_createtable(L, 0, 5);
      lua_pushstring(L, bl_plugin_name(pl));
      lua_setfield(L, -2, "name");
      lua_pushstring(L, bl_plugin_kind_name(bl_plugin_kind_of(pl)));
      lua_setfield(L, -2, "kind");
      lua_pushstring(L, bl_plugin_file(pl));
      lua_setfield(L, -2, "file");
      lua_pushstring(L, bl_plugin_description(pl));
      lua_setfield(L, -2, "description");
      lua_pushstring(L, bl_plugin_overrides(pl));
      lua_setfield(L, -2, "overrides");
      lua_rawseti(L, -2, ++k);
    }
  }
  lua_newtable(L);
  int nf = reg ? bl_plugins_failure_count(reg) : 0;
  for (int i = 0; i < nf; i++) {
    lua_createtable(L, 0, 2);
    lua_pushstring(L, bl_plugins_failure_file(reg, i));
    lua_setfield(L, -2, "file");
    lua_pushstring(L, bl_plugins_failure_msg(reg, i));
    lua_setfield(L, -2, "error");
    lua_rawseti(L, -2, i + 1);
  }
  return 2;
}

void bl_api_plugins_register(lua_State *L) {
  static const luaL_Reg funcs[] = {{"regression", api_regression}, {"plugins", api_plugins}, {NULL, NULL}};
  luaL_setfuncs(L, funcs, 0);
}
