/* params.h - parameter paths: descriptors with unit, default, range, meaning.
 * One table drives the check of each value, --set, model files, the Lua
 * API's set/get, the workbench's fields and the paths of `ballast info
 * --json`; the checks across parameters are bl_model_check (model.h) and
 * bl_model_validate. */
#ifndef BALLAST_PARAMS_H
#define BALLAST_PARAMS_H

#include <stddef.h>
#include "ballast/model.h"

typedef enum { BL_P_REAL = 0, BL_P_INT = 1, BL_P_ENUM = 2, BL_P_STRING = 3 } bl_ptype;

typedef struct bl_param {
  const char *path;         /* "ballast.kx" */
  bl_ptype type;
  const char *unit;         /* "N/m^2" ("" for dimensionless) */
  double def;               /* default (REAL/INT/ENUM index) */
  double min, max;          /* allowed closed range (REAL/INT) */
  int min_open;             /* 1: min excluded (strictly greater) */
  const char *const *choices; /* ENUM: NULL-terminated list of names */
  const char *group;        /* "Bridge", "Ballast", ... (TUI grouping) */
  const char *help;         /* one-line meaning */
  size_t offset;            /* internal: byte offset in bl_model */
  int enum_base;            /* internal: stored value = choice index + enum_base */
  size_t size;              /* internal: buffer size of STRING fields */
} bl_param;

/* The table (terminated by a NULL path) and lookup by path. */
const bl_param *bl_params(void);
const bl_param *bl_param_find(const char *path);

/* Set from a string ("1.5e6", "soil", "2") or a number, with validation:
 * unknown path, unparsable text, non-finite or out-of-range values give
 * BL_EINVAL and a message naming the path, the value with its unit and what
 * is allowed. */
int bl_param_set_string(bl_model *m, const char *path, const char *value, bl_error *err);
int bl_param_set_number(bl_model *m, const char *path, double value, bl_error *err);
/* Read as number (REAL/INT/ENUM index) or as text into buf. */
int bl_param_get_number(const bl_model *m, const char *path, double *value, bl_error *err);
int bl_param_get_string(const bl_model *m, const char *path, char *buf, size_t len, bl_error *err);
/* A decimal number, the only syntax documented for options, --set and
 * profile files: blanks, [+-] digits [. digits] [e [+-] digits] (or . digits);
 * no hexadecimal (0x10), inf or nan, which strtod also reads.
 * *end: past the number.  Returns BL_NUM_OK with a finite *v,
 * BL_NUM_SYNTAX when no decimal number starts at s, BL_NUM_HUGE beyond
 * +-DBL_MAX, BL_NUM_TINY for a nonzero value below DBL_MIN (subnormal, or
 * rounded to 0). */
enum { BL_NUM_OK = 0, BL_NUM_SYNTAX = 1, BL_NUM_HUGE = 2, BL_NUM_TINY = 3 };
int bl_parse_decimal(const char *s, double *v, char **end);
/* The reason of a BL_NUM_* code, for messages ("is not a decimal number ..."). */
const char *bl_parse_decimal_reason(int code);

/* v in the shortest %g form that reads back as v (up to 17 digits), so that
 * a refused value never prints as its limit ("10.000001 m/s is not allowed
 * (<= 10)").  Writes and returns buf (BL_NUM_BUF bytes). */
#define BL_NUM_BUF 32
const char *bl_fmt_num(double v, char *buf);

/* Check one value against a descriptor without changing anything. */
int bl_param_check(const bl_param *p, double value, bl_error *err);

#endif
