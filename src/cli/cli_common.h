/* cli_common.h - what every subcommand of `ballast` shares: option tables
 * (which also generate `ballast CMD --help`), number and list parsing with
 * messages that name the option, model loading with --set, Ctrl-C and
 * progress on stderr.  Functions returning int give 0 or an exit status
 * (2 usage error, 1 runtime failure, 130 interrupted) after printing one
 * line "ballast: ..." on stderr. */
#ifndef BALLAST_CLI_COMMON_H
#define BALLAST_CLI_COMMON_H

#include "cli_args.h"
#include "cli_model.h"
#include "cli_outputs.h"
#include "cli_term.h"
#include "cli_values.h"

#endif
