/* provenance.h - what makes a report traceable for a calculation note
 * (libballast_io): the command line, every --set override,
 * the model file and the plugin files with their SHA-256, the ballast
 * version and git commit, and the date. */
#ifndef BALLAST_PROVENANCE_H
#define BALLAST_PROVENANCE_H

#include <stdio.h>
#include <time.h>

#include "ballast/error.h"

#define BL_PROV_MAX_PLUGINS 64

typedef struct bl_prov_plugin {
  const char *kind, *name, *file; /* e.g. "train", "hslm-a1", ".../hslm.lua" */
} bl_prov_plugin;

typedef struct bl_provenance {
  int argc;
  const char *const *argv;       /* the command line, argv[0] = "ballast" */
  int nsets;
  const char *const *sets;       /* the --set PATH=VALUE overrides, in order */
  const char *model;             /* the model as given (a preset name or a path) */
  const char *model_file;        /* the file it was read from ("" when none) */
  int nplugins;
  bl_prov_plugin plugins[BL_PROV_MAX_PLUGINS];
  time_t when;                   /* the date of the run (UTC in the report) */
} bl_provenance;

/* "ballast 0.1.0": the version. */
const char *bl_version(void);
/* The git commit of the source tree when the build was configured
 * ("unknown" outside a git checkout). */
const char *bl_git_commit(void);
/* SHA-256 of a file's bytes (FIPS 180-4) as 64 lower-case hex digits. */
int bl_sha256_file(const char *path, char hex[65], bl_error *err);
/* SHA-256 of n bytes. */
void bl_sha256_hex(const void *data, size_t n, char hex[65]);
/* The Markdown section "## Traceability" (a list; names escaped). */
void bl_provenance_md(FILE *f, const bl_provenance *p);

#endif
