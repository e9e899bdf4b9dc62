/* model_ready.c - the second half of the one load path (ballast_lua.h):
 * after bl_model_load and the front end's overrides, resolve the plugins
 * into plain C data and validate the whole model, once. */
#include "ballast/validate.h"
#include "ballast_lua.h"

int bl_model_ready(const bl_plugins *p, bl_model *m, char *warn, size_t warn_len, bl_error *err) {
  if (warn && warn_len) warn[0] = '\0';
  int rc = p ? bl_plugins_resolve(p, m, err) : BL_OK;
  if (!rc) rc = bl_model_validate(m, err, warn, warn_len);
  return rc;
}
