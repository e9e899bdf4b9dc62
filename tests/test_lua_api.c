/* test_lua_api.c - the `ballast` Lua module of `ballast run` (issue 6).
 * Each case runs a Lua script of tests/lua_api/ through bl_lua_run_script;
 * the scripts check every API function and its errors against values they
 * compute themselves (tests/lua_api/check.lua).  The C side checks what a
 * script cannot: error returns with tracebacks, and Ctrl-C (SIGINT) ending
 * a loop and cancelling a spectrum while keeping its finished speeds. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ballast/error.h"
#include "ballast_lua.h"

static bl_plugins *g_reg;
static char g_dir[4096];   /* tests/lua_api of the source tree */

/* Outside bl_lua_run_script a stray SIGINT (the killer thread racing the
 * end of a script) must not end the test program. */
static void ignore_sigint(int sig) { (void)sig; }

static int setup(void **state) {
  (void)state;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = ignore_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  snprintf(g_dir, sizeof g_dir, "%s", __FILE__);
  char *slash = strrchr(g_dir, '/');
  if (slash) *slash = '\0'; else snprintf(g_dir, sizeof g_dir, ".");
  strncat(g_dir, "/lua_api", sizeof g_dir - strlen(g_dir) - 1);
  bl_error err;
  bl_error_clear(&err);
  if (bl_plugins_load(&g_reg, &err) != 0) {
    fprintf(stderr, "plugins: %s\n", err.msg);
    return -1;
  }
  return 0;
}

static int teardown(void **state) {
  (void)state;
  bl_plugins_free(g_reg);
  return 0;
}

static int run(const char *script, int argc, char **argv, bl_error *err) {
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", g_dir, script);
  bl_error_clear(err);
  int rc = bl_lua_run_script(g_reg, path, argc, argv, err);
  if (rc && rc != BL_ECANCEL) fprintf(stderr, "%s failed (%d):\n%s\n", script, rc, err->msg);
  return rc;
}

static void run_ok(const char *script) {
  bl_error err;
  assert_int_equal(run(script, 0, NULL, &err), 0);
}

static void test_model(void **state) { (void)state; run_ok("model.lua"); }
static void test_errors(void **state) { (void)state; run_ok("errors.lua"); }
static void test_results(void **state) { (void)state; run_ok("results.lua"); }
static void test_io(void **state) { (void)state; run_ok("io.lua"); }
static void test_regression(void **state) { (void)state; run_ok("regression.lua"); }
static void test_en_check(void **state) { (void)state; run_ok("en_check.lua"); }
static void test_verify(void **state) { (void)state; run_ok("verify.lua"); }
static void test_resonance(void **state) { (void)state; run_ok("resonance.lua"); }

static void test_args(void **state) {
  (void)state;
  char *argv[] = {"--out", "some dir", "x=1"};
  bl_error err;
  assert_int_equal(run("args.lua", 3, argv, &err), 0);
}

/* A failing script reports file, line and a traceback, and does not exit. */
static void test_script_errors(void **state) {
  (void)state;
  char path[] = "/tmp/ballast-lua-api-XXXXXX.lua";
  int fd = mkstemps(path, 4);
  assert_true(fd >= 0);
  const char *src = "local function f()\n  error('boom in f')\nend\nf()\n";
  assert_int_equal(write(fd, src, strlen(src)), (ssize_t)strlen(src));
  close(fd);
  bl_error err;
  bl_error_clear(&err);
  assert_int_equal(bl_lua_run_script(g_reg, path, 0, NULL, &err), BL_ELUA);
  assert_non_null(strstr(err.msg, ":2: boom in f"));
  assert_non_null(strstr(err.msg, "stack traceback"));

  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs("local x = = 1\n", f);
  fclose(f);
  assert_int_equal(bl_lua_run_script(g_reg, path, 0, NULL, &err), BL_ELUA);
  assert_non_null(strstr(err.msg, ":1:"));
  unlink(path);

  assert_int_equal(bl_lua_run_script(g_reg, "/nonexistent/x.lua", 0, NULL, &err), BL_ELUA);
  assert_non_null(strstr(err.msg, "/nonexistent/x.lua"));
}

/* ---- Ctrl-C ------------------------------------------------------------------ */

typedef struct killer {
  const char *marker;
  double delay_s;
  volatile int done;   /* the script returned: never signal after that */
  int sent;
} killer;

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Wait until the script wrote its marker (so its SIGINT handler is in
 * place), then a little more, then send SIGINT to the process. */
static void *killer_main(void *arg) {
  double t0 = now_s();
  killer *k = arg;
  while (!k->done && access(k->marker, F_OK) != 0 && now_s() - t0 < 300) usleep(10000);
  /* the marker may hold the script's time for one run: wait for several */
  double delay = k->delay_s, per = 0;
  FILE *f = fopen(k->marker, "r");
  if (f) {
    if (fscanf(f, "%lf", &per) == 1 && per > 0) delay += 10 * per;
    fclose(f);
  }
  for (double t1 = now_s(); !k->done && now_s() - t1 < delay;) usleep(10000);
  if (!k->done) {
    k->sent = 1;
    kill(getpid(), SIGINT);
  }
  return NULL;
}

static void test_interrupt_loop(void **state) {
  (void)state;
  char marker[] = "/tmp/ballast-lua-int-XXXXXX";
  int fd = mkstemp(marker);
  assert_true(fd >= 0);
  close(fd);
  unlink(marker);
  killer k = {marker, 0.2, 0, 0};
  pthread_t th;
  assert_int_equal(pthread_create(&th, NULL, killer_main, &k), 0);
  char *argv[] = {marker};
  bl_error err;
  double t0 = now_s();
  int rc = run("interrupt_loop.lua", 1, argv, &err);
  double dt = now_s() - t0;
  k.done = 1;
  pthread_join(th, NULL);
  unlink(marker);
  assert_true(k.sent);
  assert_int_equal(rc, BL_ECANCEL);
  assert_non_null(strstr(err.msg, "interrupted"));
  assert_true(dt < 10.0);
}

static void test_interrupt_spectrum(void **state) {
  (void)state;
  char marker[] = "/tmp/ballast-lua-int-XXXXXX", result[] = "/tmp/ballast-lua-res-XXXXXX";
  int fd = mkstemp(marker);
  assert_true(fd >= 0);
  close(fd);
  unlink(marker);
  fd = mkstemp(result);
  assert_true(fd >= 0);
  close(fd);
  unlink(result);
  killer k = {marker, 0.5, 0, 0};
  pthread_t th;
  assert_int_equal(pthread_create(&th, NULL, killer_main, &k), 0);
  char *argv[] = {marker, result};
  bl_error err;
  int rc = run("interrupt_spectrum.lua", 2, argv, &err);
  k.done = 1;
  pthread_join(th, NULL);
  assert_true(k.sent);
  assert_int_equal(rc, BL_ECANCEL);
  FILE *f = fopen(result, "r");
  assert_non_null(f);   /* the script kept running long enough to save what finished */
  char line[256] = "";
  assert_non_null(fgets(line, sizeof line, f));
  fclose(f);
  unlink(result);
  unlink(marker);
  char cancelled[16] = "";
  int ndone = -1, n = -1, rows = -1;
  assert_int_equal(sscanf(line, "cancelled=%15s ndone=%d n=%d rows=%d", cancelled, &ndone, &n, &rows), 4);
  assert_string_equal(cancelled, "true");
  assert_int_equal(n, 1001);
  assert_true(ndone >= 1 && ndone < n);
  assert_int_equal(rows, ndone);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_args),
    cmocka_unit_test(test_model),
    cmocka_unit_test(test_errors),
    cmocka_unit_test(test_io),
    cmocka_unit_test(test_regression),
    cmocka_unit_test(test_en_check),
    cmocka_unit_test(test_resonance),
    cmocka_unit_test(test_verify),
    cmocka_unit_test(test_script_errors),
    cmocka_unit_test(test_interrupt_loop),
    cmocka_unit_test(test_results),
    cmocka_unit_test(test_interrupt_spectrum),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
