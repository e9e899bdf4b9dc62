/* smalllu.h - internal: LU with partial pivoting for the small dense
 * systems solved at every time step (car blocks n <= 8, the Schur block of
 * the bridge modes, the Woodbury capacitance).  At these sizes LAPACK's
 * call and NaN-check overhead exceeds the arithmetic (measured in
 * share/doc/performance.md); larger and set-up-time solves use LAPACKE. */
#ifndef BALLAST_SMALLLU_H
#define BALLAST_SMALLLU_H

#include <math.h>

/* A is n x n row-major, overwritten by its LU factors; returns 0, or -1 if singular. */
int bl_lu_factor(int n, double *A, int *piv);
/* Solve with the factors (b overwritten by x). */
void bl_lu_solve(int n, const double *A, const int *piv, double *b);

/* The same two as inline bodies, for hot loops where n is a compile-time
 * constant (the loops are then unrolled); bl_lu_factor/bl_lu_solve call them. */
static inline __attribute__((always_inline)) int bl_lu_factor_inl(const int n, double *A, int *piv) {
  for (int k = 0; k < n; k++) {
    int p = k;
    double amax = fabs(A[k * n + k]);
    for (int i = k + 1; i < n; i++)
      if (fabs(A[i * n + k]) > amax) amax = fabs(A[i * n + k]), p = i;
    piv[k] = p;
    if (amax == 0 || !isfinite(amax)) return -1;
    if (p != k)
      for (int j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
    double inv = 1.0 / A[k * n + k];
    for (int i = k + 1; i < n; i++) {
      double l = A[i * n + k] * inv;
      A[i * n + k] = l;
      for (int j = k + 1; j < n; j++) A[i * n + j] -= l * A[k * n + j];
    }
  }
  return 0;
}

static inline __attribute__((always_inline)) void bl_lu_solve_inl(const int n, const double *A, const int *piv,
                                                                 double *b) {
  for (int k = 0; k < n; k++) {
    int p = piv[k];
    double t = b[k];
    b[k] = b[p];
    b[p] = t;
  }
  for (int i = 1; i < n; i++) {
    double s = b[i];
    for (int j = 0; j < i; j++) s -= A[i * n + j] * b[j];
    b[i] = s;
  }
  for (int i = n - 1; i >= 0; i--) {
    double s = b[i];
    for (int j = i + 1; j < n; j++) s -= A[i * n + j] * b[j];
    b[i] = s / A[i * n + i];
  }
}
/* nrhs right-hand sides stored as rows of B (each of length n). */
void bl_lu_solve_many(int n, const double *A, const int *piv, double *B, int nrhs);

#endif
