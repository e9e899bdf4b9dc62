/* main.c - the `ballast` program: dispatch to the subcommands.
 * No arguments: the TUI on a terminal, otherwise the default job (the
 * paper-application spectrum with Approach 2 as a text plot). */
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "ballast/ballast.h"
#include "cli_common.h"
#include "commands.h"
#ifdef BALLAST_MPI
#include "mpi_api.h"
#endif

typedef struct command {
  const char *name;
  int (*fn)(int argc, char **argv);
  const char *summary;
} command;

static const command commands[] = {
    {"info", bl_cmd_info, "frequencies, soil, rail and resonance speeds of a model (--json)"},
    {"history", bl_cmd_history, "time histories of one crossing at points on the bridge"},
    {"spectrum", bl_cmd_spectrum, "response spectrum over train speed (CSV, JSON, PNG, text plot)"},
    {"check", bl_cmd_check, "EN 1991-2 dynamic check for a line speed: HSLM-A envelope, PASS/FAIL"},
    {"modes", bl_cmd_modes, "coupled track-bridge frequencies and damping, kx stiffening table"},
    {"converge", bl_cmd_converge, "peaks for Nr = 25..200 and dt, dt/2 at one speed"},
    {"verify", bl_cmd_verify, "compare the approaches with the FE reference"},
    {"plugins", bl_cmd_plugins, "list the plugins found (trains, PSDs, studies) and failures"},
    {"run", bl_cmd_run, "run a Lua study script: ballast run SCRIPT.lua [ARGS...]"},
    {"bench", bl_cmd_bench, "time the set-up and one crossing of a model (for scripts/bench.sh)"},
    {"tui", bl_cmd_tui, "the interactive terminal workbench: ballast tui [MODEL]"},
    {NULL, NULL, NULL}};

static void usage(FILE *f) {
  fprintf(f,
          "Usage: ballast [COMMAND [ARGS...]]\n"
          "Dynamics of ballasted railway bridges under high-speed trains with longitudinal\n"
          "track-bridge interaction (Koenig & Adam 2024, Acta Mech 235:1395-1418).\n\n"
          "Commands:\n");
  for (const command *c = commands; c->name; c++) fprintf(f, "  %-10s %s\n", c->name, c->summary);
  fprintf(f,
          "\nWithout a command: the TUI on a terminal, otherwise the paper-application\n"
          "spectrum (Approach 2) as a text plot on stdout.\n"
          "MODEL is a preset (paper-verification, paper-application, paper-full) or a\n"
          "path to a Lua model file.  'ballast COMMAND --help' lists every option.\n"
          "  --help       this help        --version    the version\n"
          "Exit status: 0 ok, 1 failure, 2 usage error, 130 interrupted (results so far\n"
          "written).  Manual: man ballast; docs in share/doc/.\n");
}

static int dispatch(int argc, char **argv) {
  if (argc < 2) {
    if (isatty(0) && isatty(1)) return bl_cmd_tui(1, (char *[]){"tui", NULL});
    return bl_cmd_default();
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
    if (strcmp(cmd, "help") == 0 && argc > 2) {
      for (const command *c = commands; c->name; c++)
        if (strcmp(c->name, argv[2]) == 0) return c->fn(2, (char *[]){argv[2], "--help", NULL});
      return cli_usage("help: unknown command '%s' (see 'ballast --help')", argv[2]);
    }
    usage(stdout);
    return 0;
  }
  if (strcmp(cmd, "--version") == 0 || strcmp(cmd, "-V") == 0) {
    printf("ballast %s\n", BALLAST_VERSION);
    return 0;
  }
  for (const command *c = commands; c->name; c++)
    if (strcmp(c->name, cmd) == 0) return c->fn(argc - 1, argv + 1);
  /* cli_usage escapes ESC, CR and newlines of the argument */
  if (cmd[0] == '-') return cli_usage("unknown option '%s' (see 'ballast --help')", cmd);
  return cli_usage("unknown command '%s' (see 'ballast --help')", cmd);
}

/* OpenBLAS threads only oversubscribe the cores here: every matrix the solvers
 * factor is small or banded, and speeds already run in parallel (OpenMP). */
void openblas_set_num_threads(int);

/* Numbers are parsed and printed with a decimal point on this thread
 * whatever the process locale becomes; static, so that the
 * object stays reachable. */
static locale_t c_numeric;

int main(int argc, char **argv) {
  openblas_set_num_threads(1);
  /* A file size limit (ulimit -f) must not kill a writer silently and leave
   * its temporary file: with SIGXFSZ ignored, the write fails with EFBIG,
   * the temporary file is removed and the message names the file.  gnuplot
   * inherits the ignored signal, and its truncated PNG is refused.  A broken pipe (`ballast ... --csv - | head`) ends the program
   * quietly, as it does any filter: SIGPIPE has its default action even
   * when the caller ignored it. */
  signal(SIGXFSZ, SIG_IGN);
  signal(SIGPIPE, SIG_DFL);
  if ((c_numeric = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0)) != (locale_t)0) uselocale(c_numeric);
#ifdef BALLAST_MPI
  bl_mpi_init(&argc, &argv);
#endif
  cli_args_note(argc, argv);
  int status = dispatch(argc, argv);
  fflush(stdout);
#ifdef BALLAST_MPI
  bl_mpi_finalize();
#endif
  return status;
}
