/* cli_common.c - option parsing, messages, model loading, Ctrl-C, progress. */
#define _GNU_SOURCE
#include "ballast/params.h"
#include "cli_common.h"
#include "ballast/montecarlo.h"
#include "ballast/check.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "atomic_file.h"
#include "ballast/outpath.h"
#include "ballast/plot.h"
#include "ballast/output.h"
#include "ballast/validate.h"

/* ---- messages ------------------------------------------------------------ */

/* The program's arguments, for cli_escape; set once by main. */
static int cli_argc;
static char *const *cli_argv;

void cli_args_note(int argc, char *const *argv) {
  cli_argc = argc;
  cli_argv = argv;
}

static int has_control(const char *s, size_t n) {
  for (size_t i = 0; i < n; i++)
    if ((unsigned char)s[i] < 0x20 || s[i] == 0x7f) return 1;
  return 0;
}

/* The longest piece of an argument holding a control character that starts
 * at p: the whole argument, or a part of it between '=', ',' and ':' (a
 * --set value, a list item, a range bound), as a message quotes it. */
static size_t arg_piece_at(const char *p) {
  size_t best = 0;
  for (int i = 0; i < cli_argc && cli_argv; i++) {
    const char *a = cli_argv[i];
    if (!a || !has_control(a, strlen(a))) continue;
    for (const char *q = a; *q;) {
      size_t whole = strlen(q), part = strcspn(q, "=,:");
      size_t lens[2] = {q == a ? whole : 0, part};
      for (int k = 0; k < 2; k++)
        if (lens[k] > best && has_control(q, lens[k]) && strncmp(p, q, lens[k]) == 0) best = lens[k];
      q += part;
      if (*q) q++;
    }
  }
  return best;
}

/* Messages quote command-line arguments, which may hold ESC, CR or a
 * newline: every control character of an echoed argument goes out as \xNN,
 * never raw, wherever the message was built (the core, Lua or the CLI:
 * issue 25 item 15).  keep_newlines keeps the newlines and tabs of the rest
 * (a Lua traceback); ESC, CR and invalid bytes are escaped everywhere. */
void cli_escape(const char *msg, char *out, size_t len, int keep_newlines) {
  size_t u = 0;
  if (!len) return;
  out[0] = '\0';
  const char *p = msg ? msg : "", *seg = p;
  int any = 0;
  for (int i = 0; i < cli_argc && cli_argv && !any; i++) any = cli_argv[i] && has_control(cli_argv[i], strlen(cli_argv[i]));
  if (!any) p += strlen(p); /* nothing to look for */
  while (u + 1 < len) {
    size_t n = *p ? arg_piece_at(p) : 0;
    if (n == 0 && *p) {
      p++;
      continue;
    }
    /* the text before the argument, then the argument with every control
     * character escaped */
    char tmp[4096];
    for (int pass = 0; pass < 2 && u + 1 < len; pass++) {
      const char *s = pass == 0 ? seg : p;
      size_t sl = pass == 0 ? (size_t)(p - seg) : n;
      while (sl > 0 && u + 1 < len) {
        size_t c = sl < sizeof tmp - 1 ? sl : sizeof tmp - 1;
        memcpy(tmp, s, c);
        tmp[c] = '\0';
        bl_text_escape(tmp, out + u, len - u, pass == 0 && keep_newlines);
        u += strlen(out + u);
        s += c;
        sl -= c;
      }
    }
    if (!*p) break;
    p += n;
    seg = p;
  }
}

static void message(const char *prefix, const char *msg, int keep_newlines) {
  char shown[16384];
  cli_escape(msg, shown, sizeof shown, keep_newlines);
  fprintf(stderr, "%s%s\n", prefix, shown);
}

void cli_message(const char *prefix, const char *msg) { message(prefix, msg, 0); }

int cli_usage(const char *fmt, ...) {
  char msg[4096];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  cli_message("ballast: ", msg);
  return CLI_USAGE;
}

int cli_status_of(int code) {
  switch (code) {
    case BL_OK: return CLI_OK;
    case BL_EINVAL: return CLI_USAGE;
    case BL_ECANCEL: return CLI_INTERRUPTED;
    default: return CLI_FAIL;
  }
}

int cli_fail(const bl_error *err) {
  /* names from files and arguments may hold ESC or invalid bytes; the
   * newlines of a Lua traceback stay */
  message("ballast: ", err->msg[0] ? err->msg : "unknown error", 1);
  return cli_status_of(err->code ? err->code : BL_EINVAL);
}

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

/* ---- numbers --------------------------------------------------------------- */

int cli_parse_double(const char *what, const char *text, const char *unit, double *out) {
  char *end = NULL;
  double v = 0;
  const int pc = text ? bl_parse_decimal(text, &v, &end) : BL_NUM_SYNTAX;
  if (!pc && *end != '\0') v = 0;
  if (pc || *end != '\0')
    return cli_usage("%s: '%s'%s%s%s %s", what, text ? text : "", unit && *unit ? " (" : "", unit ? unit : "",
                     unit && *unit ? ")" : "", bl_parse_decimal_reason(pc ? pc : BL_NUM_SYNTAX));
  *out = v;
  return 0;
}

int cli_double(const cli_args *a, const char *opt, const char *unit, double *out) {
  const char *s = cli_str(a, opt);
  if (!s) return 0;
  char what[64];
  snprintf(what, sizeof what, "--%s", opt);
  return cli_parse_double(what, s, unit, out);
}

int cli_cutoff_rule(const cli_args *a, bl_cutoff_rule *rule) {
  const char *s = cli_str(a, "cutoff");
  *rule = BL_CUTOFF_EN;
  if (s && bl_cutoff_rule_parse(s, rule) != 0)
    return cli_usage("--cutoff: '%s' is not a cutoff rule (allowed: " BL_CUTOFF_RULE_NAMES ")", s);
  if (s && cli_str(a, "accel-cutoff"))
    return cli_usage("--cutoff %s and --accel-cutoff %s: give one (--accel-cutoff is the cutoff itself)", s,
                     cli_str(a, "accel-cutoff"));
  return 0;
}

int cli_cutoff(const bl_model *m, double requested_Hz, bl_cutoff_rule rule, double *cutoff) {
  return cli_cutoff_named(m, requested_Hz, rule, cutoff, NULL, 0);
}

int cli_cutoff_named(const bl_model *m, double requested_Hz, bl_cutoff_rule rule, double *cutoff, char *name,
                     size_t name_len) {
  bl_error err;
  bl_error_clear(&err);
  /* the cutoff and the filtered column's name from the one search the core
   * makes too (bl_response_cutoff_rule_find), so they cannot disagree */
  if (bl_response_cutoff_rule_find(m, requested_Hz, rule, cutoff, name, name_len, &err)) return cli_fail(&err);
  if (bl_response_cutoff_check(*cutoff, m->solver.dt, &err)) {
    if (rule == BL_CUTOFF_EN && !(requested_Hz > 0) && !(m->solver.accel_cutoff > 0))
      return cli_usage("%s (the EN low-pass with gain 0.995 at the frequency limit %.1f Hz; --cutoff paper "
                       "filters at the limit itself)", err.msg, bl_spectrum_default_cutoff(m));
    return cli_usage("%s", err.msg);
  }
  return 0;
}

int cli_positive(const cli_args *a, const char *opt, const char *unit, double *out) {
  double v = *out;
  int rc = cli_double(a, opt, unit, &v);
  if (rc) return rc;
  if (cli_str(a, opt) && !(v > 0))
    return cli_usage("--%s: %s %s is not allowed (must be > 0)", opt, bl_fmt_num(v, (char[BL_NUM_BUF]){0}), unit);
  *out = v;
  return 0;
}

int cli_int(const cli_args *a, const char *opt, int lo, int hi, int *out) {
  const char *s = cli_str(a, opt);
  if (!s) return 0;
  char *end = NULL;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (!*s || *end != '\0' || errno == ERANGE)
    return cli_usage("--%s: '%s' is not an integer", opt, s);
  if (v < lo || v > hi)
    return cli_usage("--%s: %ld is out of range (allowed %d .. %d)", opt, v, lo, hi);
  *out = (int)v;
  return 0;
}

/* ---- model ----------------------------------------------------------------- */

static void print_warnings(const char *w) {
  while (w && *w) {
    size_t n = strcspn(w, "\n");
    if (n > 0) {
      char line[4096];
      snprintf(line, sizeof line, "%.*s", (int)n, w);
      cli_message("warning: ", line);
    }
    w += n;
    if (*w == '\n') w++;
  }
}

/* Ctrl-C while the model loads (plugins, the model file, a long train's
 * assembly and checks): the Lua code stops at once (bl_lua_interrupt from the
 * handler), each step is followed by a look at cli_cancel, and the command
 * ends with 130 saying what was interrupted (issue 25 item 12). */
static int sig_installed; /* (Ctrl-C below) */

static int setup_interrupted(const char *what, int owned) {
  if (owned) cli_sigint_restore();
  fprintf(stderr, "ballast: interrupted while %s: nothing computed, nothing written\n", what);
  return CLI_INTERRUPTED;
}

static int setup_fail(const char *what, int owned, const bl_error *err) {
  if (cli_cancel) return setup_interrupted(what, owned);
  if (owned) cli_sigint_restore();
  return cli_fail(err);
}

int cli_setup_check(const char *what) {
  return cli_cancel ? setup_interrupted(what, 0) : 0;
}

int cli_model_load(const cli_args *a, const char *name, cli_model *cm) {
  memset(cm, 0, sizeof *cm);
  bl_error err;
  bl_error_clear(&err);
  snprintf(cm->name, sizeof cm->name, "%s", name);
  /* a command that stops on Ctrl-C has installed the handler already and
   * keeps it (and the flag) for its solver set-up; for the others it lasts
   * as long as the load */
  int owned = !sig_installed;
  if (owned) cli_sigint_install();
#define SETUP_FAIL(what) setup_fail(what, owned, &err)
  if (bl_plugins_load(&cm->plugins, &err) != 0 || cli_cancel) return SETUP_FAIL("loading the plugins");
  bl_model_defaults(&cm->m);
  cm->have_model = 1;
  if (bl_model_load(cm->plugins, name, &cm->m, &err) != 0 || cli_cancel) return SETUP_FAIL("loading the model");
  int iset = find_opt(a->cmd, "set", 3);
  int nset = iset >= 0 ? a->nval[iset] : 0;
  for (int k = 0; k < nset; k++) {
    const char *s = a->val[iset][k];
    if (!strchr(s, '=')) return cli_usage("--set: '%s' is not PATH=VALUE (e.g. ballast.kx=26.4e6)", s);
    if (bl_model_apply_set(&cm->m, s, &err) != 0) {
      bl_error_prefix(&err, "--set %s: ", s);
      cli_message("ballast: ", err.msg);
      return CLI_USAGE; /* a bad override is always a usage error */
    }
  }
  if ((nset > 0 && bl_plugins_resolve(cm->plugins, &cm->m, &err) != 0) || cli_cancel)
    return SETUP_FAIL("resolving the train and the plugins");
  /* a single --approach replaces solver.approach before validation, so the
   * checks that depend on the solver (FE mesh, RK4 stability) see it */
  int iapp = find_opt(a->cmd, "approach", 8);
  if (iapp >= 0 && a->nval[iapp] > 0 && !strchr(a->val[iapp][a->nval[iapp] - 1], ',')) {
    const char *v = a->val[iapp][a->nval[iapp] - 1]; /* an invalid one is reported by the command */
    bl_approach app;
    if (bl_approach_parse(v, &app) == 0) cm->m.solver.approach = app;
  }
  if (bl_model_validate(&cm->m, &err, cm->warnings, sizeof cm->warnings) != 0 || cli_cancel)
    return SETUP_FAIL("checking the model");
#undef SETUP_FAIL
  if (owned) cli_sigint_restore();
  print_warnings(cm->warnings);
  return 0;
}

void cli_model_free(cli_model *cm) {
  if (cm->have_model) bl_model_free(&cm->m);
  if (cm->plugins) bl_plugins_free(cm->plugins);
  cm->have_model = 0;
  cm->plugins = NULL;
}

/* ---- lists ------------------------------------------------------------------ */

void cli_speed_text(char *buf, size_t len, double v_ms, int kmh) {
  if (kmh) snprintf(buf, len, "%.1f km/h (%g m/s)", 3.6 * v_ms, v_ms);
  else snprintf(buf, len, "%g m/s (%.1f km/h)", v_ms, 3.6 * v_ms);
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* ---- speeds and their unit ---------------------------------------------------
 * Every speed option reads its numbers in one unit: a suffix on the value
 * ("250kmh", "200:300:10kmh", "60ms"; also "km/h", "m/s") wins, else
 * --units (spectrum), else m/s.  The core always gets m/s. */

static const cli_unit unit_ms = {"m/s", 1.0, 0, 0}, unit_kmh = {"km/h", 1 / 3.6, 1, 0};

int cli_units(const cli_args *a, cli_unit *u) {
  const char *s = cli_str(a, "units");
  *u = unit_ms;
  u->given = 0;
  if (!s) return 0;
  if (strcmp(s, "kmh") == 0 || strcmp(s, "km/h") == 0) *u = unit_kmh;
  else if (strcmp(s, "ms") != 0 && strcmp(s, "m/s") != 0)
    return cli_usage("--units: '%s' is not a speed unit (allowed: ms, kmh)", s);
  u->given = 1;
  return 0;
}

/* The length of spec without a unit suffix; *u is the suffix's unit (given
 * set) or left as it was. */
static size_t strip_unit(const char *spec, cli_unit *u) {
  static const struct { const char *sfx; int kmh; } sfx[] = {{"km/h", 1}, {"kmh", 1}, {"m/s", 0}, {"ms", 0}};
  size_t n = strlen(spec);
  for (size_t i = 0; i < sizeof sfx / sizeof sfx[0]; i++) {
    size_t k = strlen(sfx[i].sfx);
    if (n > k && strcmp(spec + n - k, sfx[i].sfx) == 0) {
      *u = sfx[i].kmh ? unit_kmh : unit_ms;
      u->given = 1;
      return n - k;
    }
  }
  return n;
}

/* The speeds the model's parameters allow: (0, study.v_max's maximum] m/s. */
static double speed_limit_ms(void) {
  const bl_param *p = bl_param_find("study.v_max");
  return p ? p->max : 500;
}

/* "2000 km/h (555.6 m/s)" or "600 m/s (2160 km/h)": a speed in both units. */
static const char *both_units(char *buf, size_t len, double v, const cli_unit *u) {
  char num[BL_NUM_BUF]; /* the value as typed, to the digits that tell it from a limit */
  bl_fmt_num(v, num);
  if (u->kmh) snprintf(buf, len, "%s km/h (%.4g m/s)", num, v * u->to_ms);
  else snprintf(buf, len, "%s m/s (%.4g km/h)", num, 3.6 * v);
  return buf;
}

/* A speed v in unit u: > 0 and within the model's range, else a message
 * naming the speed and the range in both units. */
static int check_speed(const char *what, double v, const cli_unit *u) {
  double lim = speed_limit_ms();
  char b[96];
  if (!(v > 0))
    return cli_usage("%s: %s is not allowed (speeds must be in (0, %g] m/s = (0, %g] km/h)", what,
                     both_units(b, sizeof b, v, u), lim, 3.6 * lim);
  if (v * u->to_ms > lim * (1 + 1e-12))
    return cli_usage("%s: %s is above the model's speed range (0, %g] m/s = (0, %g] km/h)", what,
                     both_units(b, sizeof b, v, u), lim, 3.6 * lim);
  return 0;
}

/* Faster than any railway line, in m/s that were not asked for: say how to
 * give km/h (the mistake of reading "300" meant as km/h as m/s). */
static void warn_fast(const char *what, double vmax_ms, const cli_unit *u) {
  if (u->given || !(3.6 * vmax_ms > BL_CHECK_LINE_KMH_MAX)) return;
  fprintf(stderr, "warning: %s: %g m/s = %.4g km/h is faster than any railway line (above %g km/h); "
                  "speeds are read in m/s: for km/h give --units kmh or a suffix (e.g. 300kmh)\n",
          what, vmax_ms, 3.6 * vmax_ms, BL_CHECK_LINE_KMH_MAX);
}

int cli_parse_speed(const char *what, const char *text, cli_unit u, double *v_ms) {
  char num[128];
  size_t n = text ? strip_unit(text, &u) : 0;
  if (!text || n >= sizeof num) return cli_usage("%s: '%.40s' is not a speed", what, text ? text : "");
  snprintf(num, sizeof num, "%.*s", (int)n, text);
  double v;
  int rc;
  if ((rc = cli_parse_double(what, num, u.name, &v)) || (rc = check_speed(what, v, &u))) return rc;
  *v_ms = v * u.to_ms;
  warn_fast(what, *v_ms, &u);
  return 0;
}

int cli_speed(const cli_args *a, const char *opt, double *v_ms) {
  const char *s = cli_str(a, opt);
  if (!s) return 0;
  char what[64];
  snprintf(what, sizeof what, "--%s", opt);
  return cli_parse_speed(what, s, unit_ms, v_ms);
}

int cli_speed_step(const cli_args *a, const char *opt, double hi_ms, double *v_ms) {
  const char *s = cli_str(a, opt);
  if (!s) return 0;
  char what[64], num[128], b[96];
  snprintf(what, sizeof what, "--%s", opt);
  cli_unit u = unit_ms;
  size_t n = strip_unit(s, &u);
  if (n >= sizeof num) return cli_usage("%s: '%.40s' is not a speed step", what, s);
  snprintf(num, sizeof num, "%.*s", (int)n, s);
  double v;
  int rc = cli_parse_double(what, num, u.name, &v);
  if (rc) return rc;
  if (!(v * u.to_ms > 0 && v * u.to_ms <= hi_ms * (1 + 1e-12)))
    return cli_usage("%s: %s is not allowed (0 < step <= %g m/s = %g km/h)", what, both_units(b, sizeof b, v, &u),
                     hi_ms, 3.6 * hi_ms);
  *v_ms = v * u.to_ms;
  return 0;
}

/* "V1,V2,..." in unit u: each > 0 and within the model's range, sorted,
 * no speed twice; *speeds in m/s. */
static int parse_speed_list(const char *spec, const char *list, const cli_unit *u, double **speeds, int *n) {
  int cap = 1;
  for (const char *p = list; *p; p++) cap += *p == ',';
  double *v = malloc(sizeof(double) * (size_t)cap);
  char *buf = strdup(list);
  if (!v || !buf) {
    free(v), free(buf);
    return cli_usage("--speeds: out of memory");
  }
  int k = 0, rc = 0;
  char *p = buf;
  for (;;) {
    char *comma = strchr(p, ',');
    if (comma) *comma = '\0';
    char what[48];
    snprintf(what, sizeof what, "--speeds value %d", k + 1);
    if (!*p) {
      rc = cli_usage("--speeds: '%s' has an empty value (expected V1,V2,... in %s)", spec, u->name);
      break;
    }
    if ((rc = cli_parse_double(what, p, u->name, &v[k])) || (rc = check_speed("--speeds", v[k], u))) break;
    k++;
    if (!comma) break;
    p = comma + 1;
  }
  free(buf);
  if (!rc) {
    qsort(v, (size_t)k, sizeof *v, cmp_double);
    for (int i = 1; i < k && !rc; i++)
      if (v[i] == v[i - 1]) rc = cli_usage("--speeds: %g %s is given twice", v[i], u->name);
  }
  if (rc) {
    free(v);
    return rc;
  }
  for (int i = 0; i < k; i++) v[i] *= u->to_ms;
  *speeds = v;
  *n = k;
  return 0;
}

int cli_parse_speeds(const char *spec, const bl_model *m, cli_unit u, double **speeds, int *n) {
  *speeds = NULL;
  *n = 0;
  if (!spec || !*spec)
    return cli_usage("--speeds: empty speed range (expected VMIN:VMAX:STEP in %s)", u.name);
  char buf[256];
  size_t len = strip_unit(spec, &u);
  if (len >= sizeof buf) return cli_usage("--speeds: '%.40s...' is too long", spec);
  snprintf(buf, sizeof buf, "%.*s", (int)len, spec);
  int rc;
  if (strchr(buf, ',')) {
    if (strchr(buf, ':'))
      return cli_usage("--speeds: '%s' mixes a list and a range (give V1,V2,... or VMIN:VMAX:STEP in %s)", spec,
                       u.name);
    if ((rc = parse_speed_list(spec, buf, &u, speeds, n))) return rc;
    warn_fast("--speeds", (*speeds)[*n - 1], &u);
    return 0;
  }
  char *part[4];
  int np = 0;
  for (char *p = buf, *save = NULL, *tok; np < 4 && (tok = strtok_r(p, ":", &save)); p = NULL)
    part[np++] = tok;
  int ncolon = 0;
  for (const char *p = spec; *p; p++) ncolon += *p == ':';
  if (np != ncolon + 1 || np > 3)
    return cli_usage("--speeds: '%s' is not VMIN:VMAX:STEP (%s), VMIN:VMAX, V or a list V1,V2,...", spec, u.name);
  double v[3] = {0, 0, m->study.v_step / u.to_ms}; /* the model's step is in m/s */
  for (int i = 0; i < np; i++) {
    static const char *const what[3] = {"--speeds VMIN", "--speeds VMAX", "--speeds STEP"};
    if ((rc = cli_parse_double(what[i], part[i], u.name, &v[i]))) return rc;
  }
  if (np == 1) v[1] = v[0];
  if ((rc = check_speed("--speeds VMIN", v[0], &u))) return rc;
  if (v[1] < v[0])
    return cli_usage("--speeds: reversed range %g:%g %s (VMAX must be >= VMIN)", v[0], v[1], u.name);
  if ((rc = check_speed("--speeds VMAX", v[1], &u))) return rc;
  if (np == 3 && !(v[2] > 0))
    return cli_usage("--speeds: STEP = %s %s is not allowed (must be > 0 %s)", bl_fmt_num(v[2], (char[BL_NUM_BUF]){0}), u.name, u.name);
  if (np == 1) v[2] = 1.0;
  bl_error err;
  bl_error_clear(&err);
  if (bl_speed_list(v[0] * u.to_ms, v[1] * u.to_ms, v[2] * u.to_ms, speeds, n, &err) != 0) {
    bl_error_prefix(&err, "--speeds %s: ", spec);
    return cli_fail(&err);
  }
  if (*n <= 0) return cli_usage("--speeds: '%s' contains no speed", spec);
  warn_fast("--speeds", (*speeds)[*n - 1], &u);
  return 0;
}

int cli_speeds(const cli_args *a, const bl_model *m, cli_unit u, double **speeds, int *n) {
  const char *spec = cli_str(a, "speeds");
  if (spec) return cli_parse_speeds(spec, m, u, speeds, n);
  bl_error err;
  bl_error_clear(&err);
  if (bl_speed_list(m->study.v_min, m->study.v_max, m->study.v_step, speeds, n, &err) != 0) return cli_fail(&err);
  return 0;
}

int cli_parse_approach(const char *s, bl_approach *out) {
  if (bl_approach_parse(s, out) == 0) return 0;
  return cli_usage("--approach: '%s' is not an approach (allowed: " BL_APPROACH_NAMES ")", s);
}

const char *cli_approach_name(bl_approach a) {
  switch (a) {
    case BL_APPROACH_1: return "Approach 1";
    case BL_APPROACH_2: return "Approach 2";
    case BL_APPROACH_FE: return "FE reference";
    case BL_APPROACH_BRIDGE: return "bridge only";
  }
  return "?";
}

int cli_parse_points(const char *s, double L, double **x, int *n) {
  *x = NULL;
  *n = 0;
  if (!s || !*s) return cli_usage("--at: empty list of points (expected X1,X2,... in m)");
  int cap = 1;
  for (const char *p = s; *p; p++) cap += *p == ',';
  const bl_param *pp = bl_param_find("study.points"); /* the same limit as --points */
  if (pp && cap > pp->max)
    return cli_usage("--at: %d points; at most %.0f points are allowed (the limit of study.points)", cap,
                     pp->max);
  double *v = malloc((size_t)cap * sizeof *v);
  if (!v) return cli_usage("--at: out of memory");
  char *buf = strdup(s);
  char *p = buf;
  int k = 0, rc = 0;
  for (;;) {
    char *comma = strchr(p, ',');
    if (comma) *comma = '\0';
    if ((rc = cli_parse_double("--at", p, "m", &v[k]))) break;
    if (!(v[k] >= 0 && v[k] <= L)) {
      rc = cli_usage("--at: point x = %g m is outside the bridge (allowed 0 .. %g m)", v[k], L);
      break;
    }
    k++;
    if (!comma) break;
    p = comma + 1;
  }
  free(buf);
  if (rc) {
    free(v);
    return rc;
  }
  *x = v;
  *n = k;
  return 0;
}

char *cli_partial_name(const char *path) {
  if (!path) return NULL;
  if (bl_afile_is_stdout(path)) return strdup(path); /* standard output: in place */
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) return strdup(path); /* a device or FIFO: in place */
  size_t n = strlen(path) + sizeof ".partial";
  char *s = malloc(n);
  if (!s) return NULL;
  const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
  if (!dot || (slash && dot < slash) || dot == path || (slash && dot == slash + 1))
    snprintf(s, n, "%s.partial", path);
  else
    snprintf(s, n, "%.*s.partial%s", (int)(dot - path), path, dot);
  return s;
}

void cli_partial_outputs(char **path, int ndone, const char *what) {
  if (!*path || bl_afile_is_stdout(*path)) return; /* standard output: what finished goes there */
  char *p = ndone > 0 ? cli_partial_name(*path) : NULL;
  if (p)
    fprintf(stderr, "ballast: the %d %s that finished are written to %s; %s is left as it was\n", ndone,
            what, p, *path);
  else
    fprintf(stderr, "ballast: nothing finished; %s is left as it was\n", *path);
  free(*path);
  *path = p;
}

int cli_check_outputs(const char *const *paths, int n) {
  int nstd = 0;
  for (int i = 0; i < n; i++) {
    if (!paths[i]) continue;
    /* one rule for every output name (outpath.h): control characters, link
     * loops, folders and names that cannot be created are refused now */
    bl_error err;
    bl_error_clear(&err);
    if (bl_outpath_check(paths[i], &err) != 0) {
      cli_message("ballast: ", err.msg);
      return CLI_USAGE;
    }
    nstd += bl_afile_is_stdout(paths[i]);
  }
  if (nstd + cli_stdout_claimed > 1)
    return cli_usage("only one output can go to standard output ('-'); name a file for the others");
  cli_stdout_claimed += nstd;
  return 0;
}

int cli_stdout_claimed;

int cli_check_outdir(const char *dir) {
  if (!dir) return 0;
  bl_error err;
  bl_error_clear(&err);
  if (bl_outdir_prepare(dir, &err) != 0) {
    cli_message("ballast: ", err.msg);
    return CLI_USAGE;
  }
  if (bl_afile_is_stdout(dir)) {
    if (cli_stdout_claimed)
      return cli_usage("only one output can go to standard output ('-'); name a file for the others");
    cli_stdout_claimed = 1;
  }
  return 0;
}

FILE *cli_table_stream(const char *const *paths, int n) {
  for (int i = 0; i < n; i++)
    if (paths[i] && bl_outpath_is_stdout(paths[i])) return stderr;
  return stdout;
}

/* ---- Ctrl-C ------------------------------------------------------------------- */

volatile int cli_cancel;
volatile int cli_plot_cancel;
static volatile int *sig_flag = &cli_cancel; /* the flag the current phase's Ctrl-C sets */
static struct sigaction old_int, old_wo;
static int sig_installed, wo_installed;

static void on_sigint(int sig) {
  (void)sig;
  if (*sig_flag) {
    /* second Ctrl-C: the user does not want to wait for the write-out */
    signal(SIGINT, SIG_DFL);
    raise(SIGINT);
  }
  *sig_flag = 1;
  /* Lua code (plugins, model files) stops at once; it runs only in the
   * set-up of the commands that watch cli_cancel */
  if (sig_flag == &cli_cancel) bl_lua_interrupt(1);
}

/* Ctrl-C sets *flag (cleared now); the previous action goes to *old. */
static int install_on(volatile int *flag, struct sigaction *old) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  *flag = 0;
  sig_flag = flag;
  return sigaction(SIGINT, &sa, old) == 0;
}

/* Once: a second call (the run after the set-up) keeps the flag, so that a
 * Ctrl-C during the set-up is not lost. */
void cli_sigint_install(void) {
  if (!sig_installed) sig_installed = install_on(&cli_cancel, &old_int);
}

void cli_sigint_restore(void) {
  if (sig_installed) sigaction(SIGINT, &old_int, NULL);
  sig_installed = 0;
}

/* The write-out: a Ctrl-C kills a running gnuplot at once (the plot fails
 * with BL_ECANCEL, its temporary file is removed) and the later plots are
 * skipped, while the CSV, JSON and report files are still written; a second
 * one ends the program (issue 25 item 24). */
void cli_writeout_begin(void) {
  wo_installed = install_on(&cli_plot_cancel, &old_wo);
  bl_plot_set_cancel(&cli_plot_cancel);
}

int cli_writeout_end(int status) {
  bl_plot_set_cancel(NULL);
  if (wo_installed) sigaction(SIGINT, &old_wo, NULL);
  wo_installed = 0;
  if (cli_plot_cancel) {
    fprintf(stderr, "ballast: interrupted: plots not drawn\n");
    return CLI_INTERRUPTED;
  }
  return status;
}

/* ---- progress ----------------------------------------------------------------- */

double cli_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void cli_progress_init(cli_progress *p, const char *what) {
  memset(p, 0, sizeof *p);
  p->enabled = isatty(2);
  p->t0 = cli_now();
  snprintf(p->what, sizeof p->what, "%s", what);
}

void cli_progress_cb(void *ctx, int done, int total) {
  cli_progress *p = ctx;
  p->done = done;
  p->total = total;
  if (!p->enabled) return;
  double now = cli_now();
  if (done < total && now - p->last < 0.1) return; /* at most 10 updates a second */
  p->last = now;
  double el = now - p->t0, rate = el > 0 ? done / el : 0;
  char line[160];
  int n;
  if (done > 0 && rate > 0)
    n = snprintf(line, sizeof line, "%s: %d/%d speeds, %.1f speeds/s, %.0f s left", p->what,
                 done, total, rate, (total - done) / rate);
  else
    n = snprintf(line, sizeof line, "%s: %d/%d speeds", p->what, done, total);
  fprintf(stderr, "\r%s%*s", line, p->last_len > n ? p->last_len - n : 0, "");
  p->last_len = n;
  fflush(stderr);
}

void cli_progress_end(cli_progress *p) {
  if (p->enabled && p->last_len > 0) fprintf(stderr, "\r%*s\r", p->last_len, "");
  p->last_len = 0;
}

/* ---- irregularity seeds (--seeds A:B) ---- */

static int parse_seed(const char *what, const char *s, uint64_t *out) {
  char *end;
  if (!s || !*s || *s == '-' || *s == '+')
    return cli_usage("--seeds: %s '%s' is not a non-negative integer", what, s ? s : "");
  unsigned long long v = strtoull(s, &end, 10);
  if (*end || v > 9007199254740992ULL)
    return cli_usage("--seeds: %s '%s' is not an integer in 0..9007199254740992", what, s);
  *out = v;
  return 0;
}

int cli_parse_seeds(const char *spec, uint64_t *a, uint64_t *b) {
  const char *colon = spec ? strchr(spec, ':') : NULL;
  if (!colon || strchr(colon + 1, ':'))
    return cli_usage("--seeds: '%s' is not A:B (first and last seed, e.g. 1:200)", spec ? spec : "");
  char first[64];
  if ((size_t)(colon - spec) >= sizeof first) return cli_usage("--seeds: '%s' is too long", spec);
  memcpy(first, spec, (size_t)(colon - spec));
  first[colon - spec] = '\0';
  int rc;
  if ((rc = parse_seed("A", first, a)) || (rc = parse_seed("B", colon + 1, b))) return rc;
  if (*b < *a) return cli_usage("--seeds: reversed range %s (B must be >= A)", spec);
  if (*b - *a + 1 < 2)
    return cli_usage("--seeds: %s is one seed; the statistics need at least 2 (e.g. 1:20)", spec);
  if (*b - *a >= BL_MC_MAX_SEEDS)
    return cli_usage("--seeds: %s is %" PRIu64 " seeds; at most %d", spec, *b - *a + 1,
                     BL_MC_MAX_SEEDS);
  return 0;
}

/* out.csv -> out-a2.csv when several approaches share one option. */
char *cli_suffixed_path(const char *path, const char *tag, int several) {
  if (!path) return NULL;
  if (bl_afile_is_stdout(path)) return strdup(path); /* several on stdout: refused by cli_check_outputs */
  size_t n = strlen(path) + strlen(tag) + 2;
  char *s = malloc(n);
  if (!s) return NULL;
  if (!several) {
    snprintf(s, n, "%s", path);
    return s;
  }
  const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
  if (!dot || (slash && dot < slash) || dot == path || (slash && dot == slash + 1))
    snprintf(s, n, "%s-%s", path, tag);
  else
    snprintf(s, n, "%.*s-%s%s", (int)(dot - path), path, tag, dot);
  return s;
}
