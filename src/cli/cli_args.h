/* cli_args.h - option tables (which also generate `ballast CMD --help`) and
 * the parsed command line. */
#ifndef BALLAST_CLI_ARGS_H
#define BALLAST_CLI_ARGS_H

#include <stddef.h>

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
/* Every value of option name in the order given (*vals NULL when none);
 * returns their number. */
int cli_values_of(const cli_args *a, const char *name, const char *const **vals);

#endif
