/* api_results.c - helpers shared by the result objects of the Lua API
 * (api_history.c, api_spectrum.c): which peak a name means, the filter
 * cutoff and approach options, and the class set-up of a result type. */
#include <stdio.h>
#include <string.h>
#include "ballast/ballast.h"
#include "api_internal.h"
#include "ballast/response.h"

double bl_api_cutoff(const bl_model *m, double opt) { return bl_response_cutoff(m, opt); }

int bl_api_opt_cutoff(lua_State *L, int opt, int arg, double *cutoff, bl_cutoff_rule *rule) {
  *cutoff = 0;
  *rule = BL_CUTOFF_EN;
  if (!opt) return 0;
  int t = lua_getfield(L, opt, "cutoff");
  if (t == LUA_TSTRING) {
    const char *s = lua_tostring(L, -1);
    if (bl_cutoff_rule_parse(s, rule) != 0)
      return luaL_argerror(L, arg, lua_pushfstring(L, "field 'cutoff': '%s' is not a cutoff rule (allowed: "
                                                      BL_CUTOFF_RULE_NAMES ", or a cutoff in Hz)", s));
    lua_pop(L, 1);
    return 1;
  }
  lua_pop(L, 1);
  bl_api_opt_number(L, opt, arg, "cutoff", cutoff);
  if (!(*cutoff >= 0 && *cutoff < 1e5)) return luaL_argerror(L, arg, "field 'cutoff': expected [0, 1e5) Hz, \"en\" or \"paper\"");
  return 1;
}

/* Which peak a name asks for (the quantity table of response.h): the column
 * names w, a, af, wrel, or their older long forms disp, acc, acc_filtered, rel. */
const bl_peak *bl_api_row_peak(const bl_spectrum_row *r, const char *kind) {
  const bl_quantity_info *q = bl_quantity_find(kind);
  return q ? bl_row_peak(r, q->q) : NULL;
}

const char *bl_api_check_kind(lua_State *L, int arg, const bl_spectrum_row *probe) {
  const char *kind = luaL_checkstring(L, arg);
  if (!bl_api_row_peak(probe, kind)) {
    /* "w", "a", "af" or "wrel" (also "disp", ...): the quantity table's names and aliases */
    char names[160], alias[160];
    size_t n = 0, m = 0;
    for (int q = 0; q < BL_QTY_N && n < sizeof names && m < sizeof alias; q++) {
      const bl_quantity_info *qi = bl_quantity_get((bl_quantity)q);
      const char *sep = q == 0 ? "" : q + 1 < BL_QTY_N ? ", " : " or ";
      n += (size_t)snprintf(names + n, sizeof names - n, "%s\"%s\"", sep, qi->name);
      m += (size_t)snprintf(alias + m, sizeof alias - m, "%s\"%s\"", q ? ", " : "", qi->alias);
    }
    luaL_argerror(L, arg, lua_pushfstring(L, "expected %s (also %s), got \"%s\"", names, alias, kind));
  }
  return kind;
}

bl_approach bl_api_opt_approach(lua_State *L, const bl_model *m, int opt, int arg) {
  bl_approach a = m->solver.approach;
  if (opt && lua_getfield(L, opt, "approach") != LUA_TNIL) a = bl_api_to_approach(L, -1, arg, "approach");
  if (opt) lua_pop(L, 1);
  return a;
}

void bl_api_new_class(lua_State *L, const char *name, const luaL_Reg *methods, lua_CFunction index,
                      lua_CFunction gc, lua_CFunction tostr) {
  luaL_newmetatable(L, name);
  lua_newtable(L);
  luaL_setfuncs(L, methods, 0);
  lua_setfield(L, -2, "methods");
  lua_pushcfunction(L, index);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, gc);
  lua_setfield(L, -2, "__gc");
  if (tostr) {
    lua_pushcfunction(L, tostr);
    lua_setfield(L, -2, "__tostring");
  }
  lua_pop(L, 1);
}
