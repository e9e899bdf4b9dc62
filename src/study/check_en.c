/* check_en.c - the dynamic factors, pre-check and edition of the EN 1991-2
 * check (check_en.h): the rules of en1991_factors.c and en1991_precheck.c
 * applied to the checked bridge. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "ballast/check_en.h"
#include "ballast/en1991_factors.h"

int bl_check_en_validate(const bl_check_en_opts *o, bl_error *err) {
  if (o->edition != 0 && o->edition != BL_EN_EDITION_2003 && o->edition != BL_EN_EDITION_2023)
    return bl_error_set(err, BL_EINVAL, "edition %d is not allowed (2003 or 2023: EN 1991-2:2003 or EN 1991-2:2023)",
                        o->edition);
  if (o->alpha != 0 && !(o->alpha >= 0.75 && o->alpha <= 1.46))
    return bl_error_set(err, BL_EINVAL, "alpha = %g is not allowed (classification factor of EN 1991-2 6.3.2(3): "
                        "0.75 .. 1.46)", o->alpha);
  if (o->comfort_bv != 0 && o->comfort_bv != 1.0 && o->comfort_bv != 1.3 && o->comfort_bv != 2.0)
    return bl_error_set(err, BL_EINVAL, "comfort b_v = %g m/s^2 is not allowed (EN 1990 Table A2.9: 1.0 very good, "
                        "1.3 good or 2.0 acceptable)", o->comfort_bv);
  return 0;
}

int bl_check_en_factors(double L, double n0, double line_kmh, double v_min, const bl_check_en_opts *o,
                        bl_check_en *e, bl_error *err) {
  memset(e, 0, sizeof *e);
  int rc = bl_check_en_validate(o, err);
  if (rc) return rc;
  e->edition = o->edition ? o->edition : BL_EN_EDITION_2003;
  /* Table 6.2: one simply supported span, L_Phi = L */
  if ((rc = bl_en_determinant_length(&L, 1, &e->L_phi, err))) return rc;
  e->Phi2 = bl_en_phi2(e->L_phi), e->Phi3 = bl_en_phi3(e->L_phi);
  if ((rc = bl_en_phi_pp(e->L_phi, n0, v_min, &e->phi_pp, err))) return rc;
  e->phi_pp_factor = 1.0 + 0.5 * e->phi_pp;
  if ((rc = bl_en_precheck_run(line_kmh, L, n0, NAN, 0, &e->precheck, err))) return rc;
  e->precheck_done = 1;
  if (e->edition == BL_EN_EDITION_2023)
    snprintf(e->note, sizeof e->note,
             "edition 2023 asked: the railway rules of EN 1991-2:2023 (Section 8: Table 8.6 damping with L = L_Phi, "
             "HSLM-A in Figure 8.12/Table 8.4, 1 + phi''/2 on accelerations, 8.4.6.5) could not be confirmed from a "
             "public source, so the EN 1991-2:2003 rules are applied and cited");
  return 0;
}
