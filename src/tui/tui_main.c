/* tui_main.c - bl_tui_main: terminal set-up, the event loop, and putting
 * the terminal back on every way out (normal quit, Ctrl-C, SIGINT,
 * SIGTERM, SIGHUP, a crash signal, exit()). */
#include <curses.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <term.h>
#include <termios.h>
#include <unistd.h>
#include "ballast_lua.h"
#include "tui.h"
#include "tui_app.h"
#include "tui_input.h"
#include "tui_render.h"

static volatile sig_atomic_t g_signal;
static volatile sig_atomic_t g_curses_on;
static struct termios g_tio;
static int g_have_tio;
/* what a crash handler writes: leave the alternate screen, show the
 * cursor, reset attributes (copied from terminfo while it is safe) */
static char g_restore_seq[256];
static size_t g_restore_len;

static void append_cap(const char *name, const char *fallback) {
  char *s = tigetstr((char *)name);
  const char *v = s && s != (char *)-1 ? s : fallback;
  size_t n = strlen(v);
  if (g_restore_len + n < sizeof g_restore_seq) memcpy(g_restore_seq + g_restore_len, v, n), g_restore_len += n;
}

/* Async-signal-safe: only tcsetattr and write. */
static void restore_raw(void) {
  if (g_restore_len) {
    ssize_t k = write(STDOUT_FILENO, g_restore_seq, g_restore_len);
    (void)k;
  }
  if (g_have_tio) tcsetattr(STDIN_FILENO, TCSANOW, &g_tio);
}

static void on_crash(int sig) {
  if (g_curses_on) restore_raw();
  g_curses_on = 0;
  signal(sig, SIG_DFL);
  raise(sig);
}

static void on_stop(int sig) {
  if (g_signal) {
    /* a second SIGINT/SIGTERM/SIGHUP: whatever is still running (Lua that
     * ignores the interrupt, a slow set-up), end now with the terminal back */
    if (g_curses_on) restore_raw();
    g_curses_on = 0;
    signal(sig, SIG_DFL);
    raise(sig);
  }
  g_signal = sig;
  bl_lua_interrupt(1); /* a model file or plugin looping in Lua stops at once */
}

static void leave_curses(void) {
  if (!g_curses_on) return;
  g_curses_on = 0;
  endwin();
  if (g_have_tio) tcsetattr(STDIN_FILENO, TCSANOW, &g_tio);
}

static void at_exit(void) { leave_curses(); }

static void install_handlers(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGHUP, &sa, NULL);
  sa.sa_handler = on_crash;
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGSEGV, &sa, NULL);
  sigaction(SIGBUS, &sa, NULL);
  sigaction(SIGFPE, &sa, NULL);
  sigaction(SIGILL, &sa, NULL);
  sigaction(SIGABRT, &sa, NULL);
}

static void enter_curses(void) {
  initscr();
  g_curses_on = 1;
  /* raw: Ctrl-C and Ctrl-Z arrive as keys (quit, undo); kill -INT still works */
  raw();
  noecho();
  nonl();
  keypad(stdscr, TRUE);
  set_escdelay(25);
  tui_render_init();
}

static void timing_log(tui_app *a) {
  if (!a->timing || !a->timing_pending || a->progress.running) return;
  double ms = (tui_now() - a->t_action) * 1e3;
  const tui_run *r = tui_runs_last(&a->runs);
  fprintf(a->timing, "%s key-to-redrawn-plot %.1f ms (start %.1f ms, worker %.1f ms, plot %.1f ms) run #%d %s%s\n",
          a->timing_what, ms, a->start_ms, a->run_ms, a->plot_ms, r ? r->id : 0, r ? r->solver : "",
          a->worker.cache_hits > a->timing_hits ? " solver reused" : "");
  a->timing_hits = a->worker.cache_hits;
  fflush(a->timing);
  a->timing_pending = 0;
}

/* Key to the first whole spectrum on screen: the coarse grid of a
 * progressive spectrum, or the finished one when it had a single stage. */
static void first_curve_log(tui_app *a) {
  if (!a->first_curve_pending || !(a->preview || !a->progress.running)) return;
  a->first_curve_pending = 0;
  a->t_first_curve = tui_now() - a->t_action;
  if (!a->timing) return;
  const tui_run *r = a->preview ? a->preview : tui_runs_last(&a->runs);
  fprintf(a->timing, "%s first-whole-curve %.1f ms (%d speeds, %s)\n", a->timing_what, a->t_first_curve * 1e3,
          r ? r->nrows : 0, r ? r->solver : "");
  fflush(a->timing);
}

/* A study writes to the terminal: leave curses while it runs. */
static void run_study(tui_app *a) {
  endwin();
  printf("\n== study %s\n", a->study_to_run);
  fflush(stdout);
  bl_error err;
  bl_error_clear(&err);
  int rc = tui_app_run_study(a, &err);
  if (rc)
    printf("\nstudy failed: %s\n", err.msg);
  else
    printf("\nstudy finished.\n");
  if (!g_signal) { /* after SIGTERM/SIGHUP nobody waits to press Enter */
    printf("Press Enter to return to the workbench.");
    fflush(stdout);
    int c;
    while (!g_signal && (c = getchar()) != EOF && c != '\n' && c != '\r') {}
  }
  a->study_to_run[0] = '\0';
  reset_prog_mode();
  refresh();
  tui_app_status(a, rc != 0, rc ? "study failed: %s" : "study finished%s", rc ? err.msg : "");
}

int bl_tui_main(const char *model) {
  setlocale(LC_ALL, "");
  /* the terminal's character set, but numbers always with a decimal point:
   * every parser and writer expects the C numeric locale */
  setlocale(LC_NUMERIC, "C");
  /* main() gave this thread a C locale of its own: back to the global one,
   * which now has the terminal's character set (scripts cannot change it:
   * os.setlocale only answers queries) */
  uselocale(LC_GLOBAL_LOCALE);
  if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
    fprintf(stderr, "ballast: the workbench needs a terminal on stdin and stdout\n");
    return 2;
  }
  static tui_app app; /* large: kept off the stack */
  bl_error err;
  bl_error_clear(&err);
  if (tui_app_init(&app, model, &err) != 0) {
    fprintf(stderr, "ballast: %s\n", err.msg);
    return err.code == BL_EINVAL ? 2 : 1;
  }
  if (tcgetattr(STDIN_FILENO, &g_tio) == 0) g_have_tio = 1;
  atexit(at_exit);
  enter_curses();
  g_restore_len = 0;
  append_cap("rmcup", "\033[?1049l");
  append_cap("cnorm", "\033[?25h");
  append_cap("sgr0", "\033[0m");
  install_handlers();

  int redraw = 1;
  while (!app.quit) {
    if (g_signal) {
      app.quit = 1;
      app.exit_status = 128 + g_signal;
      break;
    }
    if (tui_app_tick(&app)) redraw = 1;
    if (app.study_to_run[0]) run_study(&app), redraw = 1;
    if (redraw) {
      tui_render(&app);
      first_curve_log(&app);
      timing_log(&app);
      redraw = 0;
    }
    /* poll fast while a run is in flight so its result shows at once */
    timeout(app.progress.running ? 5 : 200);
    wint_t ch = 0;
    int kr = get_wch(&ch);
    if (kr == ERR) continue;
    if (kr == OK && ch == 3) { /* Ctrl-C */
      app.quit = 1;
      app.exit_status = 130;
      break;
    }
    tui_event ev = tui_input_event(app.mode, kr == KEY_CODE_YES, ch);
    if (ev.action == TUI_A_NONE) continue;
    if (ev.action == TUI_A_REDRAW) {
      clearok(curscr, TRUE);
      redraw = 1;
      continue;
    }
    int was_running = app.progress.running;
    double t = tui_now();
    tui_app_handle(&app, &ev);
    if (!was_running && app.progress.running) {
      app.t_action = t;
      app.timing_pending = 1;
      snprintf(app.timing_what, sizeof app.timing_what, "%s",
               ev.action == TUI_A_RUN_HISTORY ? "crossing" : ev.action == TUI_A_RUN_SPECTRUM ? "spectrum" : "sweep");
    }
    redraw = 1;
  }
  leave_curses();
  int status = app.exit_status;
  tui_app_free(&app);
  return status;
}
