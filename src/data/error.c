/* error.c - filling bl_error. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "ballast/error.h"

int bl_error_set(bl_error *err, int code, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    err->code = code;
  }
  return code;
}

void bl_error_clear(bl_error *err) {
  if (err) {
    err->code = BL_OK;
    err->msg[0] = '\0';
  }
}

void bl_error_prefix(bl_error *err, const char *fmt, ...) {
  if (!err) return;
  char pre[512], old[sizeof err->msg];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(pre, sizeof pre, fmt, ap);
  va_end(ap);
  memcpy(old, err->msg, sizeof old);
  size_t np = strlen(pre), no = strlen(old);
  if (np >= sizeof err->msg) np = sizeof err->msg - 1;
  if (np + no >= sizeof err->msg) no = sizeof err->msg - 1 - np;
  memcpy(err->msg, pre, np);
  memcpy(err->msg + np, old, no);
  err->msg[np + no] = '\0';
}

void bl_warn_append(char *warn, size_t len, const char *fmt, ...) {
  if (!warn || !len) return;
  size_t n = strlen(warn);
  if (n + 2 >= len) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(warn + n, len - n, fmt, ap);
  va_end(ap);
  n = strlen(warn);
  if (n + 1 < len) warn[n] = '\n', warn[n + 1] = '\0';
}
