/* fuzz_targets.c - the fuzz targets of issue 15: the model-file loader
 * (Lua sandbox, source map, table to model) and the irregularity CSV reader.
 * LLVMFuzzerTestOneInput dispatches on the first byte so one libFuzzer
 * binary covers both ('c' = CSV, anything else = model file); the replay
 * driver (fuzz_replay.c) calls the targets directly.  An input must never
 * crash, hang, leak or trip a sanitizer; errors are the expected outcome. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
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

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 0 && data[0] == 'c') return fuzz_irregularity_csv(data + 1, size - 1);
  return fuzz_model_file(data, size);
}
