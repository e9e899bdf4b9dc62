/* cmd_check_en.h - the options of `ballast check` for the EN 1991-2 steps
 * (--edition, ...), parsed into bl_check_en_opts. */
#ifndef BALLAST_CMD_CHECK_EN_H
#define BALLAST_CMD_CHECK_EN_H

#include "ballast/check_en.h"
#include "cli_common.h"

/* 0, or a usage error (exit 2) naming the option, the value and what is allowed. */
int cli_check_en_opts(const cli_args *a, bl_check_en_opts *o);

#endif
