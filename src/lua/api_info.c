/* api_info.c - what to check before a run, from a script: ballast.info
 * (the content of `ballast info`: eqs. 35, 45, 46, B11-B12, soil, filter)
 * and ballast.modes (eigenvalues of the coupled system without train). */
#include <string.h>
#include "ballast/ballast.h"
#include "api_internal.h"

static void set_num(lua_State *L, const char *k, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, k);
}

static void set_array(lua_State *L, const char *k, const double *v, int n) {
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, k);
}

/* ballast.info(m) -> table with the fields of bl_info (info.h). */
static int api_info(lua_State *L) {
  const bl_model *m = bl_api_ready_model(L, 1);
  bl_info in;
  bl_error err;
  bl_error_clear(&err);
  memset(&in, 0, sizeof in);
  if (bl_info_compute(m, &in, &err)) return bl_api_raise(L, &err);
  int n = in.nmodes < BL_INFO_MODES ? in.nmodes : BL_INFO_MODES;
  lua_newtable(L);
  lua_pushinteger(L, n);
  lua_setfield(L, -2, "nmodes");
  set_array(L, "f_rigid_Hz", in.f_rigid_Hz, n);
  set_array(L, "f_Hz", in.f_Hz, n);
  set_array(L, "zeta", in.zeta, n);
  set_num(L, "k_b", in.k_b);
  set_num(L, "c_b", in.c_b);
  set_num(L, "m_trapped", in.m_trapped);
  set_num(L, "m_end", in.m_end);
  set_num(L, "beta_per_m", in.beta_per_m);
  set_num(L, "decay_length_m", in.decay_length_m);
  set_num(L, "sdof_M", in.sdof_M);
  set_num(L, "sdof_C", in.sdof_C);
  set_num(L, "sdof_K", in.sdof_K);
  lua_pushinteger(L, in.axles);
  lua_setfield(L, -2, "axles");
  set_num(L, "train_length_m", in.train_length_m);
  set_num(L, "d_c", in.d_c);
  lua_createtable(L, n, 0);     /* v_res[m][i], eq. (45) */
  for (int i = 0; i < n; i++) {
    lua_createtable(L, 4, 0);
    for (int j = 0; j < 4; j++) {
      lua_pushnumber(L, in.v_res[i][j]);
      lua_rawseti(L, -2, j + 1);
    }
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "v_res");
  set_num(L, "cutoff_Hz", in.cutoff_Hz);
  lua_newtable(L);               /* warnings: one string per line */
  in.warnings[sizeof in.warnings - 1] = '\0';
  int k = 0;
  for (const char *s = in.warnings; *s;) {
    const char *e = strchr(s, '\n');
    size_t l = e ? (size_t)(e - s) : strlen(s);
    if (l) {
      lua_pushlstring(L, s, l);
      lua_rawseti(L, -2, ++k);
    }
    s += l + (e ? 1 : 0);
  }
  lua_setfield(L, -2, "warnings");
  return 1;
}

/* ballast.modes(m [, n]) -> { {f_Hz=, zeta=}, ... } of the coupled system. */
static int api_modes(lua_State *L) {
  const bl_model *m = bl_api_ready_model(L, 1);
  lua_Integer nmax = luaL_optinteger(L, 2, 6);
  luaL_argcheck(L, nmax >= 1 && nmax <= 1000, 2, "number of modes must be in 1..1000");
  bl_api_check_interrupt(L);
  double *f = lua_newuserdatauv(L, 2 * (size_t)nmax * sizeof *f, 0), *z = f + nmax;
  int nout = 0;
  bl_error err;
  bl_error_clear(&err);
  if (bl_solver_modes(m, (int)nmax, f, z, &nout, &err)) return bl_api_raise(L, &err);
  lua_createtable(L, nout, 0);
  for (int i = 0; i < nout; i++) {
    lua_createtable(L, 0, 2);
    set_num(L, "f_Hz", f[i]);
    set_num(L, "zeta", z[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

void bl_api_resonance(lua_State *L, const bl_model *m, bl_approach a, const char *markers, int arg,
                      bl_resonance *out) {
  bl_res_basis b = BL_RES_COUPLED;
  if (markers && bl_res_basis_parse(markers, &b) != 0)
    luaL_argerror(L, arg, lua_pushfstring(L, "field 'markers': '%s' is not a choice of resonance markers (allowed: "
                                             "coupled = f1 of the track-bridge system as ballast.modes, rigid = "
                                             "bridge alone of eq. 46, none)", markers));
  bl_api_check_interrupt(L);
  bl_error err;
  bl_error_clear(&err);
  if (bl_resonance_compute(m, a, b, out, &err)) bl_api_raise(L, &err);
}

/* ballast.resonance(m [, {markers = "coupled"|"rigid"|"none", approach = A}])
 * -> { markers=, what=, f1_Hz=, d_c=, v = {v1..v4}, key=, marks = {{x=, label=}...} }:
 * the resonance speeds of eq. (45) v_i = d_c f1 / i as the plots mark
 * them (marks goes straight into ballast.plot's vmarks). */
static int api_resonance(lua_State *L) {
  const bl_model *m = bl_api_ready_model(L, 1);
  const char *markers = NULL;
  int opt = lua_istable(L, 2) ? 2 : 0;
  if (opt) {
    static const char *const keys[] = {"markers", "approach", NULL};
    bl_api_opt_keys(L, opt, 2, keys);
    bl_api_opt_string(L, opt, 2, "markers", &markers);
  } else if (!lua_isnoneornil(L, 2)) {
    markers = luaL_checkstring(L, 2);
  }
  bl_approach a = bl_api_opt_approach(L, m, opt, 2);
  bl_resonance r;
  bl_api_resonance(L, m, a, markers, 2, &r);
  static const char *const NAMES[] = {"coupled", "rigid", "none"};
  lua_newtable(L);
  lua_pushstring(L, NAMES[r.basis]);
  lua_setfield(L, -2, "markers");
  lua_pushstring(L, r.what);
  lua_setfield(L, -2, "what");
  set_num(L, "f1_Hz", r.f1_Hz);
  set_num(L, "d_c", r.d_c);
  set_array(L, "v", r.v, r.n);
  char buf[160];
  bl_resonance_key(&r, buf, sizeof buf);
  lua_pushstring(L, r.n > 0 ? buf : "");
  lua_setfield(L, -2, "key");
  lua_createtable(L, r.n, 0);
  for (int i = 0; i < r.n; i++) {
    lua_createtable(L, 0, 2);
    set_num(L, "x", r.v[i]);
    bl_resonance_label(&r, i, 1, buf, sizeof buf);
    lua_pushstring(L, buf);
    lua_setfield(L, -2, "label");
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "marks");
  return 1;
}

void bl_api_info_register(lua_State *L) {
  static const luaL_Reg funcs[] = {{"info", api_info}, {"modes", api_modes}, {"resonance", api_resonance},
                                   {NULL, NULL}};
  luaL_setfuncs(L, funcs, 0);
}
