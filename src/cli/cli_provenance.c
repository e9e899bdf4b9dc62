/* cli_provenance.c - what the report needs to be traced (cli_provenance.h). */
#include "cli_provenance.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "plugins_api.h"

int cli_prov_init(cli_prov *cp, int argc, char **argv, const cli_args *a, const cli_model *cm) {
  memset(cp, 0, sizeof *cp);
  cp->argv = malloc(sizeof *cp->argv * (size_t)(argc + 1));
  if (!cp->argv) return -1;
  cp->argv[0] = "ballast";
  for (int i = 0; i < argc; i++) cp->argv[i + 1] = argv[i];
  bl_provenance *p = &cp->p;
  p->argc = argc + 1;
  p->argv = cp->argv;
  for (int i = 0; a->cmd->opts && a->cmd->opts[i].name; i++)
    if (!strcmp(a->cmd->opts[i].name, "set")) {
      p->nsets = a->nval[i];
      p->sets = a->val[i];
    }
  p->model = cm->name;
  p->model_file = cm->m.source;
  p->when = time(NULL);
  if (cm->m.irregularity.kind == BL_IRR_PSD) cli_prov_plugin(cp, cm, "psd", cm->m.irregularity.psd);
  if (cm->m.irregularity.kind == BL_IRR_FILE) {
    /* the profile file is an input as well */
    p->plugins[p->nplugins++] = (bl_prov_plugin){"irregularity profile", "irregularity.file",
                                                 cm->m.irregularity.file};
  }
  return 0;
}

void cli_prov_plugin(cli_prov *cp, const cli_model *cm, const char *kind, const char *name) {
  bl_provenance *p = &cp->p;
  for (int i = 0; i < p->nplugins; i++)
    if (!strcmp(p->plugins[i].kind, kind) && !strcmp(p->plugins[i].name, name)) return;
  if (p->nplugins >= BL_PROV_MAX_PLUGINS) return;
  bl_plugin_kind k = !strcmp(kind, "psd") ? BL_PLUGIN_PSD : BL_PLUGIN_TRAIN;
  const bl_plugin *pl = cm->plugins ? bl_plugins_find(cm->plugins, k, name) : NULL;
  p->plugins[p->nplugins++] = (bl_prov_plugin){kind, name, pl ? bl_plugin_file(pl) : ""};
}

void cli_prov_free(cli_prov *cp) {
  free(cp->argv);
  cp->argv = NULL;
}
