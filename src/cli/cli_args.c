/* cli_args.c - option parsing and --help. */
#include "cli_args.h"

#include <stdio.h>
#include <string.h>

#include "cli_term.h"

/* ---- options --------------------------------------------------------------- */

static int find_opt(const cli_cmd *c, const char *name, size_t len) {
  for (int i = 0; c->opts && c->opts[i].name; i++)
    if (strlen(c->opts[i].name) == len && strncmp(c->opts[i].name, name, len) == 0) return i;
  return -1;
}

/* "  --opt ARG   help..." with the help wrapped at 80 columns under itself. */
static void print_wrapped(const char *left, const char *help) {
  enum { INDENT = 27, WIDTH = 80 };
  int col = printf("  %-24s", left);
  if (col > INDENT - 1) {
    printf("\n%*s", INDENT - 1, "");
  }
  col = INDENT - 1;
  const char *p = help;
  while (*p) {
    size_t w = strcspn(p, " ");
    if (col + 1 + (int)w > WIDTH && col > INDENT - 1) {
      printf("\n%*s", INDENT - 1, "");
      col = INDENT - 1;
    }
    printf(" %.*s", (int)w, p);
    col += 1 + (int)w;
    p += w;
    while (*p == ' ') p++;
  }
  putchar('\n');
}

/* Paragraphs (separated by blank lines) refilled to 80 columns. */
static void print_paragraphs(const char *text) {
  int col = 0;
  const char *p = text;
  while (*p) {
    if (p[0] == '\n' && p[1] == '\n') { /* paragraph break */
      printf("\n\n");
      col = 0;
      p += 2;
      continue;
    }
    if (*p == ' ' || *p == '\n') {
      p++;
      continue;
    }
    size_t w = strcspn(p, " \n");
    /* two spaces after a sentence, as written */
    int gap = col == 0 ? 0 : (col > 0 && p > text + 1 && p[-1] == ' ' && p[-2] == ' ') ? 2 : 1;
    if (col > 0 && col + gap + (int)w > 80) {
      putchar('\n');
      col = 0;
      gap = 0;
    }
    printf("%*s%.*s", gap, "", (int)w, p);
    col += gap + (int)w;
    p += w;
  }
  putchar('\n');
}

void cli_print_help(const cli_cmd *c) {
  printf("Usage: ballast %s %s\n\n", c->name, c->usage);
  print_paragraphs(c->summary);
  if (c->details) {
    putchar('\n');
    print_paragraphs(c->details);
  }
  printf("\nOptions:\n");
  for (int i = 0; c->opts && c->opts[i].name; i++) {
    const cli_opt *o = &c->opts[i];
    char left[64];
    snprintf(left, sizeof left, "--%s%s%s", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
    print_wrapped(left, o->help);
  }
  print_wrapped("--help", "show this help and exit");
}

int cli_parse(const cli_cmd *c, int argc, char **argv, cli_args *a) {
  memset(a, 0, sizeof *a);
  a->cmd = c;
  int only_pos = 0;
  for (int k = 1; k < argc; k++) {
    const char *s = argv[k];
    if (!only_pos && strcmp(s, "--") == 0) { only_pos = 1; continue; }
    if (!only_pos && (strcmp(s, "--help") == 0 || strcmp(s, "-h") == 0)) {
      cli_print_help(c);
      return 0;
    }
    if (!only_pos && s[0] == '-' && s[1] == '-') {
      const char *name = s + 2, *eq = strchr(name, '=');
      size_t len = eq ? (size_t)(eq - name) : strlen(name);
      int i = find_opt(c, name, len);
      if (i < 0)
        return cli_usage("%s: unknown option '--%.*s' (see 'ballast %s --help')", c->name,
                         (int)len, name, c->name);
      const cli_opt *o = &c->opts[i];
      const char *val = NULL;
      if (o->arg) {
        if (eq) val = eq + 1;
        else if (k + 1 < argc) val = argv[++k];
        else return cli_usage("%s: option --%s needs a value %s", c->name, o->name, o->arg);
      } else if (eq) {
        return cli_usage("%s: option --%s takes no value", c->name, o->name);
      } else {
        val = "1";
      }
      if (!o->repeat && a->nval[i] > 0 && o->arg)
        return cli_usage("%s: option --%s given twice", c->name, o->name);
      if (a->nval[i] >= CLI_MAXV)
        return cli_usage("%s: option --%s given more than %d times", c->name, o->name, CLI_MAXV);
      a->val[i][a->nval[i]++] = val;
      continue;
    }
    if (!only_pos && s[0] == '-' && s[1] != '\0' && !(s[1] >= '0' && s[1] <= '9'))
      return cli_usage("%s: unknown option '%s' (see 'ballast %s --help')", c->name, s, c->name);
    if (a->npos >= c->max_pos || a->npos >= CLI_MAXPOS)
      return cli_usage("%s: unexpected argument '%s' (see 'ballast %s --help')", c->name, s,
                       c->name);
    a->pos[a->npos++] = s;
  }
  if (a->npos < c->min_pos)
    return cli_usage("%s: missing argument (usage: ballast %s %s)", c->name, c->name, c->usage);
  return -1;
}

const char *cli_str(const cli_args *a, const char *name) {
  int i = find_opt(a->cmd, name, strlen(name));
  return (i >= 0 && a->nval[i] > 0) ? a->val[i][a->nval[i] - 1] : NULL;
}

int cli_flag(const cli_args *a, const char *name) { return cli_str(a, name) != NULL; }

int cli_values_of(const cli_args *a, const char *name, const char *const **vals) {
  int i = find_opt(a->cmd, name, strlen(name));
  int n = i >= 0 ? a->nval[i] : 0;
  *vals = n > 0 ? a->val[i] : NULL;
  return n;
}
