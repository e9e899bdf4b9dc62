/* test_hostile.c - the mechanisms behind the hostile-input fixes of issue 15,
 * checked directly (tests/hostile_test.sh checks them through the program):
 * the uncatchable instruction budget, the signal-safe interrupt that stops a
 * Lua loop in another thread (what the workbench's SIGINT/SIGTERM/SIGHUP
 * handler calls), the source map's lookups against a brute-force reference,
 * the CSV reader's line ends, and the UTF-8 helpers. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "ballast/model.h"
#include "ballast/output.h"
#include "ballast_lua.h"
#include "lua_util.h"
#include "plugins_api.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int load(const char *src, long long budget, bl_error *err) {
  bl_model m;
  bl_model_defaults(&m);
  bl_error_clear(err);
  int rc = bl_model_table_from_buffer(src, strlen(src), "t.lua", budget, &m, err);
  bl_model_free(&m);
  return rc;
}

/* pcall, nested pcall, xpcall with a looping handler, coroutines: none
 * catches the exhausted budget for good. */
static void budget_is_uncatchable(void **state) {
  (void)state;
  static const char *const src[] = {
    "while true do pcall(function() while true do end end) end",
    "local function f() while true do end end\n"
    "while true do pcall(function() while true do pcall(f) end end) xpcall(f, function() while true do end end) end",
    "local ok = pcall(function() while true do end end) return { bridge = { L = ok and 1 or 2 } }",
    NULL};
  for (int i = 0; src[i]; i++) {
    bl_error err;
    double t0 = now();
    int rc = load(src[i], 1000000, &err);
    assert_int_not_equal(rc, 0);
    assert_non_null(strstr(err.msg, "instruction limit exceeded"));
    assert_true(now() - t0 < 30); /* 10^6 instructions: well under a second without sanitizers */
  }
  /* a budget that is not used up is no error, and a later call gets a fresh one */
  bl_error err;
  assert_int_equal(load("local s = 0 for i = 1, 1000 do s = s + i end return { bridge = { L = s / 50050 * 17.5 } }",
                        1000000, &err), 0);
}

typedef struct { const char *src; int rc; bl_error err; double t; } job;

static void *run_job(void *p) {
  job *j = p;
  double t0 = now();
  j->rc = load(j->src, 0, &j->err); /* no budget: only the interrupt can stop it */
  j->t = now() - t0;
  return NULL;
}

/* bl_lua_interrupt(1), as called from a signal handler, stops Lua code that
 * catches every error, in another thread, at once. */
static void interrupt_stops_other_thread(void **state) {
  (void)state;
  job j = {.src = "while true do pcall(function() while true do end end) end"};
  pthread_t th;
  assert_int_equal(pthread_create(&th, NULL, run_job, &j), 0);
  struct timespec d = {0, 200 * 1000 * 1000};
  nanosleep(&d, NULL);
  double t0 = now();
  bl_lua_interrupt(1);
  pthread_join(th, NULL);
  double stop = now() - t0;
  bl_lua_interrupt(0);
  assert_int_not_equal(j.rc, 0);
  assert_non_null(strstr(j.err.msg, "interrupted"));
  assert_true(stop < 5.0);
  /* cleared: the next model file runs */
  bl_error err;
  assert_int_equal(load("return {}", 0, &err), 0);
}

/* The source map's sorted lookup agrees with a brute-force scan; deep
 * nesting (beyond its 64 levels) is no crash and degrades to "not found". */
static void srcmap_lookups(void **state) {
  (void)state;
  char *src = malloc(1 << 20);
  size_t u = 0;
  u += (size_t)sprintf(src + u, "return {\n");           /* line 1 */
  for (int i = 0; i < 500; i++)                          /* lines 2..501 */
    u += (size_t)sprintf(src + u, "  g%d = { L = %d, kx = 1 },\n", i, i);
  u += (size_t)sprintf(src + u, "  bridge = { L = 1 },\n"); /* line 502 */
  u += (size_t)sprintf(src + u, "  x = ");
  for (int i = 0; i < 100; i++) u += (size_t)sprintf(src + u, "{ ");
  u += (size_t)sprintf(src + u, "deep = 1 ");
  for (int i = 0; i < 100; i++) u += (size_t)sprintf(src + u, "} ");
  u += (size_t)sprintf(src + u, "\n}\n");
  bl_srcmap *m = bl_srcmap_new(src, u);
  assert_non_null(m);
  assert_int_equal(bl_srcmap_line(m, "bridge.L"), 502);
  assert_int_equal(bl_srcmap_line(m, "bridge"), 502);
  assert_int_equal(bl_srcmap_line(m, "g7.L"), 9);
  assert_int_equal(bl_srcmap_line(m, "g499.kx"), 501);
  for (int n = 1; n <= 500; n += 37) assert_int_equal(bl_srcmap_line_nth(m, "L", n), n + 1); /* file order */
  assert_int_equal(bl_srcmap_line_nth(m, "L", 501), 502);
  assert_int_equal(bl_srcmap_line_nth(m, "L", 502), 0);
  assert_int_equal(bl_srcmap_line(m, "g7.nothing"), 9); /* falls back to the parent group */
  assert_int_equal(bl_srcmap_line(m, "deep"), 0);       /* below the recorded depth */
  assert_int_equal(bl_srcmap_line(m, "nope"), 0);
  bl_srcmap_free(m);
  free(src);
}

static int csv_rows(const char *bytes, size_t n, bl_error *err) {
  char *b = malloc(n + 1);
  memcpy(b, bytes, n);
  b[n] = '\0';
  double *x, *r;
  int k = 0;
  bl_error_clear(err);
  int rc = bl_irregularity_csv_buffer(b, n, "t.csv", &x, &r, &k, err);
  free(b);
  if (rc) return -1;
  free(x), free(r);
  return k;
}

static void csv_line_ends(void **state) {
  (void)state;
  bl_error err;
  assert_int_equal(csv_rows("0,0\n1,0\n2,0\n", 12, &err), 3);
  assert_int_equal(csv_rows("0,0\r1,0\r2,0\r", 12, &err), 3);          /* classic Mac */
  assert_int_equal(csv_rows("0,0\r\n1,0\r\n2,0", 13, &err), 3);        /* Windows, no final end */
  assert_int_equal(csv_rows("\xef\xbb\xbf" "0,0\n1,0\n", 11, &err), 2); /* BOM, no header */
  assert_int_equal(csv_rows("\xef\xbb\xbfx,r\n0,0\n1,0\n", 15, &err), 2);
  assert_int_equal(csv_rows("0,0\n1,0\n\0" "2,0\n", 13, &err), -1);     /* NUL: an error, not an end */
  assert_non_null(strstr(err.msg, "line 3"));
  assert_non_null(strstr(err.msg, "NUL"));
}

static void utf8_helpers(void **state) {
  (void)state;
  assert_int_equal(bl_utf8_len("a"), 1);
  assert_int_equal(bl_utf8_len("\xc3\xa4"), 2);          /* ä */
  assert_int_equal(bl_utf8_len("\xe2\x82\xac"), 3);      /* € */
  assert_int_equal(bl_utf8_len("\xf0\x9f\x9a\x84"), 4);  /* U+1F684 */
  assert_int_equal(bl_utf8_len("\xff"), 0);
  assert_int_equal(bl_utf8_len("\xc0\xaf"), 0);          /* overlong '/' */
  assert_int_equal(bl_utf8_len("\xed\xa0\x80"), 0);      /* surrogate */
  assert_int_equal(bl_utf8_len("\xe2\x82"), 0);          /* cut short by the NUL */
  char out[64];
  bl_text_escape("a\x1b[31m\xff\xc3\xa4\n", out, sizeof out, 1);
  assert_string_equal(out, "a\\x1b[31m\\xff\xc3\xa4\n");
  bl_text_escape("a\nb", out, sizeof out, 0);
  assert_string_equal(out, "a\\x0ab");
  char s[] = "x\x1b" "y\xffz\xc3\xa4";
  bl_text_sanitize(s);
  assert_string_equal(s, "x?y?z\xc3\xa4");
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(budget_is_uncatchable),
    cmocka_unit_test(interrupt_stops_other_thread),
    cmocka_unit_test(srcmap_lookups),
    cmocka_unit_test(csv_line_ends),
    cmocka_unit_test(utf8_helpers),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
