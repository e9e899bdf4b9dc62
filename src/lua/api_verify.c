/* api_verify.c - ballast.verify{...}: the verification set of `ballast
 * verify` (verify.h: Sect. 5.1, Figs. 7-9, and Sect. 5.4.3) from Lua,
 * returning per case and point the maxima, differences, NRMSE and whether
 * the acceptance bounds hold.  No report and no figures (use the command
 * for those).  Ctrl-C raises "interrupted". */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "ballast/response.h"
#include "ballast/validate.h"
#include "ballast/verify.h"
#include "api_internal.h"

static void setnum(lua_State *L, const char *k, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, k);
}

/* {A1, A2, FE} */
static void setsolvers(lua_State *L, const char *k, const double v[3]) {
  lua_createtable(L, 3, 0);
  for (int s = 0; s < 3; s++) {
    lua_pushnumber(L, v[s]);
    lua_rawseti(L, -2, s + 1);
  }
  lua_setfield(L, -2, k);
}

static void push_point(lua_State *L, int p, const bl_verify_point *pm) {
  lua_createtable(L, 0, 16);
  lua_pushstring(L, bl_verify_point_label[p]);
  lua_setfield(L, -2, "x");
  setsolvers(L, "w", pm->w);
  setsolvers(L, "a", pm->a);
  setsolvers(L, "af", pm->af);
  setnum(L, "dw", pm->dw);
  setnum(L, "daf", pm->daf);
  setnum(L, "nrmse_w", pm->nr_w[0]);
  setnum(L, "nrmse_a", pm->nr_a[0]);
  setnum(L, "nrmse_af", pm->nr_af[0]);
  setnum(L, "dw_21", bl_verify_rel(pm->w[1], pm->w[0]));
  setnum(L, "daf_21", bl_verify_rel(pm->af[1], pm->af[0]));
  setnum(L, "nrmse_w_21", pm->nr_w[1]);
  setnum(L, "nrmse_af_21", pm->nr_af[1]);
  lua_pushboolean(L, pm->pass);
  lua_setfield(L, -2, "pass");
}

/* the jobs and models, freed by __gc even when a Lua error is raised */
typedef struct vstate {
  int nc, nloaded;
  bl_model models[BL_VERIFY_NCASES];
  bl_verify_job jobs[3 * BL_VERIFY_NCASES];
} vstate;

static void vstate_free(vstate *st) {
  bl_verify_jobs_free(st->jobs, 3 * st->nc);
  for (int i = 0; i < st->nloaded; i++) bl_model_free(&st->models[i]);
  st->nc = st->nloaded = 0;
}

static int vstate_gc(lua_State *L) {
  vstate_free(lua_touserdata(L, 1));
  return 0;
}

static void load_case(lua_State *L, const bl_verify_case *c, bl_model *m) {
  bl_error err;
  bl_error_clear(&err);
  const bl_plugins *pl = bl_api_plugins(L);
  int rc = bl_model_load(c->preset, m, &err); /* load -> the case's overrides -> ready */
  if (rc) bl_error_prefix(&err, "verify case %s: ", c->id);
  for (int k = 0; !rc && c->sets[k]; k++)
    if ((rc = bl_model_apply_set(m, c->sets[k], &err))) bl_error_prefix(&err, "verify case %s, %s: ", c->id, c->sets[k]);
  if (!rc && bl_model_ready(pl, m, NULL, 0, &err) != 0) {
    rc = -1;
    bl_error_prefix(&err, "verify case %s: ", c->id);
  }
  if (rc) bl_api_raise(L, &err);
}

/* ballast.verify{quick = true, cases = {"a-smooth", ...}} */
static int api_verify(lua_State *L) {
  if (lua_isnoneornil(L, 1)) {
    lua_settop(L, 0);
    lua_newtable(L);
  }
  luaL_checktype(L, 1, LUA_TTABLE);
  static const char *const keys[] = {"quick", "cases", NULL};
  bl_api_opt_keys(L, 1, 1, keys);
  lua_settop(L, 1);
  int quick = 0;
  bl_api_opt_bool(L, 1, 1, "quick", &quick);
  int sel[BL_VERIFY_NCASES] = {0}, nsel = 0;
  int ty = lua_getfield(L, 1, "cases");
  if (ty == LUA_TTABLE) {
    for (lua_Integer i = 1; lua_rawgeti(L, 2, i) != LUA_TNIL; i++) {
      const char *id = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
      const int k = bl_verify_case_find(id);
      if (k < 0)
        return luaL_argerror(L, 1, lua_pushfstring(L, "field 'cases': unknown case %s; allowed a-smooth, a-irregular, "
                                                      "b-smooth, b-irregular, c-smooth, c-irregular, d-smooth, "
                                                      "d-irregular, e-smooth, e-irregular",
                                                   id ? id : luaL_typename(L, -1)));
      sel[k] = 1;
      nsel++;
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  } else if (ty != LUA_TNIL) {
    return luaL_argerror(L, 1, "field 'cases': an array of case ids expected");
  }
  lua_settop(L, 1);
  bl_api_check_interrupt(L);

  vstate *st = lua_newuserdatauv(L, sizeof *st, 0); /* index 2 */
  st->nc = st->nloaded = 0;
  lua_createtable(L, 0, 1);
  lua_pushcfunction(L, vstate_gc);
  lua_setfield(L, -2, "__gc");
  lua_setmetatable(L, -2);
  int idx[BL_VERIFY_NCASES], nc = 0;
  for (int i = 0; i < bl_verify_ncases(); i++)
    if (nsel ? sel[i] : (!quick || bl_verify_case_at(i)->quick)) idx[nc++] = i;
  for (int i = 0; i < nc; i++) {
    st->nloaded = i + 1; /* freed by __gc also when loading raises */
    load_case(L, bl_verify_case_at(idx[i]), &st->models[i]);
  }
  memset(st->jobs, 0, sizeof st->jobs);
  for (int i = 0; i < nc; i++)
    for (int s = 0; s < 3; s++) {
      bl_verify_job *j = &st->jobs[3 * i + s];
      j->m = &st->models[i];
      j->a = bl_verify_solvers[s];
      j->v = st->models[i].study.speed;
    }
  st->nc = nc;
  bl_verify_run_jobs(st->jobs, 3 * nc, bl_api_cancel_flag());
  for (int i = 0; i < 3 * nc; i++)
    if (st->jobs[i].rc) {
      if (st->jobs[i].rc == BL_ECANCEL) {
        bl_api_run_cancelled();
        return luaL_error(L, "interrupted");
      }
      bl_error_prefix(&st->jobs[i].err, "verify case %s, %s: ", bl_verify_case_at(idx[i / 3])->id,
                      bl_verify_solver_label[i % 3]);
      return bl_api_raise(L, &st->jobs[i].err);
    }

  lua_createtable(L, 0, 4); /* the result, index 3 */
  lua_createtable(L, 0, 4);
  setnum(L, "w_max", BL_VERIFY_BOUND_W_MAX);
  setnum(L, "w_nrmse", BL_VERIFY_BOUND_W_NRMSE);
  setnum(L, "a_max", BL_VERIFY_BOUND_A_MAX);
  setnum(L, "a_nrmse", BL_VERIFY_BOUND_A_NRMSE);
  lua_setfield(L, -2, "bounds");
  int all = 1;
  lua_createtable(L, nc, 0);
  for (int i = 0; i < nc; i++) {
    const bl_verify_case *c = bl_verify_case_at(idx[i]);
    const bl_verify_job *jb[3] = {&st->jobs[3 * i], &st->jobs[3 * i + 1], &st->jobs[3 * i + 2]};
    const double fc = bl_response_cutoff(&st->models[i], 0);
    bl_verify_point pm[2];
    bl_error err;
    bl_error_clear(&err);
    if (bl_verify_metrics(jb, fc, pm, NULL, &err)) return bl_api_raise(L, &err);
    lua_createtable(L, 0, 8);
    lua_pushstring(L, c->id);
    lua_setfield(L, -2, "id");
    lua_pushstring(L, c->title);
    lua_setfield(L, -2, "title");
    setnum(L, "speed", st->models[i].study.speed);
    setnum(L, "cutoff", fc);
    lua_createtable(L, 2, 0);
    for (int p = 0; p < 2; p++) {
      push_point(L, p, &pm[p]);
      lua_rawseti(L, -2, p + 1);
    }
    lua_setfield(L, -2, "points");
    lua_pushboolean(L, pm[0].pass && pm[1].pass);
    lua_setfield(L, -2, "pass");
    all &= pm[0].pass && pm[1].pass;
    lua_createtable(L, 3, 0);
    for (int s = 0; s < 3; s++) {
      lua_createtable(L, 0, 2);
      setnum(L, "prepare", jb[s]->prep_s);
      setnum(L, "run", jb[s]->run_s);
      lua_rawseti(L, -2, s + 1);
    }
    lua_setfield(L, -2, "times");
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "cases");
  lua_pushboolean(L, all);
  lua_setfield(L, -2, "pass");
  lua_createtable(L, 3, 0);
  for (int s = 0; s < 3; s++) {
    lua_pushstring(L, bl_verify_solver_label[s]);
    lua_rawseti(L, -2, s + 1);
  }
  lua_setfield(L, -2, "solvers");
  vstate_free(st); /* free the histories now, not at the next collection */
  return 1;
}

void bl_api_verify_register(lua_State *L) {
  lua_pushcfunction(L, api_verify);
  lua_setfield(L, -2, "verify");
}
