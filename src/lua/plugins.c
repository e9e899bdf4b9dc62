/* plugins.c - discovery and registry of Lua plugins (share/doc/plugins.md).
 *
 * Plugins are plain Lua files searched, in this order, in the shipped
 * plugins (bl_data_plugins_dir: installed, $BALLAST_DATA_DIR or source tree), ~/.config/ballast/plugins/ and each directory of
 * $BALLAST_PLUGIN_PATH (colon-separated).  In each directory the *.lua files
 * and those of its immediate subdirectories are read in name order.  A later
 * definition of a kind and name replaces an earlier one (the report says
 * which).  Every file runs in the registry's one lua_State with its own _ENV
 * (reading through to the standard globals), under a traceback handler and
 * an instruction budget; a file that fails, or an entry of the wrong shape,
 * is recorded with file, line and traceback and skipped.  Nothing here is
 * fatal except running out of memory. */
#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <lauxlib.h>
#include "ballast/output.h"
#include "plugins_impl.h"


static const char *const KIND_NAMES[BL_PLUGIN_NKINDS] = {"train", "psd", "regression", "study"};

const char *bl_plugin_kind_name(bl_plugin_kind k) {
  return k >= 0 && k < BL_PLUGIN_NKINDS ? KIND_NAMES[k] : "?";
}

int bl_plugin_kind_parse(const char *s) {
  for (int k = 0; s && k < BL_PLUGIN_NKINDS; k++)
    if (strcmp(s, KIND_NAMES[k]) == 0) return k;
  return -1;
}

/* --- accessors ----------------------------------------------------------------- */

int bl_plugins_count(const bl_plugins *reg, bl_plugin_kind kind) {
  int c = 0;
  for (int i = 0; reg && i < reg->n; i++) c += reg->v[i]->kind == kind;
  return c;
}

const bl_plugin *bl_plugins_get(const bl_plugins *reg, bl_plugin_kind kind, int idx) {
  for (int i = 0; reg && i < reg->n; i++)
    if (reg->v[i]->kind == kind && idx-- == 0) return reg->v[i];
  return NULL;
}

const bl_plugin *bl_plugins_find(const bl_plugins *reg, bl_plugin_kind kind, const char *name) {
  for (int i = 0; reg && name && i < reg->n; i++)
    if (reg->v[i]->kind == kind && strcmp(reg->v[i]->name, name) == 0) return reg->v[i];
  return NULL;
}

int bl_plugins_failure_count(const bl_plugins *reg) { return reg ? reg->nf : 0; }
const char *bl_plugins_failure_file(const bl_plugins *reg, int i) {
  return reg && i >= 0 && i < reg->nf ? reg->f[i].file : NULL;
}
const char *bl_plugins_failure_msg(const bl_plugins *reg, int i) {
  return reg && i >= 0 && i < reg->nf ? reg->f[i].msg : NULL;
}

const char *bl_plugin_name(const bl_plugin *pl) { return pl->name; }
bl_plugin_kind bl_plugin_kind_of(const bl_plugin *pl) { return pl->kind; }
const char *bl_plugin_file(const bl_plugin *pl) { return pl->file; }
const char *bl_plugin_description(const bl_plugin *pl) { return pl->description; }
const char *bl_plugin_overrides(const bl_plugin *pl) { return pl->overrides; }
const bl_train *bl_plugin_train(const bl_plugin *pl) {
  return pl->kind == BL_PLUGIN_TRAIN ? &pl->train : NULL;
}
const bl_study_param *bl_plugin_study_params(const bl_plugin *pl, int *n) {
  *n = pl->kind == BL_PLUGIN_STUDY ? pl->nparams : 0;
  return *n ? pl->params : NULL;
}
const char *bl_plugin_regression_target(const bl_plugin *pl) {
  return pl->kind == BL_PLUGIN_REGRESSION ? pl->target : NULL;
}
const char *bl_plugin_regression_input(const bl_plugin *pl, const char **unit) {
  if (unit) *unit = pl->input_unit;
  return pl->kind == BL_PLUGIN_REGRESSION ? pl->input : NULL;
}
const bl_study_param *bl_plugin_regression_options(const bl_plugin *pl, int *n) {
  *n = pl->kind == BL_PLUGIN_REGRESSION ? pl->nparams : 0;
  return *n ? pl->params : NULL;
}
lua_State *bl_plugins_state(const bl_plugins *reg) { return reg ? reg->L : NULL; }

/* --- registry ------------------------------------------------------------------ */

void bl_plugin_clear(bl_plugin *pl) {
  bl_train_free(&pl->train);
  bl_psd_free(&pl->psd);
  free(pl->params);
  pl->params = NULL;
  pl->nparams = 0;
}

static void add_failure(bl_plugins *reg, const char *file, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void add_failure(bl_plugins *reg, const char *file, const char *fmt, ...) {
  if (reg->nf == reg->capf) {
    int nc = reg->capf ? 2 * reg->capf : 8;
    bl_failure *nf = realloc(reg->f, (size_t)nc * sizeof *nf);
    if (!nf) return;
    reg->f = nf;
    reg->capf = nc;
  }
  bl_failure *f = &reg->f[reg->nf++];
  snprintf(f->file, sizeof f->file, "%s", file);
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(f->msg, sizeof f->msg, fmt, ap);
  va_end(ap);
}

/* Takes ownership of pl; a previous plugin of the same kind and name is
 * replaced in place (load order kept for listing). */
static int add_plugin(bl_plugins *reg, bl_plugin *pl) {
  for (int i = 0; i < reg->n; i++) {
    bl_plugin *old = reg->v[i];
    if (old->kind == pl->kind && strcmp(old->name, pl->name) == 0) {
      snprintf(pl->overrides, sizeof pl->overrides, "%s", old->file);
      luaL_unref(reg->L, LUA_REGISTRYINDEX, old->ref);
      bl_plugin_clear(old);
      free(old);
      reg->v[i] = pl;
      return 0;
    }
  }
  if (reg->n == reg->cap) {
    int nc = reg->cap ? 2 * reg->cap : 32;
    bl_plugin **nv = realloc(reg->v, (size_t)nc * sizeof *nv);
    if (!nv) return -1;
    reg->v = nv;
    reg->cap = nc;
  }
  reg->v[reg->n++] = pl;
  return 0;
}

/* Runs the chunk with a fresh _ENV whose reads fall through to the globals,
 * under an instruction budget (-1: leave the state's budget alone); leaves
 * its single result (or nothing on error, msg filled). */
/* "FILE:LINE: what: rest" from Lua's "FILE:LINE: rest" (or "FILE: what:
 * rest" when the message has no location), so every line of the failure
 * report starts with the file name. */
static void located(char *msg, size_t mlen, const char *file, const char *what, const char *m) {
  size_t fl = strlen(file);
  if (!m) m = "(no message)";
  if (strncmp(m, file, fl) == 0 && m[fl] == ':') {
    const char *q = m + fl + 1;
    while (*q >= '0' && *q <= '9') q++;
    if (*q == ':' && q > m + fl + 1) {
      snprintf(msg, mlen, "%.*s: %s:%s", (int)(q - m), m, what, q + 1);
      return;
    }
  }
  snprintf(msg, mlen, "%s: %s: %s", file, what, m);
}

static int run_with_env(lua_State *L, const char *src, size_t len, const char *file, long long budget,
                        char *msg, size_t mlen) {
  int base = lua_gettop(L);
  char chunk[600];
  snprintf(chunk, sizeof chunk, "@%s", file);
  lua_pushcfunction(L, bl_lua_traceback);
  if (luaL_loadbufferx(L, src, len, chunk, "t") != LUA_OK) {
    located(msg, mlen, file, "syntax error", lua_tostring(L, -1));
    lua_settop(L, base);
    return -1;
  }
  lua_newtable(L);                 /* _ENV */
  lua_newtable(L);                 /* its metatable */
  lua_pushglobaltable(L);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);
  if (budget >= 0) bl_lua_box_budget(L, budget);
  if (lua_pcall(L, 0, 1, base + 1) != LUA_OK) {
    located(msg, mlen, file, "runtime error", lua_tostring(L, -1));
    lua_settop(L, base);
    return -1;
  }
  lua_remove(L, base + 1);
  return 0;
}

/* Line of an entry for messages: its `name =` (nth occurrence), else the
 * file's return statement. */
static int entry_line(const bl_srcmap *map, int nth) {
  int line = bl_srcmap_line_nth(map, "name", nth);
  return line ? line : bl_srcmap_return_line(map);
}

/* Registers the plugin table on top of reg->L (popped). */
static void register_entry(bl_plugins *reg, const char *file, const bl_srcmap *map, int nth,
                           int nentries) {
  lua_State *L = reg->L;
  char where[64] = "", msg[1500];
  int line = entry_line(map, nth);
  if (nentries > 1) snprintf(where, sizeof where, " (entry %d)", nth);
  if (lua_type(L, -1) != LUA_TTABLE) {
    add_failure(reg, file, "%s%s: wrong shape: entry is a %s, expected a table { kind = ..., name = ... }",
                file, where, luaL_typename(L, -1));
    lua_pop(L, 1);
    return;
  }
  lua_getfield(L, -1, "kind");
  const char *ks = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
  int kind = bl_plugin_kind_parse(ks);
  lua_pop(L, 1);
  if (kind < 0) {
    add_failure(reg, file,
                "%s, line %d%s: wrong shape: kind must be \"train\", \"psd\", \"regression\" or "
                "\"study\", got %s%s%s",
                file, bl_srcmap_line_nth(map, "kind", nth) ? bl_srcmap_line_nth(map, "kind", nth) : line,
                where, ks ? "\"" : "", ks ? ks : "nothing", ks ? "\"" : "");
    lua_pop(L, 1);
    return;
  }
  lua_getfield(L, -1, "name");
  size_t nl = 0;
  const char *name = lua_type(L, -1) == LUA_TSTRING ? lua_tolstring(L, -1, &nl) : NULL;
  int printable = name != NULL;
  for (const char *q = name; printable && *q;) { /* no control characters, valid UTF-8 */
    size_t k = bl_utf8_len(q);
    printable = k > 0 && (unsigned char)*q >= 0x20 && *q != 0x7f;
    q += k ? k : 1;
  }
  if (!name || nl == 0 || nl >= BL_NAME_MAX || strpbrk(name, " \t\n=") || !printable || strlen(name) != nl) {
    add_failure(reg, file,
                "%s, line %d%s: wrong shape: name must be a non-empty string of at most %d "
                "characters without blanks, '=', control characters or invalid UTF-8",
                file, line, where, BL_NAME_MAX - 1);
    lua_pop(L, 2);
    return;
  }
  bl_plugin *pl = calloc(1, sizeof *pl);
  if (!pl) {
    lua_pop(L, 2);
    return;
  }
  pl->kind = (bl_plugin_kind)kind;
  snprintf(pl->name, sizeof pl->name, "%s", name);
  snprintf(pl->file, sizeof pl->file, "%s", file);
  lua_pop(L, 1);
  lua_getfield(L, -1, "description");
  if (lua_type(L, -1) == LUA_TSTRING)
    snprintf(pl->description, sizeof pl->description, "%s", lua_tostring(L, -1));
  bl_text_sanitize(pl->description); /* shown on terminals and in JSON */
  lua_pop(L, 1);
  if (bl_plugin_parse(reg, pl, map, msg, sizeof msg)) {
    add_failure(reg, file, "%s%s: %s '%s': %s", file, where, KIND_NAMES[kind], pl->name, msg);
    bl_plugin_clear(pl);
    free(pl);
    lua_pop(L, 1);
    return;
  }
  pl->ref = luaL_ref(L, LUA_REGISTRYINDEX);
  if (add_plugin(reg, pl)) {
    luaL_unref(L, LUA_REGISTRYINDEX, pl->ref);
    bl_plugin_clear(pl);
    free(pl);
  }
}

/* 1 when a table reachable from the value at idx (keys and values, walked
 * raw, to depth 16) has a metatable, 2 when there are too many tables to
 * look at.  The plugin table is read outside any protected call: an __index
 * or __len that fails there would abort the process, one that loops would
 * hang it (the same caps as for model files). */
static int has_metatable(lua_State *L, int idx, int depth, long *left) {
  if (lua_type(L, idx) != LUA_TTABLE) return 0;
  if (lua_getmetatable(L, idx)) {
    lua_pop(L, 1);
    return 1;
  }
  if (depth >= 16) return 0; /* deeper than any plugin field */
  if (--*left < 0 || !lua_checkstack(L, 4)) return 2;
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    int r = has_metatable(L, -1, depth + 1, left);
    if (!r) r = has_metatable(L, -2, depth + 1, left);
    if (r) {
      lua_pop(L, 2);
      return r;
    }
    lua_pop(L, 1);
  }
  return 0;
}

/* " (it defines train 'big', ...)" for the entries of the returned value (a table or a list
 * of them) whose kind and name are plain strings, read raw: a file refused
 * as a whole still names the plugins it meant to define, so that looking
 * one up says it failed to load and why, not that there is none. */
static void entry_names(lua_State *L, int idx, char *out, size_t len) {
  size_t u = 0;
  out[0] = '\0';
  idx = lua_absindex(L, idx);
  lua_Integer n = (lua_Integer)lua_rawlen(L, idx);
  lua_pushstring(L, "kind");
  int single = lua_rawget(L, idx) != LUA_TNIL;
  lua_pop(L, 1);
  if (single) n = 1;
  for (lua_Integer i = 1; i <= n && i <= 16; i++) {
    if (single) lua_pushvalue(L, idx);
    else lua_rawgeti(L, idx, i);
    if (lua_type(L, -1) == LUA_TTABLE) {
      lua_pushstring(L, "kind");
      lua_rawget(L, -2);
      lua_pushstring(L, "name");
      lua_rawget(L, -3);
      int k = lua_type(L, -2) == LUA_TSTRING ? bl_plugin_kind_parse(lua_tostring(L, -2)) : -1;
      size_t nl = 0;
      const char *name = lua_type(L, -1) == LUA_TSTRING ? lua_tolstring(L, -1, &nl) : NULL;
      if (k >= 0 && name && nl > 0 && nl < BL_NAME_MAX && strlen(name) == nl && u < len)
        u += (size_t)snprintf(out + u, len - u, "%s%s '%s'", u ? ", " : " (it defines ", KIND_NAMES[k], name);
      lua_pop(L, 2);
    }
    lua_pop(L, 1);
  }
  if (u > 0 && u + 2 < len) snprintf(out + u, len - u, ")");
}

static void load_file(bl_plugins *reg, const char *file) {
  char *src = NULL;
  size_t len = 0;
  bl_error err;
  if (bl_read_file(file, &src, &len, &err)) {
    add_failure(reg, file, "%s", err.msg);
    return;
  }
  bl_srcmap *map = bl_srcmap_new(src, len);
  char msg[1500];
  lua_State *L = reg->L;
  int top = lua_gettop(L), mt;
  long left = 100000;
  if (run_with_env(L, src, len, file, PLUGIN_LOAD_BUDGET, msg, sizeof msg)) {
    add_failure(reg, file, "%s", msg);
  } else if (lua_type(L, -1) != LUA_TTABLE) {
    int line = bl_srcmap_return_line(map);
    add_failure(reg, file,
                "%s, line %d: wrong shape: a plugin file must return a table { kind = ..., name = "
                "... } or a list of them, got %s",
                file, line, lua_isnil(L, -1) ? "nothing (nil)" : luaL_typename(L, -1));
  } else if ((mt = has_metatable(L, -1, 0, &left)) != 0) {
    char names[1200];
    entry_names(L, -1, names, sizeof names);
    add_failure(reg, file,
                mt == 1 ? "%s, line %d: wrong shape: the returned tables must be plain tables (one has a metatable, "
                          "whose metamethods would run while the plugin is read)%s"
                        : "%s, line %d: wrong shape: the returned value holds more than 100000 tables%s",
                file, bl_srcmap_return_line(map), names);
  } else {
    lua_getfield(L, -1, "kind");
    int single = !lua_isnil(L, -1);
    lua_pop(L, 1);
    if (single) {
      lua_pushvalue(L, -1);
      register_entry(reg, file, map, 1, 1);
    } else {
      lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
      if (n == 0)
        add_failure(reg, file,
                    "%s, line %d: wrong shape: the returned table has no kind field and is not a "
                    "list of plugin tables",
                    file, bl_srcmap_return_line(map));
      for (lua_Integer i = 1; i <= n; i++) {
        lua_rawgeti(L, -1, i);
        register_entry(reg, file, map, (int)i, (int)n);
      }
    }
  }
  lua_settop(L, top);
  bl_srcmap_free(map);
  free(src);
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

static int is_dir(const char *p) {
  struct stat st;
  return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* *.lua of dir in name order; subdirectories (one level) when depth == 0. */
static void scan_dir(bl_plugins *reg, const char *dir, int depth) {
  DIR *d = opendir(dir);
  if (!d) {
    /* a missing directory of the path is normal (like $PATH); any other
     * failure (permissions, not a directory) is reported, not skipped */
    if (errno != ENOENT) add_failure(reg, dir, "cannot read plugin directory '%s': %s", dir, strerror(errno));
    return;
  }
  char **names = NULL;
  int n = 0, cap = 0;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.') continue;
    if (n == cap) {
      cap = cap ? 2 * cap : 32;
      char **nn = realloc(names, (size_t)cap * sizeof *nn);
      if (!nn) break;
      names = nn;
    }
    if (!(names[n] = strdup(e->d_name))) break;
    n++;
  }
  closedir(d);
  if (n > 1) qsort(names, (size_t)n, sizeof *names, cmp_str);
  for (int i = 0; i < n; i++) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    size_t k = strlen(names[i]);
    if (is_dir(path)) {
      if (depth == 0) scan_dir(reg, path, 1);
    } else if (k > 4 && strcmp(names[i] + k - 4, ".lua") == 0) {
      load_file(reg, path);
    }
    free(names[i]);
  }
  free(names);
}

static void add_dir(bl_plugins *reg, const char *dir) {
  if (!*dir || reg->ndirs >= 16) return;
  size_t k = strlen(dir);
  while (k > 1 && dir[k - 1] == '/') k--;
  snprintf(reg->dirs[reg->ndirs], sizeof reg->dirs[0], "%.*s", (int)k, dir);
  reg->dir_found[reg->ndirs] = is_dir(reg->dirs[reg->ndirs]);
  reg->ndirs++;
}

int bl_plugins_load(bl_plugins **out, bl_error *err) {
  *out = NULL;
  bl_plugins *reg = calloc(1, sizeof *reg);
  if (!reg || !(reg->L = bl_lua_box_new(BL_LUA_LIBS_ALL, PLUGIN_MEM_LIMIT))) {
    free(reg);
    return bl_error_set(err, BL_ENOMEM, "out of memory creating the plugin registry");
  }
  /* a plugin must not end the program it is loaded into */
  luaL_loadstring(reg->L, "if os then os.exit = function() error('os.exit is not available to plugins', 2) end end");
  lua_pcall(reg->L, 0, 0, 0);
  add_dir(reg, bl_data_plugins_dir());
  const char *home = getenv("HOME");
  if (home && *home) {
    char d[600];
    snprintf(d, sizeof d, "%s/.config/ballast/plugins", home);
    add_dir(reg, d);
  }
  const char *pp = getenv("BALLAST_PLUGIN_PATH");
  while (pp && *pp) {
    const char *c = strchr(pp, ':');
    size_t k = c ? (size_t)(c - pp) : strlen(pp);
    char d[512];
    snprintf(d, sizeof d, "%.*s", (int)(k < sizeof d ? k : sizeof d - 1), pp);
    add_dir(reg, d);
    pp = c ? c + 1 : NULL;
  }
  for (int i = 0; i < reg->ndirs; i++)
    if (reg->dir_found[i]) {
      scan_dir(reg, reg->dirs[i], 0);
    } else {
      struct stat st; /* present but not a directory: say so (a missing one is normal) */
      if (stat(reg->dirs[i], &st) == 0 || errno != ENOENT)
        add_failure(reg, reg->dirs[i], "plugin directory '%s': %s", reg->dirs[i],
                    stat(reg->dirs[i], &st) == 0 ? "not a directory" : strerror(errno));
    }
  *out = reg;
  bl_error_clear(err);
  return BL_OK;
}

void bl_plugins_free(bl_plugins *reg) {
  if (!reg) return;
  for (int i = 0; i < reg->n; i++) {
    bl_plugin_clear(reg->v[i]);
    free(reg->v[i]);
  }
  free(reg->v);
  free(reg->f);
  bl_lua_box_close(reg->L);
  free(reg);
}

/* --- report ---------------------------------------------------------------------- */

typedef struct sbuf {
  char *b;
  size_t len, used;
} sbuf;

static void sb_printf(sbuf *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_printf(sbuf *s, const char *fmt, ...) {
  if (s->used + 1 >= s->len) return;
  va_list ap;
  va_start(ap, fmt);
  int w = vsnprintf(s->b + s->used, s->len - s->used, fmt, ap);
  va_end(ap);
  if (w > 0) s->used += (size_t)w < s->len - s->used ? (size_t)w : s->len - s->used - 1;
}

void bl_plugins_report(const bl_plugins *reg, char *buf, size_t len) {
  sbuf s = {buf, len, 0};
  if (!len) return;
  buf[0] = '\0';
  if (!reg) {
    sb_printf(&s, "no plugin registry\n");
    return;
  }
  static const char *const titles[BL_PLUGIN_NKINDS] = {"trains (train.name)",
                                                       "irregularity PSDs (irregularity.psd)",
                                                       "regressions", "studies"};
  sb_printf(&s, "plugin directories, in search order (a later definition of a name overrides an "
                "earlier one):\n");
  for (int i = 0; i < reg->ndirs; i++)
    sb_printf(&s, "  %s%s\n", reg->dirs[i], reg->dir_found[i] ? "" : "  (not present)");
  for (int k = 0; k < BL_PLUGIN_NKINDS; k++) {
    sb_printf(&s, "\n%s: %d\n", titles[k], bl_plugins_count(reg, (bl_plugin_kind)k));
    for (int i = 0; i < reg->n; i++) {
      const bl_plugin *pl = reg->v[i];
      if ((int)pl->kind != k) continue;
      sb_printf(&s, "  %-16s %s\n", pl->name, pl->file);
      if (pl->kind == BL_PLUGIN_TRAIN)
        sb_printf(&s, "  %-16s %d cars, %d axles, %.3f m\n", "", pl->train.ncars,
                  bl_train_axle_count(&pl->train), bl_train_length(&pl->train));
      if (pl->kind == BL_PLUGIN_REGRESSION)
        sb_printf(&s, "  %-16s sets %s from %s [%s]\n", "", pl->target, pl->input, pl->input_unit);
      if (pl->description[0]) sb_printf(&s, "  %-16s %s\n", "", pl->description);
      if (pl->overrides[0]) sb_printf(&s, "  %-16s (overrides %s)\n", "", pl->overrides);
    }
  }
  sb_printf(&s, "\nfailed to load: %d\n", reg->nf);
  for (int i = 0; i < reg->nf; i++) sb_printf(&s, "  %s\n", reg->f[i].msg);
}

/* --- pushing a plugin's table onto another state ---------------------------------- */

int bl_plugin_push(const bl_plugins *reg, const bl_plugin *pl, lua_State *L, bl_error *err) {
  if (!reg || !pl || !L) return bl_error_set(err, BL_EINVAL, "plugin push: NULL argument");
  if (L == reg->L) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, pl->ref);
    return BL_OK;
  }
  char *src = NULL;
  size_t len = 0;
  int rc = bl_read_file(pl->file, &src, &len, err);
  if (rc) return rc;
  char msg[1500];
  int top = lua_gettop(L);
  /* the caller's state keeps its own limits (budget -1: untouched) */
  if (run_with_env(L, src, len, pl->file, -1, msg, sizeof msg)) {
    free(src);
    return bl_error_set(err, BL_ELUA, "plugin %s '%s': %s", KIND_NAMES[pl->kind], pl->name, msg);
  }
  free(src);
  /* find the entry of the same kind and name */
  int found = 0;
  if (lua_type(L, -1) == LUA_TTABLE) {
    lua_getfield(L, -1, "kind");
    int single = !lua_isnil(L, -1);
    lua_pop(L, 1);
    lua_Integer n = single ? 1 : (lua_Integer)lua_rawlen(L, -1);
    for (lua_Integer i = 1; i <= n && !found; i++) {
      if (single)
        lua_pushvalue(L, -1);
      else
        lua_rawgeti(L, -1, i);
      if (lua_type(L, -1) == LUA_TTABLE) {
        lua_getfield(L, -1, "kind");
        lua_getfield(L, -2, "name");
        found = lua_type(L, -2) == LUA_TSTRING && lua_type(L, -1) == LUA_TSTRING &&
                strcmp(lua_tostring(L, -2), KIND_NAMES[pl->kind]) == 0 &&
                strcmp(lua_tostring(L, -1), pl->name) == 0;
        lua_pop(L, 2);
      }
      if (!found) lua_pop(L, 1);
    }
  }
  if (!found) {
    lua_settop(L, top);
    return bl_error_set(err, BL_ELUA, "plugin %s '%s': %s no longer defines it", KIND_NAMES[pl->kind],
                        pl->name, pl->file);
  }
  lua_replace(L, top + 1);
  lua_settop(L, top + 1);
  return BL_OK;
}
