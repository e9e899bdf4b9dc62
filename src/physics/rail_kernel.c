/* rail_kernel.c - tables of the rail-mode sums of Approach 1 over axle
 * position (see rail_kernel.h for the identities, paper eqs. 24-28). */
#include <math.h>
#include <stdlib.h>
#include "rail_kernel.h"

enum { NODES_PER_MODE = 64, F_NODES_PER_MODE = 32 };

int bl_rail_kernel_build(bl_rail_kernel *k, const bl_structure *st, double k1, double x0, double cg, double cb) {
  int nb = st->nb, nd = st->nd;
  k->K = k->F = NULL;
  k->cg = cg, k->cb = cb, k->nb = nb, k->nd = nd, k->k1 = k1, k->x0 = x0;
  long nnode = (long)NODES_PER_MODE * nd + 1, fnode = (long)F_NODES_PER_MODE * nd + 1;
  if (nnode < 257) nnode = 257;
  if (fnode < 257) fnode = 257;
  if ((double)(nnode + fnode * nb) * 4 * sizeof(double) > 64.0 * 1024 * 1024) return -2;
  k->nnode = (int)nnode, k->fnode = (int)fnode;
  k->h = M_PI / (double)(nnode - 1), k->ih = 1.0 / k->h;
  k->fh = M_PI / (double)(fnode - 1), k->fih = 1.0 / k->fh;
  double *D = malloc(sizeof(double) * (size_t)nd), *C = malloc(sizeof(double) * (size_t)nb * nd);
  double *cs = malloc(sizeof(double) * 2 * (size_t)nd);
  k->K = malloc(sizeof(double) * 4 * (size_t)nnode);
  k->F = malloc(sizeof(double) * 4 * (size_t)nb * (size_t)fnode);
  if (!D || !C || !cs || !k->K || !k->F) {
    free(D), free(C), free(cs), bl_rail_kernel_free(k);
    return -1;
  }
  /* the diagonal and border of M + cg C + cb K as bl_arrow_combine forms them */
  for (int n = 0; n < nd; n++) D[n] = 1.0 * st->M.D[n] + cg * st->C.D[n] + cb * st->K.D[n];
  for (int i = 0; i < nb; i++)
    for (int n = 0; n < nd; n++) {
      size_t ix = (size_t)i * nd + n;
      C[ix] = (1.0 * st->M.U[ix] + cg * st->C.U[ix] + cb * st->K.U[ix]) / D[n];
    }
  for (int tab = 0; tab < 2; tab++) {
    long nn = tab == 0 ? nnode : fnode;
    double hh = tab == 0 ? k->h : k->fh;
    for (long j = 0; j < nn; j++) {
      double th = (double)j * hh, s1 = sin(th), c1 = cos(th);
      /* sin(n th), cos(n th) by the recurrence of the angle sum, re-seeded
       * from sin/cos every 16 modes to keep the rounding at 1e-15 */
      for (int n = 0; n < nd; n++) {
        double a = (n + 1) * th;
        if (n % 16 == 0) {
          cs[2 * n] = sin(a), cs[2 * n + 1] = cos(a);
        } else {
          double sp = cs[2 * n - 2], cp = cs[2 * n - 1];
          cs[2 * n] = sp * c1 + cp * s1, cs[2 * n + 1] = cp * c1 - sp * s1;
        }
      }
      if (tab == 0) {
        double k0 = 0, kd1 = 0, kd2 = 0, kd3 = 0;
        for (int n = 0; n < nd; n++) {
          double m = n + 1, s = cs[2 * n], c = cs[2 * n + 1], e = 0.5 / D[n];
          k0 += e * c, kd1 -= e * m * s, kd2 -= e * m * m * c, kd3 += e * m * m * m * s;
        }
        double *Kj = k->K + 4 * (size_t)j;
        Kj[0] = k0, Kj[1] = kd1, Kj[2] = kd2, Kj[3] = kd3;
        continue;
      }
      double *Fj = k->F + 4 * (size_t)nb * (size_t)j;
      for (int i = 0; i < nb; i++) {
        const double *ci = C + (size_t)i * nd;
        double f0 = 0, f1 = 0, f2 = 0, f3 = 0;
        for (int n = 0; n < nd; n++) {
          double m = n + 1, s = cs[2 * n], c = cs[2 * n + 1];
          f0 += ci[n] * s, f1 += ci[n] * m * c, f2 -= ci[n] * m * m * s, f3 -= ci[n] * m * m * m * c;
        }
        Fj[i] = f0, Fj[nb + i] = f1, Fj[2 * nb + i] = f2, Fj[3 * nb + i] = f3;
      }
    }
  }
  free(D), free(C), free(cs);
  return 0;
}

void bl_rail_kernel_free(bl_rail_kernel *k) {
  free(k->K), free(k->F);
  k->K = k->F = NULL;
}

/* node index and cubic Hermite basis at theta in [0, pi] */
static inline int basis(int nnode, double h, double ih, double th, double b[4]) {
  double u = th * ih;
  int j = (int)u;
  if (j < 0) j = 0;
  if (j > nnode - 2) j = nnode - 2;
  double t = u - j, t2 = t * t, t1 = t - 1;
  b[0] = (1 + 2 * t) * t1 * t1, b[1] = h * t * t1 * t1, b[2] = t2 * (3 - 2 * t), b[3] = h * t2 * t1;
  return j;
}

static inline void kc(const bl_rail_kernel *k, double phi, double out[3]) {
  /* Kc is even and 2 pi periodic: Kc, Kc'' even, Kc' and Kc''' odd */
  double sg = 1;
  if (phi < 0) phi = -phi, sg = -sg;
  if (phi > M_PI) phi = 2 * M_PI - phi, sg = -sg;
  double b[4];
  int j = basis(k->nnode, k->h, k->ih, phi, b);
  const double *p = k->K + 4 * (size_t)j, *q = p + 4;
  double v0 = b[0] * p[0] + b[1] * p[1] + b[2] * q[0] + b[3] * q[1];
  double v1 = b[0] * p[1] + b[1] * p[2] + b[2] * q[1] + b[3] * q[2];
  double v2 = b[0] * p[2] + b[1] * p[3] + b[2] * q[2] + b[3] * q[3];
  out[0] = v0, out[1] = sg * v1, out[2] = v2;
}

void bl_rail_kernel_kc(const bl_rail_kernel *k, double phi, double out[3]) { kc(k, phi, out); }

void bl_rail_kernel_f(const bl_rail_kernel *k, double theta, double *f0, double *f1, double *f2) {
  double b[4];
  int j = basis(k->fnode, k->fh, k->fih, theta, b), nb = k->nb;
  const double *p = k->F + 4 * (size_t)nb * (size_t)j, *q = p + 4 * (size_t)nb;
  double k1 = k->k1, k2 = k1 * k1;
  for (int i = 0; i < nb; i++) {
    const double *p0 = p + i, *q0 = q + i;
    f0[i] = b[0] * p0[0] + b[1] * p0[nb] + b[2] * q0[0] + b[3] * q0[nb];
    f1[i] = k1 * (b[0] * p0[nb] + b[1] * p0[2 * nb] + b[2] * q0[nb] + b[3] * q0[2 * nb]);
    f2[i] = k2 * (b[0] * p0[2 * nb] + b[1] * p0[3 * nb] + b[2] * q0[2 * nb] + b[3] * q0[3 * nb]);
  }
}

void bl_rail_kernel_pairs(const bl_rail_kernel *k, const bl_arrow_lu *lu, int nr, int nq, const double *theta,
                          const double *G, const double *G1, const double *G2, const int *axle, int na,
                          const double *kdiff, double *W, double *scratch) {
  int nb = k->nb;
  size_t nn = (size_t)nr * nr;
  double *W0 = W, *W1 = W + nn, *W2 = W + 2 * nn;
  double *b0 = scratch, *b1 = b0 + (size_t)nr * nb, *b2 = b1 + (size_t)nr * nb, *sg = b2 + (size_t)nr * nb;
  /* reduced bridge parts beta^(j) = Psi^(j)(x_i) - F^(j)(theta_i), sigma = S^-1 beta^(0) */
  for (int i = 0; i < nr; i++) {
    double *p0 = b0 + (size_t)i * nb, *p1 = b1 + (size_t)i * nb, *p2 = b2 + (size_t)i * nb, *s = sg + (size_t)i * nb;
    bl_rail_kernel_f(k, theta[i], p0, p1, p2);
    const double *g = G + (size_t)i * nq, *g1 = G1 + (size_t)i * nq, *g2 = G2 + (size_t)i * nq;
    for (int m = 0; m < nb; m++) p0[m] = g[m] - p0[m], p1[m] = g1[m] - p1[m], p2[m] = g2[m] - p2[m];
    for (int m = 0; m < nb; m++) {
      const double *si = lu->Sinv + (size_t)m * nb;
      double v = 0;
      for (int q = 0; q < nb; q++) v += si[q] * p0[q];
      s[m] = v;
    }
  }
  double k1 = k->k1, k2 = k1 * k1;
  for (int i = 0; i < nr; i++)
    for (int b = i; b < nr; b++) {
      double kp[3];
      const double *km = kdiff + 3 * ((size_t)axle[i] * na + axle[b]);
      kc(k, theta[i] + theta[b], kp);
      const double *si = sg + (size_t)i * nb, *sb = sg + (size_t)b * nb;
      const double *a0 = b0 + (size_t)i * nb, *a1 = b1 + (size_t)i * nb, *a2 = b2 + (size_t)i * nb;
      const double *c0 = b0 + (size_t)b * nb, *c1 = b1 + (size_t)b * nb, *c2 = b2 + (size_t)b * nb;
      double x0 = 0, x1 = 0, x2 = 0, y0 = 0, y1 = 0, y2 = 0;
      for (int m = 0; m < nb; m++) {
        x0 += a0[m] * sb[m], x1 += a1[m] * sb[m], x2 += a2[m] * sb[m];
        y0 += c0[m] * si[m], y1 += c1[m] * si[m], y2 += c2[m] * si[m];
      }
      W0[(size_t)i * nr + b] = (km[0] - kp[0]) + x0, W0[(size_t)b * nr + i] = (km[0] - kp[0]) + y0;
      W1[(size_t)i * nr + b] = k1 * (km[1] - kp[1]) + x1, W1[(size_t)b * nr + i] = k1 * (-km[1] - kp[1]) + y1;
      W2[(size_t)i * nr + b] = k2 * (km[2] - kp[2]) + x2, W2[(size_t)b * nr + i] = k2 * (km[2] - kp[2]) + y2;
    }
}
