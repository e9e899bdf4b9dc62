/* engine_accel.c - the acceleration evaluation of the modal engine: the
 * coupled train-track-bridge system (paper eqs. 43-44) at one time.
 *
 * Unknowns: structure coordinates q (see engine.h) and the internal DOFs z
 * of every car (bodies, bogies).  Axle DOFs are condensed by the
 * corresponding assumption (Sect. 4, share/doc/model.md), keeping every convective
 * term: while axle k is on the track (x_lo <= x_k <= x_hi)
 *   u_k   = g_k^T q + r,
 *   u_k'  = g_k^T q' + v g_k'^T q + v r',
 *   u_k'' = g_k^T q'' + 2 v g_k'^T q' + v^2 g_k''^T q + v^2 r'',
 * with g_k = g(x_k(t)) (all convective terms kept; bl_engine_extra.no_convective
 * drops the v g' and v^2 g'' terms for the test that shows their effect); off the track the axle follows the rigid track,
 * u_k = r(x_k).  Car DOFs are measured from static equilibrium on a rigid
 * smooth track, so the structure carries the static axle loads plus the
 * dynamic part.  The contact force of axle k on the track is
 *   P_k = P_static,k - (m_a u_k'' + [C_c u_c' + K_c u_c]_axle k).
 *
 * Every step type (engine_step.c) needs one operation: given displacement
 * and velocity predictors (d~, v~) and one of its coefficient sets (cg, cb),
 * find the accelerations a with  M a + C (v~ + cg a) + K (d~ + cb a) = f.
 * The axles on the track make it the constant arrowhead part plus a
 * low-rank term of rank = axles on the track, solved by the set's strategy
 * (engine_woodbury.c, engine_kernel.c, engine_active.c); the car blocks are
 * eliminated per car with the set's constant small factorisations
 * (engine_cars.c). */
#include <math.h>
#include "engine_impl.h"

/* Step 2 of accel_t with a moving border (Approach 2, sparse contacts):
 * rhs = -C vq - K dq, the border columns of each axle on the track from
 * st->border (stored per slot in bcol for the active-set solve, their exact
 * zeros flagged in bz). */
static inline __attribute__((always_inline)) void sparse_rhs(eng_ws *w, const double *vq, const double *dq,
                                                              const int nb) {
  const bl_structure *st = w->st;
  int nd = st->nd;
  const double *QC = st->C.Q, *QK = st->K.Q;
  for (int i = 0; i < nb; i++) {
    double s = 0;
    for (int j = 0; j < nb; j++) s += QC[i * nb + j] * vq[j] + QK[i * nb + j] * dq[j];
    w->rhs[i] = -s;
  }
  for (int j = 0; j < nd; j++) w->rhs[nb + j] = -(st->C.D[j] * vq[nb + j] + st->K.D[j] * dq[nb + j]);
  for (int sl = 0; sl < w->nsl; sl++) { /* the axles on the track, ascending */
    int k = w->sax[sl];
    if (k >= nd) break;
    double *bm = w->bcol + (size_t)w->slot[k] * 3 * nb, *bc = bm + nb, *bk = bc + nb;
    if ((w->bz[w->slot[k]] = (unsigned char)(st->border(st, w->x[k], bm, bc, bk) && !w->full_elim))) continue;
    double yv = vq[nb + k], yd = dq[nb + k], s = 0;
    for (int i = 0; i < nb; i++) {
      w->rhs[i] -= bc[i] * yv + bk[i] * yd;
      s += bc[i] * vq[i] + bk[i] * dq[i];
    }
    w->rhs[nb + k] -= s;
  }
}

/* A car whose axles are all off the track does not act on the structure.
 * It need not be integrated (1) while it is at rest on a flat track
 * (r = r' = r'' = 0 at its axles, internal state exactly zero: the train
 * waiting before A), since then its accelerations are exactly zero, and
 * (2) once it has left the track at the far end when the recorder does not
 * use the contact forces (its state is then no longer used). */
static int car_idle(const eng_ws *w, int j, const double *dz, const double *vz) {
  const eng_car *cb = &w->cars[j];
  if (w->gone[j]) return 1; /* (2), set by step 1 of accel_t */
  for (int k = cb->ax0; k < cb->ax0 + cb->na; k++)
    if (w->on[k]) return 0;
  for (int k = cb->ax0; k < cb->ax0 + cb->na; k++)
    if (w->r0[k] != 0 || w->r1[k] != 0 || w->r2[k] != 0) return 0;
  for (int a = cb->z0; a < cb->z0 + cb->ni; a++)
    if (dz[a] != 0 || vz[a] != 0) return 0;
  return 1;
}

/* Step 4 of accel_t for car j: e = A^-1 const_z and the axle terms kappa;
 * ni and nac are compile-time constants for the usual cars (accel_t). */
static inline __attribute__((always_inline)) void car_pre(eng_ws *w, const eng_coefs *c, const eng_car *cb_, int j,
                                                          const double *dz, const double *vz, const int ni,
                                                          const int nac) {
  int a0 = cb_->ax0;
  size_t oa, on, onn;
  car_offsets(w, j, &oa, &on, &onn);
  double *e = w->ez + cb_->z0, f[8];
  if ((ni & 1) == 0 && (nac & 1) == 0) {
    /* two rows at a time (simd2.h) from the transposed copies: each lane
     * sees the operations of the scalar loops below, in the same order */
    const double *vzz = vz + cb_->z0, *dzz = dz + cb_->z0, *udt = w->udt + a0, *ut = w->ut + a0;
    for (int a = 0; a < ni; a += 2) {
      v2d sum = {0, 0};
      for (int b = 0; b < ni; b++)
        sum += ld2(cb_->CiiT + b * ni + a) * bc2(vzz[b]) + ld2(cb_->KiiT + b * ni + a) * bc2(dzz[b]);
      for (int l = 0; l < nac; l++)
        sum += ld2(cb_->CiaT + l * ni + a) * bc2(udt[l]) + ld2(cb_->KiaT + l * ni + a) * bc2(ut[l]);
      st2(f + a, sum);
    }
    for (int a = 0; a < ni; a += 2) {
      v2d sum = {0, 0};
      for (int b = 0; b < ni; b++) sum += ld2(c->AinvT + oa + (size_t)b * ni + a) * bc2(f[b]);
      st2(e + a, sum);
    }
    for (int k = 0; k < nac; k += 2) {
      int K = a0 + k;
      v2d ck = ld2(w->mass + K) * ld2(w->uddc + K);
      for (int l = 0; l < nac; l++)
        ck += ld2(cb_->CaaT + l * nac + k) * bc2(udt[l]) + ld2(cb_->KaaT + l * nac + k) * bc2(ut[l]);
      for (int a = 0; a < ni; a++)
        ck += ld2(cb_->Cia + a * nac + k) * bc2(vzz[a]) + ld2(cb_->Kia + a * nac + k) * bc2(dzz[a]) -
              ld2(c->ET + on + (size_t)a * nac + k) * bc2(e[a]);
      st2(w->kap + K, ck);
    }
    return;
  }
  for (int a = 0; a < ni; a++) {
    double sum = 0;
    for (int b = 0; b < ni; b++)
      sum += cb_->Cii[a * ni + b] * vz[cb_->z0 + b] + cb_->Kii[a * ni + b] * dz[cb_->z0 + b];
    for (int l = 0; l < nac; l++) sum += cb_->Cia[a * nac + l] * w->udt[a0 + l] + cb_->Kia[a * nac + l] * w->ut[a0 + l];
    f[a] = sum;
  }
  for (int a = 0; a < ni; a++) { /* e = A^-1 f */
    const double *ai = c->Ainv + oa + (size_t)a * ni;
    double sum = 0;
    for (int b = 0; b < ni; b++) sum += ai[b] * f[b];
    e[a] = sum;
  }
  for (int k = 0; k < nac; k++) {
    int K = a0 + k;
    double ck = w->mass[K] * w->uddc[K];
    for (int l = 0; l < nac; l++) ck += cb_->Caa[k * nac + l] * w->udt[a0 + l] + cb_->Kaa[k * nac + l] * w->ut[a0 + l];
    for (int a = 0; a < ni; a++)
      ck += cb_->Cia[a * nac + k] * vz[cb_->z0 + a] + cb_->Kia[a * nac + k] * dz[cb_->z0 + a] -
            c->E[on + (size_t)k * ni + a] * e[a];
    w->kap[K] = ck;
  }
}

/* Step 7 of accel_t for a car: its internal accelerations z'' (ni, nac
 * compile-time constants for the usual cars) */
static inline __attribute__((always_inline)) void car_post(eng_ws *w, const eng_coefs *c, const eng_car *cb_,
                                                           double *zdd, const int ni, const int nac) {
  size_t on = cb_->on;
  int a0 = cb_->ax0;
  if ((ni & 1) == 0) { /* two rows at a time, as in car_pre */
    for (int a = 0; a < ni; a += 2) {
      v2d sum = ld2(w->ez + cb_->z0 + a);
      for (int l = 0; l < nac; l++)
        sum += ld2(c->YC + on + (size_t)l * ni + a) * bc2(w->sc[a0 + l]) +
               ld2(c->YK + on + (size_t)l * ni + a) * bc2(w->sk[a0 + l]);
      st2(zdd + cb_->z0 + a, -sum);
    }
    return;
  }
  for (int a = 0; a < ni; a++) {
    double sum = w->ez[cb_->z0 + a];
    for (int l = 0; l < nac; l++)
      sum += c->YC[on + (size_t)l * ni + a] * w->sc[a0 + l] + c->YK[on + (size_t)l * ni + a] * w->sk[a0 + l];
    zdd[cb_->z0 + a] = -sum;
  }
}

/* The core operation: accelerations a = [q'', z''] for predictors (dt, vt).
 * sp = w->sp and nbc = w->nb, as compile-time constants for Approach 2
 * with the default N_b = 6 (bl_eng_accel). */
static inline __attribute__((always_inline)) int accel_t(eng_ws *w, const eng_coefs *c, double t, const double *dt_,
                                                         const double *vt, double *acc, const int sp, const int nbc) {
  const bl_structure *st = w->st;
  const bl_solver *s = w->s;
  int nq = w->nq, nz = w->nz, na = w->na;
  double v = w->v, vc = w->vc;
  const double *dq = dt_, *vq = vt, *dz = dt_ + nq, *vz = vt + nq;
  double *qdd = acc, *zdd = acc + nq;
  /* 1. axles: position, irregularity, contact vectors */
  int nr = 0;
  for (int k = 0; k < na; k++) w->x[k] = bl_axle_x(s, k, v, t);
  for (int j = 0; j < w->ncar; j++) { /* the profile is not needed under a car that has left (car_idle) */
    const eng_car *cb_ = &w->cars[j];
    if (w->gone[j]) continue; /* its r were set to zero when it went */
    int gone = w->no_forces;
    for (int k = cb_->ax0; k < cb_->ax0 + cb_->na && gone; k++) gone = w->x[k] > st->x_hi;
    w->gone[j] = (unsigned char)gone;
    for (int k = cb_->ax0; k < cb_->ax0 + cb_->na; k++)
      if (gone)
        w->r0[k] = w->r1[k] = w->r2[k] = 0;
      else
        bl_profile_eval(s->profile, w->x[k], &w->r0[k], &w->r1[k], &w->r2[k]);
  }
  for (int k = 0; k < na; k++) {
    double x = w->x[k];
    w->on[k] = (x >= st->x_lo && x <= st->x_hi);
    w->slot[k] = -1;
    if (w->on[k]) {
      if (nr >= w->nslot) return -1; /* more axles on the track than their spacings allow (engine_ws.c) */
      w->slot[k] = nr, w->sax[nr] = k;
      double *g = w->G + (size_t)nr * nq, *g1 = w->G1 + (size_t)nr * nq, *g2 = w->G2 + (size_t)nr * nq;
      w->gz[nr] = (unsigned char)(st->contact(st, k, x, g, g1, g2) && !w->full_elim);
      if (c->kern) {
        double th = c->kern->k1 * (x - c->kern->x0);
        w->kth[nr] = th < 0 ? 0 : (th > M_PI ? M_PI : th);
        w->kax[nr] = k;
      }
      nr++;
    }
  }
  w->nsl = nr;
  /* 2. structure operator for this time; rhs = sum_on g_k P_st,k - C vq - K dq */
  if (st->border) {
    sparse_rhs(w, vq, dq, nbc);
  } else {
    bl_arrow_matvec2(&st->C, vq, &st->K, dq, w->rhs);
    for (int i = 0; i < nq; i++) w->rhs[i] = -w->rhs[i];
  }
  for (int sl = 0; sl < nr && !c->kern; sl++) { /* (the kernel solve adds g_k (P_st,k - kappa_k) itself) */
    int k = w->sax[sl];
    const double *g = w->G + (size_t)sl * nq;
    int n = sp ? nbc : nq;
    if (!sp || !w->gz[sl])
      for (int i = 0; i < n; i++) w->rhs[i] += g[i] * w->Pst[k];
    if (sp) w->rhs[nbc + k] += g[nbc + k] * w->Pst[k];
  }
  /* 3. axle predictor kinematics */
  for (int k = 0; k < na; k++) {
    if (w->on[k]) {
      const double *g = w->G + (size_t)w->slot[k] * nq, *g1 = w->G1 + (size_t)w->slot[k] * nq,
                   *g2 = w->G2 + (size_t)w->slot[k] * nq;
      /* the five products in one pass, each as two interleaved partial sums
       * (independent additions: the loop is not bound by their latency) */
      int n = sp ? nbc : nq, i = 0;
      double gd = 0, gv = 0, g1d = 0, g1v = 0, g2d = 0, hd = 0, hv = 0, h1d = 0, h1v = 0, h2d = 0;
      if (sp && w->gz[w->slot[k]])
        i = n; /* the sums of exact zeros */
      else {
        v2d sd = {0, 0}, sv = {0, 0}, s1d = {0, 0}, s1v = {0, 0}, s2d = {0, 0};
        for (; i + 1 < n; i += 2) {
          v2d a = ld2(g + i), a1 = ld2(g1 + i), a2 = ld2(g2 + i), x = ld2(dq + i), y = ld2(vq + i);
          sd += a * x, sv += a * y, s1d += a1 * x, s1v += a1 * y, s2d += a2 * x;
        }
        gd = sd[0], gv = sv[0], g1d = s1d[0], g1v = s1v[0], g2d = s2d[0];
        hd = sd[1], hv = sv[1], h1d = s1d[1], h1v = s1v[1], h2d = s2d[1];
      }
      for (; i < n; i++) {
        gd += g[i] * dq[i], gv += g[i] * vq[i];
        g1d += g1[i] * dq[i], g1v += g1[i] * vq[i], g2d += g2[i] * dq[i];
      }
      gd += hd, gv += hv, g1d += h1d, g1v += h1v, g2d += h2d;
      if (sp) gd += g[nbc + k] * dq[nbc + k], gv += g[nbc + k] * vq[nbc + k];
      w->ut[k] = gd + w->r0[k];
      w->udt[k] = gv + vc * g1d + v * w->r1[k];
      w->uddc[k] = 2 * vc * g1v + vc * vc * g2d + v * v * w->r2[k];
    } else {
      w->ut[k] = w->r0[k], w->udt[k] = v * w->r1[k], w->uddc[k] = v * v * w->r2[k];
    }
  }
  /* 4. cars: e = A^-1 const_z, kappa_k = const_k - eps_k . e */
  for (int j = 0; j < w->ncar; j++) {
    eng_car *cb_ = &w->cars[j];
    int ni = cb_->ni, nac = cb_->na, a0 = cb_->ax0;
    if ((w->idle[j] = car_idle(w, j, dz, vz))) {
      for (int k = 0; k < nac; k++) w->kap[a0 + k] = 0;
      continue;
    }
    if (ni == 6 && nac == 4) /* ten-DOF car */
      car_pre(w, c, cb_, j, dz, vz, 6, 4);
    else if (ni == 1 && nac == 1) /* one sprung mass on one axle */
      car_pre(w, c, cb_, j, dz, vz, 1, 1);
    else
      car_pre(w, c, cb_, j, dz, vz, ni, nac);
  }
  /* 5. low-rank terms: rhs -= sum g_k kappa_k ; h_k */
  for (int sl = 0; sl < nr; sl++) {
    int k = w->sax[sl];
    const double *g = w->G + (size_t)sl * nq, *g1 = w->G1 + (size_t)sl * nq, *g2 = w->G2 + (size_t)sl * nq;
    int nlen = sp ? nbc : nq, nb = nbc, gz = sp && w->gz[sl];
    if (!c->kern && !gz)
      for (int i = 0; i < nlen; i++) w->rhs[i] -= g[i] * w->kap[k];
    if (sp) w->rhs[nb + k] -= g[nb + k] * w->kap[k];
    double mk = w->mass[k];
    if (c->kern) { /* h_k as a combination of the partners' contact vectors */
      int j = w->axle_car[k], ne = 1;
      const eng_car *cb_ = &w->cars[j];
      int nac = cb_->na, a0 = cb_->ax0, kl = k - a0;
      size_t oa, on, onn;
      car_offsets(w, j, &oa, &on, &onn);
      w->kl[sl * 8] = sl, w->ka0[sl * 8] = mk, w->ka1[sl * 8] = 2 * vc * c->cg * mk;
      w->ka2[sl] = mk * vc * vc * c->cb;
      for (int l = 0; l < nac; l++) {
        int L = a0 + l;
        if (!w->on[L]) continue;
        double pc = c->PC[onn + (size_t)kl * nac + l], pk = c->PK[onn + (size_t)kl * nac + l];
        if (pc == 0 && pk == 0) continue;
        int e = L == k ? 0 : ne++;
        if (e) w->kl[sl * 8 + e] = w->slot[L], w->ka0[sl * 8 + e] = 0, w->ka1[sl * 8 + e] = 0;
        w->ka0[sl * 8 + e] += pc * c->cg + pk * c->cb;
        w->ka1[sl * 8 + e] += pc * vc * c->cb;
      }
      w->kn[sl] = ne;
      continue;
    }
    double *h = w->H + (size_t)sl * nq;
    if (gz)
      for (int i = 0; i < nlen; i++) h[i] = 0;
    else {
      double c1 = 2 * vc * c->cg, c2 = vc * vc * c->cb;
      int i = 0; /* two entries at a time (simd2.h), the same operations per entry */
      for (; i + 1 < nlen; i += 2)
        st2(h + i, bc2(mk) * (ld2(g + i) + bc2(c1) * ld2(g1 + i) + bc2(c2) * ld2(g2 + i)));
      for (; i < nlen; i++) h[i] = mk * (g[i] + c1 * g1[i] + c2 * g2[i]);
    }
    int j = w->axle_car[k];
    eng_car *cb_ = &w->cars[j];
    int nac = cb_->na, a0 = cb_->ax0, kl = k - a0;
    if (sp) {
      for (int l = 0; l < nac; l++) h[nb + a0 + l] = 0;
      h[nb + k] = mk * g[nb + k];
    }
    size_t oa, on, onn;
    car_offsets(w, j, &oa, &on, &onn);
    /* partners l of the same car: h += pc (cg g_l + vc cb g_l') + pk cb g_l,
     * all partners in one pass over i (same order of additions per entry) */
    const double *gl[8], *gl1[8];
    double al[8], be[8]; /* pc cg + pk cb, pc vc cb (eng_coefs PA, PB) */
    int np = 0;
    for (int l = 0; l < nac; l++) {
      int L = a0 + l;
      if (!w->on[L]) continue;
      size_t o = onn + (size_t)kl * nac + l;
      if (c->PC[o] == 0 && c->PK[o] == 0) continue;
      const double *gL = w->G + (size_t)w->slot[L] * nq;
      if (sp) h[nb + L] += c->PA[o] * gL[nb + L];
      if (sp && w->gz[w->slot[L]]) continue; /* adds exact zeros to the bridge part */
      gl[np] = gL, gl1[np] = w->G1 + (size_t)w->slot[L] * nq;
      al[np] = c->PA[o], be[np] = c->PB[o], np++;
    }
    if (sp) w->hz[sl] = (unsigned char)(gz && np == 0);
    for (int q = 0; q < np; q++) { /* partner by partner: the loop over i is unit-stride */
      const double *a = gl[q], *b = gl1[q];
      double aq = al[q], bq = be[q];
      int i = 0;
      for (; i + 1 < nlen; i += 2) st2(h + i, ld2(h + i) + (bc2(aq) * ld2(a + i) + bc2(bq) * ld2(b + i)));
      for (; i < nlen; i++) h[i] += aq * a[i] + bq * b[i];
    }
  }
  /* 6. (Ahat + G H^T) q'' = rhs by the strategy of this coefficient set */
  if (c->solve->solve(w, c, nr, qdd)) return -1;
  /* 7. car accelerations and contact forces */
  for (int k = 0; k < na; k++) {
    if (w->on[k]) {
      int sl = w->slot[k];
      const double *g = w->G + (size_t)sl * nq, *g1 = w->G1 + (size_t)sl * nq, *g2 = w->G2 + (size_t)sl * nq;
      int n = sp ? nbc : nq;
      double gq = 0, g1q = 0, g2q = 0; /* gdot, g1dot, g1dot in one pass */
      if (c->kern)
        gq = w->kq[nr + sl], g1q = w->kq[2 * nr + sl], g2q = w->kq[3 * nr + sl];
      else if (!sp || !w->gz[sl])
        for (int i = 0; i < n; i++) gq += g[i] * qdd[i], g1q += g1[i] * qdd[i], g2q += g2[i] * qdd[i];
      if (sp) gq += g[nbc + k] * qdd[nbc + k];
      w->sc[k] = c->cg * gq + vc * c->cb * g1q;
      w->sk[k] = c->cb * gq;
      w->uddc[k] += gq + 2 * vc * c->cg * g1q + vc * vc * c->cb * g2q; /* now the full u'' (for P) */
    } else {
      w->sc[k] = w->sk[k] = 0;
    }
  }
  for (int j = 0; j < w->ncar; j++) {
    eng_car *cb_ = &w->cars[j];
    int ni = cb_->ni, nac = cb_->na, a0 = cb_->ax0;
    if (w->idle[j]) {
      for (int a = 0; a < ni; a++) zdd[cb_->z0 + a] = 0;
      for (int k = 0; k < nac; k++) w->P[a0 + k] = w->Pst[a0 + k];
      continue;
    }
    if (ni == 6 && nac == 4)
      car_post(w, c, cb_, zdd, 6, 4);
    else if (ni == 1 && nac == 1)
      car_post(w, c, cb_, zdd, 1, 1);
    else
      car_post(w, c, cb_, zdd, ni, nac);
    for (int k = 0; k < nac && !w->no_forces; k++) { /* contact forces: outputs only */
      int K = a0 + k;
      double f = w->mass[K] * w->uddc[K];
      for (int l = 0; l < nac; l++)
        f += cb_->Caa[k * nac + l] * (w->udt[a0 + l] + w->sc[a0 + l]) +
             cb_->Kaa[k * nac + l] * (w->ut[a0 + l] + w->sk[a0 + l]);
      for (int a = 0; a < ni; a++) {
        double zd = vz[cb_->z0 + a] + c->cg * zdd[cb_->z0 + a], zz = dz[cb_->z0 + a] + c->cb * zdd[cb_->z0 + a];
        f += cb_->Cia[a * nac + k] * zd + cb_->Kia[a * nac + k] * zz;
      }
      w->P[K] = w->Pst[K] - f;
    }
  }
  (void)nz;
  return 0;
}

int bl_eng_accel(eng_ws *w, const eng_coefs *c, double t, const double *dt_, const double *vt, double *acc) {
  if (w->sp && w->nb == 6) return accel_t(w, c, t, dt_, vt, acc, 1, 6);
  if (w->sp) return accel_t(w, c, t, dt_, vt, acc, 1, w->nb);
  return accel_t(w, c, t, dt_, vt, acc, 0, w->nb);
}
