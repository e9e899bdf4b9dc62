/* error.h - error reporting for the ballast core.
 * Every fallible routine returns 0 on success or a bl_status code and, when
 * err is non-NULL, fills a message a user can act on (parameter path, value
 * with unit, what is allowed).  Nothing in the core prints. */
#ifndef BALLAST_ERROR_H
#define BALLAST_ERROR_H

#include <stddef.h>

typedef enum {
  BL_OK = 0,
  BL_EINVAL = 1,    /* invalid parameter or argument (usage error, exit 2) */
  BL_ENOMEM = 2,    /* allocation failed */
  BL_ENUM = 3,      /* numerical failure: divergence, singular matrix, no root */
  BL_EIO = 4,       /* file could not be read or written (front ends only) */
  BL_ECANCEL = 5,   /* cancelled by the caller (Ctrl-C, Esc) */
  BL_ELUA = 6       /* error raised inside a Lua script or plugin */
} bl_status;

typedef struct bl_error {
  int code;           /* bl_status */
  char msg[1024];     /* human-readable, one or more lines, no trailing newline */
} bl_error;

/* Fill err (if non-NULL) with code and a printf-style message; returns code. */
int bl_error_set(bl_error *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Reset err to BL_OK with an empty message. */
void bl_error_clear(bl_error *err);
/* Prefix an existing message with context ("while loading X: ..."). */
void bl_error_prefix(bl_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Append one warning line (a printf-style message and '\n') to the warnings
 * in warn[0..len) (bl_model_validate's list); nothing when warn is NULL or
 * the line does not fit. */
void bl_warn_append(char *warn, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#endif
