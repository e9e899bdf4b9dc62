/* plugins_impl.h - private layout of the plugin registry (plugins.c,
 * plugin_parse.c, resolve.c). */
#ifndef BALLAST_PLUGINS_IMPL_H
#define BALLAST_PLUGINS_IMPL_H

#include "lua_util.h"
#include "plugins_api.h"

#define PLUGIN_MEM_LIMIT ((size_t)512 << 20) /* bytes for all plugins together */
#define PLUGIN_LOAD_BUDGET 200000000LL       /* Lua instructions per plugin file */
#define PLUGIN_CALL_BUDGET 50000000LL        /* per call of a plugin function */

struct bl_plugin {
  bl_plugin_kind kind;
  char name[BL_NAME_MAX];
  char file[512];
  char description[256];
  char overrides[512];
  int ref;                 /* its table in the registry state (LUA_REGISTRYINDEX) */
  bl_train train;          /* train */
  bl_psd psd;              /* psd with a family; psd_fn: S(Omega) in the table */
  int psd_fn;
  char target[128], input[64], input_unit[32]; /* regression */
  bl_study_param *params;  /* study parameters / regression options */
  int nparams;
};

typedef struct bl_failure {
  char file[512];
  char msg[2048];
} bl_failure;

struct bl_plugins {
  lua_State *L;
  bl_plugin **v;
  int n, cap;
  bl_failure *f;
  int nf, capf;
  char dirs[16][512];     /* searched directories, in order */
  int dir_found[16];
  int ndirs;
};

/* Validate the plugin table on top of reg->L (kind and name already
 * checked) and fill pl's kind-specific data.  On failure fills msg (without
 * the file prefix, with "line N: " when map locates the field) and returns
 * non-zero.  nth is the index of this entry in its file (1-based). */
int bl_plugin_parse(bl_plugins *reg, bl_plugin *pl, const bl_srcmap *map, char *msg, size_t len);
void bl_plugin_clear(bl_plugin *pl);

#endif
