/* solver_info.h - one record per solver, the only place a solver's identity
 * is written: its value of solver.approach (bl_approach), the name model
 * files, --set, --approach and Lua take, the tag (accepted as well, and the
 * suffix of per-solver output files), the key results carry (bl_solver_name:
 * CSV/JSON "solver"), the title headings and the workbench show, and what
 * the front ends may ask it for.  The solver's operations (solver_impl.h,
 * src/physics/) refer to the record by its value; every front end reads names,
 * titles and permissions from here. */
#ifndef BALLAST_SOLVER_INFO_H
#define BALLAST_SOLVER_INFO_H

#include <stddef.h>

/* What a solver allows (flags of its record). */
#define BL_SOLVER_CHECK 1   /* the EN 1991-2 check runs it (check.h, beside the standard's own model) */
#define BL_SOLVER_BALLAST 2 /* it models the ballast (kx, cx): a kx rule (kx_rule.h) applies */

/* The solvers, in the order of their values (consecutive from 1: the parameter
 * table lists the names in this order):
 *   X(value, number, name, tag, key, title, flags)
 * A new solver is one line here, its operations table (a src/physics/ file)
 * and its entry in the list of solver.c. */
#define BL_SOLVER_LIST(X)                                                                         \
  /* modal rail + CMS (paper Sect. 3.3, 4.1) */                                                   \
  X(BL_APPROACH_1, 1, "1", "a1", "approach1", "Approach 1", BL_SOLVER_CHECK | BL_SOLVER_BALLAST) \
  /* Rayleigh-Ritz rail (Sect. 3.2.2, 3.4, 4.2) */                                               \
  X(BL_APPROACH_2, 2, "2", "a2", "approach2", "Approach 2", BL_SOLVER_CHECK | BL_SOLVER_BALLAST) \
  /* independent finite-element reference (share/doc/model.md) */                                 \
  X(BL_APPROACH_FE, 3, "fe", "fe", "fe", "FE reference", 0)                                       \
  /* classical: moving loads on the bridge beam alone, the model's modes and damping */           \
  X(BL_APPROACH_BRIDGE, 4, "bridge", "bridge", "bridge", "bridge only", 0)

#define BL_SOLVER_ENUM_(id, num, ...) id = num,
typedef enum { BL_SOLVER_LIST(BL_SOLVER_ENUM_) } bl_approach;
#undef BL_SOLVER_ENUM_

typedef struct bl_solver_info {
  bl_approach approach; /* the value of solver.approach */
  const char *name;     /* "1": model files, --set, --approach, Lua */
  const char *tag;      /* "a1": accepted as a name; suffix of per-solver files */
  const char *key;      /* "approach1": the solver's name in results (bl_solver_name) */
  const char *title;    /* "Approach 1": headings, plots, the workbench */
  int flags;            /* BL_SOLVER_* */
} bl_solver_info;

/* The records in the order of BL_SOLVER_LIST, and their number. */
extern const bl_solver_info bl_solver_infos[];
extern const int bl_solver_count;
/* The names (the choices of solver.approach), NULL-terminated. */
extern const char *const bl_solver_names[];

/* The record of a value; NULL when a is no solver. */
const bl_solver_info *bl_solver_info_of(bl_approach a);
/* The record of a name or tag ("1", "a1"); NULL when unknown. */
const bl_solver_info *bl_solver_info_find(const char *name);
/* The record of a result's key ("approach1"); NULL when unknown. */
const bl_solver_info *bl_solver_info_key(const char *key);
/* "1, 2, fe, bridge": the names of the solvers having every flag of flags
 * (0: all), separated by sep, into buf; returns buf. */
const char *bl_solver_list_names(int flags, const char *sep, char *buf, size_t len);

/* Shorthands on the records (model files, --set, CLI, Lua): parse a name or
 * tag: 0, or -1 when unknown; name "1", tag "a1", title "Approach 1" of a
 * value ("?", "x", "?" when a is no solver). */
int bl_approach_parse(const char *name, bl_approach *out);
const char *bl_approach_name(bl_approach a);
const char *bl_approach_tag(bl_approach a);
const char *bl_approach_title(bl_approach a);

#endif
