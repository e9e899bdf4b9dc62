/* cli_term.c - exit statuses, messages, Ctrl-C, progress. */
#define _GNU_SOURCE
#include "cli_term.h"

#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ballast/output.h"
#include "ballast/plot.h"
#include "ballast_lua.h"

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
 * the escape rule of every message).  keep_newlines keeps the newlines and tabs of the rest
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

int cli_sigint_installed(void) { return sig_installed; }

void cli_sigint_restore(void) {
  if (sig_installed) sigaction(SIGINT, &old_int, NULL);
  sig_installed = 0;
}

/* The write-out: a Ctrl-C kills a running gnuplot at once (the plot fails
 * with BL_ECANCEL, its temporary file is removed) and the later plots are
 * skipped, while the CSV, JSON and report files are still written; a second
 * one ends the program. */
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
