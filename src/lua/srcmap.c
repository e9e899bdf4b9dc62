/* srcmap.c - source lines of table keys in a Lua text (see lua_util.h).
 * A light tokenizer (comments, short and long strings, numbers, names and
 * the punctuation that matters) followed by a walk that keeps the stack of
 * `name = {` constructors.  It does not parse Lua; it only has to find where
 * a literal key was written, and degrades to "line not found" otherwise. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include "lua_util.h"

enum { T_NAME, T_STRING, T_EQ, T_LBRACE, T_RBRACE, T_LBRACK, T_RBRACK, T_RETURN, T_OTHER };

typedef struct tok {
  int type, line;
  const char *s;
  size_t n;
} tok;

typedef struct rec {
  char *chain;
  int line;
} rec;

struct bl_srcmap {
  rec *r;
  int n, cap;
  int return_line;
  int *by_tail; /* record indices sorted by the chain read backwards, then file order */
};

#define MAX_DEPTH 64 /* nesting of constructors whose key chains are recorded */

/* Level of a long bracket starting at p ("[[" -> 0, "[==[" -> 2), or -1. */
static int long_bracket(const char *p, const char *end) {
  if (p >= end || *p != '[') return -1;
  const char *q = p + 1;
  while (q < end && *q == '=') q++;
  return q < end && *q == '[' ? (int)(q - p - 1) : -1;
}

/* Skips a long bracket of the given level starting at p; counts lines. */
static const char *skip_long(const char *p, const char *end, int level, int *line) {
  p += level + 2;
  while (p < end) {
    if (*p == '\n') (*line)++;
    if (*p == ']') {
      const char *q = p + 1;
      while (q < end && *q == '=') q++;
      if (q < end && *q == ']' && q - p - 1 == level) return q + 1;
    }
    p++;
  }
  return end;
}

static int push_tok(tok **v, int *n, int *cap, int type, int line, const char *s, size_t len) {
  if (*n == *cap) {
    int nc = *cap ? 2 * *cap : 256;
    tok *nv = realloc(*v, (size_t)nc * sizeof *nv);
    if (!nv) return -1;
    *v = nv;
    *cap = nc;
  }
  (*v)[(*n)++] = (tok){type, line, s, len};
  return 0;
}

static int tokenize(const char *src, size_t len, tok **out, int *nout) {
  const char *p = src, *end = src + len;
  int line = 1, n = 0, cap = 0;
  tok *v = NULL;
  if (len >= 1 && *p == '#') /* shebang line */
    while (p < end && *p != '\n') p++;
  while (p < end) {
    char c = *p;
    if (c == '\n') {
      line++;
      p++;
    } else if (isspace((unsigned char)c)) {
      p++;
    } else if (c == '-' && p + 1 < end && p[1] == '-') {
      p += 2;
      int lv = long_bracket(p, end);
      if (lv >= 0)
        p = skip_long(p, end, lv, &line);
      else
        while (p < end && *p != '\n') p++;
    } else if (c == '"' || c == '\'') {
      int l0 = line;
      const char *s = ++p;
      while (p < end && *p != c) {
        if (*p == '\\' && p + 1 < end) {
          if (p[1] == '\n') line++;
          p++;
        } else if (*p == '\n') {
          line++; /* unfinished string: Lua itself reports it */
        }
        p++;
      }
      if (push_tok(&v, &n, &cap, T_STRING, l0, s, (size_t)(p - s))) goto oom;
      if (p < end) p++;
    } else if (c == '[' && long_bracket(p, end) >= 0) {
      int l0 = line, lv = long_bracket(p, end);
      const char *s = p + lv + 2;
      p = skip_long(p, end, lv, &line);
      if (push_tok(&v, &n, &cap, T_STRING, l0, s, (size_t)(p - s))) goto oom;
    } else if (isalpha((unsigned char)c) || c == '_') {
      const char *s = p;
      while (p < end && (isalnum((unsigned char)*p) || *p == '_')) p++;
      size_t k = (size_t)(p - s);
      int type = k == 6 && memcmp(s, "return", 6) == 0 ? T_RETURN : T_NAME;
      if (push_tok(&v, &n, &cap, type, line, s, k)) goto oom;
    } else if (isdigit((unsigned char)c) || (c == '.' && p + 1 < end && isdigit((unsigned char)p[1]))) {
      const char *s = p;
      while (p < end) {
        if ((*p == '+' || *p == '-') && strchr("eEpP", p[-1]))
          p++;
        else if (isalnum((unsigned char)*p) || *p == '.')
          p++;
        else
          break;
      }
      if (push_tok(&v, &n, &cap, T_OTHER, line, s, (size_t)(p - s))) goto oom;
    } else {
      int type = T_OTHER;
      size_t k = 1;
      if (c == '=') {
        if (p + 1 < end && p[1] == '=')
          k = 2;
        else
          type = T_EQ;
      } else if ((c == '<' || c == '>' || c == '~') && p + 1 < end && p[1] == '=') {
        k = 2;
      } else if (c == '{') {
        type = T_LBRACE;
      } else if (c == '}') {
        type = T_RBRACE;
      } else if (c == '[') {
        type = T_LBRACK;
      } else if (c == ']') {
        type = T_RBRACK;
      }
      if (push_tok(&v, &n, &cap, type, line, p, k)) goto oom;
      p += k;
    }
  }
  *out = v;
  *nout = n;
  return 0;
oom:
  free(v);
  return -1;
}

static int add_rec(bl_srcmap *m, char **stack, int depth, const char *key, size_t klen, int line) {
  size_t total = klen + 1;
  for (int i = 0; i < depth; i++)
    if (stack[i]) total += strlen(stack[i]) + 1;
  char *chain = malloc(total);
  if (!chain) return -1;
  size_t u = 0;
  for (int i = 0; i < depth; i++)
    if (stack[i]) {
      size_t k = strlen(stack[i]);
      memcpy(chain + u, stack[i], k);
      u += k;
      chain[u++] = '.';
    }
  memcpy(chain + u, key, klen);
  chain[u + klen] = '\0';
  if (m->n == m->cap) {
    int nc = m->cap ? 2 * m->cap : 64;
    rec *nr = realloc(m->r, (size_t)nc * sizeof *nr);
    if (!nr) {
      free(chain);
      return -1;
    }
    m->r = nr;
    m->cap = nc;
  }
  m->r[m->n++] = (rec){chain, line};
  return 0;
}

/* Compares a and b read backwards over their last n characters (at most). */
static int cmp_tail(const char *a, size_t na, const char *b, size_t nb) {
  while (na && nb) {
    unsigned char x = (unsigned char)a[--na], y = (unsigned char)b[--nb];
    if (x != y) return x < y ? -1 : 1;
  }
  return (na > 0) - (nb > 0);
}

static const bl_srcmap *sort_map; /* qsort has no context argument; used only while sorting */

static int by_tail_cmp(const void *a, const void *b) {
  int i = *(const int *)a, j = *(const int *)b;
  const char *x = sort_map->r[i].chain, *y = sort_map->r[j].chain;
  int c = cmp_tail(x, strlen(x), y, strlen(y));
  return c ? c : (i > j) - (i < j);
}

/* Records sorted by their chains read backwards: the chains that end in a
 * path are one contiguous run, found by binary search, so a file with 10^5
 * keys is checked in O(n log n) instead of O(n^2) (a model file of many keys loads in seconds). */
static int build_index(bl_srcmap *m) {
  if (m->n == 0) return 0;
  m->by_tail = malloc((size_t)m->n * sizeof *m->by_tail);
  if (!m->by_tail) return -1;
  for (int i = 0; i < m->n; i++) m->by_tail[i] = i;
  sort_map = m;
  qsort(m->by_tail, (size_t)m->n, sizeof *m->by_tail, by_tail_cmp);
  sort_map = NULL;
  return 0;
}

bl_srcmap *bl_srcmap_new(const char *src, size_t len) {
  bl_srcmap *m = calloc(1, sizeof *m);
  tok *t = NULL;
  int nt = 0;
  if (!m || tokenize(src, len, &t, &nt)) {
    free(m);
    return NULL;
  }
  char *stack[MAX_DEPTH];
  int depth = 0;
  const char *pend = NULL; /* name of a constructor about to open */
  size_t pendn = 0;
  int ok = 1;
  for (int i = 0; i < nt && ok; i++) {
    const char *key = NULL;
    size_t klen = 0;
    int kline = 0, next = i;
    if (t[i].type == T_NAME && i + 1 < nt && t[i + 1].type == T_EQ) {
      key = t[i].s, klen = t[i].n, kline = t[i].line, next = i + 2;
    } else if (t[i].type == T_LBRACK && i + 3 < nt && t[i + 1].type == T_STRING &&
               t[i + 2].type == T_RBRACK && t[i + 3].type == T_EQ) {
      key = t[i + 1].s, klen = t[i + 1].n, kline = t[i + 1].line, next = i + 4;
    }
    if (key) {
      /* below MAX_DEPTH the chain is unknown: no record ("line not found") */
      if (depth <= MAX_DEPTH && add_rec(m, stack, depth, key, klen, kline)) ok = 0;
      pend = next < nt && t[next].type == T_LBRACE ? key : NULL;
      pendn = klen;
      i = next - 1;
      continue;
    }
    switch (t[i].type) {
      case T_LBRACE:
        if (depth < MAX_DEPTH) {
          stack[depth] = NULL;
          if (pend) {
            stack[depth] = malloc(pendn + 1);
            if (!stack[depth]) {
              ok = 0;
              break;
            }
            memcpy(stack[depth], pend, pendn);
            stack[depth][pendn] = '\0';
          }
        }
        depth++;
        break;
      case T_RBRACE:
        if (depth > 0) {
          depth--;
          if (depth < MAX_DEPTH) free(stack[depth]);
        }
        break;
      case T_RETURN:
        if (depth == 0) m->return_line = t[i].line;
        break;
      default:
        break;
    }
    pend = NULL;
  }
  for (int i = 0; i < depth && i < MAX_DEPTH; i++) free(stack[i]);
  free(t);
  if (ok && build_index(m)) ok = 0;
  if (!ok) {
    bl_srcmap_free(m);
    return NULL;
  }
  return m;
}

void bl_srcmap_free(bl_srcmap *m) {
  if (!m) return;
  for (int i = 0; i < m->n; i++) free(m->r[i].chain);
  free(m->r);
  free(m->by_tail);
  free(m);
}

static int find_suffix(const bl_srcmap *m, const char *path, size_t pl, int nth) {
  int lo = 0, hi = m->n;
  while (lo < hi) { /* first chain whose backward reading is >= path's */
    int mid = lo + (hi - lo) / 2;
    const char *c = m->r[m->by_tail[mid]].chain;
    if (cmp_tail(c, strlen(c), path, pl) < 0)
      lo = mid + 1;
    else
      hi = mid;
  }
  /* the run of chains ending in path, in sorted order; pick the nth in file order */
  int found = 0, best = -1;
  for (int want = 0; want < nth; want++) {
    int next = -1;
    for (int k = lo; k < m->n; k++) {
      int i = m->by_tail[k];
      const char *c = m->r[i].chain;
      size_t cl = strlen(c);
      if (cl < pl || strncmp(c + cl - pl, path, pl) != 0) break;
      if ((cl == pl || c[cl - pl - 1] == '.') && i > best && (next < 0 || i < next)) next = i;
    }
    if (next < 0) return 0;
    best = next;
    found++;
  }
  return found && best >= 0 ? m->r[best].line : 0;
}

int bl_srcmap_line_nth(const bl_srcmap *m, const char *path, int nth) {
  if (!m || !path || !*path) return 0;
  return find_suffix(m, path, strlen(path), nth);
}

int bl_srcmap_line(const bl_srcmap *m, const char *path) {
  if (!m || !path || !*path) return 0;
  size_t pl = strlen(path);
  int line = find_suffix(m, path, pl, 1);
  if (line) return line;
  const char *dot = strrchr(path, '.');
  return dot ? find_suffix(m, path, (size_t)(dot - path), 1) : 0;
}

int bl_srcmap_return_line(const bl_srcmap *m) { return m ? m->return_line : 0; }
