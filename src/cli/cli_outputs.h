/* cli_outputs.h - output files: names, checks before a run, the partial
 * outputs after a failed one, standard output. */
#ifndef BALLAST_CLI_OUTPUTS_H
#define BALLAST_CLI_OUTPUTS_H

#include <stdio.h>

/* path with "-tag" before its extension when several (out.csv -> out-a2.csv),
 * else a copy; NULL for a NULL path (caller frees). */
char *cli_suffixed_path(const char *path, const char *tag, int several);
/* The output rule after a failed run (share/doc/output-formats.md): what
 * finished goes to "NAME.partial.EXT" (a device or FIFO is written in place),
 * never over the requested file.  cli_partial_name returns a malloc'ed name;
 * cli_partial_outputs replaces *path by it (NULL when ndone == 0) and says so
 * on stderr. */
char *cli_partial_name(const char *path);
void cli_partial_outputs(char **path, int ndone, const char *what);
/* Every output file can be created (bl_outpath_check, before a long run),
 * and at most one output of the whole command goes to standard output;
 * 0 or 2 after the message. */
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

#endif
