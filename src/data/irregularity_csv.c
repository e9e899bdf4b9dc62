/* irregularity_csv.c - the parser of irregularity profiles given as CSV
 * (irregularity.file, share/doc/irregularity.md): two columns x [m], r [m].
 * It reads a buffer only; the file is read by the plugin layer's
 * resolution (src/lua/resolve.c), which calls it. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "ballast/irregularity.h"
#include "ballast/params.h"

static int parse_row(char *s, double *x, double *r) {
  for (char *c = s; *c; c++)
    if (*c == ',' || *c == ';' || *c == '\t') *c = ' ';
  char *end;
  /* decimal only: no 0x.., inf, nan (bl_parse_decimal) */
  if (bl_parse_decimal(s, x, &end)) return -1;
  s = end;
  if (bl_parse_decimal(s, r, &end)) return -1;
  while (isspace((unsigned char)*end)) end++;
  return *end ? -1 : 0;
}

/* The next line of src (ending at "\n", "\r\n" or a lone "\r", so files
 * from any system read alike) is terminated in place; returns the start of
 * the line after it, or NULL at the end. */
static char *cut_line(char *ln, char *end) {
  char *c = ln;
  while (c < end && *c != '\n' && *c != '\r') c++;
  if (c >= end) return NULL;
  char *next = c + 1 + (*c == '\r' && c + 1 < end && c[1] == '\n');
  *c = '\0';
  return next < end ? next : NULL;
}

int bl_irregularity_csv_buffer(char *src, size_t len, const char *path, double **xo, double **ro,
                               int *no, bl_error *err) {
  *xo = *ro = NULL;
  *no = 0;
  int rc = BL_OK;
  const char *nul = memchr(src, '\0', len);
  if (nul) {
    int l = 1;
    for (const char *c = src; c < nul; c++)
      l += *c == '\n' || (*c == '\r' && c[1] != '\n');
    return bl_error_set(err, BL_EINVAL,
                        "irregularity.file '%s', line %d: contains a NUL byte (not a text CSV file)",
                        path, l);
  }
  char *end = src + len;
  if (len >= 3 && memcmp(src, "\xEF\xBB\xBF", 3) == 0) src += 3; /* UTF-8 byte order mark */
  int cap = 1024, n = 0, line = 0, data_lines = 0;
  double *x = malloc((size_t)cap * sizeof *x), *r = malloc((size_t)cap * sizeof *r);
  char *save = NULL;
  for (char *ln = src; ln && !rc; ln = save) {
    save = cut_line(ln, end);
    line++;
    char *hash = strchr(ln, '#');
    if (hash) *hash = '\0';
    char *s = ln;
    while (isspace((unsigned char)*s)) s++;
    if (!*s) continue;
    data_lines++;
    if (!x || !r) {
      rc = bl_error_set(err, BL_ENOMEM, "irregularity.file: out of memory reading '%s'", path);
      break;
    }
    double xv, rv;
    if (parse_row(s, &xv, &rv)) {
      if (data_lines == 1) continue; /* a header row such as "x,r" */
      /* the text of the line is not shown: a sandboxed model must not be
       * able to read any file through this message */
      int fields = 0;
      for (const char *c = s; *c; fields++) {
        while (isspace((unsigned char)*c)) c++;
        if (!*c) break;
        while (*c && !isspace((unsigned char)*c)) c++;
      }
      rc = bl_error_set(err, BL_EINVAL,
                        "irregularity.file '%s', line %d: not two numbers x [m], r [m] (%s%d field%s; "
                        "the line is not shown)",
                        path, line, fields == 2 ? "a field is not a number in " : "", fields,
                        fields == 1 ? "" : "s");
      break;
    }
    if (!isfinite(xv) || !isfinite(rv)) {
      rc = bl_error_set(err, BL_EINVAL, "irregularity.file '%s', line %d: x = %g m, r = %g m must be finite",
                        path, line, xv, rv);
      break;
    }
    if (n > 0 && !(xv > x[n - 1])) {
      rc = bl_error_set(err, BL_EINVAL,
                        "irregularity.file '%s', line %d: x = %g m is not above the previous x = %g m "
                        "(x must increase strictly)",
                        path, line, xv, x[n - 1]);
      break;
    }
    if (fabs(rv) > 0.1) {
      rc = bl_error_set(err, BL_EINVAL,
                        "irregularity.file '%s', line %d: r = %g m; irregularities are given in metres "
                        "and must stay within +-0.1 m (millimetres given as metres?)",
                        path, line, rv);
      break;
    }
    if (n == cap) {
      cap *= 2;
      double *nx = realloc(x, (size_t)cap * sizeof *x);
      if (nx) x = nx;
      double *nr = realloc(r, (size_t)cap * sizeof *r);
      if (nr) r = nr;
      if (!nx || !nr) {
        rc = bl_error_set(err, BL_ENOMEM, "irregularity.file: out of memory reading '%s'", path);
        break;
      }
    }
    x[n] = xv;
    r[n] = rv;
    n++;
  }
  if (!rc && n < 2)
    rc = bl_error_set(err, BL_EINVAL, "irregularity.file '%s': %d data rows; at least 2 are needed",
                      path, n);
  if (rc) {
    free(x);
    free(r);
    return rc;
  }
  *xo = x;
  *ro = r;
  *no = n;
  return BL_OK;
}
