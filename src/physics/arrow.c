/* arrow.c - arrowhead matrices [Q U; L D] (D diagonal): products and a
 * factorisation through the Schur complement on the dense border, which
 * costs O(nb^2 nd + nb^3) instead of O((nb+nd)^3); solves use the explicit
 * inverse of the nb x nb Schur block. */
#include <stdlib.h>
#include <string.h>
#include "engine.h"
#include "smalllu.h"

int bl_arrow_alloc(bl_arrow *a, int nb, int nd) {
  a->nb = nb, a->nd = nd;
  a->Q = calloc((size_t)nb * nb + 1, sizeof(double));
  a->U = calloc((size_t)nb * nd + 1, sizeof(double));
  a->L = calloc((size_t)nd * nb + 1, sizeof(double));
  a->D = calloc((size_t)nd + 1, sizeof(double));
  return (a->Q && a->U && a->L && a->D) ? 0 : -1;
}

void bl_arrow_free(bl_arrow *a) {
  free(a->Q), free(a->U), free(a->L), free(a->D);
  a->Q = a->U = a->L = a->D = NULL;
}

void bl_arrow_matvec(const bl_arrow *a, const double *x, double *y) {
  int nb = a->nb, nd = a->nd;
  const double *xd = x + nb;
  for (int i = 0; i < nb; i++) {
    double s = 0;
    const double *q = a->Q + (size_t)i * nb, *u = a->U + (size_t)i * nd;
    for (int j = 0; j < nb; j++) s += q[j] * x[j];
    for (int j = 0; j < nd; j++) s += u[j] * xd[j];
    y[i] = s;
  }
  for (int j = 0; j < nd; j++) {
    double s = a->D[j] * xd[j];
    const double *l = a->L + (size_t)j * nb;
    for (int i = 0; i < nb; i++) s += l[i] * x[i];
    y[nb + j] = s;
  }
}

/* a . b with four partial sums (independent additions) */
static inline double dot4(const double *a, const double *b, int n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int i = 0;
  for (; i + 3 < n; i += 4) s0 += a[i] * b[i], s1 += a[i + 1] * b[i + 1], s2 += a[i + 2] * b[i + 2], s3 += a[i + 3] * b[i + 3];
  for (; i < n; i++) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

void bl_arrow_matvec2(const bl_arrow *a, const double *x, const bl_arrow *b, const double *z, double *y) {
  int nb = a->nb, nd = a->nd;
  const double *xd = x + nb, *zd = z + nb;
  for (int i = 0; i < nb; i++) {
    const double *qa = a->Q + (size_t)i * nb, *ua = a->U + (size_t)i * nd;
    const double *qb = b->Q + (size_t)i * nb, *ub = b->U + (size_t)i * nd;
    y[i] = (dot4(qa, x, nb) + dot4(ua, xd, nd)) + (dot4(qb, z, nb) + dot4(ub, zd, nd));
  }
  for (int j = 0; j < nd; j++) {
    double s = a->D[j] * xd[j] + b->D[j] * zd[j];
    const double *la = a->L + (size_t)j * nb, *lb = b->L + (size_t)j * nb;
    for (int i = 0; i < nb; i++) s += la[i] * x[i] + lb[i] * z[i];
    y[nb + j] = s;
  }
}

void bl_arrow_combine(bl_arrow *dst, double a, const bl_arrow *A, double b, const bl_arrow *B, double c,
                      const bl_arrow *C) {
  size_t nb = (size_t)A->nb, nd = (size_t)A->nd;
  for (size_t i = 0; i < nb * nb; i++) dst->Q[i] = a * A->Q[i] + b * B->Q[i] + c * C->Q[i];
  for (size_t i = 0; i < nb * nd; i++) {
    dst->U[i] = a * A->U[i] + b * B->U[i] + c * C->U[i];
    dst->L[i] = a * A->L[i] + b * B->L[i] + c * C->L[i];
  }
  for (size_t i = 0; i < nd; i++) dst->D[i] = a * A->D[i] + b * B->D[i] + c * C->D[i];
}

int bl_arrow_lu_alloc(bl_arrow_lu *f, int nb, int nd) {
  f->nb = nb, f->nd = nd;
  f->S = calloc((size_t)nb * nb + 1, sizeof(double));
  f->ipiv = calloc((size_t)nb + 1, sizeof(int));
  f->Dinv = calloc((size_t)nd + 1, sizeof(double));
  f->tmp = calloc((size_t)nb + 1, sizeof(double));
  f->Sinv = calloc((size_t)nb * nb + 1, sizeof(double));
  f->UD = calloc((size_t)nb * nd + 1, sizeof(double));
  f->A = NULL;
  return (f->S && f->ipiv && f->Dinv && f->tmp && f->Sinv && f->UD) ? 0 : -1;
}

void bl_arrow_lu_free(bl_arrow_lu *f) {
  free(f->S), free(f->ipiv), free(f->Dinv), free(f->tmp), free(f->Sinv), free(f->UD);
  f->S = NULL, f->ipiv = NULL, f->Dinv = NULL, f->tmp = NULL, f->Sinv = NULL, f->UD = NULL;
}

int bl_arrow_factor(bl_arrow_lu *f, const bl_arrow *A) {
  int nb = A->nb, nd = A->nd;
  f->A = A;
  for (int j = 0; j < nd; j++) {
    if (A->D[j] == 0) return -1;
    f->Dinv[j] = 1.0 / A->D[j];
  }
  /* S = Q - U D^-1 L (row-major) */
  for (int i = 0; i < nb; i++)
    for (int k = 0; k < nb; k++) {
      double s = A->Q[(size_t)i * nb + k];
      const double *u = A->U + (size_t)i * nd;
      for (int j = 0; j < nd; j++) s -= u[j] * f->Dinv[j] * A->L[(size_t)j * nb + k];
      f->S[(size_t)i * nb + k] = s;
    }
  for (int i = 0; i < nb; i++)
    for (int j = 0; j < nd; j++) f->UD[(size_t)i * nd + j] = A->U[(size_t)i * nd + j] * f->Dinv[j];
  if (nb == 0) return 0;
  if (bl_lu_factor(nb, f->S, f->ipiv)) return -1;
  /* explicit inverse (columns of the identity, stored transposed): the
   * solves at every step become products without a dependency chain */
  for (int c = 0; c < nb; c++) {
    double *e = f->tmp;
    for (int i = 0; i < nb; i++) e[i] = i == c;
    bl_lu_solve(nb, f->S, f->ipiv, e);
    for (int i = 0; i < nb; i++) f->Sinv[(size_t)i * nb + c] = e[i];
  }
  return 0;
}

void bl_arrow_solve(const bl_arrow_lu *f, double *b) {
  const bl_arrow *A = f->A;
  int nb = A->nb, nd = A->nd;
  double *bd = b + nb, *t = f->tmp;
  for (int i = 0; i < nb; i++) t[i] = b[i] - dot4(f->UD + (size_t)i * nd, bd, nd);
  for (int i = 0; i < nb; i++) {
    const double *si = f->Sinv + (size_t)i * nb;
    double s = 0;
    for (int j = 0; j < nb; j++) s += si[j] * t[j];
    b[i] = s;
  }
  t = b;
  for (int j = 0; j < nd; j++) {
    double s = bd[j];
    const double *l = A->L + (size_t)j * nb;
    for (int i = 0; i < nb; i++) s -= l[i] * t[i];
    bd[j] = s * f->Dinv[j];
  }
}

