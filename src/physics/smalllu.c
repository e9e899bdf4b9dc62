/* smalllu.c - see smalllu.h. */
#include <math.h>
#include <stddef.h>
#include "smalllu.h"

int bl_lu_factor(int n, double *A, int *piv) { return bl_lu_factor_inl(n, A, piv); }

void bl_lu_solve(int n, const double *A, const int *piv, double *b) { bl_lu_solve_inl(n, A, piv, b); }

void bl_lu_solve_many(int n, const double *A, const int *piv, double *B, int nrhs) {
  for (int r = 0; r < nrhs; r++) bl_lu_solve(n, A, piv, B + (size_t)r * n);
}
