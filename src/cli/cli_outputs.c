/* cli_outputs.c - output names, checks before a run, partial outputs. */
#define _GNU_SOURCE
#include "cli_outputs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "atomic_file.h"
#include "ballast/outpath.h"
#include "cli_term.h"

char *cli_partial_name(const char *path) {
  if (!path) return NULL;
  if (bl_afile_is_stdout(path)) return strdup(path); /* standard output: in place */
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) return strdup(path); /* a device or FIFO: in place */
  size_t n = strlen(path) + sizeof ".partial";
  char *s = malloc(n);
  if (!s) return NULL;
  const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
  if (!dot || (slash && dot < slash) || dot == path || (slash && dot == slash + 1))
    snprintf(s, n, "%s.partial", path);
  else
    snprintf(s, n, "%.*s.partial%s", (int)(dot - path), path, dot);
  return s;
}

void cli_partial_outputs(char **path, int ndone, const char *what) {
  if (!*path || bl_afile_is_stdout(*path)) return; /* standard output: what finished goes there */
  char *p = ndone > 0 ? cli_partial_name(*path) : NULL;
  if (p)
    fprintf(stderr, "ballast: the %d %s that finished are written to %s; %s is left as it was\n", ndone,
            what, p, *path);
  else
    fprintf(stderr, "ballast: nothing finished; %s is left as it was\n", *path);
  free(*path);
  *path = p;
}

int cli_check_outputs(const char *const *paths, int n) {
  int nstd = 0;
  for (int i = 0; i < n; i++) {
    if (!paths[i]) continue;
    /* one rule for every output name (outpath.h): control characters, link
     * loops, folders and names that cannot be created are refused now */
    bl_error err;
    bl_error_clear(&err);
    if (bl_outpath_check(paths[i], &err) != 0) {
      cli_message("ballast: ", err.msg);
      return CLI_USAGE;
    }
    nstd += bl_afile_is_stdout(paths[i]);
  }
  if (nstd + cli_stdout_claimed > 1)
    return cli_usage("only one output can go to standard output ('-'); name a file for the others");
  cli_stdout_claimed += nstd;
  return 0;
}

int cli_stdout_claimed;

int cli_check_outdir(const char *dir) {
  if (!dir) return 0;
  bl_error err;
  bl_error_clear(&err);
  if (bl_outdir_prepare(dir, &err) != 0) {
    cli_message("ballast: ", err.msg);
    return CLI_USAGE;
  }
  if (bl_afile_is_stdout(dir)) {
    if (cli_stdout_claimed)
      return cli_usage("only one output can go to standard output ('-'); name a file for the others");
    cli_stdout_claimed = 1;
  }
  return 0;
}

FILE *cli_table_stream(const char *const *paths, int n) {
  for (int i = 0; i < n; i++)
    if (paths[i] && bl_outpath_is_stdout(paths[i])) return stderr;
  return stdout;
}

/* out.csv -> out-a2.csv when several approaches share one option. */
char *cli_suffixed_path(const char *path, const char *tag, int several) {
  if (!path) return NULL;
  if (bl_afile_is_stdout(path)) return strdup(path); /* several on stdout: refused by cli_check_outputs */
  size_t n = strlen(path) + strlen(tag) + 2;
  char *s = malloc(n);
  if (!s) return NULL;
  if (!several) {
    snprintf(s, n, "%s", path);
    return s;
  }
  const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
  if (!dot || (slash && dot < slash) || dot == path || (slash && dot == slash + 1))
    snprintf(s, n, "%s-%s", path, tag);
  else
    snprintf(s, n, "%.*s-%s%s", (int)(dot - path), path, tag, dot);
  return s;
}
