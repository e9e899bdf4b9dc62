/* cmd_run.c - `ballast run SCRIPT.lua [ARGS...]`: a Lua study script with
 * the ballast module; ARGS reach the script as ballast.args and arg. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli_common.h"
#include "commands.h"

static const cli_opt run_opts[] = {{NULL, NULL, NULL, 0}};
static const cli_cmd run_cmd = {
    "run", "SCRIPT.lua [ARGS...]",
    "Run a Lua 5.4 study script with the ballast module (models, solvers, spectra).",
    "Every argument after SCRIPT.lua is passed to the script (ballast.args, arg[1..]);\n"
    "options after the script name are the script's, not ballast's.  Scripts shipped\n"
    "with ballast are in share/ballast/studies/*.lua; the API is described in share/doc/.",
    run_opts, 1, 1};

int bl_cmd_run(int argc, char **argv) {
  /* only options before the script are ours */
  int k = 1;
  if (k < argc && (strcmp(argv[k], "--help") == 0 || strcmp(argv[k], "-h") == 0)) {
    cli_print_help(&run_cmd);
    return 0;
  }
  if (k < argc && strcmp(argv[k], "--") == 0) k++;
  if (k >= argc) return cli_usage("run: missing SCRIPT.lua (usage: ballast run SCRIPT.lua [ARGS...])");
  if (argv[k][0] == '-' && argv[k][1] != '\0')
    return cli_usage("run: unknown option '%s' (see 'ballast run --help')", argv[k]);
  const char *script = argv[k];
  if (access(script, R_OK) != 0)
    return cli_usage("run: cannot read script '%s': %s", script, strerror(errno));
  bl_plugins *p = NULL;
  bl_error err;
  bl_error_clear(&err);
  if (bl_plugins_load(&p, &err) != 0) return cli_fail(&err);
  int rc = bl_lua_run_script(p, script, argc - k - 1, argv + k + 1, &err);
  if (rc != 0) rc = cli_fail(&err); /* a script that fails is a runtime failure (1) */
  bl_plugins_free(p);
  return rc;
}
