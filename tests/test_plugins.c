/* test_plugins.c - plugin discovery and failure isolation, the shipped
 * trains (ICE 3, msd2, HSLM-A geometry against the rules of EN 1991-2 Annex
 * E), the PSD plugins against the C built-ins, function PSDs, the
 * regressions against eqs. (47)-(48), and model resolution. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <lauxlib.h>
#include <lualib.h>
#include "ballast/params.h"
#include "ballast_lua.h"
#include "plugins_api.h"

#define G 9.81

/* cmocka's assert_float_equal compares floats; these checks need doubles. */
#define assert_close(a, b, tol)                                                          \
  do {                                                                                   \
    double a_ = (a), b_ = (b), t_ = (tol);                                               \
    if (!(fabs(a_ - b_) <= t_)) fprintf(stderr, "%.17g != %.17g (tol %g)\n", a_, b_, t_); \
    assert_true(fabs(a_ - b_) <= t_);                                                    \
  } while (0)

static char tmpdir[64];

static int rm_cb(const char *p, const struct stat *sb, int flag, struct FTW *f) {
  (void)sb, (void)flag, (void)f;
  return remove(p);
}

static int setup_all(void **state) {
  (void)state;
  snprintf(tmpdir, sizeof tmpdir, "/tmp/bl_plugins_XXXXXX");
  if (!mkdtemp(tmpdir)) return -1;
  setenv("HOME", tmpdir, 1); /* no user plugins */
  unsetenv("BALLAST_PLUGIN_PATH");
  return 0;
}

static int teardown_all(void **state) {
  (void)state;
  return nftw(tmpdir, rm_cb, 16, FTW_DEPTH | FTW_PHYS);
}

static void write_file(const char *rel, const char *text) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", tmpdir, rel);
  /* create parent directories */
  for (char *s = path + strlen(tmpdir) + 1; (s = strchr(s, '/')); s++) {
    *s = '\0';
    mkdir(path, 0700);
    *s = '/';
  }
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs(text, f);
  fclose(f);
}

static bl_plugins *load_shipped(void) {
  bl_plugins *p = NULL;
  bl_error err;
  unsetenv("BALLAST_PLUGIN_PATH");
  assert_int_equal(bl_plugins_load(&p, &err), 0);
  if (bl_plugins_failure_count(p)) fprintf(stderr, "%s\n", bl_plugins_failure_msg(p, 0));
  assert_int_equal(bl_plugins_failure_count(p), 0);
  return p;
}

static const bl_train *train(const bl_plugins *p, const char *name) {
  const bl_plugin *pl = bl_plugins_find(p, BL_PLUGIN_TRAIN, name);
  assert_non_null(pl);
  return bl_plugin_train(pl);
}

static void test_shipped(void **state) {
  (void)state;
  bl_plugins *p = load_shipped();
  assert_true(bl_plugins_count(p, BL_PLUGIN_TRAIN) >= 12);
  assert_int_equal(bl_plugins_count(p, BL_PLUGIN_PSD), 8);
  assert_int_equal(bl_plugins_count(p, BL_PLUGIN_REGRESSION), 2);
  assert_true(bl_plugins_count(p, BL_PLUGIN_STUDY) >= 1);
  const bl_plugin *st = bl_plugins_find(p, BL_PLUGIN_STUDY, "kx-sweep");
  assert_non_null(st);
  int n;
  const bl_study_param *sp = bl_plugin_study_params(st, &n);
  assert_int_equal(n, 6);
  assert_string_equal(sp[0].name, "model");
  assert_string_equal(sp[0].def, "paper-application");
  assert_string_equal(sp[2].def, "50");
  assert_string_equal(sp[2].unit, "m/s");
  char buf[1 << 15];
  bl_plugins_report(p, buf, sizeof buf);
  assert_non_null(strstr(buf, "ice3"));
  assert_non_null(strstr(buf, "hslm-a10"));
  assert_non_null(strstr(buf, "stollwitzer-kx"));
  assert_non_null(strstr(buf, "failed to load: 0"));
  bl_plugins_free(p);
}

/* ICE 3: 8 cars, 32 axles, 2 x 25.835 + 6 x 24.775 m, axle loads summing to
 * the weight of each car (static equilibrium). */
static void test_ice3(void **state) {
  (void)state;
  bl_plugins *p = load_shipped();
  const bl_train *t = train(p, "ice3");
  assert_int_equal(t->ncars, 8);
  assert_int_equal(bl_train_axle_count(t), 32);
  assert_close(bl_train_length(t), 2 * 25.835 + 6 * 24.775, 1e-9);
  for (int j = 0; j < 8; j++) {
    const bl_car *c = &t->cars[j];
    double mass = c->mp + 2 * c->ms + 4 * c->ma, sum = 0;
    for (int a = 0; a < c->naxles; a++) sum += c->axle_load_N[a];
    assert_close(sum, mass * G, 1e-6 * mass * G);
    assert_close(c->hs, 17.375 / 2, 1e-12);
    assert_close(c->ha, 1.25, 1e-12);
  }
  assert_true(t->cars[3].mp == 41200 && t->cars[0].mp == 47800);
  assert_close(t->cars[0].front_m, 4.76 - 1.25, 1e-12);
  assert_close(t->cars[7].front_m, 3.70 - 1.25, 1e-12);
  /* the distance between the last axle of car 1 and the first of car 2:
   * rear overhang of car 1 plus front overhang of car 2, minus ha each */
  bl_axles ax;
  bl_error err;
  assert_int_equal(bl_train_axles(t, &ax, &err), 0);
  assert_close(ax.d_m[4] - ax.d_m[3], 2 * 3.70 - 2 * 1.25, 1e-9);
  bl_axles_free(&ax);
  const bl_train *m2 = train(p, "msd2");
  assert_int_equal(m2->ncars, 1);
  assert_int_equal(bl_train_axle_count(m2), 1);
  assert_close(m2->cars[0].axle_load_N[0], (15125 + 1800) * G, 1e-6);
  bl_plugins_free(p);
}

/* HSLM-A: the rules of EN 1991-2 Annex E (Table E.1, Figure E.1), coded
 * here independently of plugins/trains/hslm.lua: power car axles at 0, 3,
 * 14, 17 m; end-coach outer bogie at 20.525 and 20.525 + d m; articulated
 * bogies centred at 18.7625 + i D (i = 1 ... N + 1), axles +- d/2; the rear
 * mirrors the front, the last axle at 37.525 + (N + 2) D. */
static void test_hslm(void **state) {
  (void)state;
  static const struct { int N; double D, d, P; } T[10] = {
      {18, 18, 2.0, 170}, {17, 19, 3.5, 200}, {16, 20, 2.0, 180}, {15, 21, 3.0, 190}, {14, 22, 2.0, 170},
      {13, 23, 2.0, 180}, {13, 24, 2.0, 190}, {12, 25, 2.5, 190}, {11, 26, 2.0, 210}, {11, 27, 2.0, 210}};
  bl_plugins *p = load_shipped();
  for (int k = 0; k < 10; k++) {
    char name[16];
    snprintf(name, sizeof name, "hslm-a%d", k + 1);
    const bl_train *t = train(p, name);
    const int N = T[k].N;
    const double D = T[k].D, d = T[k].d, L = 37.525 + (N + 2) * D;
    int n = bl_train_axle_count(t);
    assert_int_equal(n, 2 * N + 14);
    assert_close(bl_train_length(t), L, 1e-9);
    bl_axles ax;
    bl_error err;
    assert_int_equal(bl_train_axles(t, &ax, &err), 0);
    assert_int_equal(ax.n, n);
    for (int i = 0; i < n; i++) assert_close(ax.load_N[i], T[k].P * 1e3, 1e-9);
    const double lead[] = {0, 3, 14, 17, 20.525, 20.525 + d};
    for (int i = 0; i < 6; i++) {
      assert_close(ax.d_m[i], lead[i], 1e-9);
      assert_close(ax.d_m[n - 1 - i], L - lead[i], 1e-9);
    }
    for (int b = 1; b <= N + 1; b++) {
      const double c = 18.7625 + b * D;
      assert_close(ax.d_m[4 + 2 * b], c - d / 2, 1e-9);
      assert_close(ax.d_m[5 + 2 * b], c + d / 2, 1e-9);
    }
    for (int i = 1; i < n; i++) assert_true(ax.d_m[i] > ax.d_m[i - 1]);
    bl_axles_free(&ax);
  }
  /* a few positions worked out by hand from Figure E.1 and Table E.1 */
  static const struct { const char *name; int axle; double x; } H[] = {
      {"hslm-a1", 49, 397.525},  {"hslm-a1", 5, 22.525},   {"hslm-a1", 6, 35.7625},
      {"hslm-a1", 7, 37.7625},   {"hslm-a1", 42, 359.7625}, {"hslm-a1", 44, 375.0},
      {"hslm-a2", 5, 24.025},    {"hslm-a2", 6, 36.0125},  {"hslm-a2", 47, 398.525},
      {"hslm-a2", 42, 374.5},    {"hslm-a10", 35, 388.525}, {"hslm-a10", 6, 44.7625},
      {"hslm-a8", 6, 42.5125},   {"hslm-a8", 37, 387.525}};
  for (size_t i = 0; i < sizeof H / sizeof H[0]; i++) {
    bl_axles ax;
    bl_error err;
    assert_int_equal(bl_train_axles(train(p, H[i].name), &ax, &err), 0);
    assert_true(H[i].axle < ax.n);
    assert_close(ax.d_m[H[i].axle], H[i].x, 1e-9);
    bl_axles_free(&ax);
  }
  bl_plugins_free(p);
}

/* The PSD plugins give the same spectra as the C built-ins. */
static void test_psd_matches_builtin(void **state) {
  (void)state;
  static const char *const names[] = {"german-low", "german-high", "fra1", "fra2", "fra3", "fra4", "fra5", "fra6"};
  bl_plugins *p = load_shipped();
  for (int i = 0; i < 8; i++) {
    bl_psd a, b;
    bl_error err;
    assert_non_null(bl_plugins_find(p, BL_PLUGIN_PSD, names[i]));
    assert_int_equal(bl_plugins_psd(p, names[i], 1.0, 80.0, &a, &err), 0);
    assert_int_equal(bl_psd_builtin(names[i], &b, &err), 0);
    assert_int_equal(a.kind, b.kind);
    assert_close(a.lambda_min, b.lambda_min, 1e-12);
    assert_close(a.lambda_max, b.lambda_max, 1e-12);
    for (double O = 0.01; O < 10; O *= 1.7) {
      double sa = bl_psd_eval(&a, O), sb = bl_psd_eval(&b, O);
      assert_true(sb > 0);
      assert_close(sa, sb, 1e-12 * sb);
    }
    bl_psd_free(&a);
    bl_psd_free(&b);
  }
  bl_plugins_free(p);
}

static void test_regressions(void **state) {
  (void)state;
  bl_plugins *p = load_shipped();
  bl_model m;
  bl_error err;
  bl_model_defaults(&m); /* Lb = 17.5 m, rb = 0.7 m, rr = 0.3 m */
  double kx;
  /* Sect. 5.4.3: w_b0 = 6 mm -> u0eq ~ 0.76 mm -> kx ~ 26.40e6 N/m^2 */
  assert_int_equal(bl_plugins_regression(p, "stollwitzer-kx", &m, 6e-3, 0, NULL, NULL, &kx, &err), 0);
  const double u0_mm = M_PI * 6e-3 * (0.3 + 0.7) / (sqrt(2.0) * 17.5) * 1e3;
  assert_close(u0_mm, 0.76, 0.005);
  assert_close(kx, (-9.03 * log(u0_mm) + 23.92) * 1e6, 1e-6);
  assert_close(kx, 26.40e6, 0.002 * 26.40e6);
  /* eq. (47) at u0 = 1 mm: 23.92 kN/mm/m */
  double w1 = sqrt(2.0) * 17.5 * 1e-3 / (M_PI * 1.0);
  assert_int_equal(bl_plugins_regression(p, "stollwitzer-kx", &m, w1, 0, NULL, NULL, &kx, &err), 0);
  assert_close(kx, 23.92e6, 1e-6);
  /* eb adds to the lever arm (documented assumption): larger u0, smaller kx */
  const char *on[] = {"eb"};
  double ov[] = {0.5};
  assert_int_equal(bl_plugins_regression(p, "stollwitzer-kx", &m, w1, 1, on, ov, &kx, &err), 0);
  assert_close(kx, (-9.03 * log(1.5) + 23.92) * 1e6, 1e-6);
  /* errors */
  assert_int_equal(bl_plugins_regression(p, "stollwitzer-kx", &m, -1e-3, 0, NULL, NULL, &kx, &err), BL_ELUA);
  assert_non_null(strstr(err.msg, "w_b0"));
  const char *bad[] = {"zz"};
  assert_int_equal(bl_plugins_regression(p, "stollwitzer-kx", &m, w1, 1, bad, ov, &kx, &err), BL_EINVAL);
  assert_int_equal(bl_plugins_regression(p, "nope", &m, w1, 0, NULL, NULL, &kx, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "cob-frequency"));
  /* cob(f): the defaults reproduce 8.7e3 N s/m^2 at any frequency */
  double cob;
  assert_int_equal(bl_plugins_regression(p, "cob-frequency", &m, 6.75, 0, NULL, NULL, &cob, &err), 0);
  assert_close(cob, 8.7e3, 1e-9);
  const char *pn[] = {"p"};
  double pv[] = {1.0};
  assert_int_equal(bl_plugins_regression(p, "cob-frequency", &m, 14.2, 1, pn, pv, &cob, &err), 0);
  assert_close(cob, 17.4e3, 1e-6);
  const bl_plugin *pl = bl_plugins_find(p, BL_PLUGIN_REGRESSION, "stollwitzer-kx");
  assert_string_equal(bl_plugin_regression_target(pl), "ballast.kx");
  /* the table pushed into another state carries the second result */
  lua_State *L = luaL_newstate();
  luaL_openlibs(L);
  assert_int_equal(bl_plugin_push(p, pl, L, &err), 0);
  assert_int_equal(lua_getfield(L, -1, "u0eq"), LUA_TFUNCTION);
  lua_newtable(L);
  lua_newtable(L);
  lua_pushnumber(L, 17.5), lua_setfield(L, -2, "L");
  lua_setfield(L, -2, "bridge");
  lua_newtable(L);
  lua_pushnumber(L, 0.7), lua_setfield(L, -2, "rb");
  lua_pushnumber(L, 0.3), lua_setfield(L, -2, "rr");
  lua_setfield(L, -2, "ballast");
  lua_pushnumber(L, 6e-3);
  lua_pushnumber(L, 0);
  assert_int_equal(lua_pcall(L, 3, 1, 0), LUA_OK);
  assert_close(lua_tonumber(L, -1), u0_mm * 1e-3, 1e-15);
  lua_close(L);
  bl_model_free(&m);
  bl_plugins_free(p);
}

/* Discovery from $BALLAST_PLUGIN_PATH: good plugins load, broken ones are
 * reported with file, line and traceback, and skipped; later definitions
 * override earlier ones. */
static void test_discovery_and_failures(void **state) {
  (void)state;
  write_file("p1/good.lua",
             "return { kind = 'train', name = 'mine', description = 'two loads',\n"
             "  cars = { { kind = 'loads', axles = { {offset = 0, load = 1e5}, {offset = 2.5, load = 1e5} } } } }\n");
  write_file("p1/sub/psd.lua",
             "-- a user PSD in a few lines\n"
             "return { kind = 'psd', name = 'my-psd', lambda_min = 2, lambda_max = 50,\n"
             "  S = function(O) return 1e-6 / (O * O + 0.04) end }\n");
  write_file("p1/sub/deeper/hidden.lua", "return { kind = 'train', name = 'hidden', cars = {} }\n");
  write_file("p1/syntax.lua", "return {\n  kind = 'train',\n  name = = 'x',\n}\n");
  write_file("p1/runtime.lua", "local t = {}\nlocal x = t.a.b\nreturn t\n");
  write_file("p1/shape.lua", "return 42\n");
  write_file("p1/nokind.lua", "return { name = 'x', kind = 'engine' }\n");
  write_file("p1/badcar.lua",
             "return { kind = 'train', name = 'bad',\n"
             "  cars = {\n"
             "    { kind = '2dof', ms = 1, ma = 1, ka = 1, ca = 0 },\n"
             "    { kind = '2dof', ms = 'heavy', ma = 1, ka = 1, ca = 0 },\n"
             "  } }\n");
  write_file("p1/typo.lua", "return { kind = 'train', name = 'typo',\n  cars = { { kind = '2dof', ms = 1, ma = 1,\n"
                            "  ka = 1, ca = 0, mass = 3 } } }\n");
  write_file("p1/loop.lua", "while true do end\n");
  write_file("p1/exit.lua", "os.exit(3)\n");
  write_file("p1/list.lua",
             "return { { kind = 'study', name = 'st', run = function() end },\n"
             "         { kind = 'regression', name = 'rg', target = 'ballast.nope', eval = function() end } }\n");
  write_file("p2/msd2.lua",
             "return { kind = 'train', name = 'msd2', cars = { { kind = '2dof', ms = 1000, ma = 100, ka = 1e6, ca = 0 } } }\n");
  char path[300];
  snprintf(path, sizeof path, "%s/p1:%s/nonexistent:%s/p2", tmpdir, tmpdir, tmpdir);
  setenv("BALLAST_PLUGIN_PATH", path, 1);
  bl_plugins *p = NULL;
  bl_error err;
  assert_int_equal(bl_plugins_load(&p, &err), 0);
  unsetenv("BALLAST_PLUGIN_PATH");

  /* good ones, including one level of subdirectory, and the shipped ones */
  assert_non_null(bl_plugins_find(p, BL_PLUGIN_TRAIN, "mine"));
  assert_non_null(bl_plugins_find(p, BL_PLUGIN_PSD, "my-psd"));
  assert_non_null(bl_plugins_find(p, BL_PLUGIN_STUDY, "st"));
  assert_non_null(bl_plugins_find(p, BL_PLUGIN_TRAIN, "ice3"));
  assert_null(bl_plugins_find(p, BL_PLUGIN_TRAIN, "hidden"));
  assert_null(bl_plugins_find(p, BL_PLUGIN_TRAIN, "bad"));
  assert_null(bl_plugins_find(p, BL_PLUGIN_REGRESSION, "rg"));
  assert_int_equal(bl_train_axle_count(bl_plugin_train(bl_plugins_find(p, BL_PLUGIN_TRAIN, "mine"))), 2);
  /* override */
  const bl_plugin *m2 = bl_plugins_find(p, BL_PLUGIN_TRAIN, "msd2");
  assert_non_null(strstr(bl_plugin_file(m2), "p2/msd2.lua"));
  assert_non_null(strstr(bl_plugin_overrides(m2), "trains/msd2.lua"));
  assert_true(bl_plugin_train(m2)->cars[0].ms == 1000);

  /* failures: every broken file once, with its line */
  struct { const char *file, *needle1, *needle2; } want[] = {
      {"syntax.lua", "syntax.lua:3:", "syntax error"},
      {"runtime.lua", "runtime.lua:2:", "stack traceback"},
      {"shape.lua", "wrong shape", "line 1"},
      {"nokind.lua", "engine", "line 1"},
      {"badcar.lua", "cars[2]", "line 4"},
      {"typo.lua", "mass", "line 3"},
      {"loop.lua", "instruction limit", "loop.lua"},
      {"list.lua", "ballast.nope", "entry 2"},
      {"exit.lua", "os.exit is not available", "exit.lua:1:"},
  };
  int nw = (int)(sizeof want / sizeof want[0]);
  assert_int_equal(bl_plugins_failure_count(p), nw);
  for (int w = 0; w < nw; w++) {
    int found = 0;
    for (int i = 0; i < bl_plugins_failure_count(p); i++) {
      if (!strstr(bl_plugins_failure_file(p, i), want[w].file)) continue;
      found++;
      const char *msg = bl_plugins_failure_msg(p, i);
      if (!strstr(msg, want[w].needle1) || !strstr(msg, want[w].needle2)) fprintf(stderr, "%s\n", msg);
      assert_non_null(strstr(msg, want[w].needle1));
      assert_non_null(strstr(msg, want[w].needle2));
    }
    assert_int_equal(found, 1);
  }
  char buf[1 << 16];
  bl_plugins_report(p, buf, sizeof buf);
  assert_non_null(strstr(buf, "overrides"));
  assert_non_null(strstr(buf, "nonexistent  (not present)"));
  assert_non_null(strstr(buf, "badcar.lua"));
  assert_non_null(strstr(buf, "failed to load: 9"));

  /* a function PSD is sampled into a table: no Lua after resolution */
  bl_psd psd;
  assert_int_equal(bl_plugins_psd(p, "my-psd", 1.0, 80.0, &psd, &err), 0);
  assert_int_equal(psd.kind, BL_PSD_TABLE);
  bl_plugins_free(p);
  for (double O = 2 * M_PI / 79.0; O < 2 * M_PI / 1.01; O *= 1.13) {
    double exact = 1e-6 / (O * O + 0.04);
    assert_close(bl_psd_eval(&psd, O), exact, 1e-3 * exact);
  }
  bl_psd_free(&psd);
}

static void test_resolve(void **state) {
  (void)state;
  bl_plugins *p = load_shipped();
  bl_model m;
  bl_error err;
  bl_model_defaults(&m);
  snprintf(m.train.name, sizeof m.train.name, "hslm-a4");
  assert_int_equal(bl_plugins_resolve(p, &m, &err), 0);
  assert_int_equal(bl_train_axle_count(&m.train.cars), 2 * 15 + 14);
  /* resolving again replaces, not leaks */
  snprintf(m.train.name, sizeof m.train.name, "ice3");
  assert_int_equal(bl_plugins_resolve(p, &m, &err), 0);
  assert_int_equal(m.train.cars.ncars, 8);
  snprintf(m.train.name, sizeof m.train.name, "tgv");
  assert_int_equal(bl_plugins_resolve(p, &m, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "train.name = \"tgv\""));
  assert_non_null(strstr(err.msg, "hslm-a1"));
  snprintf(m.train.name, sizeof m.train.name, "msd2");
  m.irregularity.kind = BL_IRR_PSD;
  snprintf(m.irregularity.psd, sizeof m.irregularity.psd, "bumpy");
  assert_int_equal(bl_plugins_resolve(p, &m, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "irregularity.psd = \"bumpy\""));
  assert_non_null(strstr(err.msg, "fra6"));
  snprintf(m.irregularity.psd, sizeof m.irregularity.psd, "fra3");
  assert_int_equal(bl_plugins_resolve(p, &m, &err), 0);
  assert_int_equal(m.irregularity.psd_data.kind, BL_PSD_FRA);
  /* irregularity files */
  write_file("track.csv", "x,r\n# measured\n0, 0\n1.0; 1e-3\n2.5\t-2e-3\n\n4 0\n");
  m.irregularity.kind = BL_IRR_FILE;
  snprintf(m.irregularity.file, sizeof m.irregularity.file, "%s/track.csv", tmpdir);
  assert_int_equal(bl_plugins_resolve(p, &m, &err), 0);
  assert_int_equal(m.irregularity.file_n, 4);
  assert_true(m.irregularity.file_x[2] == 2.5 && m.irregularity.file_r[2] == -2e-3);
  /* relative to the model file's directory */
  snprintf(m.source, sizeof m.source, "%s/model.lua", tmpdir);
  snprintf(m.irregularity.file, sizeof m.irregularity.file, "track.csv");
  assert_int_equal(bl_plugins_resolve(p, &m, &err), 0);
  assert_int_equal(m.irregularity.file_n, 4);
  write_file("bad1.csv", "x,r\n0,0\n1,abc\n");
  write_file("bad2.csv", "0,0\n2,0\n1,0\n");
  write_file("bad3.csv", "x,r\n0,0\n");
  write_file("bad4.csv", "0,0\n1,5\n");
  struct { const char *f, *needle; } bad[] = {
      {"bad1.csv", "line 3"}, {"bad2.csv", "line 3"}, {"bad3.csv", "at least 2"}, {"bad4.csv", "metres"},
      {"missing.csv", "cannot read"}};
  for (int i = 0; i < 5; i++) {
    snprintf(m.irregularity.file, sizeof m.irregularity.file, "%s/%s", tmpdir, bad[i].f);
    assert_int_equal(bl_plugins_resolve(p, &m, &err), BL_EINVAL);
    if (!strstr(err.msg, bad[i].needle)) fprintf(stderr, "%s\n", err.msg);
    assert_non_null(strstr(err.msg, bad[i].needle));
    assert_non_null(strstr(err.msg, bad[i].f));
  }
  bl_model_free(&m);
  bl_plugins_free(p);
}

/* A study's table pushed into a foreign state is native there. */
static void test_push_study(void **state) {
  (void)state;
  bl_plugins *p = load_shipped();
  bl_error err;
  lua_State *L = luaL_newstate();
  luaL_openlibs(L);
  const bl_plugin *st = bl_plugins_find(p, BL_PLUGIN_STUDY, "kx-sweep");
  assert_int_equal(bl_plugin_push(p, st, L, &err), 0);
  assert_int_equal(lua_gettop(L), 1);
  assert_int_equal(lua_getfield(L, 1, "run"), LUA_TFUNCTION);
  lua_pop(L, 1);
  /* a train out of a list file */
  assert_int_equal(bl_plugin_push(p, bl_plugins_find(p, BL_PLUGIN_TRAIN, "hslm-a7"), L, &err), 0);
  lua_getfield(L, -1, "name");
  assert_string_equal(lua_tostring(L, -1), "hslm-a7");
  lua_close(L);
  /* the registry's own state: the stored table */
  lua_State *R = bl_plugins_state(p);
  int top = lua_gettop(R);
  assert_int_equal(bl_plugin_push(p, st, R, &err), 0);
  assert_int_equal(lua_type(R, -1), LUA_TTABLE);
  lua_settop(R, top);
  bl_plugins_free(p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_shipped),     cmocka_unit_test(test_ice3),
      cmocka_unit_test(test_hslm),        cmocka_unit_test(test_psd_matches_builtin),
      cmocka_unit_test(test_regressions), cmocka_unit_test(test_discovery_and_failures),
      cmocka_unit_test(test_resolve),     cmocka_unit_test(test_push_study),
  };
  return cmocka_run_group_tests(tests, setup_all, teardown_all);
}
