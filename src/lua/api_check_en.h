/* api_check_en.h - the EN 1991-2 steps (check_en.h) in ballast.check{}:
 * the fields edition, mass_bounds, refine and the result keys edition,
 * refined, factors, precheck, mass_bounds (share/doc/lua-api.md). */
#ifndef BALLAST_API_CHECK_EN_H
#define BALLAST_API_CHECK_EN_H

#include <lua.h>
#include "ballast/check.h"

/* read the fields of the option table at index idx (errors name the field) */
void bl_api_check_en_opts(lua_State *L, int idx, bl_check_en_opts *o);
/* set the result keys in the table on top of the stack */
void bl_api_check_en_push(lua_State *L, const bl_check_result *r);

#endif
