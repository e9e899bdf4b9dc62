/* cli_common.h - what every subcommand of `ballast` shares: option tables
 * (which also generate `ballast CMD --help`), number and list parsing with
 * messages that name the option, model loading with --set, Ctrl-C and
 * progress on stderr.  Functions returning int give 0 or an exit status
 * (2 usage error, 1 runtime failure, 130 interrupted) after printing one
 * line "ballast: ..." on stderr. */
#ifndef BALLAST_CLI_COMMON_H
#define BALLAST_CLI_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include "ballast/ballast.h"
#include "ballast/params.h"
#include "ballast/response.h"
#include "ballast_lua.h"

enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2, CLI_INTERRUPTED = 130 };

typedef struct cli_opt {
  const char *name;   /* long name without "--" */
  const char *arg;    /* metavariable ("V") or NULL for a flag */
  const char *help;   /* meaning, unit and default */
  int repeat;         /* may be given several times */
} cli_opt;

typedef struct cli_cmd {
  const char *name;     /* "spectrum" */
  const char *usage;    /* "MODEL [options]" */
  const char *summary;  /* one line, also in `ballast --help` */
  const char *details;  /* paragraph(s) for CMD --help, or NULL */
  const cli_opt *opts;  /* terminated by a NULL name */
  int min_pos, max_pos; /* number of positional arguments allowed */
} cli_cmd;

#define CLI_MAXOPT 32
#define CLI_MAXV 64
#define CLI_MAXPOS 16
typedef struct cli_args {
  const cli_cmd *cmd;
  int nval[CLI_MAXOPT];
  const char *val[CLI_MAXOPT][CLI_MAXV];
  int npos;
  const char *pos[CLI_MAXPOS];
} cli_args;

/* The --set option every model command takes. */
#define CLI_OPT_SET                                                                      \
  {"set", "PATH=VALUE",                                                                  \
   "override a model parameter, e.g. ballast.kx=26.4e6 (SI units; repeatable; "  \
   "all paths: ballast info MODEL --json, key parameters)", 1}

/* Parse argv[1..argc) (argv[0] is the command name).  Returns -1 to go on,
 * 0 after printing --help, 2 on a usage error. */
int cli_parse(const cli_cmd *c, int argc, char **argv, cli_args *a);
void cli_print_help(const cli_cmd *c);
const char *cli_str(const cli_args *a, const char *name);   /* last value or NULL */
int cli_flag(const cli_args *a, const char *name);          /* given at least once */

/* prefix and msg on stderr with control characters as \xNN. */
void cli_message(const char *prefix, const char *msg);
/* Print "ballast: <message>" (escaped) and return 2. */
int cli_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Print the message of err and return the exit status for its code. */
int cli_fail(const bl_error *err);
/* The program's arguments (main), so that every message escapes the control
 * characters of an argument it quotes: cli_escape, used by cli_message,
 * cli_usage and cli_fail. */
void cli_args_note(int argc, char *const *argv);
void cli_escape(const char *msg, char *out, size_t len, int keep_newlines);
int cli_status_of(int code);

/* Numbers: the option name and the unit appear in every message.
 * *out is left unchanged when the option is absent. */
int cli_double(const cli_args *a, const char *opt, const char *unit, double *out);
int cli_positive(const cli_args *a, const char *opt, const char *unit, double *out);
/* The acceleration cutoff of a run (response.h: --accel-cutoff when > 0,
 * else the model's solver.accel_cutoff, else the rule's) into *cutoff; a
 * usage error when the low-pass cannot be applied at the model's solver.dt. */
int cli_cutoff(const bl_model *m, double requested_Hz, bl_cutoff_rule rule, double *cutoff);
/* The same and the filtered column's name (bl_response_cutoff_rule_find). */
int cli_cutoff_named(const bl_model *m, double requested_Hz, bl_cutoff_rule rule, double *cutoff, char *name,
                     size_t name_len);
/* --cutoff en|paper (default en); a usage error beside --accel-cutoff. */
int cli_cutoff_rule(const cli_args *a, bl_cutoff_rule *rule);
/* The --cutoff option of the commands that filter accelerations. */
#define CLI_OPT_CUTOFF                                                                                 \
  {"cutoff", "RULE", "which low-pass filters the accelerations when no cutoff is given: en (default; "  \
                     "the check's: gain 0.995 at the EN 1991-2 frequency limit f_lim = max(30 Hz, 1.5 f1, "  \
                     "f3), so modes up to f_lim count in full) or paper (cutoff at f_lim, which halves a "   \
                     "mode there; the paper's figures)", 0}
int cli_int(const cli_args *a, const char *opt, int lo, int hi, int *out);
int cli_parse_double(const char *what, const char *text, const char *unit, double *out);

/* Model: preset or path, then every --set, then plugins, then validation
 * (warnings to stderr as "warning: ..."). */
typedef struct cli_model {
  bl_model m;
  bl_plugins *plugins;
  int have_model;
  char name[512];
  char warnings[4096];
} cli_model;
int cli_model_load(const cli_args *a, const char *name, cli_model *cm);
void cli_model_free(cli_model *cm);

/* The unit speeds are read and shown in: m/s (to_ms 1) or km/h (1/3.6);
 * given: asked for (--units or a suffix), not the default. */
typedef struct cli_unit {
  const char *name; /* "m/s", "km/h" */
  double to_ms;     /* m/s per unit */
  int kmh, given;
} cli_unit;
/* --units ms|kmh (default m/s). */
int cli_units(const cli_args *a, cli_unit *u);
/* "VMIN:VMAX:STEP", "VMIN:VMAX" (step of the model), "V" or a list
 * "V1,V2,..." (sorted, each once), in unit u unless the whole value ends in
 * a unit suffix (kmh, km/h, ms, m/s: "200:300:10kmh"); *speeds in m/s.
 * Speeds outside the model's range are refused naming both units; a warning
 * when speeds read in m/s by default exceed any line speed. */
int cli_parse_speeds(const char *spec, const bl_model *m, cli_unit u, double **speeds, int *n);
/* The speeds of --speeds, or the model's study.v_min:v_max:v_step when absent. */
int cli_speeds(const cli_args *a, const bl_model *m, cli_unit u, double **speeds, int *n);
/* One speed ("250kmh", "70", "70ms") in unit u unless suffixed, into m/s;
 * cli_speed: option opt (m/s by default), *v_ms unchanged when absent. */
int cli_parse_speed(const char *what, const char *text, cli_unit u, double *v_ms);
int cli_speed(const cli_args *a, const char *opt, double *v_ms);
/* A speed step: as cli_speed (unit suffix), 0 < step <= hi_ms m/s. */
int cli_speed_step(const cli_args *a, const char *opt, double hi_ms, double *v_ms);
/* "69.4444 m/s (250.0 km/h)", or with kmh "250.0 km/h (69.4444 m/s)". */
void cli_speed_text(char *buf, size_t len, double v_ms, int kmh);
/* "1", "2", "fe", "bridge" (also "a1", "a2"). */
int cli_parse_approach(const char *s, bl_approach *out);
const char *cli_approach_name(bl_approach a);
/* Comma-separated points on the bridge, each in [0, L]. */
int cli_parse_points(const char *s, double L, double **x, int *n);
/* "A:B": first and last irregularity seed (at least 2, at most BL_MC_MAX_SEEDS). */
int cli_parse_seeds(const char *spec, uint64_t *a, uint64_t *b);
/* path with "-tag" before its extension when several (out.csv -> out-a2.csv),
 * else a copy; NULL for a NULL path (caller frees). */
char *cli_suffixed_path(const char *path, const char *tag, int several);
/* Every output file can be created (checked before a long run). */
/* The output rule after a failed run (share/doc/output-formats.md): what
 * finished goes to "NAME.partial.EXT" (a device or FIFO is written in place),
 * never over the requested file.  cli_partial_name returns a malloc'ed name;
 * cli_partial_outputs replaces *path by it (NULL when ndone == 0) and says so
 * on stderr. */
char *cli_partial_name(const char *path);
void cli_partial_outputs(char **path, int ndone, const char *what);
int cli_check_outputs(const char *const *paths, int n);
/* --out DIR: created as `mkdir -p` does and checked before the run (a
 * file, a control character or a folder without write permission is a
 * usage error); "-" sends the report to standard output. */
int cli_check_outdir(const char *dir);
/* Outputs named "-" so far (at most one may be). */
extern int cli_stdout_claimed;
/* Where the human table and summaries go: stderr when one of the outputs
 * is standard output ("-", /dev/stdout), else stdout. */
FILE *cli_table_stream(const char *const *paths, int n);

/* Ctrl-C: the first sets cli_cancel (runs stop, results so far are kept);
 * a second one ends the program. */
extern volatile int cli_cancel;
/* After a set-up step of a command (the solver's preparation): when Ctrl-C
 * was pressed, says "interrupted while WHAT: nothing computed" and returns
 * 130; else 0. */
int cli_setup_check(const char *what);
void cli_sigint_install(void);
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
