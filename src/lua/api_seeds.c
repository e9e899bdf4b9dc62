/* api_seeds.c - ballast.spectrum_seeds: Monte Carlo spectra over
 * irregularity realisations in Lua, on bl_mc_run and
 * bl_mc_compute_stats (include/ballast/montecarlo.h).  Under the MPI build
 * bl_mpi_mc_run distributes it over the ranks like `ballast spectrum --seeds`. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "ballast/ballast.h"
#include "ballast/montecarlo.h"
#include "api_internal.h"
#include "mpi_api.h"

static void push_stat(lua_State *L, const bl_mc_stat *st, int nfrac) {
  lua_createtable(L, 0, 5);
  lua_pushnumber(L, st->mean), lua_setfield(L, -2, "mean");
  lua_pushnumber(L, st->std), lua_setfield(L, -2, "std");
  lua_pushnumber(L, st->min), lua_setfield(L, -2, "min");
  lua_pushnumber(L, st->max), lua_setfield(L, -2, "max");
  lua_createtable(L, 0, nfrac);
  for (int f = 0; f < nfrac; f++) {
    lua_pushnumber(L, st->q[f]);
    lua_rawseti(L, -2, (lua_Integer)(f + 1));
  }
  lua_setfield(L, -2, "q");
}

/* ballast.spectrum_seeds(m, {seeds = {first, last} | {s1, s2, ...}, speeds =, points =,
 *                        threads =, cutoff =, fractiles = {50, 95}})
 * -> { seeds = {...}, fractiles = {...}, rows = { {v =, w = stat, a = stat, af = stat, wrel = stat}, ... } }
 * with stat = {mean, std, min, max, q = {fractile values}}. */
static int api_spectrum_seeds(lua_State *L) {
  const bl_model *m = bl_api_ready_model(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"seeds", "speeds", "points", "threads", "cutoff", "fractiles", "range", NULL};
  bl_api_opt_keys(L, 2, 2, keys);
  int points = 0, threads = 0;
  double cutoff = 0;
  bl_cutoff_rule rule = BL_CUTOFF_EN;
  bl_api_opt_int(L, 2, 2, "points", &points);
  bl_api_opt_int(L, 2, 2, "threads", &threads);
  bl_api_opt_cutoff(L, 2, 2, &cutoff, &rule);
  if (points != 0 && (points < BL_POINTS_MIN || points > BL_POINTS_MAX))
    return luaL_argerror(L, 2, lua_pushfstring(L, "field 'points': %d is not allowed: expected %d..%d (x_i = i Lb/(N-1); "
                                                  "2 points are the supports only)", points, BL_POINTS_MIN, BL_POINTS_MAX));
  if (m->irregularity.kind != BL_IRR_PSD)
    return luaL_argerror(L, 1, "irregularity.kind must be \"psd\" for realisations over seeds");
  /* seeds: {first, last} when range = true or exactly two increasing numbers with range, else a list */
  if (lua_getfield(L, 2, "seeds") != LUA_TTABLE) return luaL_argerror(L, 2, "field 'seeds': table expected");
  int ns = (int)luaL_len(L, -1), range = 0;
  lua_getfield(L, 2, "range");
  range = lua_toboolean(L, -1);
  lua_pop(L, 1);
  lua_Integer s0 = 0, s1 = 0;
  if (range) {
    if (ns != 2) return luaL_argerror(L, 2, "field 'seeds': {first, last} expected with range = true");
    lua_rawgeti(L, -1, 1), lua_rawgeti(L, -2, 2);
    s0 = luaL_checkinteger(L, -2), s1 = luaL_checkinteger(L, -1);
    lua_pop(L, 2);
    if (s0 < 0 || s1 < s0 + 1 || s1 - s0 + 1 > BL_MC_MAX_SEEDS)
      return luaL_argerror(L, 2, "field 'seeds': need 0 <= first < last (at least 2 seeds)");
    ns = (int)(s1 - s0 + 1);
  }
  if (ns < 2) return luaL_argerror(L, 2, "field 'seeds': at least 2 seeds are needed");
  uint64_t *seeds = lua_newuserdatauv(L, sizeof(uint64_t) * (size_t)ns, 0);
  for (int i = 0; i < ns; i++) {
    if (range) {
      seeds[i] = (uint64_t)(s0 + i);
    } else {
      lua_rawgeti(L, -2, i + 1);
      lua_Integer v = luaL_checkinteger(L, -1);
      if (v < 0) return luaL_argerror(L, 2, "field 'seeds': seeds must be >= 0");
      seeds[i] = (uint64_t)v;
      lua_pop(L, 1);
    }
  }
  double fr[BL_MC_MAX_FRACTILES] = {50, 95};
  int nfrac = 2;
  if (lua_getfield(L, 2, "fractiles") == LUA_TTABLE) {
    nfrac = (int)luaL_len(L, -1);
    if (nfrac < 1 || nfrac > BL_MC_MAX_FRACTILES) return luaL_argerror(L, 2, "field 'fractiles': 1..8 values expected");
    for (int f = 0; f < nfrac; f++) {
      lua_rawgeti(L, -1, f + 1);
      fr[f] = luaL_checknumber(L, -1);
      lua_pop(L, 1);
      if (!(fr[f] >= 0 && fr[f] <= 100)) return luaL_argerror(L, 2, "field 'fractiles': values in [0, 100] %");
    }
  }
  lua_pop(L, 1);
  int n = 0;
  double *speeds = bl_api_speed_list(L, m, 2, 2, &n);
  bl_api_check_interrupt(L);
  bl_mc_job job = {1, m, ns, seeds, n, speeds,
                   {.npoints = points, .cutoff_Hz = cutoff, .threads = threads, .cancel = bl_api_cancel_flag(),
                    .cutoff_rule = rule}};
  bl_mc_result r;
  bl_error err;
  bl_error_clear(&err);
  int rc = bl_mc_job_check(&job, &err);
  if (!rc) rc = bl_mc_result_init(&job, &r, &err);
  if (rc) return bl_api_raise(L, &err);
  rc = bl_mpi_mc_run(&job, &r, &err);
  if (!rc) rc = bl_mc_compute_stats(&r, fr, nfrac, &err);
  if (rc) {
    bl_mc_result_free(&r);
    if (rc == BL_ECANCEL) bl_api_run_cancelled();
    return bl_api_raise(L, &err);
  }
  lua_createtable(L, 0, 3);
  lua_createtable(L, ns, 0);
  for (int i = 0; i < ns; i++) lua_pushinteger(L, (lua_Integer)seeds[i]), lua_rawseti(L, -2, i + 1);
  lua_setfield(L, -2, "seeds");
  lua_createtable(L, nfrac, 0);
  for (int f = 0; f < nfrac; f++) lua_pushnumber(L, fr[f]), lua_rawseti(L, -2, f + 1);
  lua_setfield(L, -2, "fractiles");
  lua_createtable(L, n, 0);
  for (int v = 0; v < n; v++) {
    lua_createtable(L, 0, 5);
    lua_pushnumber(L, speeds[v]), lua_setfield(L, -2, "v");
    for (int q = 0; q < BL_QTY_N; q++) {
      push_stat(L, bl_mc_stat_at(&r, 0, v, q), nfrac);
      lua_setfield(L, -2, bl_quantity_get((bl_quantity)q)->name);
    }
    lua_rawseti(L, -2, v + 1);
  }
  lua_setfield(L, -2, "rows");
  bl_mc_result_free(&r);
  return 1;
}

void bl_api_seeds_register(lua_State *L) {
  lua_pushcfunction(L, api_spectrum_seeds);
  lua_setfield(L, -2, "spectrum_seeds");
}
