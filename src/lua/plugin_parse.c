/* plugin_parse.c - checking the shape of plugin tables and turning their data
 * into C (share/doc/plugins.md lists every field).  Data plugins (trains,
 * PSDs) are strict: an unknown field is an error, so a typo cannot silently
 * fall back to a default.  Code plugins (regressions, studies) may carry
 * extra fields for their own use. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lauxlib.h>
#include "ballast/params.h"
#include "ballast/output.h"
#include "plugins_impl.h"

typedef struct pctx {
  lua_State *L;
  const bl_srcmap *map;
  char *msg;
  size_t len;
} pctx;

/* Fills the message, with "line N: " when the field is found in the source
 * (nth occurrence of the dotted key path). */
static int fail(pctx *c, const char *key, int nth, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int fail(pctx *c, const char *key, int nth, const char *fmt, ...) {
  int line = key ? bl_srcmap_line_nth(c->map, key, nth > 0 ? nth : 1) : 0;
  if (!line && key) line = bl_srcmap_line(c->map, key);
  size_t u = 0;
  if (line) u = (size_t)snprintf(c->msg, c->len, "line %d: ", line);
  if (u >= c->len) return -1;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->msg + u, c->len - u, fmt, ap);
  va_end(ap);
  return -1;
}

static int in_list(const char *s, const char *const *list) {
  for (int i = 0; list[i]; i++)
    if (strcmp(s, list[i]) == 0) return 1;
  return 0;
}

static void join(const char *const *list, char *buf, size_t len) {
  size_t u = 0;
  buf[0] = '\0';
  for (int i = 0; list[i] && u < len; i++)
    u += (size_t)snprintf(buf + u, len - u, "%s%s", i ? ", " : "", list[i]);
}

/* Every key of the table at idx must be a string in allowed. */
static int check_keys(pctx *c, int idx, const char *const *allowed, const char *what,
                      const char *keypfx, int nth) {
  lua_State *L = c->L;
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1); /* the value: the key is on top */
    if (lua_type(L, -1) != LUA_TSTRING || !in_list(lua_tostring(L, -1), allowed)) {
      char names[400], key[64], kp[96];
      join(allowed, names, sizeof names);
      lua_pushvalue(L, -1);
      snprintf(key, sizeof key, "%s", luaL_tolstring(L, -1, NULL));
      lua_pop(L, 3);
      snprintf(kp, sizeof kp, "%s%s", keypfx, key);
      return fail(c, kp, nth, "%s: unknown field '%s'; allowed: %s", what, key, names);
    }
  }
  return 0;
}

/* Physical ranges of plugin numbers, as the parameter table (params.c) has
 * for model parameters: a value outside is an error naming field, value,
 * unit and range, never a 300-digit deflection with exit 0. */
static const struct { const char *key; double lo, hi; } RANGES[] = {
  {"mp", 0, 1e6}, {"ms", 0, 1e6}, {"ma", 0, 1e6},            /* kg */
  {"Ip", 0, 1e9}, {"Is", 0, 1e9},                            /* kg m^2 */
  {"ka", 0, 1e10}, {"ks", 0, 1e10},                          /* N/m */
  {"ca", 0, 1e9}, {"cs", 0, 1e9},                            /* N s/m */
  {"hs", 0, 100}, {"ha", 0, 100},                            /* m */
  {"front", 0, 1000}, {"length", 0, 1000}, {"offset", 0, 1000}, /* m */
  {"load", 0, 1e7},                                          /* N: 10 MN per axle */
  {"lambda_min", 0, 1e5}, {"lambda_max", 0, 1e5},            /* m */
  {"A", 0, 1}, {"Omega_c", 0, 1e3}, {"Omega_r", 0, 1e3}, {"k", 0, 100},
  {NULL, 0, 0}};

/* t[key] as a finite number into *v; missing fields keep *v unless required. */
static int get_number(pctx *c, int idx, const char *key, int required, const char *unit,
                      const char *what, const char *keypfx, int nth, double *v) {
  lua_State *L = c->L;
  char kp[96];
  snprintf(kp, sizeof kp, "%s%s", keypfx, key);
  int t = lua_getfield(L, idx, key);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    if (required) return fail(c, NULL, 0, "%s: missing field %s (a number in %s)", what, key, unit);
    return 0;
  }
  if (t != LUA_TNUMBER) {
    const char *tn = luaL_typename(L, -1);
    lua_pop(L, 1);
    return fail(c, kp, nth, "%s: %s must be a number in %s, got a %s", what, key, unit, tn);
  }
  double x = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (!isfinite(x)) return fail(c, kp, nth, "%s: %s = %g %s is not finite", what, key, x, unit);
  for (int i = 0; RANGES[i].key; i++)
    if (!strcmp(RANGES[i].key, key) && !(x >= RANGES[i].lo && x <= RANGES[i].hi))
      return fail(c, kp, nth, "%s: %s = %g %s is outside the physical range [%g, %g] %s", what, key, x, unit,
                  RANGES[i].lo, RANGES[i].hi, unit);
  *v = x;
  return 0;
}

static int get_string(pctx *c, int idx, const char *key, int required, const char *what,
                      char *buf, size_t len) {
  lua_State *L = c->L;
  int t = lua_getfield(L, idx, key);
  if (t == LUA_TNIL && !required) {
    lua_pop(L, 1);
    return 0;
  }
  if (t != LUA_TSTRING) {
    const char *tn = luaL_typename(L, -1);
    lua_pop(L, 1);
    return fail(c, key, 1, "%s: %s must be a string, got %s", what, key,
                t == LUA_TNIL ? "nothing" : tn);
  }
  size_t sl = 0;
  const char *sv = lua_tolstring(L, -1, &sl);
  if (strlen(sv) != sl) { /* refused, not cut at the NUL */
    lua_pop(L, 1);
    return fail(c, key, 1, "%s: %s contains a NUL byte (\\0)", what, key);
  }
  snprintf(buf, len, "%s", sv);
  bl_text_sanitize(buf); /* shown on terminals and in JSON */
  lua_pop(L, 1);
  return 0;
}

/* --- trains --------------------------------------------------------------------- */

static const char *const F10[] = {"mp", "Ip", "ms", "Is", "ma", "ka", "ca", "ks", "cs", "hs", "ha", NULL};
static const char *const U10[] = {"kg", "kg m^2", "kg", "kg m^2", "kg", "N/m", "N s/m", "N/m",
                                  "N s/m", "m", "m"};
static const char *const K10[] = {"kind", "mp", "Ip", "ms", "Is", "ma", "ka", "ca", "ks", "cs",
                                  "hs", "ha", "front", "length", NULL};
static const char *const F2[] = {"ms", "ma", "ka", "ca", NULL};
static const char *const U2[] = {"kg", "kg", "N/m", "N s/m"};
static const char *const K2[] = {"kind", "ms", "ma", "ka", "ca", "front", "length", NULL};
static const char *const KL[] = {"kind", "axles", "front", "length", NULL};
static const char *const KAXLE[] = {"offset", "load", NULL};
static const char *const KTRAIN[] = {"kind", "name", "description", "source", "cars", NULL};

static double *car_field(bl_car *car, const char *f) {
  if (!strcmp(f, "mp")) return &car->mp;
  if (!strcmp(f, "Ip")) return &car->Ip;
  if (!strcmp(f, "ms")) return &car->ms;
  if (!strcmp(f, "Is")) return &car->Is;
  if (!strcmp(f, "ma")) return &car->ma;
  if (!strcmp(f, "ka")) return &car->ka;
  if (!strcmp(f, "ca")) return &car->ca;
  if (!strcmp(f, "ks")) return &car->ks;
  if (!strcmp(f, "cs")) return &car->cs;
  if (!strcmp(f, "hs")) return &car->hs;
  if (!strcmp(f, "ha")) return &car->ha;
  return NULL;
}

static int parse_car(pctx *c, int idx, int i, bl_car *car) {
  lua_State *L = c->L;
  char what[64];
  snprintf(what, sizeof what, "cars[%d]", i);
  if (lua_type(L, idx) != LUA_TTABLE)
    return fail(c, "cars", 1, "%s must be a table { kind = \"10dof\"|\"2dof\"|\"loads\", ... }, got a %s",
                what, luaL_typename(L, idx));
  char kind[16] = "";
  if (get_string(c, idx, "kind", 1, what, kind, sizeof kind)) return -1;
  const char *const *fields, *const *units, *const *keys;
  if (!strcmp(kind, "10dof")) {
    car->kind = BL_CAR_10DOF, fields = F10, units = U10, keys = K10;
  } else if (!strcmp(kind, "2dof")) {
    car->kind = BL_CAR_2DOF, fields = F2, units = U2, keys = K2;
  } else if (!strcmp(kind, "loads")) {
    car->kind = BL_CAR_LOADS, fields = NULL, units = NULL, keys = KL;
  } else {
    return fail(c, "cars.kind", i, "%s: kind = \"%s\"; allowed: \"10dof\", \"2dof\", \"loads\"", what,
                kind);
  }
  if (check_keys(c, idx, keys, what, "cars.", i)) return -1;
  char kp[16];
  snprintf(kp, sizeof kp, "cars.");
  for (int f = 0; fields && fields[f]; f++)
    if (get_number(c, idx, fields[f], 1, units[f], what, kp, i, car_field(car, fields[f])))
      return -1;
  if (get_number(c, idx, "front", 0, "m", what, kp, i, &car->front_m) ||
      get_number(c, idx, "length", 0, "m", what, kp, i, &car->length_m))
    return -1;
  if (car->kind == BL_CAR_LOADS) {
    if (lua_getfield(L, idx, "axles") != LUA_TTABLE) {
      lua_pop(L, 1);
      return fail(c, "cars.axles", i,
                  "%s: axles must be a list { {offset = 0, load = 170e3}, ... } (offset in m from "
                  "the car's first axle, load in N)",
                  what);
    }
    int ax = lua_gettop(L);
    int n = (int)lua_rawlen(L, ax);
    if (n < 1 || n > BL_MAX_CAR_AXLES) {
      lua_pop(L, 1);
      return fail(c, "cars.axles", i, "%s: %d axles; allowed 1..%d per car (split longer ones)", what,
                  n, BL_MAX_CAR_AXLES);
    }
    for (int a = 1; a <= n; a++) {
      char aw[96];
      snprintf(aw, sizeof aw, "%s.axles[%d]", what, a);
      lua_rawgeti(L, ax, a);
      int bad = lua_type(L, -1) != LUA_TTABLE;
      if (bad) fail(c, "cars.axles", i, "%s must be a table {offset = ..., load = ...}", aw);
      if (!bad) bad = check_keys(c, -1, KAXLE, aw, "", 0);
      if (!bad) bad = get_number(c, lua_gettop(L), "offset", 1, "m", aw, "", 0, &car->axle_off_m[a - 1]);
      if (!bad) bad = get_number(c, lua_gettop(L), "load", 1, "N", aw, "", 0, &car->axle_load_N[a - 1]);
      lua_pop(L, 1);
      if (bad) {
        lua_pop(L, 1);
        return -1;
      }
    }
    car->naxles = n;
    lua_pop(L, 1);
  }
  return 0;
}

static int parse_train(pctx *c, bl_plugin *pl) {
  lua_State *L = c->L;
  int t = lua_gettop(L);
  if (check_keys(c, t, KTRAIN, "train", "", 1)) return -1;
  if (lua_getfield(L, t, "cars") != LUA_TTABLE) {
    lua_pop(L, 1);
    return fail(c, "name", 1, "missing field cars (a list of car tables)");
  }
  int ct = lua_gettop(L);
  int n = (int)lua_rawlen(L, ct);
  bl_error err;
  if (n < 1) {
    lua_pop(L, 1);
    return fail(c, "cars", 1, "cars is empty; a train needs at least one car");
  }
  if (bl_train_init(&pl->train, pl->name, n, &err)) {
    lua_pop(L, 1);
    return fail(c, "cars", 1, "%s", err.msg);
  }
  for (int i = 1; i <= n; i++) {
    /* a long train takes a while: Ctrl-C (bl_lua_interrupt) stops it here too */
    if ((i & 1023) == 0 && bl_lua_box_interrupted()) {
      lua_pop(L, 1);
      return fail(c, "cars", 1, "interrupted at car %d of %d", i, n);
    }
    lua_rawgeti(L, ct, i);
    int rc = parse_car(c, lua_gettop(L), i, &pl->train.cars[i - 1]);
    lua_pop(L, 1);
    if (rc) {
      lua_pop(L, 1);
      return -1;
    }
  }
  lua_pop(L, 1);
  if (bl_train_finish(&pl->train, &err)) return fail(c, "cars", 1, "%s", err.msg);
  return 0;
}

/* --- PSDs ----------------------------------------------------------------------- */

static const char *const KPSD[] = {"kind", "name", "description", "source", "family", "A",
                                   "Omega_c", "Omega_r", "k", "S", "lambda_min", "lambda_max",
                                   NULL};

static int parse_psd(pctx *c, bl_plugin *pl) {
  lua_State *L = c->L;
  int t = lua_gettop(L);
  if (check_keys(c, t, KPSD, "psd", "", 1)) return -1;
  bl_psd *p = &pl->psd;
  memset(p, 0, sizeof *p);
  snprintf(p->name, sizeof p->name, "%s", pl->name);
  if (get_number(c, t, "lambda_min", 0, "m", "psd", "", 1, &p->lambda_min) ||
      get_number(c, t, "lambda_max", 0, "m", "psd", "", 1, &p->lambda_max))
    return -1;
  if (p->lambda_min < 0 || p->lambda_max < 0 ||
      (p->lambda_max > 0 && !(p->lambda_min > 0 && p->lambda_min < p->lambda_max)))
    return fail(c, "lambda_min", 1,
                "band lambda_min = %g m, lambda_max = %g m; both must be positive with "
                "lambda_min < lambda_max (or both omitted)",
                p->lambda_min, p->lambda_max);
  int st = lua_getfield(L, t, "S");
  lua_pop(L, 1);
  if (st != LUA_TNIL) {
    if (st != LUA_TFUNCTION) return fail(c, "S", 1, "S must be a function S(Omega) -> m^2/(rad/m)");
    if (!(p->lambda_max > 0))
      return fail(c, "S", 1, "a PSD given as a function needs its band lambda_min, lambda_max [m]");
    pl->psd_fn = 1;
    p->kind = BL_PSD_TABLE;
    /* one trial call, so a broken function is reported at load time */
    double Om = 2 * M_PI / sqrt(p->lambda_min * p->lambda_max);
    lua_pushcfunction(L, bl_lua_traceback);
    lua_getfield(L, t, "S");
    lua_pushnumber(L, Om);
    bl_lua_box_budget(L, PLUGIN_CALL_BUDGET);
    if (lua_pcall(L, 1, 1, -3) != LUA_OK) {
      fail(c, NULL, 0, "S(%g) failed: %s", Om, lua_tostring(L, -1));
      lua_pop(L, 2);
      return -1;
    }
    int isnum = lua_type(L, -1) == LUA_TNUMBER;
    double s = lua_tonumber(L, -1);
    lua_pop(L, 2);
    if (!isnum || !isfinite(s) || s < 0)
      return fail(c, "S", 1, "S(%g rad/m) must return a finite number >= 0 in m^2/(rad/m)", Om);
    return 0;
  }
  char fam[16] = "";
  if (get_string(c, t, "family", 1, "psd (give family = \"german\"|\"fra\" or S = function)", fam,
                 sizeof fam))
    return -1;
  if (!strcmp(fam, "german")) {
    p->kind = BL_PSD_GERMAN;
    p->k = 1.0;
    if (get_number(c, t, "A", 1, "m rad", "psd", "", 1, &p->A) ||
        get_number(c, t, "Omega_c", 1, "rad/m", "psd", "", 1, &p->Omega_c) ||
        get_number(c, t, "Omega_r", 1, "rad/m", "psd", "", 1, &p->Omega_r))
      return -1;
    if (!(p->A > 0 && p->Omega_c > 0 && p->Omega_r >= 0))
      return fail(c, "A", 1, "A = %g m rad and Omega_c = %g rad/m must be positive, Omega_r = %g rad/m >= 0",
                  p->A, p->Omega_c, p->Omega_r);
  } else if (!strcmp(fam, "fra")) {
    p->kind = BL_PSD_FRA;
    p->k = 0.25;
    if (get_number(c, t, "A", 1, "m^2 rad/m", "psd", "", 1, &p->A) ||
        get_number(c, t, "Omega_c", 1, "rad/m", "psd", "", 1, &p->Omega_c) ||
        get_number(c, t, "k", 0, "", "psd", "", 1, &p->k))
      return -1;
    if (!(p->A > 0 && p->Omega_c > 0 && p->k > 0))
      return fail(c, "A", 1, "A = %g m^2 rad/m, Omega_c = %g rad/m and k = %g must be positive", p->A,
                  p->Omega_c, p->k);
  } else {
    return fail(c, "family", 1, "family = \"%s\"; allowed: \"german\", \"fra\" (or give S = function)",
                fam);
  }
  return 0;
}

/* --- parameter lists (studies, regression options) ------------------------------- */

static int parse_params(pctx *c, int t, bl_plugin *pl, int numeric) {
  lua_State *L = c->L;
  int ty = lua_getfield(L, t, "params");
  if (ty == LUA_TNIL) {
    lua_pop(L, 1);
    return 0;
  }
  const char *field = "params";
  if (ty != LUA_TTABLE) {
    lua_pop(L, 1);
    return fail(c, field, 1, "%s must be a list { {name = ..., default = ..., unit = ..., help = ...}, ... }",
                field);
  }
  int lt = lua_gettop(L);
  int n = (int)lua_rawlen(L, lt);
  if (n > 0 && !(pl->params = calloc((size_t)n, sizeof *pl->params))) {
    lua_pop(L, 1);
    return fail(c, NULL, 0, "out of memory");
  }
  for (int i = 1; i <= n; i++) {
    char what[48];
    snprintf(what, sizeof what, "%s[%d]", field, i);
    bl_study_param *sp = &pl->params[i - 1];
    lua_rawgeti(L, lt, i);
    int et = lua_gettop(L), bad = 0;
    if (lua_type(L, et) != LUA_TTABLE) {
      bad = fail(c, field, 1, "%s must be a table {name = ..., default = ...}", what);
    } else {
      bad = get_string(c, et, "name", 1, what, sp->name, sizeof sp->name) ||
            get_string(c, et, "unit", 0, what, sp->unit, sizeof sp->unit) ||
            get_string(c, et, "help", 0, what, sp->help, sizeof sp->help);
      if (!bad) {
        int dt = lua_getfield(L, et, "default");
        if (dt == LUA_TNUMBER) {
          double v = lua_tonumber(L, -1);
          for (int prec = 6; prec <= 17; prec++) {
            snprintf(sp->def, sizeof sp->def, "%.*g", prec, v);
            if (strtod(sp->def, NULL) == v) break;
          }
        } else if (numeric) {
          bad = fail(c, "default", i, "%s (%s): default must be a number", what, sp->name);
        } else if (dt == LUA_TSTRING) {
          snprintf(sp->def, sizeof sp->def, "%s", lua_tostring(L, -1));
        } else if (dt == LUA_TBOOLEAN) {
          snprintf(sp->def, sizeof sp->def, "%s", lua_toboolean(L, -1) ? "true" : "false");
        } else if (dt != LUA_TNIL) {
          bad = fail(c, "default", i, "%s (%s): default must be a number, string or boolean", what,
                     sp->name);
        }
        lua_pop(L, 1);
      }
    }
    lua_pop(L, 1);
    if (bad) {
      lua_pop(L, 1);
      return -1;
    }
    pl->nparams = i;
  }
  lua_pop(L, 1);
  return 0;
}

static int need_function(pctx *c, int t, const char *key, const char *form) {
  int ty = lua_getfield(c->L, t, key);
  lua_pop(c->L, 1);
  if (ty != LUA_TFUNCTION)
    return fail(c, ty == LUA_TNIL ? "name" : key, 1, "%s must be a function %s", key, form);
  return 0;
}

static int parse_regression(pctx *c, bl_plugin *pl) {
  int t = lua_gettop(c->L);
  if (need_function(c, t, "eval", "eval(model, input, options) -> value")) return -1;
  if (get_string(c, t, "target", 1, "regression", pl->target, sizeof pl->target)) return -1;
  const bl_param *p = bl_param_find(pl->target);
  if (!p || p->type != BL_P_REAL)
    return fail(c, "target", 1, "target = \"%s\" must be a real-valued parameter path such as \"ballast.kx\"",
                pl->target);
  snprintf(pl->input, sizeof pl->input, "input");
  if (get_string(c, t, "input", 0, "regression", pl->input, sizeof pl->input) ||
      get_string(c, t, "input_unit", 0, "regression", pl->input_unit, sizeof pl->input_unit))
    return -1;
  return parse_params(c, t, pl, 1);
}

static int parse_study(pctx *c, bl_plugin *pl) {
  int t = lua_gettop(c->L);
  if (need_function(c, t, "run", "run(ballast, args)")) return -1;
  return parse_params(c, t, pl, 0);
}

int bl_plugin_parse(bl_plugins *reg, bl_plugin *pl, const bl_srcmap *map, char *msg, size_t len) {
  pctx c = {reg->L, map, msg, len};
  int top = lua_gettop(reg->L), rc = -1;
  msg[0] = '\0';
  switch (pl->kind) {
    case BL_PLUGIN_TRAIN: rc = parse_train(&c, pl); break;
    case BL_PLUGIN_PSD: rc = parse_psd(&c, pl); break;
    case BL_PLUGIN_REGRESSION: rc = parse_regression(&c, pl); break;
    case BL_PLUGIN_STUDY: rc = parse_study(&c, pl); break;
    default: break;
  }
  lua_settop(reg->L, top);
  return rc;
}
