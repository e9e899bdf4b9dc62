/* modelfile.c - model files: plain Lua 5.4 tables keyed by the parameter
 * paths of params.h (share/doc/model-files.md).
 *
 * A model file runs in a fresh sandboxed state (base library without file
 * access or output, math, string, table) with a memory cap and an
 * instruction budget, so a model file can neither touch the system nor hang
 * the program.  Its table is applied on top of bl_model_defaults() through
 * bl_param_set_*, so one table of parameter descriptors checks the values
 * of model files, --set and the Lua API alike.  Loading only parses:
 * bl_model_ready (model_ready.c) resolves and validates, after the front
 * end's overrides. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lauxlib.h>
#include "ballast/params.h"
#include "atomic_file.h"
#include "ballast_lua.h"
#include "lua_util.h"
#include "model_deck.h"

#define MODEL_MEM_LIMIT ((size_t)64 << 20)  /* bytes */
#define MODEL_INSTR_LIMIT 50000000LL        /* Lua VM instructions */

/* The presets of the paper (share/ballast/models/<name>.lua). */
static const char *const presets[] = {"paper-verification", "paper-application", "paper-full", "three-span-chain",
                                      NULL};

const char *const *bl_model_presets(void) { return presets; }

static int ends_with(const char *s, const char *suffix) {
  size_t n = strlen(s), k = strlen(suffix);
  return n >= k && strcmp(s + n - k, suffix) == 0;
}

/* A MODEL argument is a path when it contains '/' or ends in ".lua";
 * otherwise it names a preset. */
static int model_path(const char *name, char *path, size_t len, bl_error *err) {
  if (strchr(name, '/') || ends_with(name, ".lua")) {
    snprintf(path, len, "%s", name);
    return BL_OK;
  }
  snprintf(path, len, "%s/%s.lua", bl_data_models_dir(), name);
  for (int i = 0; presets[i]; i++)
    if (strcmp(presets[i], name) == 0) return BL_OK;
  FILE *f = fopen(path, "r"); /* a preset added to the share directory */
  if (f) {
    fclose(f);
    return BL_OK;
  }
  char list[512] = "";
  size_t u = 0;
  for (int i = 0; presets[i] && u < sizeof list; i++)
    u += (size_t)snprintf(list + u, sizeof list - u, "%s%s", i ? ", " : "", presets[i]);
  return bl_error_set(err, BL_EINVAL,
                      "unknown preset '%s'; presets: %s (to load a model file give a path "
                      "containing '/' or ending in .lua)",
                      name, list);
}

static int load_table(const char *path, bl_model *m, bl_error *err) {
  char *src = NULL;
  size_t len = 0;
  int rc = bl_read_file(path, &src, &len, err);
  if (rc) {
    bl_error_prefix(err, "model file: ");
    return rc;
  }
  rc = bl_model_table_from_buffer(src, len, path, MODEL_INSTR_LIMIT, m, err);
  free(src);
  return rc;
}

int bl_model_table_from_buffer(const char *src, size_t len, const char *path, long long budget,
                               bl_model *m, bl_error *err) {
  int rc;
  lua_State *L = bl_lua_box_new(BL_LUA_LIBS_SAFE, MODEL_MEM_LIMIT);
  bl_srcmap *map = bl_srcmap_new(src, len);
  if (!L || !map) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory loading model file '%s'", path);
    goto done;
  }
  char chunk[600];
  snprintf(chunk, sizeof chunk, "@%s", path);
  bl_lua_box_budget(L, budget);
  rc = bl_lua_run_buffer(L, src, len, chunk, 1, err);
  if (rc) {
    if (rc == BL_EINVAL) {
      bl_error_prefix(err, "model file: ");
    } else if (rc == BL_ENOMEM && bl_lua_box_exhausted(L)) {
      bl_error_set(err, BL_EINVAL,
                   "model file %s: exceeded the instruction limit (%lld million Lua instructions, "
                   "8 bytes allocated counting as one): an endless loop?",
                   path, budget / 1000000);
    } else if (rc == BL_ENOMEM) {
      bl_error_set(err, BL_EINVAL, "model file %s: exceeded the memory limit of %zu MB for model files",
                   path, MODEL_MEM_LIMIT >> 20);
    } else {
      bl_error_prefix(err, "model file: error while running %s: ", path);
    }
    rc = BL_EINVAL; /* bad input, not a program fault */
    if (err) err->code = rc;
    goto done;
  }
  if (lua_type(L, -1) != LUA_TTABLE) {
    int line = bl_srcmap_return_line(map);
    char where[64] = "";
    if (line) snprintf(where, sizeof where, ", line %d", line);
    rc = bl_error_set(err, BL_EINVAL,
                      "model file %s%s: must return a table such as return { bridge = { L = 17.5 "
                      "} }, but it returns %s",
                      path, where, lua_isnone(L, -1) || lua_isnil(L, -1) ? "nothing (nil)"
                                                                          : luaL_typename(L, -1));
    goto done;
  }
  rc = bl_lua_table_to_model(L, -1, m, path, map, err);
done:
  bl_srcmap_free(map);
  bl_lua_box_close(L);
  return rc;
}

/* Prefix a resolution or cross-check error with the file and the line of the
 * first parameter path its message names (e.g. train.name, study.v_min). */
void bl_model_locate_error(const bl_model *m, bl_error *err) {
  if (!err || !m || !m->source[0]) return;
  const char *path = m->source;
  const char *first = NULL, *which = NULL;
  for (const bl_param *q = bl_params(); q->path; q++) {
    const char *at = strstr(err->msg, q->path);
    size_t n = strlen(q->path);
    /* a whole path, not the prefix of a longer one */
    while (at && (at[n] == '.' || at[n] == '_' || (at[n] >= 'a' && at[n] <= 'z') ||
                  (at[n] >= 'A' && at[n] <= 'Z') || (at[n] >= '0' && at[n] <= '9')))
      at = strstr(at + 1, q->path);
    if (at && (!first || at < first)) first = at, which = q->path;
  }
  int line = 0;
  char *src = NULL;
  size_t len = 0;
  if (which && bl_read_file(path, &src, &len, NULL) == BL_OK) {
    bl_srcmap *map = bl_srcmap_new(src, len);
    line = bl_srcmap_line(map, which);
    bl_srcmap_free(map);
    free(src);
  }
  if (line > 0)
    bl_error_prefix(err, "%s, line %d: ", path, line);
  else
    bl_error_prefix(err, "model file %s: ", path);
}

int bl_model_load(const char *name_or_path, bl_model *m, bl_error *err) {
  bl_model_defaults(m);
  if (!name_or_path || !*name_or_path)
    return bl_error_set(err, BL_EINVAL, "MODEL: expected a preset name or a model file path");
  char path[512];
  int rc = model_path(name_or_path, path, sizeof path, err);
  if (!rc) rc = load_table(path, m, err);
  if (!rc) snprintf(m->source, sizeof m->source, "%s", path);
  if (rc) {
    bl_model_free(m);
    bl_model_defaults(m);
  }
  return rc;
}

int bl_model_apply_set(bl_model *m, const char *assignment, bl_error *err) {
  const char *eq = assignment ? strchr(assignment, '=') : NULL;
  if (!eq)
    return bl_error_set(err, BL_EINVAL, "'%s' is not PATH=VALUE (e.g. ballast.kx=20e6)",
                        assignment ? assignment : "");
  char path[160], value[600];
  const char *a = assignment, *b = eq;
  while (a < b && (*a == ' ' || *a == '\t')) a++;
  while (b > a && (b[-1] == ' ' || b[-1] == '\t')) b--;
  snprintf(path, sizeof path, "%.*s", (int)(b - a), a);
  a = eq + 1;
  while (*a == ' ' || *a == '\t') a++;
  b = a + strlen(a);
  while (b > a && (b[-1] == ' ' || b[-1] == '\t')) b--;
  if (b - a >= 2 && (*a == '"' || *a == '\'') && b[-1] == *a) a++, b--; /* PATH="text" */
  snprintf(value, sizeof value, "%.*s", (int)(b - a), a);
  if (!*path)
    return bl_error_set(err, BL_EINVAL, "'%s': the parameter path before '=' is empty", assignment);
  if (!bl_param_find(path)) {
    char names[600];
    const char *dot = strrchr(path, '.');
    /* a bare name of one parameter (kx): say its full path (ballast.kx) */
    const char *leaf = dot ? dot + 1 : path;
    char same[400] = "";
    int nsame = 0;
    for (const bl_param *p = bl_params(); p->path; p++) {
      const char *pd = strrchr(p->path, '.');
      if (strcmp(pd ? pd + 1 : p->path, leaf) != 0) continue;
      size_t n = strlen(same);
      snprintf(same + n, sizeof same - n, "%s%s", nsame++ ? " or " : "", p->path);
    }
    if (nsame) return bl_error_set(err, BL_EINVAL, "unknown parameter '%s'; did you mean %s?", path, same);
    char parent[160];
    snprintf(parent, sizeof parent, "%.*s", dot ? (int)(dot - path) : 0, path);
    bl_param_names_under(parent, names, sizeof names);
    if (*parent && *names)
      return bl_error_set(err, BL_EINVAL, "unknown parameter '%s'; the keys of %s are: %s", path,
                          parent, names);
    bl_param_names_under("", names, sizeof names);
    return bl_error_set(err, BL_EINVAL, "unknown parameter '%s'; the groups are: %s", path, names);
  }
  /* callers add the assignment as context (--set ..., verify case ...) */
  return bl_param_set_string(m, path, value, err);
}

/* --- saving ------------------------------------------------------------------ */

static int is_identifier(const char *s) {
  static const char *const kw[] = {"and", "break", "do", "else", "elseif", "end", "false", "for",
                                   "function", "goto", "if", "in", "local", "nil", "not", "or",
                                   "repeat", "return", "then", "true", "until", "while", NULL};
  if (!(s[0] == '_' || (s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z'))) return 0;
  for (const char *c = s; *c; c++)
    if (!(*c == '_' || (*c >= '0' && *c <= '9') || (*c >= 'a' && *c <= 'z') ||
          (*c >= 'A' && *c <= 'Z')))
      return 0;
  for (int i = 0; kw[i]; i++)
    if (strcmp(kw[i], s) == 0) return 0;
  return 1;
}

static void put_string(FILE *f, const char *s) {
  fputc('"', f);
  for (const unsigned char *c = (const unsigned char *)s; *c; c++) {
    if (*c == '"' || *c == '\\')
      fprintf(f, "\\%c", *c);
    else if (*c < 32 || *c == 127)
      fprintf(f, "\\%03d", *c);
    else
      fputc(*c, f);
  }
  fputc('"', f);
}

static void put_key(FILE *f, const char *k, size_t n) {
  char key[160];
  snprintf(key, sizeof key, "%.*s", (int)n, k);
  if (is_identifier(key)) {
    fputs(key, f);
  } else {
    fputc('[', f);
    put_string(f, key);
    fputc(']', f);
  }
}

/* Shortest "%.Ng" that reads back as exactly v. */
static void put_number(FILE *f, double v) {
  char buf[40];
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
  fputs(buf, f);
}

static int write_level(FILE *f, const bl_model *m, const char *prefix, int indent,
                       bl_error *err) {
  const bl_param *ps = bl_params();
  size_t pl = strlen(prefix);
  for (int i = 0; ps[i].path; i++) {
    size_t n;
    const char *rest = bl_param_child(ps, i, prefix, pl, &n); /* NULL: written already */
    if (!rest) continue;
    fprintf(f, "%*s", indent, "");
    put_key(f, rest, n);
    if (rest[n] == '.') {
      char sub[160];
      snprintf(sub, sizeof sub, "%.*s", (int)(rest - ps[i].path + n), ps[i].path);
      fputs(" = {\n", f);
      int rc = write_level(f, m, sub, indent + 2, err);
      if (rc) return rc;
      fprintf(f, "%*s},\n", indent, "");
      continue;
    }
    fputs(" = ", f);
    const bl_param *p = &ps[i];
    double v;
    char text[600];
    int rc;
    if (p->type == BL_P_REAL || p->type == BL_P_INT) {
      if ((rc = bl_param_get_number(m, p->path, &v, err))) return rc;
      if (!isfinite(v))
        return bl_error_set(err, BL_EINVAL, "cannot save %s = %g: not a finite number", p->path, v);
      if (p->type == BL_P_INT)
        fprintf(f, "%lld", (long long)v);
      else
        put_number(f, v);
    } else {
      if ((rc = bl_param_get_string(m, p->path, text, sizeof text, err))) return rc;
      put_string(f, text);
    }
    fprintf(f, ",  -- %s%s%s%s\n", p->unit && *p->unit ? "[" : "", p->unit ? p->unit : "",
            p->unit && *p->unit ? "] " : "", p->help ? p->help : "");
  }
  if (strcmp(prefix, "bridge") == 0) bl_deck_write(f, m, indent, put_number);
  return BL_OK;
}

int bl_model_save(const bl_model *m, const char *path, bl_error *err) {
  /* the output rule of every writer (output-formats.md): a temporary file
   * renamed when complete, symbolic links followed, devices and FIFOs
   * written in place; a failure leaves an existing file as it was */
  bl_afile a;
  int rc = bl_afile_open(&a, path, err);
  if (rc) {
    bl_error_prefix(err, "model file: ");
    return rc;
  }
  FILE *f = a.f;
  fprintf(f, "-- ballast model file (share/doc/model-files.md)%s%s\n",
          m->source[0] ? "; derived from " : "", m->source);
  fputs("return {\n", f);
  rc = write_level(f, m, "", 2, err);
  fputs("}\n", f);
  if (rc) {
    bl_afile_abort(&a);
    return rc;
  }
  rc = bl_afile_commit(&a, err);
  if (rc) bl_error_prefix(err, "model file: ");
  return rc;
}
