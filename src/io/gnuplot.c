/* gnuplot.c - plots through gnuplot run as a child process (plot.h).
 *
 * Safety: gnuplot is started with fork/execvp (no shell) and fed a script on
 * its stdin.  No caller string is ever placed in a gnuplot command: every
 * title, label, legend text and the output file name travel as lines of a
 * data block ($S) and are referenced as $S[i], which gnuplot treats as a
 * string value, never parses as a command.  The numbers travel in data
 * blocks too.  Lines are made single-line (control characters become
 * spaces) and the block terminator is chosen so no line can contain it. */
#define _GNU_SOURCE
#include <errno.h>
#include <limits.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "atomic_file.h"
#include "ballast/output.h"
#include "ballast/plot.h"
#include "png_check.h"

/* The front end's cancel flag (bl_plot_set_cancel); NULL: never cancelled. */
static const volatile int *plot_cancel;

void bl_plot_set_cancel(const volatile int *flag) { plot_cancel = flag; }

int bl_gnuplot_available(void) {
  const char *path = getenv("PATH");
  if (!path || !*path) return 0;
  char dir[4096];
  while (*path) {
    size_t n = strcspn(path, ":");
    if (n > 0 && n + 9 < sizeof dir) {
      memcpy(dir, path, n);
      strcpy(dir + n, "/gnuplot");
      struct stat st;
      if (stat(dir, &st) == 0 && S_ISREG(st.st_mode) && access(dir, X_OK) == 0) return 1;
    }
    path += n;
    if (*path == ':') path++;
  }
  return 0;
}

/* ---- script construction ------------------------------------------------ */

typedef struct strtab {
  const char *s[256];
  int n;
} strtab;

/* Index (1-based, as gnuplot indexes data blocks) of a new string line. */
static int str_add(strtab *t, const char *s) {
  if (t->n >= 256) return 1;
  t->s[t->n++] = s ? s : "";
  return t->n;
}

static void put_line(FILE *f, const char *s) {
  for (const unsigned char *p = (const unsigned char *)s; *p; p++)
    fputc(*p < 0x20 || *p == 0x7f ? ' ' : *p, f);
  fputc('\n', f);
}

/* A terminator contained in no string line (a line starting with it would
 * end the block early and let the rest of the script be read as commands). */
static void choose_eod(const strtab *t, char *eod, size_t len) {
  for (unsigned k = 0;; k++) {
    snprintf(eod, len, "BALLAST_EOD_%u", k);
    int clash = 0;
    for (int i = 0; i < t->n && !clash; i++) clash = strstr(t->s[i], eod) != NULL;
    if (!clash) return;
  }
}

/* x range and largest y of all series; returns 1 when every y is >= 0. */
static int range_of(const bl_plot *p, double *xmin, double *xmax, double *ymax) {
  int nonneg = 1;
  *ymax = 0;
  *xmin = INFINITY;
  *xmax = -INFINITY;
  for (int s = 0; s < p->nseries; s++)
    for (int i = 0; i < p->series[s].n; i++) {
      double x = p->series[s].x[i];
      if (!isfinite(x)) continue;
      if (x < *xmin) *xmin = x;
      if (x > *xmax) *xmax = x;
      double y = p->series[s].y[i];
      if (y < 0) nonneg = 0;
      if (isfinite(y) && y > *ymax) *ymax = y;
    }
  return nonneg;
}

/* Twelve colours told apart also by viewers with a red-green deficiency
 * as far as twelve can be (Tol's muted scheme, then four dark ones). */
static const char *const COLOURS[BL_PLOT_COLOURS] = {"#332288", "#CC6677", "#117733", "#DDCC77", "#88CCEE",
                                                      "#882255", "#44AA99", "#999933", "#AA4499", "#000000",
                                                      "#E66100", "#5D3A9B"};

/* "with ..." of series s of nser for an image (png) or text (dumb). */
static void series_style(FILE *f, const bl_series *se, int s, int nser, int png) {
  bl_style st = se->style;
  int pts = st == BL_STYLE_POINTS || st == BL_STYLE_LINESPOINTS || (st == BL_STYLE_AUTO && png && nser > 4);
  int dash = st == BL_STYLE_DASHED ? 2 : st == BL_STYLE_DOTTED ? 3 : (st == BL_STYLE_AUTO && s >= BL_PLOT_COLOURS) ? 4 : 1;
  if (!png) {
    /* the dumb terminal tells series apart by their characters */
    fprintf(f, "with %s", st == BL_STYLE_POINTS ? "points" : "lines");
    return;
  }
  if (st == BL_STYLE_POINTS)
    fprintf(f, "with points pt %d ps 0.9", 1 + s % 13);
  else if (pts) {
    int every = se->n > 24 ? se->n / 12 : 1; /* about a dozen symbols per curve, staggered */
    fprintf(f, "with linespoints pt %d ps 0.9 pi %d", 1 + s % 13, every);
  } else
    fputs("with lines", f);
  if (st != BL_STYLE_POINTS) fprintf(f, " lw 1.5 dt %d", dash);
  fprintf(f, " lc rgb '%s'", COLOURS[s % BL_PLOT_COLOURS]);
}

/* terminal: the complete "set terminal ..." line; output_idx: string index
 * of the output file name or 0 for stdout. */
static char *build_script(const bl_plot *p, const char *terminal, const char *outname,
                          size_t *len) {
  int png = strstr(terminal, "dumb") == NULL;
  strtab t = {.n = 0};
  int i_title = p->title ? str_add(&t, p->title) : 0;
  int i_x = p->xlabel ? str_add(&t, p->xlabel) : 0;
  int i_y = p->ylabel ? str_add(&t, p->ylabel) : 0;
  int i_out = outname ? str_add(&t, outname) : 0;
  int i_x2 = p->x2_factor > 0 && p->x2label ? str_add(&t, p->x2label) : 0;
  int i_h = p->has_hline ? str_add(&t, p->hline_label ? p->hline_label : "") : 0;
  int i_ser[64] = {0}, i_vm[64] = {0}, i_mk[16] = {0};
  int nmk = p->nmarks < 16 ? p->nmarks : 16;
  for (int k = 0; k < nmk; k++) i_mk[k] = p->mark_labels && p->mark_labels[k] ? str_add(&t, p->mark_labels[k]) : 0;
  int nser = p->nseries < 64 ? p->nseries : 64;
  int nvm = p->nvmarks < 64 ? p->nvmarks : 64;
  for (int s = 0; s < nser; s++) i_ser[s] = str_add(&t, p->series[s].label);
  for (int v = 0; v < nvm; v++)
    i_vm[v] = p->vmark_labels && p->vmark_labels[v] ? str_add(&t, p->vmark_labels[v]) : 0;
  double xmin, xmax, ymax;
  int nonneg = range_of(p, &xmin, &xmax, &ymax);
  /* the markers' legend entry, when a marker is inside the plotted range */
  int vm_in = 0;
  for (int v = 0; v < nvm && isfinite(xmin) && xmax > xmin; v++) vm_in += p->vmarks[v] >= xmin && p->vmarks[v] <= xmax;
  int i_vk = p->vmark_key && vm_in > 0 ? str_add(&t, p->vmark_key) : 0;
  char eod[32];
  choose_eod(&t, eod, sizeof eod);

  char *buf = NULL;
  FILE *f = open_memstream(&buf, len);
  if (!f) return NULL;
  fprintf(f, "$S << %s\n", eod);
  for (int i = 0; i < t.n; i++) put_line(f, t.s[i]);
  fprintf(f, "%s\n", eod);
  for (int s = 0; s < nser; s++) {
    const bl_series *se = &p->series[s];
    fprintf(f, "$D%d << %s\n", s, eod);
    for (int i = 0; i < se->n; i++) {
      double x = se->x[i], y = se->y[i];
      int band = se->ylo && se->yhi;
      if (!isfinite(x) || !isfinite(y) || (band && (!isfinite(se->ylo[i]) || !isfinite(se->yhi[i])))) {
        fputc('\n', f); /* a gap, never a NaN point */
        continue;
      }
      if (band) fprintf(f, "%.17g %.17g %.17g %.17g\n", x, y, se->ylo[i], se->yhi[i]);
      else fprintf(f, "%.17g %.17g\n", x, y);
    }
    fprintf(f, "%s\n", eod);
  }
  fprintf(f, "%s\n", terminal);
  if (i_out) fprintf(f, "set output $S[%d]\n", i_out);
  /* text: the title one row up, off the row of the y label (below) */
  if (i_title) fprintf(f, "set title $S[%d]%s\n", i_title, png || !i_y ? "" : " offset 0,1");
  if (i_x) fprintf(f, "set xlabel $S[%d]\n", i_x);
  /* the dumb terminal cannot turn a y label: it goes above the axis, at
   * the left of the title row */
  if (i_y && png) fprintf(f, "set ylabel $S[%d]\n", i_y);
  if (i_y && !png) fprintf(f, "set label $S[%d] at screen 0, graph 1 left offset character 0, 1\n", i_y);
  fputs("set grid\n", f);
  switch (p->key) {
    case BL_KEY_BELOW_COLUMNS: fputs("set key outside below horizontal Left reverse\n", f); break;
    case BL_KEY_RIGHT: fputs("set key outside right top vertical Left reverse\n", f); break;
    case BL_KEY_INSIDE: fputs("set key inside right top vertical Left reverse opaque box\n", f); break;
    case BL_KEY_NONE: fputs("unset key\n", f); break;
    default: fputs("set key outside below vertical Left reverse\n", f); break;
  }
  if (png && (p->key == BL_KEY_BELOW || p->key == BL_KEY_BELOW_COLUMNS)) {
    /* room under the x label for the legend, which gnuplot would
     * otherwise draw over it */
    int entries = nser + (p->has_hline ? 1 : 0) + (i_vk ? 1 : 0);
    int rows = entries;
    if (p->key == BL_KEY_BELOW_COLUMNS) {
      /* two columns when two of the widest entries fit side by side (sans
       * 10: about 7 px a character, 80 px of line sample and gap) */
      size_t wide = p->has_hline && p->hline_label ? strlen(p->hline_label) : 0;
      for (int s = 0; s < nser; s++)
        if (p->series[s].label && strlen(p->series[s].label) > wide) wide = strlen(p->series[s].label);
      if (i_vk && strlen(p->vmark_key) > wide) wide = strlen(p->vmark_key);
      int width = p->width > 0 ? p->width : 1000;
      if (2 * (7 * (double)wide + 80) < width) rows = (entries + 1) / 2;
    }
    if (p->key == BL_KEY_BELOW_COLUMNS) fprintf(f, "set key maxrows %d\n", rows);
    fprintf(f, "set bmargin %d\n", (rows < 30 ? rows : 30) + 4);
  }
  if (p->x2_factor > 0 && isfinite(p->x2_factor)) {
    fprintf(f, "set xtics nomirror\nset x2tics\nset link x2 via x*%.17g inverse x/%.17g\n", p->x2_factor,
            p->x2_factor);
    if (i_x2) fprintf(f, "set x2label $S[%d]\n", i_x2);
  }
  double top = ymax;
  if (p->has_hline && isfinite(p->hline) && p->hline > top) top = p->hline;
  if (p->has_yrange && isfinite(p->ymin) && isfinite(p->ymax) && p->ymax > p->ymin) {
    fprintf(f, "set yrange [%.17g:%.17g]\n", p->ymin, p->ymax); /* the caller's */
  } else if (nonneg && top > 0 && ((p->has_hline && isfinite(p->hline) && p->hline > 0) || nmk > 0 || vm_in > 0)) {
    /* keep a limit line off the top border, where it would be invisible,
     * and a marked peak below the markers' labels in the top row */
    fprintf(f, "set yrange [0:%.17g]\n", (nmk > 0 || vm_in > 0 ? 1.18 : 1.1) * top);
  } else if (nonneg) {
    fputs("set yrange [0:*]\n", f); /* peaks and magnitudes start at zero */
  }
  if (isfinite(xmin) && xmax > xmin) {
    fprintf(f, "set xrange [%.17g:%.17g]\n", xmin, xmax);
    for (int v = 0; v < nvm; v++) {
      double x = p->vmarks[v];
      if (!(x >= xmin && x <= xmax)) continue; /* arrows are not clipped */
      /* 0.98: the dumb terminal rounds a line to graph 1 onto the row above */
      fprintf(f, "set arrow from %.17g, graph 0 to %.17g, graph 0.98 nohead dt 3 lc rgb 'gray40'\n",
              x, x);
      /* the text beside the line, on its left near the right border */
      int left = x > xmin + 0.8 * (xmax - xmin);
      if (i_vm[v])
        fprintf(f, "set label $S[%d] at %.17g, graph %s %s font ',8'%s\n", i_vm[v], x, png ? "0.96" : "1",
                left ? (png ? "right offset character -1,0" : "right offset character -1,-1")
                     : (png ? "left offset character 2,0" : "left offset character 2,-1"),
                png ? "" : " front"); /* text: the first row inside the frame, over its tic marks */
    }
  }
  for (int k = 0; k < nmk; k++) {
    if (!isfinite(p->mark_x[k]) || !isfinite(p->mark_y[k])) continue;
    /* the text on the side with room: left of a point in the right half */
    int right = isfinite(xmin) && xmax > xmin && p->mark_x[k] > 0.5 * (xmin + xmax);
    if (i_mk[k])
      fprintf(f, "set label $S[%d] at %.17g, %.17g %s point pt 7 ps 1.2 offset character %d,0.6 front\n", i_mk[k],
              p->mark_x[k], p->mark_y[k], right ? "right" : "left", right ? -1 : 1);
    else
      fprintf(f, "set label '' at %.17g, %.17g point pt 7 ps 1.2 front\n", p->mark_x[k], p->mark_y[k]);
  }
  fputs("plot ", f);
  int first = 1;
  for (int s = 0; s < nser; s++) {
    const bl_series *se = &p->series[s];
    if (se->ylo && se->yhi) {
      fprintf(f, "%s$D%d using 1:3:4 with filledcurves fs transparent solid 0.25 lc rgb '%s' notitle",
              first ? "" : ", ", s, COLOURS[s % BL_PLOT_COLOURS]);
      first = 0;
    }
    fprintf(f, "%s$D%d using 1:2 ", first ? "" : ", ", s);
    series_style(f, se, s, nser, png);
    fprintf(f, " title $S[%d]", i_ser[s]);
    first = 0;
  }
  if (p->has_hline && isfinite(p->hline))
    fprintf(f, "%s%.17g with lines dt 2 lw 1.5 lc rgb 'red' title $S[%d]", first ? "" : ", ",
            p->hline, i_h);
  /* the markers' legend entry: a sample of their dotted grey line; in text
   * the '|' the dumb terminal draws them with */
  if (i_vk && png) fprintf(f, "%sNaN with lines dt 3 lc rgb 'gray40' title $S[%d]", first ? "" : ", ", i_vk);
  else if (i_vk) fprintf(f, "%sNaN with points pt '|' title $S[%d]", first ? "" : ", ", i_vk);
  fputs("\n", f);
  if (i_out) fputs("unset output\n", f);
  if (fclose(f) != 0) {
    free(buf);
    return NULL;
  }
  return buf;
}

/* ---- running gnuplot ----------------------------------------------------- */

/* Feed script to gnuplot; its stdout goes to out (NUL-terminated, truncated
 * to outlen) or is inherited when out is NULL.  Returns 0 or fills err with
 * gnuplot's last error line. */
static int run_gnuplot(const char *script, size_t slen, char *out, size_t outlen, bl_error *err) {
  int pin[2], pout[2] = {-1, -1}, perr[2];
  if (pipe2(pin, O_CLOEXEC) != 0)
    return bl_error_set(err, BL_EIO, "gnuplot: pipe: %s", strerror(errno));
  if (pipe2(perr, O_CLOEXEC) != 0) {
    close(pin[0]); close(pin[1]);
    return bl_error_set(err, BL_EIO, "gnuplot: pipe: %s", strerror(errno));
  }
  if (out && pipe2(pout, O_CLOEXEC) != 0) {
    close(pin[0]); close(pin[1]); close(perr[0]); close(perr[1]);
    return bl_error_set(err, BL_EIO, "gnuplot: pipe: %s", strerror(errno));
  }
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) {
    int e = errno;
    close(pin[0]); close(pin[1]); close(perr[0]); close(perr[1]);
    if (out) { close(pout[0]); close(pout[1]); }
    return bl_error_set(err, BL_EIO, "gnuplot: fork: %s", strerror(e));
  }
  if (pid == 0) {
    dup2(pin[0], 0);
    if (out) dup2(pout[1], 1);
    dup2(perr[1], 2);
    signal(SIGPIPE, SIG_DFL);
    char *argv[] = {"gnuplot", NULL};
    execvp("gnuplot", argv);
    _exit(127);
  }
  close(pin[0]);
  close(perr[1]);
  if (out) close(pout[1]);

  /* gnuplot may die before reading everything: no SIGPIPE for us */
  struct sigaction ign = {.sa_handler = SIG_IGN}, old;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, &old);

  char ebuf[1024];
  size_t elen = 0, olen = 0, sent = 0;
  int fin = pin[1], fout = out ? pout[0] : -1, ferr = perr[0];
  fcntl(fin, F_SETFL, O_NONBLOCK);
  if (slen == 0) { close(fin); fin = -1; }
  int cancelled = 0;
  while (fin >= 0 || fout >= 0 || ferr >= 0) {
    if (plot_cancel && *plot_cancel) { /* Ctrl-C: no waiting for a slow render */
      kill(pid, SIGKILL);
      cancelled = 1;
      break;
    }
    struct pollfd pf[3];
    int np = 0, ii = -1, io = -1, ie = -1;
    if (fin >= 0) { pf[np] = (struct pollfd){fin, POLLOUT, 0}; ii = np++; }
    if (fout >= 0) { pf[np] = (struct pollfd){fout, POLLIN, 0}; io = np++; }
    if (ferr >= 0) { pf[np] = (struct pollfd){ferr, POLLIN, 0}; ie = np++; }
    if (poll(pf, (nfds_t)np, plot_cancel ? 100 : -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (ii >= 0 && pf[ii].revents) {
      ssize_t k = write(fin, script + sent, slen - sent);
      if (k > 0) sent += (size_t)k;
      if ((k < 0 && errno != EAGAIN && errno != EINTR) || sent >= slen) { close(fin); fin = -1; }
    }
    if (io >= 0 && pf[io].revents) {
      char tmp[4096];
      ssize_t k = read(fout, tmp, sizeof tmp);
      if (k <= 0 && !(k < 0 && errno == EINTR)) { close(fout); fout = -1; }
      else if (k > 0 && outlen > 0) {
        size_t room = outlen - 1 - olen;
        size_t c = (size_t)k < room ? (size_t)k : room;
        memcpy(out + olen, tmp, c);
        olen += c;
      }
    }
    if (ie >= 0 && pf[ie].revents) {
      char tmp[4096];
      ssize_t k = read(ferr, tmp, sizeof tmp);
      if (k <= 0 && !(k < 0 && errno == EINTR)) { close(ferr); ferr = -1; }
      else if (k > 0) {
        size_t room = sizeof ebuf - 1 - elen;
        size_t c = (size_t)k < room ? (size_t)k : room;
        memcpy(ebuf + elen, tmp, c);
        elen += c;
      }
    }
  }
  if (fin >= 0) close(fin);
  if (fout >= 0) close(fout);
  if (ferr >= 0) close(ferr);
  sigaction(SIGPIPE, &old, NULL);
  if (out && outlen > 0) out[olen] = '\0';
  ebuf[elen] = '\0';

  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (cancelled) return bl_error_set(err, BL_ECANCEL, "plot cancelled (interrupted)");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && elen == 0)
    return bl_error_set(err, BL_EIO, "gnuplot could not be started (is gnuplot-nox installed?)");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    /* the last non-empty line of gnuplot's complaint names the problem */
    char *msg = ebuf;
    while (*msg == '\n' || *msg == ' ') msg++;
    size_t n = strlen(msg);
    while (n > 0 && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) msg[--n] = '\0';
    char *nl = strrchr(msg, '\n');
    return bl_error_set(err, BL_EIO, "gnuplot failed: %s", *msg ? (nl ? nl + 1 : msg) : "no message");
  }
  return 0;
}

static int check_plot(const bl_plot *p, bl_error *err) {
  if (!p || p->nseries <= 0 || !p->series)
    return bl_error_set(err, BL_EINVAL, "plot: nothing to plot (no series)");
  if (p->nseries > 64) return bl_error_set(err, BL_EINVAL, "plot: %d series (at most 64)", p->nseries);
  if (p->nvmarks > 64)
    return bl_error_set(err, BL_EINVAL, "plot: %d vertical markers (at most 64)", p->nvmarks);
  if (!bl_gnuplot_available())
    return bl_error_set(err, BL_EIO, "gnuplot not found on PATH (install gnuplot-nox); no plot drawn");
  return 0;
}

int bl_plot_png(const bl_plot *p, const char *path, bl_error *err) {
  int rc = check_plot(p, err);
  if (rc) return rc;
  if ((rc = bl_check_writable(path, err))) return rc;
  /* the name travels as one data-block line: a control character would be
   * replaced there and gnuplot would write somewhere else */
  for (const unsigned char *c = (const unsigned char *)path; *c; c++)
    if (*c < 0x20 || *c == 0x7f)
      return bl_error_set(err, BL_EINVAL, "cannot write '%s': the file name contains a control character",
                          path);
  /* gnuplot writes a regular file next to the final one (the file a symbolic
   * link names), or in $TMPDIR when the output is a device or FIFO */
  char tmp[4096], real[PATH_MAX], spool[PATH_MAX];
  const char *base = real;
  struct stat tst;
  bl_afile_resolve(path, real, sizeof real);
  if (bl_afile_is_stdout(path) || (stat(path, &tst) == 0 && !S_ISREG(tst.st_mode))) {
    const char *td = getenv("TMPDIR");
    snprintf(spool, sizeof spool, "%s/ballast-plot.png", td && *td ? td : "/tmp");
    base = spool;
  }
  if (bl_afile_tmpname(base, tmp, sizeof tmp) != 0)
    return bl_error_set(err, BL_EIO, "cannot write '%s': file name too long", path);
  char term[160];
  snprintf(term, sizeof term, "set terminal pngcairo size %d,%d noenhanced font 'sans,10'",
           p->width > 0 ? p->width : 1000, p->height > 0 ? p->height : 600);
  size_t len = 0;
  char *script = build_script(p, term, tmp, &len);
  if (!script) return bl_error_set(err, BL_ENOMEM, "plot: out of memory");
  rc = run_gnuplot(script, len, NULL, 0, err);
  free(script);
  /* gnuplot exits 0 when its write fails (a full disk, ulimit -f): only a
   * complete PNG replaces the old file */
  struct stat st;
  if (!rc && (stat(tmp, &st) != 0 || st.st_size == 0))
    rc = bl_error_set(err, BL_EIO, "gnuplot wrote no image for '%s'", path);
  else if (!rc && !bl_png_complete(tmp))
    rc = bl_error_set(err, BL_EIO, "cannot write '%s': gnuplot wrote an incomplete image (%lld bytes; disk full "
                      "or file size limit?); the old file is left as it was", path, (long long)st.st_size);
  if (rc) {
    unlink(tmp);
    return rc;
  }
  return bl_afile_install(tmp, path, err); /* symlinks followed, devices and FIFOs in place */
}

int bl_plot_dumb(const bl_plot *p, char *buf, size_t len, bl_error *err) {
  int rc = check_plot(p, err);
  if (rc) return rc;
  int w = p->width, h = p->height;
  if (w <= 0 || h <= 0) {
    struct winsize ws;
    if (!buf && isatty(1) && ioctl(1, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20 && ws.ws_row > 8) {
      w = ws.ws_col;
      h = ws.ws_row - 1; /* keep the prompt line */
    } else {
      w = 100;
      h = 30;
    }
  }
  char term[120];
  snprintf(term, sizeof term, "set terminal dumb size %d,%d noenhanced nofeed", w, h);
  size_t slen = 0;
  char *script = build_script(p, term, NULL, &slen);
  if (!script) return bl_error_set(err, BL_ENOMEM, "plot: out of memory");
  /* always captured: gnuplot's dumb terminal starts every page with a form
   * feed (even with nofeed), which a pipe or a file should not receive */
  size_t cap = buf ? len : (size_t)1 << 20;
  char *out = buf ? buf : malloc(cap);
  if (!out || cap == 0) {
    free(script);
    if (!buf) free(out);
    return cap == 0 ? 0 : bl_error_set(err, BL_ENOMEM, "plot: out of memory");
  }
  out[0] = '\0';
  rc = run_gnuplot(script, slen, out, cap, err);
  free(script);
  char *keep = out;
  for (const char *r = out; *r; r++)
    if (*r != '\f') *keep++ = *r;
  *keep = '\0';
  if (!buf) {
    if (!rc) {
      fputs(out, stdout);
      size_t n = strlen(out);
      if (n && out[n - 1] != '\n') fputc('\n', stdout); /* what follows starts on its own line */
    }
    free(out);
  }
  return rc;
}

/* For gnuplot_session.c (the workbench's long-lived gnuplot): the script
 * bl_plot_dumb would send, with the same escaping. */
char *bl_gnuplot_script(const bl_plot *p, const char *terminal, size_t *len) {
  return build_script(p, terminal, NULL, len);
}
