/* lua_util.c - sandboxed Lua states, protected chunk execution and reading
 * files (model_table.c converts models to and from Lua tables). */
#include <errno.h>
#include <fcntl.h>
#include <unistd.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <lauxlib.h>
#include <lualib.h>
#include "ballast_lua.h"
#include "lua_util.h"

/* --- sandboxed states ------------------------------------------------------ */

typedef struct bl_box {
  size_t used, limit;          /* bytes allocated by Lua, cap (0 = none) */
  long long budget, executed;  /* instruction budget (0 = none) and use */
  int exhausted;               /* budget used up: every further instruction fails */
} bl_box;

/* Set from signal handlers (bl_lua_box_interrupt): stops every box. */
static volatile sig_atomic_t g_box_interrupt;

void bl_lua_box_interrupt(int on) { g_box_interrupt = on ? 1 : 0; }
int bl_lua_box_interrupted(void) { return g_box_interrupt != 0; }
void bl_lua_interrupt(int on) { bl_lua_box_interrupt(on); }

static void *box_alloc(void *ud, void *ptr, size_t osize, size_t nsize) {
  bl_box *b = ud;
  size_t old = ptr ? osize : 0;
  if (nsize == 0) {
    free(ptr);
    b->used -= old;
    return NULL;
  }
  if (b->limit && nsize > old && b->used - old + nsize > b->limit) return NULL;
  /* C functions (string.rep, gsub, concat) do much work in one instruction:
   * every 8 bytes allocated count as one instruction of the budget, and once
   * it is used up no allocation grows, so a loop of large allocations ends
   * within one hook interval (the hook then raises the budget error) */
  if (nsize > old) {
    b->executed += (long long)((nsize - old) >> 3);
    if (b->budget > 0 && b->executed > b->budget) b->exhausted = 1;
    if (b->exhausted && nsize - old > 4096) return NULL; /* small ones: the error message */
  }
  void *q = realloc(ptr, nsize);
  if (!q) return NULL;
  b->used = b->used - old + nsize;
  return q;
}

#define BL_HOOK_EVERY 1000

/* The count hook.  A budget that pcall could catch would be no budget: once
 * it is used up (or a signal asked every box to stop) the hook fires on
 * every instruction of every coroutine of the state and raises the error
 * again, so a script that catches it cannot run a single further
 * instruction and the error reaches the host's lua_pcall.  (Finalizers run
 * without hooks; bl_lua_box_new refuses __gc metatables for that reason.) */
static void box_hook(lua_State *L, lua_Debug *ar) {
  (void)ar;
  void *ud;
  if (lua_getallocf(L, &ud) != box_alloc) return;
  bl_box *b = ud;
  b->executed += BL_HOOK_EVERY;
  if (b->budget > 0 && b->executed > b->budget) b->exhausted = 1;
  if (!b->exhausted && !g_box_interrupt) return;
  lua_sethook(L, box_hook, LUA_MASKCOUNT, 1);
  if (g_box_interrupt) luaL_error(L, "interrupted");
  luaL_error(L, "instruction limit exceeded (%d million Lua instructions: an endless loop?)",
             (int)(b->budget / 1000000));
}

/* setmetatable without __gc or __close: a finalizer runs with hooks off,
 * and so does the __close of a coroutine that the budget stopped when
 * coroutine.wrap or coroutine.close closes it (Lua leaves hooks off in a
 * thread that failed in a hook), so an endless loop in either could not be
 * stopped by the budget. */
static int safe_setmetatable(lua_State *L) {
  static const char *const banned[] = {"__gc", "__close"};
  for (int i = 0; i < 2 && lua_type(L, 2) == LUA_TTABLE; i++) {
    lua_pushstring(L, banned[i]);
    if (lua_rawget(L, 2) != LUA_TNIL)
      return luaL_error(L, "setmetatable: %s metamethods are not allowed here", banned[i]);
    lua_pop(L, 1);
  }
  lua_settop(L, 2);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, 2, 1);
  return 1;
}

/* xpcall with a guarded message handler.  Lua calls the message handler
 * where the error is raised; the budget (or interrupt) error is raised in
 * the count hook, and Lua runs hooks with hooks off, so a handler such as
 * function(m) while true do end end would run for ever.  Once
 * the state is stopped (the predicate, upvalue 2 of the guard, says so) the
 * guard returns the message without calling the script's handler; before
 * that the handler runs as usual, under the hook.  The pcallk continuation
 * keeps xpcall yieldable inside coroutines. */
static int guarded_handler(lua_State *L) {
  lua_settop(L, 1);
  if (lua_tocfunction(L, lua_upvalueindex(2))(L)) return 1; /* the error as it is */
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, 1, 1);
  return 1;
}

static int xpcall_done(lua_State *L, int status, lua_KContext extra) {
  if (status != LUA_OK && status != LUA_YIELD) {
    lua_pushboolean(L, 0);
    lua_pushvalue(L, -2);
    return 2;
  }
  return lua_gettop(L) - (int)extra;
}

static int guarded_xpcall(lua_State *L) {
  int n = lua_gettop(L);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_pushvalue(L, 2);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushcclosure(L, guarded_handler, 2);
  lua_replace(L, 2);     /* f, guard, args... */
  lua_pushboolean(L, 1); /* the first result on success */
  lua_pushvalue(L, 1);
  lua_rotate(L, 3, 2);   /* f, guard, true, f, args... */
  int status = lua_pcallk(L, n - 2, LUA_MULTRET, 2, 2, xpcall_done);
  return xpcall_done(L, status, 2);
}

void bl_lua_guard_xpcall(lua_State *L, lua_CFunction stopped) {
  lua_pushcfunction(L, stopped);
  lua_pushcclosure(L, guarded_xpcall, 1);
  lua_setglobal(L, "xpcall");
}

/* os.setlocale that only answers queries.  The locale is the process's:
 * os.setlocale("") in a plugin or a study under a decimal-comma locale
 * would make every later CSV, JSON and model file use commas and refuse
 * "0.5" (every parser and writer expects the C numeric locale).  A request to change it fails as os.setlocale
 * documents a failure, with nil; os.setlocale() and os.setlocale(nil, cat)
 * still tell the current locale. */
static int query_setlocale(lua_State *L) {
  if (!lua_isnoneornil(L, 1)) {
    lua_pushnil(L);
    return 1;
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

void bl_lua_guard_locale(lua_State *L) {
  if (lua_getglobal(L, "os") == LUA_TTABLE && lua_getfield(L, -1, "setlocale") == LUA_TFUNCTION) {
    lua_pushcclosure(L, query_setlocale, 1);
    lua_setfield(L, -2, "setlocale");
  } else {
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}

/* Lua's pattern matcher backtracks inside C, where no hook runs: with k
 * repetition items (* + - ?) it may try about n^(k+1) steps on a subject of
 * n characters and a pattern of m, so string.find(("a"):rep(40),
 * ("a*"):rep(40) .. "b") would run for ever.  The boxed find, match, gmatch
 * and gsub refuse a call whose bound (n+1)^(k+1) (m+1) exceeds PATTERN_STEPS
 * (ordinary patterns on ordinary strings are far below it). */
#define PATTERN_STEPS 1e10

static int pattern_reps(const char *p, size_t n) {
  int k = 0;
  for (size_t i = 0; i < n; i++) {
    if (p[i] == '%') {
      i++;
    } else if (p[i] == '[') { /* a set: skip to its closing ']' */
      i++;
      if (i < n && p[i] == '^') i++;
      if (i < n && p[i] == ']') i++;
      while (i < n && p[i] != ']') i += p[i] == '%' ? 2 : 1;
    } else if (p[i] == '*' || p[i] == '+' || p[i] == '-' || p[i] == '?') {
      k++;
    }
  }
  return k;
}

static int guarded_pattern(lua_State *L) {
  size_t n = 0, pn = 0;
  const char *name = lua_tostring(L, lua_upvalueindex(2));
  if (lua_type(L, 1) == LUA_TSTRING || lua_type(L, 1) == LUA_TNUMBER) lua_tolstring(L, 1, &n);
  const char *pat = lua_type(L, 2) == LUA_TSTRING ? lua_tolstring(L, 2, &pn) : NULL;
  int plain = strcmp(name, "find") == 0 && lua_toboolean(L, 4);
  if (pat) {
    int k = plain ? 0 : pattern_reps(pat, pn); /* a plain find is a substring search, O(n m) */
    if (pow((double)n + 1, k + 1) * ((double)pn + 1) > PATTERN_STEPS)
      return luaL_error(L,
                        "string.%s: a pattern of %d characters with %d repetition items on %d characters "
                        "could run for ever (limit: (n+1)^(k+1) (m+1) <= 1e10)",
                        name, (int)(pn > 2147483647 ? 2147483647 : pn), k, (int)(n > 2147483647 ? 2147483647 : n));
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

static void guard_patterns(lua_State *L) {
  static const char *const fns[] = {"find", "match", "gmatch", "gsub", NULL};
  lua_getglobal(L, "string");
  for (int i = 0; fns[i]; i++) {
    lua_getfield(L, -1, fns[i]);
    lua_pushstring(L, fns[i]);
    lua_pushcclosure(L, guarded_pattern, 2);
    lua_setfield(L, -2, fns[i]);
  }
  lua_pop(L, 1);
}

lua_State *bl_lua_box_new(int libs, size_t mem_limit) {
  bl_box *b = calloc(1, sizeof *b);
  if (!b) return NULL;
  b->limit = mem_limit;
  lua_State *L = lua_newstate(box_alloc, b);
  if (!L) {
    free(b);
    return NULL;
  }
  if (libs == BL_LUA_LIBS_ALL) {
    luaL_openlibs(L);
    bl_lua_guard_locale(L);
  } else {
    luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
    luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
    luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
    luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
    lua_pop(L, 4);
    /* No file access, no loading of (binary) chunks, no output. */
    static const char *const banned[] = {"dofile", "loadfile", "load", "print", "collectgarbage",
                                         NULL};
    for (int i = 0; banned[i]; i++) {
      lua_pushnil(L);
      lua_setglobal(L, banned[i]);
    }
  }
  guard_patterns(L); /* the string metatable's __index is this same table */
  lua_getglobal(L, "setmetatable");
  lua_pushcclosure(L, safe_setmetatable, 1);
  lua_setglobal(L, "setmetatable");
  bl_lua_guard_xpcall(L, bl_lua_box_exhausted);
  lua_sethook(L, box_hook, LUA_MASKCOUNT, BL_HOOK_EVERY);
  return L;
}

int bl_lua_box_exhausted(lua_State *L) {
  void *ud;
  if (lua_getallocf(L, &ud) != box_alloc) return 0;
  return ((bl_box *)ud)->exhausted || g_box_interrupt;
}

void bl_lua_box_budget(lua_State *L, long long instructions) {
  void *ud;
  if (lua_getallocf(L, &ud) != box_alloc) return; /* not a sandboxed state */
  bl_box *b = ud;
  b->budget = instructions;
  b->executed = 0;
  b->exhausted = 0;
  lua_sethook(L, box_hook, LUA_MASKCOUNT, BL_HOOK_EVERY);
}

void bl_lua_box_close(lua_State *L) {
  if (!L) return;
  void *ud;
  int boxed = lua_getallocf(L, &ud) == box_alloc;
  lua_close(L);
  if (boxed) free(ud);
}

int bl_lua_traceback(lua_State *L) {
  const char *msg = lua_tostring(L, 1);
  if (!msg) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
      msg = lua_tostring(L, -1);
    else
      msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

int bl_lua_run_buffer(lua_State *L, const char *buf, size_t len, const char *chunkname,
                      int nres, bl_error *err) {
  int base = lua_gettop(L);
  lua_pushcfunction(L, bl_lua_traceback);
  int rc = luaL_loadbufferx(L, buf, len, chunkname, "t");
  if (rc != LUA_OK) {
    int code = rc == LUA_ERRMEM ? BL_ENOMEM : BL_EINVAL;
    bl_error_set(err, code, "malformed Lua: %s", lua_tostring(L, -1));
    lua_settop(L, base);
    return code;
  }
  rc = lua_pcall(L, 0, nres, base + 1);
  if (rc != LUA_OK) {
    const char *m = lua_tostring(L, -1);
    bl_error_set(err, rc == LUA_ERRMEM ? BL_ENOMEM : BL_ELUA, "%s",
                 m ? m : "(error without message)");
    lua_settop(L, base);
    return err ? err->code : BL_ELUA;
  }
  if (bl_lua_box_exhausted(L)) { /* cannot happen (the hook fails every instruction), checked anyway */
    lua_settop(L, base);
    return bl_error_set(err, BL_ELUA, "%s: instruction limit exceeded or interrupted", chunkname);
  }
  lua_remove(L, base + 1);
  return BL_OK;
}

/* --- files ----------------------------------------------------------------- */

int bl_read_file(const char *path, char **out, size_t *len, bl_error *err) {
  return bl_read_file_max(path, out, len, BL_READ_MAX_LUA, err);
}

int bl_read_file_max(const char *path, char **out, size_t *len, size_t max, bl_error *err) {
  *out = NULL;
  if (len) *len = 0;
  /* O_NONBLOCK: opening a FIFO must not wait for a writer before it is refused */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    int e = errno;
    return bl_error_set(err, e == ENOENT ? BL_EINVAL : BL_EIO, "cannot read '%s': %s", path,
                        strerror(e));
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    int e = errno;
    close(fd);
    return bl_error_set(err, BL_EIO, "cannot read '%s': %s", path, strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    close(fd);
    return bl_error_set(err, BL_EINVAL, "cannot read '%s': it is %s, not a regular file", path,
                        S_ISDIR(st.st_mode)    ? "a directory"
                        : S_ISFIFO(st.st_mode) ? "a FIFO"
                        : S_ISCHR(st.st_mode)  ? "a character device"
                        : S_ISBLK(st.st_mode)  ? "a block device"
                        : S_ISSOCK(st.st_mode) ? "a socket"
                                               : "a special file");
  }
  if ((unsigned long long)st.st_size > max) {
    close(fd);
    return bl_error_set(err, BL_EINVAL, "cannot read '%s': %lld bytes, more than the limit of %zu MB",
                        path, (long long)st.st_size, max >> 20);
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  FILE *f = fdopen(fd, "rb");
  if (!f) {
    close(fd);
    return bl_error_set(err, BL_ENOMEM, "out of memory reading '%s'", path);
  }
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  for (;;) {
    if (!buf) {
      fclose(f);
      return bl_error_set(err, BL_ENOMEM, "out of memory reading '%s'", path);
    }
    n += fread(buf + n, 1, cap - 1 - n, f);
    if (n < cap - 1) break;
    if (n > max) { /* the file grew while being read */
      fclose(f);
      free(buf);
      return bl_error_set(err, BL_EINVAL, "cannot read '%s': more than the limit of %zu MB", path,
                          max >> 20);
    }
    cap *= 2;
    char *nb = realloc(buf, cap);
    if (!nb) free(buf);
    buf = nb;
  }
  int bad = ferror(f);
  fclose(f);
  if (bad) {
    free(buf);
    return bl_error_set(err, BL_EIO, "cannot read '%s': read error", path);
  }
  buf[n] = '\0';
  *out = buf;
  if (len) *len = n;
  return BL_OK;
}
