/* model_table.c - models as Lua tables and back (lua_util.h): the one path
 * from a Lua value to a parameter, shared by model files and the Lua API.
 * Every value goes through bl_param_set_*, so the check of each value (type,
 * range, allowed names) lives in one table (params.c); this file adds types,
 * locations and the order of errors.  The checks across parameters come
 * later, in bl_model_ready. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lauxlib.h>
#include "ballast/params.h"
#include "lua_util.h"
#include "model_deck.h"

/* --- parameter names ------------------------------------------------------- */

/* The path component of parameter i just below prefix ("" = top level),
 * with its length in *n; NULL if parameter i is not under prefix or an
 * earlier parameter already has the same component (so each is seen once). */
const char *bl_param_child(const bl_param *ps, int i, const char *prefix, size_t pl, size_t *n) {
  const char *rest = ps[i].path;
  if (pl) {
    if (strncmp(rest, prefix, pl) != 0 || rest[pl] != '.') return NULL;
    rest += pl + 1;
  }
  *n = strcspn(rest, ".");
  for (int j = 0; j < i; j++) {
    const char *r2 = ps[j].path;
    if (pl) {
      if (strncmp(r2, prefix, pl) != 0 || r2[pl] != '.') continue;
      r2 += pl + 1;
    }
    if (strcspn(r2, ".") == *n && strncmp(r2, rest, *n) == 0) return NULL;
  }
  return rest;
}

void bl_param_names_under(const char *prefix, char *buf, size_t len) {
  size_t pl = strlen(prefix), used = 0;
  if (len) buf[0] = '\0';
  const bl_param *ps = bl_params();
  for (int i = 0; ps[i].path; i++) {
    size_t n;
    const char *rest = bl_param_child(ps, i, prefix, pl, &n);
    if (!rest) continue;
    int w = snprintf(buf + used, len > used ? len - used : 0, "%s%.*s", used ? ", " : "", (int)n,
                     rest);
    if (w > 0) used += (size_t)w;
    if (used >= len) break;
  }
}

static int has_params_under(const char *prefix) {
  size_t pl = strlen(prefix);
  const bl_param *ps = bl_params();
  for (int i = 0; ps[i].path; i++)
    if (strncmp(ps[i].path, prefix, pl) == 0 && ps[i].path[pl] == '.') return 1;
  return 0;
}

/* --- model -> table ---------------------------------------------------------- */

/* Leaves the table at path's parent on top (created when missing). */
static void push_parent(lua_State *L, int root, const char *path, const char **leaf) {
  lua_pushvalue(L, root);
  const char *s = path, *dot;
  while ((dot = strchr(s, '.')) != NULL) {
    lua_pushlstring(L, s, (size_t)(dot - s));
    lua_pushvalue(L, -1);
    if (lua_gettable(L, -3) != LUA_TTABLE) {
      lua_pop(L, 1);
      lua_newtable(L);
      lua_pushvalue(L, -2);     /* key */
      lua_pushvalue(L, -2);     /* new table */
      lua_settable(L, -5);
    }
    lua_remove(L, -2);          /* key */
    lua_remove(L, -2);          /* parent */
    s = dot + 1;
  }
  *leaf = s;
}

void bl_lua_push_model(lua_State *L, const bl_model *m) {
  lua_newtable(L);
  int root = lua_gettop(L);
  const bl_param *ps = bl_params();
  for (int i = 0; ps[i].path; i++) {
    const char *leaf;
    push_parent(L, root, ps[i].path, &leaf);
    double v = 0;
    char buf[600];
    switch (ps[i].type) {
      case BL_P_REAL:
        bl_param_get_number(m, ps[i].path, &v, NULL);
        lua_pushnumber(L, v);
        break;
      case BL_P_INT:
        bl_param_get_number(m, ps[i].path, &v, NULL);
        lua_pushinteger(L, (lua_Integer)v);
        break;
      default:
        buf[0] = '\0';
        bl_param_get_string(m, ps[i].path, buf, sizeof buf, NULL);
        lua_pushstring(L, buf);
        break;
    }
    lua_setfield(L, -2, leaf);
    lua_pop(L, 1);
  }
  bl_lua_push_deck(L, root, m);
}

/* --- table -> model ---------------------------------------------------------- */

enum { E_LEAF, E_UNKNOWN, E_BADKEY, E_NOTTABLE, E_DECK };

typedef struct entry {
  char path[160];
  char keys[160];     /* the Lua keys leading to the value, separated by KEYSEP */
  int line, kind;
  char keytext[64];   /* E_BADKEY: the key as written */
  char vtype[16];     /* E_NOTTABLE: the value's type */
} entry;

typedef struct entries {
  entry *v;
  int n, cap;
} entries;

static entry *entry_add(entries *es, const char *path, int kind) {
  if (es->n == es->cap) {
    int nc = es->cap ? 2 * es->cap : 32;
    entry *nv = realloc(es->v, (size_t)nc * sizeof *nv);
    if (!nv) return NULL;
    es->v = nv;
    es->cap = nc;
  }
  entry *e = &es->v[es->n++];
  memset(e, 0, sizeof *e);
  snprintf(e->path, sizeof e->path, "%s", path);
  e->kind = kind;
  return e;
}

/* A key that is not a string, for messages: numbers and booleans as
 * written, anything else by its type.  No metamethod is called: this runs
 * outside any protected call, where a __tostring that fails, loops or
 * returns 60 MB would abort the process: memory is capped. */
static void key_text(lua_State *L, int idx, char *buf, size_t len) {
  int ty = lua_type(L, idx);
  if (ty == LUA_TNUMBER && lua_isinteger(L, idx))
    snprintf(buf, len, "%lld", (long long)lua_tointeger(L, idx));
  else if (ty == LUA_TNUMBER)
    snprintf(buf, len, "%.14g", lua_tonumber(L, idx));
  else if (ty == LUA_TBOOLEAN)
    snprintf(buf, len, "%s", lua_toboolean(L, idx) ? "true" : "false");
  else
    snprintf(buf, len, "a %s", lua_typename(L, ty));
}

#define KEYSEP '\x1f' /* flat keys such as ["ballast.kx"] contain dots themselves */

static int collect(lua_State *L, int t, const char *prefix, const char *keys, entries *es,
                   int depth) {
  if (depth > 8) return BL_OK; /* deeper than any parameter path */
  lua_pushnil(L);
  while (lua_next(L, t)) {
    char path[160];
    entry *e;
    if (lua_type(L, -2) != LUA_TSTRING) {
      if (!(e = entry_add(es, prefix, E_BADKEY))) goto oom;
      key_text(L, -2, e->keytext, sizeof e->keytext);
    } else {
      char kp[160];
      snprintf(path, sizeof path, "%s%s%s", prefix, *prefix ? "." : "", lua_tostring(L, -2));
      snprintf(kp, sizeof kp, "%s%s%s", keys, *keys ? "\x1f" : "", lua_tostring(L, -2));
      if (bl_param_find(path) || bl_lua_deck_key(path)) {
        if (!(e = entry_add(es, path, bl_lua_deck_key(path) ? E_DECK : E_LEAF))) goto oom;
        snprintf(e->keys, sizeof e->keys, "%s", kp);
      } else if (has_params_under(path)) {
        if (lua_type(L, -1) == LUA_TTABLE) {
          int rc = collect(L, lua_absindex(L, -1), path, kp, es, depth + 1);
          if (rc) return rc;
        } else {
          if (!(e = entry_add(es, path, E_NOTTABLE))) goto oom;
          snprintf(e->vtype, sizeof e->vtype, "%s", luaL_typename(L, -1));
        }
      } else if (!entry_add(es, path, E_UNKNOWN)) {
        goto oom;
      }
    }
    lua_pop(L, 1);
  }
  return BL_OK;
oom:
  lua_pop(L, 2);
  return BL_ENOMEM;
}

static int entry_cmp(const void *a, const void *b) {
  const entry *x = a, *y = b;
  unsigned lx = x->line ? (unsigned)x->line : ~0u, ly = y->line ? (unsigned)y->line : ~0u;
  if (lx != ly) return lx < ly ? -1 : 1;
  return strcmp(x->path, y->path);
}

/* Pushes the value at the KEYSEP-separated string keys below table t. */
static void push_keys(lua_State *L, int t, const char *keys) {
  lua_pushvalue(L, t);
  const char *s = keys;
  for (;;) {
    const char *dot = strchr(s, KEYSEP);
    size_t n = dot ? (size_t)(dot - s) : strlen(s);
    if (lua_type(L, -1) != LUA_TTABLE) {
      lua_pop(L, 1);
      lua_pushnil(L);
      return;
    }
    lua_pushlstring(L, s, n);
    lua_rawget(L, -2); /* no __index: the keys were found by lua_next */
    lua_remove(L, -2);
    if (!dot) return;
    s = dot + 1;
  }
}

/* What a parameter allows, for messages. */
static void describe_allowed(const bl_param *p, char *buf, size_t len) {
  if (p->type == BL_P_ENUM || (p->type == BL_P_STRING && p->choices)) {
    size_t used = (size_t)snprintf(buf, len, "one of ");
    for (int i = 0; p->choices && p->choices[i] && used < len; i++)
      used += (size_t)snprintf(buf + used, len - used, "%s\"%s\"", i ? ", " : "", p->choices[i]);
    return;
  }
  if (p->type == BL_P_STRING) {
    snprintf(buf, len, "a string");
    return;
  }
  const char *what = p->type == BL_P_INT ? "an integer" : "a number";
  const char *u = p->unit && *p->unit ? p->unit : "";
  snprintf(buf, len, "%s in %s%.10g, %.10g] %s", what, p->min_open ? "(" : "[", p->min, p->max,
           u);
}

static void locate(char *loc, size_t len, const char *where, const bl_srcmap *map,
                   const char *path) {
  if (!where) {
    loc[0] = '\0';
    return;
  }
  int line = map ? bl_srcmap_line(map, path) : 0;
  if (line > 0)
    snprintf(loc, len, "%s, line %d: ", where, line);
  else
    snprintf(loc, len, "%s (line not found: value not written literally): ", where);
}

static int set_leaf(lua_State *L, int t, const entry *e, bl_model *m, const char *loc,
                    bl_error *err) {
  const bl_param *p = bl_param_find(e->path);
  char allowed[512];
  describe_allowed(p, allowed, sizeof allowed);
  const char *unit = p->unit && *p->unit ? p->unit : "";
  push_keys(L, t, e->keys);
  int ty = lua_type(L, -1);
  int rc = BL_OK;
  bl_error sub;
  bl_error_clear(&sub);
  if (p->type == BL_P_REAL || p->type == BL_P_INT) {
    if (ty != LUA_TNUMBER) {
      const char *shown = ty == LUA_TSTRING ? lua_tostring(L, -1) : luaL_typename(L, -1);
      rc = bl_error_set(err, BL_EINVAL, "%s%s = %s%s%s: wrong type, expected %s (got a %s)", loc,
                        e->path, ty == LUA_TSTRING ? "\"" : "", shown,
                        ty == LUA_TSTRING ? "\"" : "", allowed, luaL_typename(L, -1));
    } else {
      double v = lua_tonumber(L, -1);
      if (v != v || v - v != 0) {
        rc = bl_error_set(err, BL_EINVAL, "%s%s = %g %s is not a finite number; allowed: %s", loc,
                          e->path, v, unit, allowed);
      } else if (p->type == BL_P_INT && lua_isinteger(L, -1) &&
                 (v >= 0x1p63 || v < -0x1p63 || (lua_Integer)v != lua_tointeger(L, -1))) {
        rc = bl_error_set(err, BL_EINVAL,
                          "%s%s = %lld cannot be kept exactly (integers above 2^53 = 9007199254740992 are "
                          "rounded); allowed: %s",
                          loc, e->path, (long long)lua_tointeger(L, -1), allowed);
      } else if (p->type == BL_P_INT && v != floor(v)) { /* no (long long) cast: 1e300 is UB */
        rc = bl_error_set(err, BL_EINVAL, "%s%s = %.10g %s is not an integer; allowed: %s", loc,
                          e->path, v, unit, allowed);
      } else if ((rc = bl_param_set_number(m, e->path, v, &sub)) != BL_OK) {
        bl_error_set(err, rc, "%s%s", loc, sub.msg);
      }
    }
  } else {
    char text[600];
    size_t tl = 0;
    const char *tv = ty == LUA_TSTRING ? lua_tolstring(L, -1, &tl) : NULL;
    if (tv && strlen(tv) != tl) {
      lua_pop(L, 1);
      return bl_error_set(err, BL_EINVAL,
                          "%s%s: the text contains a NUL byte (\\0) at position %zu of %zu; allowed: %s "
                          "without NUL bytes",
                          loc, e->path, strlen(tv) + 1, tl, allowed);
    }
    if (ty == LUA_TSTRING) {
      snprintf(text, sizeof text, "%s", tv);
    } else if (p->type == BL_P_ENUM && ty == LUA_TNUMBER && lua_tonumber(L, -1) == floor(lua_tonumber(L, -1)) &&
               fabs(lua_tonumber(L, -1)) < 1e15) {
      snprintf(text, sizeof text, "%lld", (long long)lua_tonumber(L, -1)); /* approach = 2 (or 2.0) */
    } else {
      lua_pop(L, 1);
      return bl_error_set(err, BL_EINVAL, "%s%s: wrong type, expected %s (got a %s)", loc, e->path,
                          allowed, lua_typename(L, ty));
    }
    if ((rc = bl_param_set_string(m, e->path, text, &sub)) != BL_OK)
      bl_error_set(err, rc, "%s%s", loc, sub.msg);
  }
  lua_pop(L, 1);
  return rc;
}

int bl_lua_table_to_model(lua_State *L, int idx, bl_model *m, const char *where,
                          const bl_srcmap *map, bl_error *err) {
  idx = lua_absindex(L, idx);
  if (lua_type(L, idx) != LUA_TTABLE)
    return bl_error_set(err, BL_EINVAL, "%s%sexpected a model table, got a %s", where ? where : "",
                        where ? ": " : "", luaL_typename(L, idx));
  entries es = {0};
  int rc = collect(L, idx, "", "", &es, 0);
  if (rc) {
    free(es.v);
    return bl_error_set(err, rc, "out of memory reading the model table");
  }
  for (int i = 0; i < es.n; i++) es.v[i].line = map ? bl_srcmap_line(map, es.v[i].path) : 0;
  if (es.n > 1) qsort(es.v, (size_t)es.n, sizeof *es.v, entry_cmp); /* es.v is NULL for {} */
  bl_deck_read deck;
  memset(&deck, 0, sizeof deck);
  for (int i = 0; i < es.n && rc == BL_OK; i++) {
    const entry *e = &es.v[i];
    char loc[700], names[600];
    locate(loc, sizeof loc, where, map, e->path);
    const char *dot = strrchr(e->path, '.');
    switch (e->kind) {
      case E_LEAF:
        rc = set_leaf(L, idx, e, m, loc, err);
        break;
      case E_DECK: /* read now, applied after every parameter (spans inherit bridge.*) */
        push_keys(L, idx, e->keys);
        rc = bl_lua_deck_value(L, -1, e->path, loc, &deck, err);
        lua_pop(L, 1);
        break;
      case E_UNKNOWN:
        if (dot) {
          char parent[160];
          snprintf(parent, sizeof parent, "%.*s", (int)(dot - e->path), e->path);
          bl_param_names_under(parent, names, sizeof names);
          rc = bl_error_set(err, BL_EINVAL, "%sunknown key '%s'; the keys of %s are: %s", loc,
                            e->path, parent, names);
        } else {
          bl_param_names_under("", names, sizeof names);
          rc = bl_error_set(err, BL_EINVAL, "%sunknown group '%s'; the groups are: %s", loc,
                            e->path, names);
        }
        break;
      case E_BADKEY:
        rc = bl_error_set(err, BL_EINVAL,
                          "%skey [%s] in %s is not a parameter name (write name = value)", loc,
                          e->keytext, *e->path ? e->path : "the model table");
        break;
      case E_NOTTABLE:
        bl_param_names_under(e->path, names, sizeof names);
        rc = bl_error_set(err, BL_EINVAL,
                          "%s'%s' must be a table of parameters (%s = { ... } with keys %s), got a %s",
                          loc, e->path, e->path, names, e->vtype);
        break;
    }
  }
  free(es.v);
  if (rc == BL_OK) rc = bl_lua_deck_finish(&deck, m, err);
  return rc;
}
