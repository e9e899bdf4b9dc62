/* check_solvers.c - the names of the check's models: the standard's own
 * (BL_CHECK_EN_BEAM, "bridge") and the solvers whose record allows the check
 * (BL_SOLVER_CHECK, solver_info.h), so that no front end lists them. */
#include <stdio.h>
#include <string.h>
#include "ballast/check.h"

static const bl_solver_info *check_solver(bl_approach s) {
  const bl_solver_info *si = bl_solver_info_of(s);
  return si && (si->flags & BL_SOLVER_CHECK) ? si : NULL;
}

int bl_check_solver_parse(const char *name, bl_approach *out) {
  if (name && !strcmp(name, BL_CHECK_EN_BEAM_NAME)) {
    *out = BL_CHECK_EN_BEAM;
    return 0;
  }
  const bl_solver_info *si = bl_solver_info_find(name);
  if (!si || !check_solver(si->approach)) return -1;
  *out = si->approach;
  return 0;
}

const char *bl_check_solver_names(const char *sep, char *buf, size_t len) {
  int n = snprintf(buf, len, "%s%s", BL_CHECK_EN_BEAM_NAME, sep);
  if (n > 0 && (size_t)n < len) bl_solver_list_names(BL_SOLVER_CHECK, sep, buf + n, len - (size_t)n);
  return buf;
}

int bl_check_solver_ok(bl_approach s) { return s == BL_CHECK_EN_BEAM || check_solver(s) != NULL; }

const char *bl_check_solver_title(bl_approach s) {
  return s == BL_CHECK_EN_BEAM ? "bridge-only (EN 1991-2)" : bl_approach_title(s);
}

const char *bl_check_solver_tag(bl_approach s) {
  return s == BL_CHECK_EN_BEAM ? BL_CHECK_EN_BEAM_NAME : bl_approach_tag(s);
}
