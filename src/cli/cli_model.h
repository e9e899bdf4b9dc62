/* cli_model.h - the model of a command: preset or path with --set. */
#ifndef BALLAST_CLI_MODEL_H
#define BALLAST_CLI_MODEL_H

#include "ballast/ballast.h"
#include "ballast_lua.h"
#include "cli_args.h"

/* Model: preset or path (bl_model_load), then every --set and a single
 * --approach, then plugins and validation once (bl_model_ready; warnings to
 * stderr as "warning: ..."). */
typedef struct cli_model {
  bl_model m;
  bl_plugins *plugins;
  int have_model;
  char name[512];
  char warnings[4096];
} cli_model;
int cli_model_load(const cli_args *a, const char *name, cli_model *cm);
void cli_model_free(cli_model *cm);

/* After a set-up step of a command (the solver's preparation): when Ctrl-C
 * was pressed, says "interrupted while WHAT: nothing computed" and returns
 * 130; else 0. */
int cli_setup_check(const char *what);

#endif
