/* check_design_output.h - the EN 1991-2 steps of the check (check_en.h) in
 * the check's outputs: lines for the stdout table, the JSON keys
 * "edition", "factors", "precheck" (share/doc/check.md), and one report
 * section per step.  SI units; null where a value does not apply. */
#ifndef BALLAST_CHECK_DESIGN_OUTPUT_H
#define BALLAST_CHECK_DESIGN_OUTPUT_H

#include <stdio.h>
#include "ballast/check.h"
#include "ballast/output.h"

/* "# ..." comment lines for the table on stdout */
void bl_check_en_text(FILE *f, const bl_check_result *r);
/* the force keys of one train's JSON object (null for solvers 1/2) */
void bl_check_train_forces_json(bl_json *j, const bl_check_train *t);
/* the keys inside the open top-level object of the check's JSON */
void bl_check_en_json(bl_json *j, const bl_check_result *r);
/* Markdown sections of report.md (one per step) */
void bl_check_en_report(FILE *f, const bl_check_result *const *r, int n);

#endif
