/* cli_run.h - the run options the commands repeat, parsed once: the
 * acceleration cutoff and its rule, the points, the threads, the speed unit
 * and the approach.  Only the options of the command's table are read; the
 * others keep their defaults. */
#ifndef BALLAST_CLI_RUN_H
#define BALLAST_CLI_RUN_H

#include "ballast/ballast.h"
#include "ballast/response.h"
#include "cli_args.h"
#include "cli_values.h"

#define CLI_MAXAPP 4
typedef struct cli_run {
  double cutoff;       /* --accel-cutoff in Hz, 0 when absent */
  bl_cutoff_rule rule; /* --cutoff, BL_CUTOFF_EN when absent */
  int points;          /* --points, 0 when absent (the model's study.points) */
  int threads;         /* --threads, 0 when absent (OMP_NUM_THREADS) */
  cli_unit unit;       /* --units, m/s when absent */
  int napp;            /* --approach: 0 when absent, else the approaches given */
  bl_approach app[CLI_MAXAPP];
} cli_run;

/* Parse them in this order: --accel-cutoff, --cutoff, --points, --threads,
 * --units, --approach.  max_app 1: --approach is one approach; more: a
 * comma-separated list of at most max_app (<= CLI_MAXAPP) different ones.
 * Returns 0 or 2 after a message naming the option. */
int cli_run_options(const cli_args *a, int max_app, cli_run *r);

#endif
