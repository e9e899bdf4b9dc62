/* solver_info.c - the solver records of BL_SOLVER_LIST (solver_info.h) and
 * the one parser of solver names. */
#include <stdio.h>
#include <string.h>
#include "ballast/solver_info.h"

#define RECORD_(id, num, name, tag, key, title, flags) {id, name, tag, key, title, flags},
const bl_solver_info bl_solver_infos[] = {BL_SOLVER_LIST(RECORD_)};
#define COUNT_(...) +1
const int bl_solver_count = 0 BL_SOLVER_LIST(COUNT_);
#define NAME_(id, num, name, ...) name,
const char *const bl_solver_names[] = {BL_SOLVER_LIST(NAME_) NULL};

const bl_solver_info *bl_solver_info_of(bl_approach a) {
  for (int i = 0; i < bl_solver_count; i++)
    if (bl_solver_infos[i].approach == a) return &bl_solver_infos[i];
  return NULL;
}

const bl_solver_info *bl_solver_info_find(const char *name) {
  for (int i = 0; name && i < bl_solver_count; i++)
    if (!strcmp(name, bl_solver_infos[i].name) || !strcmp(name, bl_solver_infos[i].tag)) return &bl_solver_infos[i];
  return NULL;
}

const bl_solver_info *bl_solver_info_key(const char *key) {
  for (int i = 0; key && i < bl_solver_count; i++)
    if (!strcmp(key, bl_solver_infos[i].key)) return &bl_solver_infos[i];
  return NULL;
}

const char *bl_solver_list_names(int flags, const char *sep, char *buf, size_t len) {
  size_t n = 0;
  if (len) buf[0] = '\0';
  for (int i = 0; i < bl_solver_count && n < len; i++)
    if ((bl_solver_infos[i].flags & flags) == flags) {
      int k = snprintf(buf + n, len - n, "%s%s", n ? sep : "", bl_solver_infos[i].name);
      if (k < 0) break;
      n += (size_t)k;
    }
  return buf;
}

int bl_approach_parse(const char *name, bl_approach *out) {
  const bl_solver_info *si = bl_solver_info_find(name);
  if (!si) return -1;
  *out = si->approach;
  return 0;
}

const char *bl_approach_name(bl_approach a) {
  const bl_solver_info *si = bl_solver_info_of(a);
  return si ? si->name : "?";
}

const char *bl_approach_tag(bl_approach a) {
  const bl_solver_info *si = bl_solver_info_of(a);
  return si ? si->tag : "x";
}

const char *bl_approach_title(bl_approach a) {
  const bl_solver_info *si = bl_solver_info_of(a);
  return si ? si->title : "?";
}
