/* cli_term.h - the terminal side of `ballast`: exit statuses, messages on
 * stderr (control characters escaped), Ctrl-C, progress and the clock. */
#ifndef BALLAST_CLI_TERM_H
#define BALLAST_CLI_TERM_H

#include <stddef.h>

#include "ballast/ballast.h"

enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2, CLI_INTERRUPTED = 130 };

/* prefix and msg on stderr with control characters as \xNN. */
void cli_message(const char *prefix, const char *msg);
/* Print "ballast: <message>" (escaped) and return 2. */
int cli_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Print the message of err and return the exit status for its code. */
int cli_fail(const bl_error *err);
int cli_status_of(int code);
/* The program's arguments (main), so that every message escapes the control
 * characters of an argument it quotes: cli_escape, used by cli_message,
 * cli_usage and cli_fail. */
void cli_args_note(int argc, char *const *argv);
void cli_escape(const char *msg, char *out, size_t len, int keep_newlines);

/* Ctrl-C: the first sets cli_cancel (runs stop, results so far are kept);
 * a second one ends the program. */
extern volatile int cli_cancel;
void cli_sigint_install(void);
/* Whether cli_sigint_install's handler is in place (a command installed it
 * before the model's set-up). */
int cli_sigint_installed(void);
void cli_sigint_restore(void);
/* Around the plots (write-out): Ctrl-C sets cli_plot_cancel, which kills a
 * running gnuplot (bl_plot_set_cancel); a second Ctrl-C ends the program.
 * cli_writeout_end returns 130 after a Ctrl-C, else status. */
extern volatile int cli_plot_cancel;
void cli_writeout_begin(void);
int cli_writeout_end(int status);

/* Progress on stderr, only when stderr is a terminal. */
typedef struct cli_progress {
  int enabled, total, done, last_len;
  double t0, last;
  char what[64];
} cli_progress;
void cli_progress_init(cli_progress *p, const char *what);
void cli_progress_cb(void *ctx, int done, int total);
void cli_progress_end(cli_progress *p);

/* Seconds since an arbitrary start (monotonic). */
double cli_now(void);

#endif
