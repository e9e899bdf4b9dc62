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

/* ---- messages ------------------------------------------------------------ */

/* Messages quote command-line arguments, which may hold ESC, CR or a
 * newline: control characters go out as \xNN, never raw (issue 25 item 15). */
static void message(const char *prefix, const char *msg, int keep_newlines) {
  char shown[16384];
  bl_text_escape(msg, shown, sizeof shown, keep_newlines);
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

void cli_sigint_install(void) { sig_installed = install_on(&cli_cancel, &old_int); }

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
