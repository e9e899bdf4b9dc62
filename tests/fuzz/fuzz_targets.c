/* fuzz_targets.c - the fuzz targets of issue 15: the model-file loader
 * (Lua sandbox, source map, table to model) and the irregularity CSV reader.
 * LLVMFuzzerTestOneInput dispatches on the first byte so one libFuzzer
 * binary covers all three ('c' = CSV, 'p' = train plugin, anything else =
 * model file); the replay
 * driver (fuzz_replay.c) calls the targets directly.  An input must never
 * crash, hang, leak or trip a sanitizer; errors are the expected outcome. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "ballast/model.h"
#include "fuzz_targets.h"
#include "lua_util.h"
#include "plugins_api.h"

#define FUZZ_BUDGET 2000000LL /* Lua instructions: keeps looping inputs fast */

int fuzz_model_file(const uint8_t *data, size_t size) {
  bl_model m;
  bl_model_defaults(&m);
  bl_error err;
  bl_error_clear(&err);
  int rc = bl_model_table_from_buffer((const char *)data, size, "fuzz.lua", FUZZ_BUDGET, &m, &err);
  if (rc && !err.msg[0]) abort(); /* every failure carries a message */
  bl_model_free(&m);
  return 0;
}

int fuzz_irregularity_csv(const uint8_t *data, size_t size) {
  char *buf = malloc(size + 1);
  if (!buf) return 0;
  memcpy(buf, data, size);
  buf[size] = '\0';
  double *x = NULL, *r = NULL;
  int n = 0;
  bl_error err;
  bl_error_clear(&err);
  int rc = bl_irregularity_csv_buffer(buf, size, "fuzz.csv", &x, &r, &n, &err);
  if (rc && !err.msg[0]) abort();
  if (!rc) { /* what is accepted is what the reader promises */
    if (n < 2) abort();
    for (int i = 1; i < n; i++)
      if (!(x[i] > x[i - 1])) abort();
  }
  free(x);
  free(r);
  free(buf);
  return 0;
}

/* A train plugin file (issue 25 round 3: long trains, tables over the
 * limit, failed loads that must be named as such): written as
 * trains/fuzz.lua of a plugin directory of its own, loaded beside the
 * shipped plugins, then looked up as the train "fuzz".  Every failure
 * carries a message. */
static char plugin_dir[64];

static void plugin_dir_remove(void) {
  char f[128];
  snprintf(f, sizeof f, "%s/trains/fuzz.lua", plugin_dir);
  unlink(f);
  snprintf(f, sizeof f, "%s/trains", plugin_dir);
  rmdir(f);
  rmdir(plugin_dir);
}

int fuzz_plugin_file(const uint8_t *data, size_t size) {
  char f[128];
  if (!plugin_dir[0]) {
    snprintf(plugin_dir, sizeof plugin_dir, "/tmp/ballast-fuzz-plugin.XXXXXX");
    if (!mkdtemp(plugin_dir)) abort();
    snprintf(f, sizeof f, "%s/trains", plugin_dir);
    if (mkdir(f, 0700) != 0) abort();
    setenv("BALLAST_PLUGIN_PATH", plugin_dir, 1);
    atexit(plugin_dir_remove);
  }
  snprintf(f, sizeof f, "%s/trains/fuzz.lua", plugin_dir);
  FILE *fp = fopen(f, "wb");
  if (!fp) abort();
  if (size && fwrite(data, 1, size, fp) != size) abort();
  if (fclose(fp) != 0) abort();
  bl_plugins *reg = NULL;
  bl_error err;
  bl_error_clear(&err);
  if (bl_plugins_load(&reg, &err) != 0) {
    if (!err.msg[0]) abort();
    return 0;
  }
  for (int i = 0; i < bl_plugins_failure_count(reg); i++)
    if (!bl_plugins_failure_msg(reg, i)[0]) abort();
  bl_train t;
  memset(&t, 0, sizeof t);
  bl_error_clear(&err);
  if (bl_plugins_train(reg, "fuzz", &t, &err) == 0) bl_train_free(&t);
  else if (!err.msg[0]) abort();
  bl_plugins_free(reg);
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 0 && data[0] == 'c') return fuzz_irregularity_csv(data + 1, size - 1);
  if (size > 0 && data[0] == 'p') return fuzz_plugin_file(data + 1, size - 1);
  return fuzz_model_file(data, size);
}
