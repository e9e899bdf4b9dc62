/* test_io.c - CSV and JSON writers, atomic writes, gnuplot string safety.
 * Values are compared after a round trip through the text (relative 1e-11:
 * 12 significant digits are written). */
#define _GNU_SOURCE
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "ballast/ballast.h"
#include "ballast/output.h"
#include "ballast/plot.h"

static char tmpdir[256];

static int setup(void **state) {
  (void)state;
  snprintf(tmpdir, sizeof tmpdir, "/tmp/ballast-test-io-XXXXXX");
  return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  DIR *d = opendir(tmpdir);
  if (d) {
    struct dirent *e;
    char p[512];
    while ((e = readdir(d)))
      if (e->d_name[0] != '.') {
        snprintf(p, sizeof p, "%s/%s", tmpdir, e->d_name);
        unlink(p);
      }
    closedir(d);
  }
  rmdir(tmpdir);
  return 0;
}

static int count_files(void) {
  DIR *d = opendir(tmpdir);
  int n = 0;
  struct dirent *e;
  while (d && (e = readdir(d))) n += e->d_name[0] != '.';
  if (d) closedir(d);
  return n;
}

static char *slurp(const char *path) {
  FILE *f = fopen(path, "r");
  if (!f) return NULL;
  char *buf = NULL;
  size_t len = 0;
  FILE *m = open_memstream(&buf, &len);
  int c;
  while ((c = fgetc(f)) != EOF) fputc(c, m);
  fclose(f);
  fclose(m);
  return buf;
}

static void assert_rel(double got, double want, double tol) {
  double scale = fabs(want) > 1e-300 ? fabs(want) : 1.0;
  if (!(fabs(got - want) <= tol * scale)) fail_msg("got %.17g, want %.17g (rel tol %g)", got, want, tol);
}

/* ---- JSON ------------------------------------------------------------------ */

static void test_json_structure_and_escaping(void **state) {
  (void)state;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  bl_json j;
  bl_json_begin(&j, f);
  bl_json_obj(&j, NULL);
  bl_json_str(&j, "s", "a\"b\\c\nd\x01");
  bl_json_num(&j, "x", 1.5);
  bl_json_num(&j, "nan", NAN);
  bl_json_num(&j, "inf", -INFINITY);
  bl_json_int(&j, "i", -7);
  bl_json_bool(&j, "t", 1);
  bl_json_arr(&j, "a");
  bl_json_num(&j, NULL, 2);
  bl_json_obj(&j, NULL);
  bl_json_end(&j);
  bl_json_end(&j);
  bl_json_arr(&j, "empty");
  bl_json_end(&j);
  bl_json_end(&j);
  fclose(f);
  const char *want =
      "{\n"
      "  \"s\": \"a\\\"b\\\\c\\nd\\u0001\",\n"
      "  \"x\": 1.5,\n"
      "  \"nan\": null,\n"
      "  \"inf\": null,\n"
      "  \"i\": -7,\n"
      "  \"t\": true,\n"
      "  \"a\": [\n"
      "    2,\n"
      "    {}\n"
      "  ],\n"
      "  \"empty\": []\n"
      "}\n";
  assert_string_equal(buf, want);
  free(buf);
}

static void test_json_number_roundtrip(void **state) {
  (void)state;
  const double v[] = {6.75, 1.514e9, -3.033e7, 1.0 / 3.0, 2.2250738585072014e-308, 123456789.123456};
  for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    bl_json j;
    bl_json_begin(&j, f);
    bl_json_num(&j, NULL, v[k]);
    fclose(f);
    assert_rel(strtod(buf, NULL), v[k], 1e-11);
    free(buf);
  }
}

/* ---- CSV --------------------------------------------------------------------- */

static void make_history(bl_history *h, int np, int na, long nt) {
  memset(h, 0, sizeof *h);
  h->npoints = np;
  h->naxles = na;
  h->nt = nt;
  h->dt = 1e-3;
  h->x = calloc((size_t)np, sizeof(double));
  h->t = calloc((size_t)nt, sizeof(double));
  h->w = calloc((size_t)(nt * np), sizeof(double));
  h->a = calloc((size_t)(nt * np), sizeof(double));
  h->P = calloc((size_t)(nt * na), sizeof(double));
  for (int i = 0; i < np; i++) h->x[i] = 4.375 * (i + 1);
  for (long s = 0; s < nt; s++) {
    h->t[s] = s * h->dt;
    for (int i = 0; i < np; i++) {
      h->w[s * np + i] = 1e-3 * sin(0.1 * s + i) / 3.0;
      h->a[s * np + i] = 2.5 * cos(0.07 * s * (i + 1));
    }
    for (int k = 0; k < na; k++) h->P[s * na + k] = 1.6e5 + 1e3 * sin(0.3 * s + k);
  }
}

static void free_history(bl_history *h) {
  free(h->x); free(h->t); free(h->w); free(h->a); free(h->P);
}

static void test_history_csv_roundtrip(void **state) {
  (void)state;
  bl_history h;
  make_history(&h, 2, 3, 50);
  char path[512];
  snprintf(path, sizeof path, "%s/h.csv", tmpdir);
  bl_error err;
  assert_int_equal(bl_write_history_csv(path, &h, &err), 0);
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  char line[4096];
  assert_non_null(fgets(line, sizeof line, f));
  assert_string_equal(line,
                      "t [s],w_b(x=4.375) [m],a_b(x=4.375) [m/s^2],w_b(x=8.75) [m],"
                      "a_b(x=8.75) [m/s^2],P_1 [N],P_2 [N],P_3 [N]\n");
  long s = 0;
  while (fgets(line, sizeof line, f)) {
    double v[8];
    char *p = line;
    for (int c = 0; c < 8; c++) {
      v[c] = strtod(p, &p);
      if (c < 7) { assert_int_equal(*p, ','); p++; }
    }
    assert_true(*p == '\n');
    assert_rel(v[0], h.t[s], 1e-11);
    for (int i = 0; i < 2; i++) {
      assert_rel(v[1 + 2 * i], h.w[s * 2 + i], 1e-11);
      assert_rel(v[2 + 2 * i], h.a[s * 2 + i], 1e-11);
    }
    for (int k = 0; k < 3; k++) assert_rel(v[5 + k], h.P[s * 3 + k], 1e-11);
    s++;
  }
  fclose(f);
  assert_int_equal(s, h.nt);
  assert_int_equal(count_files(), 1); /* no temporary left behind */
  free_history(&h);
}

static void make_spectrum(bl_spectrum *sp, int n) {
  memset(sp, 0, sizeof *sp);
  sp->n = n;
  sp->rows = calloc((size_t)n, sizeof *sp->rows);
  sp->npoints = 101;
  sp->cutoff_Hz = 42.0;
  snprintf(sp->solver, sizeof sp->solver, "approach2");
  for (int r = 0; r < n; r++) {
    bl_spectrum_row *row = &sp->rows[r];
    row->v = 10 + 0.5 * r;
    row->pk[BL_QTY_DISP] = (bl_peak){1e-3 * (1 + r), 8.75, 0.1 * r};
    row->pk[BL_QTY_ACC] = (bl_peak){3.0 + r, 4.375, 0.2 * r};
    row->pk[BL_QTY_ACC_FILTERED] = (bl_peak){2.0 + r, 8.75, 0.3 * r};
    row->pk[BL_QTY_REL] = (bl_peak){0.9e-3 * (1 + r), 8.75, 0.4 * r};
    row->done = r != 1; /* row 1 "not computed" (interrupted run) */
    sp->ndone += row->done;
  }
}

static void test_spectrum_csv_done_rows_only(void **state) {
  (void)state;
  bl_spectrum sp;
  make_spectrum(&sp, 4);
  char path[512];
  snprintf(path, sizeof path, "%s/s.csv", tmpdir);
  bl_error err;
  assert_int_equal(bl_write_spectrum_csv(path, &sp, &err), 0);
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  char line[4096];
  assert_non_null(fgets(line, sizeof line, f));
  assert_non_null(strstr(line, "v [m/s],max|w_b| [m],x(max|w_b|) [m],t(max|w_b|) [s],"));
  assert_non_null(strstr(line, "max|a_b| filtered@42.0Hz [m/s^2]"));
  assert_non_null(strstr(line, "max|w_rel| [m]"));
  int ncol = 1;
  for (char *p = line; *p; p++) ncol += *p == ',';
  assert_int_equal(ncol, 13);
  int r = 0, rows = 0;
  while (fgets(line, sizeof line, f)) {
    if (r == 1) r++; /* skipped: not done */
    char *p = line;
    double v = strtod(p, &p);
    assert_rel(v, sp.rows[r].v, 1e-12);
    p++;
    assert_rel(strtod(p, &p), sp.rows[r].pk[BL_QTY_DISP].value, 1e-11);
    p++;
    assert_rel(strtod(p, &p), sp.rows[r].pk[BL_QTY_DISP].x, 1e-11);
    r++;
    rows++;
  }
  fclose(f);
  assert_int_equal(rows, 3);
  free(sp.rows);
}

static void test_nonfinite_is_an_error_and_keeps_old_file(void **state) {
  (void)state;
  bl_history h;
  make_history(&h, 1, 1, 10);
  h.w[5] = NAN;
  char path[512];
  snprintf(path, sizeof path, "%s/old.csv", tmpdir);
  FILE *f = fopen(path, "w");
  fputs("previous\n", f);
  fclose(f);
  bl_error err;
  int rc = bl_write_history_csv(path, &h, &err);
  assert_int_equal(rc, BL_ENUM);
  assert_non_null(strstr(err.msg, "non-finite"));
  char *text = slurp(path);
  assert_string_equal(text, "previous\n"); /* untouched: no partial garbage */
  free(text);
  assert_int_equal(count_files(), 1);
  unlink(path);
  free_history(&h);
}

static void test_unwritable_targets(void **state) {
  (void)state;
  bl_error err;
  char path[512];
  snprintf(path, sizeof path, "%s/no-such-dir/x.csv", tmpdir);
  assert_int_equal(bl_check_writable(path, &err), BL_EIO);
  assert_non_null(strstr(err.msg, "no-such-dir/x.csv"));
  assert_int_equal(bl_check_writable(tmpdir, &err), BL_EIO);
  assert_non_null(strstr(err.msg, "directory"));
  assert_int_not_equal(bl_check_writable("", &err), 0);
  bl_spectrum sp;
  make_spectrum(&sp, 2);
  assert_int_equal(bl_write_spectrum_csv(path, &sp, &err), BL_EIO);
  free(sp.rows);
  snprintf(path, sizeof path, "%s/ok.csv", tmpdir);
  assert_int_equal(bl_check_writable(path, &err), 0);
  assert_int_equal(count_files(), 0); /* the probe leaves nothing */
}

static void test_spectrum_json(void **state) {
  (void)state;
  bl_spectrum sp;
  make_spectrum(&sp, 3);
  sp.rows[2].pk[BL_QTY_ACC].value = NAN; /* non-finite becomes null, never NaN */
  char path[512];
  snprintf(path, sizeof path, "%s/s.json", tmpdir);
  bl_error err;
  assert_int_equal(bl_write_spectrum_json(path, &sp, &err), 0);
  char *text = slurp(path);
  assert_non_null(strstr(text, "\"cutoff_Hz\": 42"));
  assert_non_null(strstr(text, "\"speeds_done\": 2"));
  assert_non_null(strstr(text, "null"));
  assert_null(strstr(text, "nan"));
  /* the maximum of |w_b| over the done rows is row 2 (v = 11 m/s) */
  char *mx = strstr(text, "\"max\"");
  assert_non_null(mx);
  char *vm = strstr(mx, "\"v_mps\": ");
  assert_non_null(vm);
  assert_rel(strtod(vm + 9, NULL), 11.0, 1e-12);
  free(text);
  unlink(path);
  free(sp.rows);
}


static void test_history_json_maxima(void **state) {
  (void)state;
  bl_history h;
  make_history(&h, 2, 1, 400);
  /* one known extreme per point: -2.5 mm at sample 123 (x1), 4 mm at 250 (x2) */
  h.w[123 * 2 + 0] = -2.5e-3;
  h.w[250 * 2 + 1] = 4e-3;
  bl_run_info ri = {.tB = 0.1, .tC = 0.2, .tD = 0.3, .t_end = h.t[h.nt - 1], .nsteps = h.nt - 1,
                    .dt = h.dt};
  char path[512];
  snprintf(path, sizeof path, "%s/h.json", tmpdir);
  bl_error err;
  assert_int_equal(bl_write_history_json(path, &h, &ri, 17.5, 30.0, &err), 0);
  char *text = slurp(path);
  char *p1 = strstr(text, "\"x_m\": 4.375");
  assert_non_null(p1);
  char *w1 = strstr(p1, "\"max_abs_w_m\": ");
  assert_rel(strtod(w1 + 15, NULL), 2.5e-3, 1e-11);
  char *t1 = strstr(p1, "\"t_max_abs_w_s\": ");
  assert_rel(strtod(t1 + 17, NULL), 0.123, 1e-9);
  char *p2 = strstr(text, "\"x_m\": 8.75");
  assert_non_null(p2);
  char *w2 = strstr(p2, "\"max_abs_w_m\": ");
  assert_rel(strtod(w2 + 15, NULL), 4e-3, 1e-11);
  char *mx = strstr(text, "\"max\"");
  char *vw = strstr(mx, "\"value_m\": ");
  assert_rel(strtod(vw + 11, NULL), 4e-3, 1e-11);
  assert_non_null(strstr(text, "\"complete\": true"));
  assert_non_null(strstr(text, "\"samples\": 400"));
  free(text);
  free_history(&h);
}

/* ---- gnuplot ------------------------------------------------------------------ */

static void test_plot_strings_cannot_run_commands(void **state) {
  (void)state;
  if (!bl_gnuplot_available()) skip();
  char marker[512];
  snprintf(marker, sizeof marker, "%s/pwned", tmpdir);
  char evil[2048], evil2[4096];
  snprintf(evil, sizeof evil, "\"; system(\"touch %s\"); \"", marker);
  snprintf(evil2, sizeof evil2, "'; system('touch %s'); '\nBALLAST_EOD_0\nsystem(\"touch %s\")"
           " `touch %s` @x", marker, marker, marker);
  double x[3] = {1, 2, 3}, y[3] = {1, 4, 9};
  bl_series s[2] = {{.label = evil, .n = 3, .x = x, .y = y},
                    {.label = evil2, .n = 3, .x = x, .y = x}};
  double vm[1] = {2.0};
  const char *vml[1] = {evil2};
  bl_plot p = {.title = evil, .xlabel = evil2, .ylabel = evil, .nseries = 2, .series = s,
               .nvmarks = 1, .vmarks = vm, .vmark_labels = vml, .has_hline = 1, .hline = 5,
               .hline_label = evil2, .width = 100, .height = 30};
  char buf[16384];
  bl_error err;
  int rc = bl_plot_dumb(&p, buf, sizeof buf, &err);
  assert_int_equal(rc, 0);
  assert_non_null(strstr(buf, "system(\"touch")); /* the title is shown as text */
  struct stat st;
  assert_int_not_equal(stat(marker, &st), 0);
  char png[512];
  snprintf(png, sizeof png, "%s/p.png", tmpdir);
  assert_int_equal(bl_plot_png(&p, png, &err), 0);
  assert_int_not_equal(stat(marker, &st), 0);
  FILE *f = fopen(png, "rb");
  assert_non_null(f);
  unsigned char magic[8];
  assert_int_equal(fread(magic, 1, 8, f), 8);
  fclose(f);
  assert_memory_equal(magic, "\x89PNG\r\n\x1a\n", 8);
  unlink(png);
  /* and the output file name is not a command either */
  char cwd[1024];
  assert_non_null(getcwd(cwd, sizeof cwd));
  assert_int_equal(chdir(tmpdir), 0);
  const char *name = "q'; system('touch pwned'); '.png";
  rc = bl_plot_png(&p, name, &err);
  int made = stat(name, &st) == 0, pwned = stat("pwned", &st) == 0;
  unlink(name);
  assert_int_equal(chdir(cwd), 0);
  assert_int_equal(rc, 0);
  assert_true(made);
  assert_false(pwned);
}

char *bl_gnuplot_script(const bl_plot *p, const char *terminal, size_t *len); /* gnuplot.c */

/* Series styles in an image: twelve series, twelve different colours; more
 * than four series also get point symbols, each its own; the thirteenth
 * repeats a colour with a dash pattern; an explicit style is kept. */
static void test_plot_series_styles(void **state) {
  (void)state;
  double x[30], y[30];
  for (int i = 0; i < 30; i++) x[i] = i, y[i] = i;
  bl_series s[13];
  for (int k = 0; k < 13; k++) s[k] = (bl_series){.label = "s", .n = 30, .x = x, .y = y};
  s[2].style = BL_STYLE_DASHED;
  bl_plot p = {.title = "t", .nseries = 13, .series = s};
  size_t len = 0;
  char *sc = bl_gnuplot_script(&p, "set terminal pngcairo", &len);
  assert_non_null(sc);
  char col[13][8];
  int pt[13], dt[13], n = 0;
  for (char *c = strstr(sc, "\nplot "); c && n < 13; n++) {
    c = strstr(c, "using 1:2 ");
    assert_non_null(c);
    char *lc = strstr(c, "lc rgb '#"), *ptp = strstr(c, " pt "), *dtp = strstr(c, " dt ");
    assert_non_null(lc);
    memcpy(col[n], lc + 8, 7), col[n][7] = '\0';
    pt[n] = ptp && ptp < lc ? atoi(ptp + 4) : -1;
    dt[n] = dtp && dtp < lc ? atoi(dtp + 4) : -1;
    c = lc;
  }
  assert_int_equal(n, 13);
  for (int a = 0; a < 12; a++)
    for (int b = a + 1; b < 12; b++) {
      assert_string_not_equal(col[a], col[b]);               /* no colour repeats up to 12 */
      if (a != 2 && b != 2) assert_true(pt[a] != pt[b]); /* nor a symbol */
    }
  for (int a = 0; a < 12; a++) assert_true(a == 2 ? pt[a] == -1 : pt[a] > 0); /* 2: explicitly dashed */
  assert_string_equal(col[12], col[0]);
  assert_int_equal(dt[12], 4); /* the repeated colour is dashed */
  assert_int_equal(dt[2], 2);  /* the explicit style */
  assert_int_equal(dt[0], 1);
  free(sc);
  /* up to four series: plain lines */
  p.nseries = 4;
  sc = bl_gnuplot_script(&p, "set terminal pngcairo", &len);
  assert_null(strstr(sc, "linespoints"));
  free(sc);
  /* the legend placements */
  static const struct { bl_key_pos k; const char *want; } KEYS[] = {
      {BL_KEY_BELOW, "set key outside below vertical"}, {BL_KEY_BELOW_COLUMNS, "set key outside below horizontal"},
      {BL_KEY_RIGHT, "set key outside right"}, {BL_KEY_INSIDE, "set key inside"}, {BL_KEY_NONE, "unset key"}};
  for (int k = 0; k < 5; k++) {
    p.key = KEYS[k].k;
    sc = bl_gnuplot_script(&p, "set terminal pngcairo", &len);
    assert_non_null(strstr(sc, KEYS[k].want));
    free(sc);
  }
}

static void test_plot_dumb_size_and_errors(void **state) {
  (void)state;
  if (!bl_gnuplot_available()) skip();
  double x[2] = {0, 1}, y[2] = {0, 1};
  bl_series s = {.label = "line", .n = 2, .x = x, .y = y};
  bl_plot p = {.title = "t", .nseries = 1, .series = &s, .width = 60, .height = 15};
  char buf[8192];
  bl_error err;
  assert_int_equal(bl_plot_dumb(&p, buf, sizeof buf, &err), 0);
  int lines = 0, maxw = 0, w = 0;
  for (char *c = buf; *c; c++) {
    if (*c == '\n') { lines++; if (w > maxw) maxw = w; w = 0; } else w++;
  }
  assert_true(lines >= 14 && lines <= 16);
  assert_true(maxw <= 60);
  /* nothing to plot is an argument error */
  bl_plot none = {.title = "t"};
  assert_int_equal(bl_plot_dumb(&none, buf, sizeof buf, &err), BL_EINVAL);
  /* png into a missing directory fails before gnuplot runs */
  char png[512];
  snprintf(png, sizeof png, "%s/missing/p.png", tmpdir);
  assert_int_equal(bl_plot_png(&p, png, &err), BL_EIO);
  snprintf(png, sizeof png, "%s/a\nb.png", tmpdir);
  assert_int_equal(bl_plot_png(&p, png, &err), BL_EINVAL);
  assert_non_null(strstr(err.msg, "control character"));
  assert_int_equal(count_files(), 0);
}

static void test_gnuplot_missing(void **state) {
  (void)state;
  const char *old = getenv("PATH");
  char *save = old ? strdup(old) : NULL;
  setenv("PATH", "/nonexistent-ballast-dir", 1);
  assert_int_equal(bl_gnuplot_available(), 0);
  double x[2] = {0, 1};
  bl_series s = {.label = "l", .n = 2, .x = x, .y = x};
  bl_plot p = {.nseries = 1, .series = &s};
  char buf[64];
  bl_error err;
  assert_int_equal(bl_plot_dumb(&p, buf, sizeof buf, &err), BL_EIO);
  assert_non_null(strstr(err.msg, "gnuplot"));
  if (save) setenv("PATH", save, 1);
  free(save);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_json_structure_and_escaping),
      cmocka_unit_test(test_json_number_roundtrip),
      cmocka_unit_test_setup_teardown(test_history_csv_roundtrip, setup, teardown),
      cmocka_unit_test_setup_teardown(test_spectrum_csv_done_rows_only, setup, teardown),
      cmocka_unit_test_setup_teardown(test_nonfinite_is_an_error_and_keeps_old_file, setup, teardown),
      cmocka_unit_test_setup_teardown(test_unwritable_targets, setup, teardown),
      cmocka_unit_test_setup_teardown(test_spectrum_json, setup, teardown),
      cmocka_unit_test_setup_teardown(test_history_json_maxima, setup, teardown),
      cmocka_unit_test_setup_teardown(test_plot_strings_cannot_run_commands, setup, teardown),
      cmocka_unit_test_setup_teardown(test_plot_dumb_size_and_errors, setup, teardown),
      cmocka_unit_test(test_plot_series_styles),
      cmocka_unit_test(test_gnuplot_missing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
