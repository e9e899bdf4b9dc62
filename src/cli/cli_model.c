/* cli_model.c - a command's model: load, --set, plugins, validation. */
#include "cli_model.h"

#include <stdio.h>
#include <string.h>

#include "ballast/params.h"
#include "ballast/validate.h"
#include "cli_term.h"

/* ---- model ----------------------------------------------------------------- */

static void print_warnings(const char *w) {
  while (w && *w) {
    size_t n = strcspn(w, "\n");
    if (n > 0) {
      char line[4096];
      snprintf(line, sizeof line, "%.*s", (int)n, w);
      cli_message("warning: ", line);
    }
    w += n;
    if (*w == '\n') w++;
  }
}

int cli_model_load(const cli_args *a, const char *name, cli_model *cm) {
  memset(cm, 0, sizeof *cm);
  bl_error err;
  bl_error_clear(&err);
  snprintf(cm->name, sizeof cm->name, "%s", name);
  if (bl_plugins_load(&cm->plugins, &err) != 0) return cli_fail(&err);
  bl_model_defaults(&cm->m);
  cm->have_model = 1;
  if (bl_model_load(cm->plugins, name, &cm->m, &err) != 0) return cli_fail(&err);
  const char *const *sets;
  int nset = cli_values_of(a, "set", &sets);
  for (int k = 0; k < nset; k++) {
    const char *s = sets[k];
    if (!strchr(s, '=')) return cli_usage("--set: '%s' is not PATH=VALUE (e.g. ballast.kx=26.4e6)", s);
    if (bl_model_apply_set(&cm->m, s, &err) != 0) {
      bl_error_prefix(&err, "--set %s: ", s);
      cli_message("ballast: ", err.msg);
      return CLI_USAGE; /* a bad override is always a usage error */
    }
  }
  if (nset > 0 && bl_plugins_resolve(cm->plugins, &cm->m, &err) != 0) return cli_fail(&err);
  /* a single --approach replaces solver.approach before validation, so the
   * checks that depend on the solver (FE mesh, RK4 stability) see it */
  const char *const *apps;
  int napp = cli_values_of(a, "approach", &apps);
  if (napp > 0 && !strchr(apps[napp - 1], ',')) {
    const char *v = apps[napp - 1]; /* an invalid one is reported by the command */
    bl_approach app;
    if (bl_approach_parse(v, &app) == 0) cm->m.solver.approach = app;
  }
  if (bl_model_validate(&cm->m, &err, cm->warnings, sizeof cm->warnings) != 0) return cli_fail(&err);
  print_warnings(cm->warnings);
  return 0;
}

void cli_model_free(cli_model *cm) {
  if (cm->have_model) bl_model_free(&cm->m);
  if (cm->plugins) bl_plugins_free(cm->plugins);
  cm->have_model = 0;
  cm->plugins = NULL;
}
