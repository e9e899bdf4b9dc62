/* cmd_check_en.c - `ballast check` options of the EN 1991-2 steps (check_en.h). */
#include <string.h>
#include "cmd_check_en.h"

int cli_check_en_opts(const cli_args *a, bl_check_en_opts *o) {
  memset(o, 0, sizeof *o);
  const char *ed = cli_str(a, "edition");
  if (ed) {
    if (!strcmp(ed, "2003")) o->edition = BL_EN_EDITION_2003;
    else if (!strcmp(ed, "2023")) o->edition = BL_EN_EDITION_2023;
    else return cli_usage("--edition: '%s' is not allowed (2003 or 2023: EN 1991-2:2003 or EN 1991-2:2023)", ed);
  }
  const char *mb = cli_str(a, "mass-bounds");
  if (mb) {
    if (!strcmp(mb, "on")) o->mass_bounds_off = 0;
    else if (!strcmp(mb, "off")) o->mass_bounds_off = 1;
    else return cli_usage("--mass-bounds: '%s' is not allowed (on or off: the lower and upper bound of the "
                          "bridge mass, EN 1991-2 6.4.6.3.2)", mb);
  }
  int rc = cli_double(a, "alpha", "", &o->alpha);
  if (rc) return rc;
  if (cli_str(a, "alpha") && !(o->alpha >= 0.75 && o->alpha <= 1.46))
    return cli_usage("--alpha: %g is not allowed (the classification factor of LM71 and SW/0, EN 1991-2 6.3.2(3): "
                     "0.75 .. 1.46)", o->alpha);
  const char *cf = cli_str(a, "comfort");
  if (cf) {
    if (!strcmp(cf, "very-good")) o->comfort_bv = 1.0;
    else if (!strcmp(cf, "good")) o->comfort_bv = 1.3;
    else if (!strcmp(cf, "acceptable")) o->comfort_bv = 2.0;
    else return cli_usage("--comfort: '%s' is not allowed (very-good: b_v = 1.0 m/s^2, good: 1.3 m/s^2 or "
                          "acceptable: 2.0 m/s^2, EN 1990 Table A2.9)", cf);
  }
  const char *rf = cli_str(a, "refine");
  if (rf) {
    if (!strcmp(rf, "main")) o->refine = BL_CHECK_REFINE_MAIN;
    else if (!strcmp(rf, "all")) o->refine = BL_CHECK_REFINE_ALL;
    else if (!strcmp(rf, "off")) o->refine = BL_CHECK_REFINE_OFF;
    else return cli_usage("--refine: '%s' is not allowed (main, all or off: refine the speed of the local maxima "
                          "of max a and max w to 0.05 m/s)", rf);
  }
  return 0;
}
