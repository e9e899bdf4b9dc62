/* engine.c - time integration of the coupled train-track-bridge system
 * (paper eqs. 43-44) for the modal solvers.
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
 * Both integrators need the same operation: given displacement and
 * velocity predictors (d~, v~) and scalars cg, cb, find the accelerations a
 * with  M a + C (v~ + cg a) + K (d~ + cb a) = f.  Newmark average
 * acceleration uses cg = dt/2, cb = dt^2/4 (unconditionally stable and energy
 * conserving for constant symmetric systems; with moving masses on the rail
 * modes of Approach 1 the time-varying system needs v dt below a quarter of
 * the shortest rail-mode wavelength, enforced by bl_solver_run, and a growth
 * guard stops any other blow-up); the classical Runge-Kutta method uses cg = cb = 0 at every
 * stage.  Structure: arrowhead solve + Woodbury update of rank = axles on
 * track, car blocks eliminated per car with constant small factorisations. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "engine.h"
#include "rail_kernel.h"
#include "simd2.h"
#include "smalllu.h"

typedef struct car_blk {
  int ni, na, z0;       /* internal DOFs, axles, offset in z */
  int ax0;              /* global index of the car's first axle */
  double Mii[64], Cii[64], Kii[64];          /* ni x ni (ni <= 8) */
  double Cia[64], Kia[64];                   /* ni x na */
  double Caa[64], Kaa[64];                   /* na x na */
  double ma[8];
  /* transposed copies for the two-rows-at-a-time products of car_pre */
  double CiiT[64], KiiT[64];                 /* [b][a] = Cii[a][b] */
  double CiaT[64], KiaT[64];                 /* na x ni: [l][a] = Cia[a][l] */
  double CaaT[64], KaaT[64];                 /* [l][k] = Caa[k][l] */
  size_t oa, on, onn;   /* offsets of its blocks in the coefset arrays (ni^2, ni na, na^2 per car) */
} car_blk;

typedef struct coefset {  /* everything that depends on (cg, cb) */
  double cg, cb;
  double *Alu;           /* per car ni x ni LU (row-major) */
  double *Ainv;          /* per car ni x ni explicit inverse (row-major) */
  double *AinvT;         /* its transpose */
  int *piv;
  double *YC, *YK;       /* per car ni x na: A^-1 C_ia, A^-1 K_ia */
  double *PC, *PK;       /* per car na x na: C_aa - E Y^C, K_aa - E Y^K */
  double *PA, *PB;       /* per car na x na: PC cg + PK cb and PC (vc cb), the partner weights of h */
  double *E;             /* per car na x ni: cg C_ai + cb K_ai */
  double *ET;            /* its transpose (ni x na) */
  bl_arrow Ahat;         /* M + cg C + cb K (constant part) */
  bl_arrow_lu lu;
  const bl_rail_kernel *kern; /* Approach 1 tables for this (cg, cb), or NULL */
  double *kd;            /* with kern: Kc^(j)(theta_a - theta_b), 3 na^2 (see bl_rail_kernel_pairs) */
} coefset;

typedef struct work {
  const bl_solver *s;
  const bl_structure *st;
  double v, vc;               /* speed; speed in the convective terms (0 drops them) */
  int nq, nz, na, ncar, nr;
  int sp, nb;                 /* sparse contact vectors (Approach 2): d-part of g_k is e_k */  /* nr: axles with inertia/suspension (low-rank set) */
  car_blk *cars;
  int *axle_car;
  const double *Pst;
  double *mass;              /* axle masses (0 for load cars / loads mode) */
  int *dyn;                  /* axle belongs to a dynamic car */
  /* per-call scratch */
  double *x, *r0, *r1, *r2;  /* axle positions and irregularity */
  unsigned char *on;
  double *G, *G1, *G2, *H, *Y;   /* na x nq */
  int *slot;                 /* axle -> row in G (or -1) */
  int *sax, nsl;             /* row in G -> axle (ascending), and their count in this call */
  /* per slot, sparse contacts only: the bridge part of g, g', g'' (gz), of
   * h (hz) and the border columns (bz) are exact zeros (an axle far out on
   * an approach); the loops over the bridge modes are then skipped, which
   * only leaves out additions of exact zeros */
  unsigned char *gz, *hz, *bz;
  int *cm;                   /* per car: its axles on the track (sparse_solve_nb) */
  unsigned char *cdec;       /* per car: solved without the bridge block (car_block) */
  double *ut, *udt, *uddc;   /* per axle predictor kinematics */
  double *sc, *sk;           /* per axle c_l.q'', k_l.q'' */
  double *ez;                /* nz: A^-1 const_z per car */
  double *kap;               /* na */
  double *rhs, *tmpq, *cap, *capb;
  double *T, *Tt, *capx;     /* Approach 1 Woodbury: nq, nb, na rows of na + 1 columns padded to 8 */
  int *cappiv;
  double *bcol, *dense, *dense_b; /* Approach 2 active-set solve */
  double *zs, *ub, *bm;      /* its per-car blocks: na x nbz (nb + 1 rounded up to even), 8 x nb, 8 x 8 */
  int *dense_piv;
  coefset cs0, cs1;
  /* Approach 1 with rail-mode tables (woodbury_kernel): per slot theta, the
   * pair products W (3 nr^2), their scratch, y0 (nq), z (nq), products of
   * g, g', g'' with y0 (kp), u = P_st - kappa and the products with q'' (kq), and h_k as combinations
   * h_k = sum_e (ka0 g_l + ka1 g'_l) + ka2 g''_k over the partners l = kl */
  double *kth, *kW, *kscr, *ky0, *kz, *kp, *kq, *ka0, *ka1, *ka2;
  int *kl, *kn, *kax;
  /* Approach 2: per car the LU of its SDOF block for the axles on the track (key: bit per axle) */
  double *bmlu;
  int *bmpiv;
  unsigned *bmkey;
  const coefset **bmcs;
  double *P;                 /* contact forces output */
  int no_forces;             /* bl_run_opts.no_forces */
  int full_elim;             /* bl_engine_extra.full_elimination */
  long *n_dec;               /* bl_engine_extra.n_decoupled */
  unsigned char *idle;       /* per car: not integrated in this call (car_idle) */
  unsigned char *gone;       /* per car: has left the track for good, with no_forces (car_idle case 2;
                              * the axle positions only grow with t from call to call) */
  double *wpt, *apt, *phi;   /* output points */
  int npts;
} work;

/* ---- small dense helpers (row-major unless noted) ------------------------ */
static double dot(const double *a, const double *b, int n) {
  double s = 0;
  for (int i = 0; i < n; i++) s += a[i] * b[i];
  return s;
}

/* Products with contact vectors.  Dense (Approach 1): over all nq entries.
 * Sparse (Approach 2): the rail part of g_k is the unit vector of the axle's
 * own SDOF and g_k' and g_k'' have none there (the moving border of
 * Approach 2 always comes with sparse contacts: sparse_rhs, sparse_solve). */
static int coefset_init(work *w, coefset *c, double cg, double cb) {
  const bl_structure *st = w->st;
  c->cg = cg, c->cb = cb;
  size_t tot = 0, tna = 0, tnn = 0;
  for (int j = 0; j < w->ncar; j++) {
    tot += (size_t)w->cars[j].ni * w->cars[j].ni;
    tna += (size_t)w->cars[j].ni * w->cars[j].na;
    tnn += (size_t)w->cars[j].na * w->cars[j].na;
  }
  c->Alu = calloc(tot + 1, sizeof(double));
  c->Ainv = calloc(tot + 1, sizeof(double));
  c->AinvT = calloc(tot + 1, sizeof(double));
  c->ET = calloc(tna + 1, sizeof(double));
  c->piv = calloc((size_t)w->nz + 1, sizeof(int));
  c->YC = calloc(tna + 1, sizeof(double));
  c->YK = calloc(tna + 1, sizeof(double));
  c->E = calloc(tna + 1, sizeof(double));
  c->PC = calloc(tnn + 1, sizeof(double));
  c->PK = calloc(tnn + 1, sizeof(double));
  c->PA = calloc(tnn + 1, sizeof(double));
  c->PB = calloc(tnn + 1, sizeof(double));
  if (!c->Alu || !c->Ainv || !c->AinvT || !c->ET || !c->piv || !c->YC || !c->YK || !c->E || !c->PC || !c->PK || !c->PA || !c->PB) return -1;
  if (bl_arrow_alloc(&c->Ahat, st->nb, st->nd) || bl_arrow_lu_alloc(&c->lu, st->nb, st->nd)) return -1;
  size_t oa = 0, on = 0, onn = 0;
  for (int j = 0; j < w->ncar; j++) {
    car_blk *cb_ = &w->cars[j];
    int ni = cb_->ni, na = cb_->na;
    double *A = c->Alu + oa, *YC = c->YC + on, *YK = c->YK + on, *E = c->E + on;
    for (int a = 0; a < ni; a++)
      for (int b = 0; b < ni; b++)
        A[(size_t)a * ni + b] = cb_->Mii[a * ni + b] + cg * cb_->Cii[a * ni + b] + cb * cb_->Kii[a * ni + b];
    if (ni > 0) {
      if (bl_lu_factor(ni, A, c->piv + cb_->z0)) return -2;
      for (int col = 0; col < ni; col++) {
        double e[8];
        for (int a = 0; a < ni; a++) e[a] = a == col;
        bl_lu_solve(ni, A, c->piv + cb_->z0, e);
        for (int a = 0; a < ni; a++) c->Ainv[oa + (size_t)a * ni + col] = e[a], c->AinvT[oa + (size_t)col * ni + a] = e[a];
      }
      /* Y = A^-1 [C_ia, K_ia]: column l of each stored contiguously (na x ni) */
      for (int l = 0; l < na; l++)
        for (int a = 0; a < ni; a++) YC[(size_t)l * ni + a] = cb_->Cia[a * na + l], YK[(size_t)l * ni + a] = cb_->Kia[a * na + l];
      bl_lu_solve_many(ni, A, c->piv + cb_->z0, YC, na);
      bl_lu_solve_many(ni, A, c->piv + cb_->z0, YK, na);
    }
    /* E (na x ni row-major): eps_k = cg C_ai(k,:) + cb K_ai(k,:), C_ai = C_ia^T */
    for (int k = 0; k < na; k++)
      for (int a = 0; a < ni; a++) {
        E[k * ni + a] = cg * cb_->Cia[a * na + k] + cb * cb_->Kia[a * na + k];
        c->ET[on + (size_t)a * na + k] = E[k * ni + a];
      }
    for (int k = 0; k < na; k++)
      for (int l = 0; l < na; l++) {
        double wc = 0, wk = 0;
        for (int a = 0; a < ni; a++) wc += E[k * ni + a] * YC[(size_t)l * ni + a], wk += E[k * ni + a] * YK[(size_t)l * ni + a];
        c->PC[onn + k * na + l] = cb_->Caa[k * na + l] - wc;
        c->PK[onn + k * na + l] = cb_->Kaa[k * na + l] - wk;
        c->PA[onn + k * na + l] = c->PC[onn + k * na + l] * cg + c->PK[onn + k * na + l] * cb;
        c->PB[onn + k * na + l] = c->PC[onn + k * na + l] * (w->vc * cb);
      }
    oa += (size_t)ni * ni, on += (size_t)ni * na, onn += (size_t)na * na;
  }
  bl_arrow_combine(&c->Ahat, 1.0, &st->M, cg, &st->C, cb, &st->K);
  if (!st->border && bl_arrow_factor(&c->lu, &c->Ahat)) return -2;
  c->kern = NULL, c->kd = NULL;
  for (int i = 0; i < 2 && w->kth && !w->sp; i++)
    if (st->kernel[i] && st->kernel[i]->cg == cg && st->kernel[i]->cb == cb) c->kern = st->kernel[i];
  if (c->kern) { /* axle spacings are fixed: Kc at the differences once per run */
    size_t na = (size_t)w->na;
    if (!(c->kd = malloc(sizeof(double) * 3 * (na * na + 1)))) return -1;
    for (size_t a = 0; a < na; a++)
      for (size_t b = 0; b < na; b++) {
        double d = bl_axle_x(w->s, (int)a, w->v, 0.0) - bl_axle_x(w->s, (int)b, w->v, 0.0);
        bl_rail_kernel_kc(c->kern, c->kern->k1 * d, c->kd + 3 * (a * na + b));
      }
  }
  return 0;
}

static void coefset_free(coefset *c) {
  free(c->kd), free(c->Alu), free(c->Ainv), free(c->AinvT), free(c->ET), free(c->piv), free(c->YC), free(c->YK), free(c->E), free(c->PC), free(c->PK), free(c->PA), free(c->PB);
  bl_arrow_free(&c->Ahat);
  bl_arrow_lu_free(&c->lu);
}

/* per-car offsets into the coefset arrays */
static inline void car_offsets(const work *w, int j, size_t *oa, size_t *on, size_t *onn) {
  const car_blk *b = &w->cars[j];
  *oa = b->oa, *on = b->on, *onn = b->onn;
}

/* Approach 2 (moving border, sparse contacts): the SDOFs of axles off the
 * track are uncoupled, so the system is solved densely on the active set
 * [q_b, y_k for axles on the track] (nb + nr unknowns), and the inactive
 * SDOFs separately.  Border columns come from st->border per active axle. */
static inline __attribute__((always_inline)) void sparse_rhs(work *w, const double *vq, const double *dq,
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

/* y -= a x over n entries (n a compile-time constant where it matters),
 * two at a time (simd2.h): the same operations per entry */
static inline __attribute__((always_inline)) void sub_ax(double *y, double a, const double *x, const int n) {
  int i = 0;
  for (; i + 1 < n; i += 2) st2(y + i, ld2(y + i) - bc2(a) * ld2(x + i));
  for (; i < n; i++) y[i] -= a * x[i];
}

/* y += a x, likewise */
static inline __attribute__((always_inline)) void add_ax(double *y, double a, const double *x, const int n) {
  int i = 0;
  for (; i + 1 < n; i += 2) st2(y + i, ld2(y + i) + bc2(a) * ld2(x + i));
  for (; i < n; i++) y[i] += a * x[i];
}

/* bl_lu_solve of the ncol columns of X (n rows of ncol, row-major) at once:
 * the same operations in the same order for every column, the inner loops
 * over the columns. */
static inline __attribute__((always_inline)) void lu_solve_rows(int n, const double *A, const int *piv, double *X,
                                                                 int ncol) {
  for (int k = 0; k < n; k++) {
    int p = piv[k];
    if (p != k)
      for (int c = 0; c < ncol; c++) {
        double t = X[k * ncol + c];
        X[k * ncol + c] = X[p * ncol + c], X[p * ncol + c] = t;
      }
  }
  /* two columns at a time (simd2.h), the same operations per column */
  for (int i = 1; i < n; i++)
    for (int j = 0; j < i; j++) sub_ax(X + i * ncol, A[i * n + j], X + j * ncol, ncol);
  for (int i = n - 1; i >= 0; i--) {
    for (int j = i + 1; j < n; j++) sub_ax(X + i * ncol, A[i * n + j], X + j * ncol, ncol);
    double d = A[i * n + i];
    int c = 0;
    for (; c + 1 < ncol; c += 2) st2(X + i * ncol + c, ld2(X + i * ncol + c) / bc2(d));
    for (; c < ncol; c++) X[i * ncol + c] /= d;
  }
}

/* One car's block of the active set (sparse_solve_nb): its m SDOFs
 * eliminated onto the bridge unknowns, A -= Ub B^-1 [L_b | rhs_p], with
 * Zc = B^-1 [L_b | rhs_p] kept for the back-substitution; m and nb are
 * compile-time constants where sparse_solve_nb dispatches on them. */
static inline __attribute__((always_inline)) int car_block(work *w, const coefset *c, int j, double *A, double *x,
                                                           double *Zc, const int *act, const int m, const int nb) {
  int nq = w->nq, nb1 = (nb + 2) & ~1; /* row length of Zc: nb + 1, even */
  double *Ub = w->ub;                    /* Ub^T: row a is the column of axle act[a] */
  /* B = D + the car's SDOF coupling depends only on which of its axles are
   * on the track and on (cg, cb): its LU is kept while they do not change */
  unsigned key = 0;
  for (int a = 0; a < m; a++) key |= 1u << (act[a] - w->cars[j].ax0);
  double *Bm = w->bmlu + (size_t)j * 64;
  int *piv = w->bmpiv + (size_t)j * 8, fresh = w->bmkey[j] != key || w->bmcs[j] != c;
  /* a car whose axles on the track have no bridge coupling at all (contact
   * vectors, their combinations h and border columns zero in the bridge
   * modes: far out on the approaches) adds nothing to the bridge block; its
   * SDOFs are solved alone.  The same bits as the full elimination, whose
   * bridge terms are exact zeros then. */
  int dec = !w->full_elim;
  for (int a = 0; a < m && dec; a++) {
    int sl = w->slot[act[a]];
    dec = w->gz[sl] && w->hz[sl] && w->bz[sl];
  }
  for (int a = 0; a < m; a++) {
    int k = act[a];
    const double *g = w->G + (size_t)w->slot[k] * nq, *h = w->H + (size_t)w->slot[k] * nq;
    const double *bm = w->bcol + (size_t)w->slot[k] * 3 * nb, *bc = bm + nb, *bk = bc + nb;
    double gk = g[nb + k];
    if (dec)
      for (int i = 0; i < nb; i++) Zc[a * nb1 + i] = 0;
    else
      for (int i = 0; i < nb; i++) {
        double v = bm[i] + c->cg * bc[i] + c->cb * bk[i];
        Ub[a * nb + i] = v;              /* column of axle k in the bridge rows */
        Zc[a * nb1 + i] = v + gk * h[i]; /* row of axle k, bridge columns */
      }
    Zc[a * nb1 + nb] = w->rhs[nb + k];
    for (int i = nb + 1; i < nb1; i++) Zc[a * nb1 + i] = 0; /* padding */
    if (fresh)
      for (int b = 0; b < m; b++) Bm[a * m + b] = (a == b ? c->Ahat.D[k] : 0) + gk * h[nb + act[b]];
  }
  if (fresh) {
    w->bmkey[j] = 0, w->bmcs[j] = NULL;
    if (bl_lu_factor_inl(m, Bm, piv)) return -1;
    w->bmkey[j] = key, w->bmcs[j] = c;
  }
  if (dec) { /* the right-hand side column alone */
    double z[8];
    for (int a = 0; a < m; a++) z[a] = Zc[a * nb1 + nb];
    lu_solve_rows(m, Bm, piv, z, 1);
    for (int a = 0; a < m; a++) Zc[a * nb1 + nb] = z[a];
    if (w->n_dec) ++*w->n_dec;
    w->cdec[j] = 1;
    return 0;
  }
  w->cdec[j] = 0;
  for (int a = 0; a < m; a++) { /* + sum_k g_k (bridge) h_k[l] in the column of axle l */
    if (w->gz[w->slot[act[a]]]) continue;
    const double *g = w->G + (size_t)w->slot[act[a]] * nq, *h = w->H + (size_t)w->slot[act[a]] * nq;
    for (int b = 0; b < m; b++) {
      double hl = h[nb + act[b]];
      if (hl != 0) add_ax(Ub + b * nb, hl, g, nb);
    }
  }
  lu_solve_rows(m, Bm, piv, Zc, nb1);
  for (int a = 0; a < m; a++) { /* A -= Ub Zc, x -= Ub z: row a of Zc at a time (unit stride) */
    const double *za = Zc + a * nb1;
    for (int i = 0; i < nb; i++) {
      double u = Ub[a * nb + i];
      sub_ax(A + i * nb, u, za, nb);
      x[i] -= u * za[nb];
    }
  }
  return 0;
}

/* The active-set matrix, unknowns [q_b, y_k of the axles on the track]:
 *   [ Q^ + sum_k g_k h_k^T (bridge part)   b_l + sum_k g_k h_k[l]  ]
 *   [ b_k^T + h_k^T (bridge part)          D_k delta_kl + h_k[l]   ],
 * b_k the border column of axle k (M + cg C + cb K), h_k[l] non-zero only
 * for axles l of the car of k: the SDOF block is block diagonal by car.
 * Each car's block (at most 8 axles) is eliminated by the Schur complement
 * onto the nb bridge unknowns (small LU with partial pivoting per block and
 * for the bridge block), instead of one LU of the whole active set. */
static inline __attribute__((always_inline)) int sparse_solve_nb(work *w, const coefset *c, double *qdd,
                                                                  const int nb) {
  const bl_structure *st = w->st;
  int nd = st->nd, nq = w->nq, nb1 = (nb + 2) & ~1; /* as in car_block */
  double *A = w->dense, *x = w->dense_b, *Z = w->zs;
  const double *QA = c->Ahat.Q;
  for (int i = 0; i < nb * nb; i++) A[i] = QA[i];
  for (int i = 0; i < nb; i++) x[i] = w->rhs[i];
  /* bridge-bridge part of G H^T */
  for (int sl = 0; sl < w->nsl; sl++) {
    if (w->gz[sl]) continue;
    const double *g = w->G + (size_t)sl * nq, *h = w->H + (size_t)sl * nq;
    for (int i = 0; i < nb; i++) {
      double gi = g[i];
      if (gi == 0) continue;
      add_ax(A + i * nb, gi, h, nb);
    }
  }
  size_t zo = 0;
  for (int j = 0; j < w->ncar; j++) {
    const car_blk *cb = &w->cars[j];
    int act[8], m = 0;
    for (int l = cb->ax0; l < cb->ax0 + cb->na && l < nd; l++)
      if (w->on[l]) act[m++] = l;
    w->cm[j] = m;
    if (m == 0) continue;
    double *Zc = Z + zo; /* m rows of nb + 1: B^-1 [L_b | rhs_p] */
    int rc;
    switch (m) { /* the usual active counts of a car with up to 4 axles, unrolled */
    case 1: rc = car_block(w, c, j, A, x, Zc, act, 1, nb); break;
    case 2: rc = car_block(w, c, j, A, x, Zc, act, 2, nb); break;
    case 3: rc = car_block(w, c, j, A, x, Zc, act, 3, nb); break;
    case 4: rc = car_block(w, c, j, A, x, Zc, act, 4, nb); break;
    default: rc = car_block(w, c, j, A, x, Zc, act, m, nb);
    }
    if (rc) return -1;
    zo += (size_t)m * nb1;
  }
  if (nb > 0) {
    if (bl_lu_factor_inl(nb, A, w->dense_piv)) return -1;
    bl_lu_solve_inl(nb, A, w->dense_piv, x);
  }
  for (int i = 0; i < nb; i++) qdd[i] = x[i];
  for (int j = 0; j < nd; j++) qdd[nb + j] = w->rhs[nb + j] / c->Ahat.D[j];
  /* back-substitution per car: y = B^-1 rhs_p - B^-1 L_b q_b'' (the second
   * term is exactly zero for a car solved without the bridge block) */
  zo = 0;
  for (int j = 0; j < w->ncar; j++) {
    const car_blk *cb = &w->cars[j];
    int m = w->cm[j];
    if (m == 0) continue;
    const double *Zc = Z + zo;
    int a = 0, dec = w->cdec[j];
    for (int l = cb->ax0; l < cb->ax0 + cb->na && l < nd; l++) {
      if (!w->on[l]) continue;
      double y = Zc[a * nb1 + nb];
      if (!dec)
        for (int i = 0; i < nb; i++) y -= Zc[a * nb1 + i] * x[i];
      qdd[nb + l] = y;
      a++;
    }
    zo += (size_t)m * nb1;
  }
  return 0;
}

/* with the bridge-mode count known to the compiler for the default Nb = 6
 * (the loops over the modes unrolled), else generic: the same operations */
static int sparse_solve(work *w, const coefset *c, int nr, double *qdd) {
  (void)nr;
  if (w->st->nb == 6) return sparse_solve_nb(w, c, qdd, 6);
  return sparse_solve_nb(w, c, qdd, w->st->nb);
}

/* A car whose axles are all off the track does not act on the structure.
 * It need not be integrated (1) while it is at rest on a flat track
 * (r = r' = r'' = 0 at its axles, internal state exactly zero: the train
 * waiting before A), since then its accelerations are exactly zero, and
 * (2) once it has left the track at the far end when the recorder does not
 * use the contact forces (its state is then no longer used). */
static int car_idle(const work *w, int j, const double *dz, const double *vz) {
  const car_blk *cb = &w->cars[j];
  if (w->gone[j]) return 1; /* (2), set by step 1 of accel */
  for (int k = cb->ax0; k < cb->ax0 + cb->na; k++)
    if (w->on[k]) return 0;
  for (int k = cb->ax0; k < cb->ax0 + cb->na; k++)
    if (w->r0[k] != 0 || w->r1[k] != 0 || w->r2[k] != 0) return 0;
  for (int a = cb->z0; a < cb->z0 + cb->ni; a++)
    if (dz[a] != 0 || vz[a] != 0) return 0;
  return 1;
}

/* Approach 1: (Ahat + G H^T) q'' = rhs by the Woodbury identity,
 *   y0 = Ahat^-1 rhs, Y = Ahat^-1 G, (I + H^T Y) c = H^T y0, q'' = y0 - Y c.
 * The nr + 1 right-hand sides [G^T, rhs] are solved together, stored
 * interleaved (T[i nc + col], nc = nr + 1 rounded up to 8 with zero
 * columns), so the inner loops run over blocks of 8 columns kept in
 * registers (independent sums instead of one serial sum per dot product); each column sees the operations of
 * bl_arrow_solve in the same order, and each entry of H^T [Y, y0] is summed
 * over i in the same order as a dot product, so the result is the same to
 * the bit as one solve per column. */
static int woodbury(work *w, const coefset *c, int nr, double *qdd) {
  const bl_arrow_lu *lu = &c->lu;
  const bl_arrow *A = lu->A;
  enum { WB = 8 };
  /* nc columns stored, padded with zero columns to ncp (a multiple of WB) */
  int nq = w->nq, nb = A->nb, nd = A->nd, ncp = (nr + WB) / WB * WB, nc = ncp;
  double *T = w->T, *t = w->Tt, *cx = w->capx;
  for (int i = 0; i < nq; i++) {
    double *Ti = T + (size_t)i * nc;
    for (int col = 0; col < nr; col++) Ti[col] = w->G[(size_t)col * nq + i];
    Ti[nr] = w->rhs[i];
    for (int col = nr + 1; col < ncp; col++) Ti[col] = 0;
  }
  /* arrowhead solve (bl_arrow_solve) of all columns; blocks of WB columns
   * are accumulated in registers */
  const double *Td = T + (size_t)nb * nc;
  for (int i = 0; i < nb; i++) {
    double *ti = t + (size_t)i * nc;
    const double *u = A->U + (size_t)i * nd;
    for (int c0 = 0; c0 < ncp; c0 += WB) {
      double acc[WB];
      for (int q = 0; q < WB; q++) acc[q] = T[(size_t)i * nc + c0 + q];
      for (int j = 0; j < nd; j++) {
        double f = u[j] * lu->Dinv[j];
        const double *bj = Td + (size_t)j * nc + c0;
        for (int q = 0; q < WB; q++) acc[q] -= f * bj[q];
      }
      for (int q = 0; q < WB; q++) ti[c0 + q] = acc[q];
    }
  }
  /* bl_lu_solve of the Schur block, all columns */
  for (int k = 0; k < nb; k++) {
    int p = lu->ipiv[k];
    if (p != k)
      for (int col = 0; col < nc; col++) {
        double x = t[(size_t)k * nc + col];
        t[(size_t)k * nc + col] = t[(size_t)p * nc + col], t[(size_t)p * nc + col] = x;
      }
  }
  for (int i = 1; i < nb; i++)
    for (int j = 0; j < i; j++) {
      double l = lu->S[(size_t)i * nb + j];
      for (int col = 0; col < nc; col++) t[(size_t)i * nc + col] -= l * t[(size_t)j * nc + col];
    }
  for (int i = nb - 1; i >= 0; i--) {
    double *ti = t + (size_t)i * nc;
    for (int j = i + 1; j < nb; j++) {
      double u = lu->S[(size_t)i * nb + j];
      for (int col = 0; col < nc; col++) ti[col] -= u * t[(size_t)j * nc + col];
    }
    double piv = lu->S[(size_t)i * nb + i];
    for (int col = 0; col < nc; col++) ti[col] /= piv;
  }
  memcpy(T, t, sizeof(double) * (size_t)nb * nc);
  for (int j = 0; j < nd; j++) {
    double *bj = T + (size_t)(nb + j) * nc;
    const double *l = A->L + (size_t)j * nb;
    for (int c0 = 0; c0 < ncp; c0 += WB) {
      double acc[WB];
      for (int q = 0; q < WB; q++) acc[q] = bj[c0 + q];
      for (int i = 0; i < nb; i++)
        for (int q = 0; q < WB; q++) acc[q] -= l[i] * t[(size_t)i * nc + c0 + q];
      for (int q = 0; q < WB; q++) bj[c0 + q] = acc[q] * lu->Dinv[j];
    }
  }
  if (nr == 0) {
    for (int i = 0; i < nq; i++) qdd[i] = T[(size_t)i * nc];
    return 0;
  }
  /* [cap | capb] = H^T [Y | y0], then cap += I */
  for (int a = 0; a < nr; a++) {
    const double *h = w->H + (size_t)a * nq;
    double *row = cx + (size_t)a * nc;
    for (int c0 = 0; c0 < ncp; c0 += WB) {
      double acc[WB] = {0};
      for (int i = 0; i < nq; i++) {
        double hi = h[i];
        const double *Ti = T + (size_t)i * nc + c0;
        for (int q = 0; q < WB; q++) acc[q] += hi * Ti[q];
      }
      for (int q = 0; q < WB; q++) row[c0 + q] = acc[q];
    }
    for (int b = 0; b < nr; b++) w->cap[(size_t)a * nr + b] = (a == b) + row[b];
    w->capb[a] = row[nr];
  }
  if (bl_lu_factor(nr, w->cap, w->cappiv)) return -1;
  bl_lu_solve(nr, w->cap, w->cappiv, w->capb);
  for (int i = 0; i < nq; i++) {
    const double *Ti = T + (size_t)i * nc;
    double q = Ti[nr];
    for (int b = 0; b < nr; b++) q -= Ti[b] * w->capb[b];
    qdd[i] = q;
  }
  return 0;
}

/* Approach 1 with the rail-mode tables of rail_kernel.h: the same Woodbury
 * identity as woodbury(), with the capacitance I + H^T Ahat^-1 G assembled
 * from the pair products W_j = G^(j)T Ahat^-1 G (looked up, O(nr^2)) and the
 * combinations h_k = sum (ka0 g_l + ka1 g'_l) + ka2 g''_k.  With rhs0 the
 * right-hand side without the axle terms G u (u = P_st - kappa):
 *   y0 = Ahat^-1 rhs0,  p_j = G^(j)T y0 + W_j u,  cap = I + A0 W0 + A1 W1 + A2 W2,
 *   cap c = A0 p0 + A1 p1 + A2 p2,  q'' = Ahat^-1 (rhs0 + G (u - c)),
 * and the products g^(j)_k . q'' = p_j - W_j c that step 7 needs (kq). */
static int woodbury_kernel(work *w, const coefset *c, int nr, double *qdd) {
  const bl_rail_kernel *K = c->kern;
  int nq = w->nq;
  double *y0 = w->ky0, *z = w->kz, *p0 = w->kp, *p1 = p0 + nr, *p2 = p1 + nr, *u = w->kq;
  /* rhs here lacks the axle terms G u, u_k = P_st,k - kappa_k: they enter
   * through W (p_j += W_j u) and the final solve (q'' = Ahat^-1 (rhs + G (u - c))) */
  memcpy(y0, w->rhs, sizeof(double) * (size_t)nq);
  bl_arrow_solve(&c->lu, y0);
  if (nr == 0) {
    memcpy(qdd, y0, sizeof(double) * (size_t)nq);
    return 0;
  }
  for (int i = 0; i < nr; i++) {
    const double *g = w->G + (size_t)i * nq, *g1 = w->G1 + (size_t)i * nq, *g2 = w->G2 + (size_t)i * nq;
    v2d a0 = {0, 0}, a1 = {0, 0}, a2 = {0, 0};
    int j = 0;
    for (; j + 1 < nq; j += 2) {
      v2d y = ld2(y0 + j);
      a0 += ld2(g + j) * y, a1 += ld2(g1 + j) * y, a2 += ld2(g2 + j) * y;
    }
    double s0 = a0[0], s1 = a1[0], s2 = a2[0], t0 = a0[1], t1 = a1[1], t2 = a2[1];
    for (; j < nq; j++) s0 += g[j] * y0[j], s1 += g1[j] * y0[j], s2 += g2[j] * y0[j];
    p0[i] = s0 + t0, p1[i] = s1 + t1, p2[i] = s2 + t2;
    int k = w->kax[i];
    u[i] = w->Pst[k] - w->kap[k];
  }
  bl_rail_kernel_pairs(K, &c->lu, nr, nq, w->kth, w->G, w->G1, w->G2, w->kax, w->na, c->kd, w->kW, w->kscr);
  size_t nn = (size_t)nr * nr;
  const double *W0 = w->kW, *W1 = W0 + nn, *W2 = W1 + nn;
  for (int i = 0; i < nr; i++) {
    const double *w0 = W0 + (size_t)i * nr, *w1 = W1 + (size_t)i * nr, *w2 = W2 + (size_t)i * nr;
    double s0 = 0, s1 = 0, s2 = 0;
    for (int b = 0; b < nr; b++) s0 += w0[b] * u[b], s1 += w1[b] * u[b], s2 += w2[b] * u[b];
    p0[i] += s0, p1[i] += s1, p2[i] += s2;
  }
  for (int i = 0; i < nr; i++) {
    double *row = w->cap + (size_t)i * nr, a2 = w->ka2[i];
    const double *w2 = W2 + (size_t)i * nr;
    double rb = a2 * p2[i];
    for (int b = 0; b < nr; b++) row[b] = (i == b) + a2 * w2[b];
    for (int e = 0; e < w->kn[i]; e++) {
      int l = w->kl[i * 8 + e];
      double a0 = w->ka0[i * 8 + e], a1 = w->ka1[i * 8 + e];
      const double *w0 = W0 + (size_t)l * nr, *w1 = W1 + (size_t)l * nr;
      for (int b = 0; b < nr; b++) row[b] += a0 * w0[b] + a1 * w1[b];
      rb += a0 * p0[l] + a1 * p1[l];
    }
    w->capb[i] = rb;
  }
  if (bl_lu_factor(nr, w->cap, w->cappiv)) return -1;
  bl_lu_solve(nr, w->cap, w->cappiv, w->capb);
  const double *cv = w->capb;
  memcpy(z, w->rhs, sizeof(double) * (size_t)nq);
  for (int b = 0; b < nr; b++) {
    const double *g = w->G + (size_t)b * nq;
    double cb = u[b] - cv[b];
    for (int j = 0; j < nq; j++) z[j] += g[j] * cb;
  }
  bl_arrow_solve(&c->lu, z);
  memcpy(qdd, z, sizeof(double) * (size_t)nq);
  double *q0 = w->kq + nr, *q1 = q0 + nr, *q2 = q1 + nr;
  for (int i = 0; i < nr; i++) {
    const double *w0 = W0 + (size_t)i * nr, *w1 = W1 + (size_t)i * nr, *w2 = W2 + (size_t)i * nr;
    double s0 = p0[i], s1 = p1[i], s2 = p2[i];
    for (int b = 0; b < nr; b++) s0 -= w0[b] * cv[b], s1 -= w1[b] * cv[b], s2 -= w2[b] * cv[b];
    q0[i] = s0, q1[i] = s1, q2[i] = s2;
  }
  return 0;
}

/* Step 4 of accel for car j: e = A^-1 const_z and the axle terms kappa;
 * ni and nac are compile-time constants for the usual cars (accel). */
static inline __attribute__((always_inline)) void car_pre(work *w, const coefset *c, const car_blk *cb_, int j,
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

/* Step 7 of accel for a car: its internal accelerations z'' (ni, nac
 * compile-time constants for the usual cars) */
static inline __attribute__((always_inline)) void car_post(work *w, const coefset *c, const car_blk *cb_,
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
 * with the default N_b = 6 (accel). */
static inline __attribute__((always_inline)) int accel_t(work *w, coefset *c, double t, const double *dt_,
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
    const car_blk *cb_ = &w->cars[j];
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
  for (int sl = 0; sl < nr && !c->kern; sl++) { /* (woodbury_kernel adds g_k (P_st,k - kappa_k) itself) */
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
    car_blk *cb_ = &w->cars[j];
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
      const car_blk *cb_ = &w->cars[j];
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
    car_blk *cb_ = &w->cars[j];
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
    double al[8], be[8]; /* pc cg + pk cb, pc vc cb (coefset PA, PB) */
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
  /* 6. Woodbury: (Ahat + G H^T) q'' = rhs; Approach 2: dense on the active set */
  if (st->border) {
    if (sparse_solve(w, c, nr, qdd)) return -1;
  } else if (c->kern) {
    if (woodbury_kernel(w, c, nr, qdd)) return -1;
  } else {
    if (woodbury(w, c, nr, qdd)) return -1;
  }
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
    car_blk *cb_ = &w->cars[j];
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

static int accel(work *w, coefset *c, double t, const double *dt_, const double *vt, double *acc) {
  if (w->sp && w->nb == 6) return accel_t(w, c, t, dt_, vt, acc, 1, 6);
  if (w->sp) return accel_t(w, c, t, dt_, vt, acc, 1, w->nb);
  return accel_t(w, c, t, dt_, vt, acc, 0, w->nb);
}

/* ---- set-up of the train blocks ----------------------------------------- */
static int cars_init(work *w) {
  const bl_solver *s = w->s;
  const bl_train *tr = &s->model.train.cars;
  int loads = s->model.train.vehicle == BL_VEHICLE_LOADS;
  w->ncar = w->na == 0 ? 0 : tr->ncars;
  w->cars = calloc((size_t)w->ncar + 1, sizeof(car_blk));
  w->idle = calloc((size_t)w->ncar + 1, 1);
  w->gone = calloc((size_t)w->ncar + 1, 1);
  if (!w->cars || !w->idle || !w->gone) return -1;
  int z0 = 0, ax = 0;
  for (int j = 0; j < w->ncar; j++) {
    const bl_car *car = &tr->cars[j];
    car_blk *b = &w->cars[j];
    int ni, n = bl_car_dofs(car, &ni);
    int na = car->naxles;
    b->ax0 = ax;
    b->na = na;
    if (loads || car->kind == BL_CAR_LOADS || n == 0) {
      b->ni = 0;
    } else {
      double M[100], C[100], K[100];
      bl_car_matrices(car, M, C, K);
      b->ni = ni;
      for (int a = 0; a < ni; a++)
        for (int c = 0; c < ni; c++)
          b->Mii[a * ni + c] = M[a * n + c], b->Cii[a * ni + c] = C[a * n + c], b->Kii[a * ni + c] = K[a * n + c];
      for (int a = 0; a < ni; a++)
        for (int l = 0; l < na; l++) b->Cia[a * na + l] = C[a * n + ni + l], b->Kia[a * na + l] = K[a * n + ni + l];
      for (int k = 0; k < na; k++)
        for (int l = 0; l < na; l++) b->Caa[k * na + l] = C[(ni + k) * n + ni + l], b->Kaa[k * na + l] = K[(ni + k) * n + ni + l];
      for (int k = 0; k < na; k++) b->ma[k] = M[(ni + k) * n + ni + k];
      for (int a = 0; a < ni; a++)
        for (int c = 0; c < ni; c++) b->CiiT[c * ni + a] = b->Cii[a * ni + c], b->KiiT[c * ni + a] = b->Kii[a * ni + c];
      for (int a = 0; a < ni; a++)
        for (int l = 0; l < na; l++) b->CiaT[l * ni + a] = b->Cia[a * na + l], b->KiaT[l * ni + a] = b->Kia[a * na + l];
      for (int k = 0; k < na; k++)
        for (int l = 0; l < na; l++) b->CaaT[l * na + k] = b->Caa[k * na + l], b->KaaT[l * na + k] = b->Kaa[k * na + l];
    }
    b->z0 = z0;
    z0 += b->ni;
    for (int k = 0; k < na; k++) {
      w->axle_car[ax + k] = j;
      w->mass[ax + k] = b->ni > 0 ? b->ma[k] : 0.0;
    }
    ax += na;
  }
  w->nz = z0;
  size_t oa = 0, on = 0, onn = 0;
  for (int j = 0; j < w->ncar; j++) {
    car_blk *b = &w->cars[j];
    b->oa = oa, b->on = on, b->onn = onn;
    oa += (size_t)b->ni * b->ni, on += (size_t)b->ni * b->na, onn += (size_t)b->na * b->na;
  }
  return ax == w->na ? 0 : -1;
}

static void work_free(work *w) {
  free(w->cars), free(w->idle), free(w->gone), free(w->axle_car), free(w->mass), free(w->dyn);
  free(w->x), free(w->r0), free(w->r1), free(w->r2), free(w->on), free(w->sax), free(w->gz), free(w->hz), free(w->bz);
  free(w->G), free(w->G1), free(w->G2), free(w->H), free(w->Y), free(w->slot);
  free(w->ut), free(w->udt), free(w->uddc), free(w->sc), free(w->sk), free(w->ez), free(w->kap);
  free(w->rhs), free(w->tmpq), free(w->cap), free(w->capb), free(w->cappiv);
  free(w->T), free(w->Tt), free(w->capx);
  free(w->bcol), free(w->dense), free(w->dense_b), free(w->dense_piv);
  free(w->zs), free(w->ub), free(w->bm);
  free(w->P), free(w->wpt), free(w->apt), free(w->phi);
  free(w->kth), free(w->kW), free(w->kscr), free(w->ky0), free(w->kz), free(w->kp), free(w->kq);
  free(w->ka0), free(w->ka1), free(w->ka2), free(w->kl), free(w->kn), free(w->kax);
  free(w->bmlu), free(w->bmpiv), free(w->bmkey), free(w->bmcs), free(w->cm), free(w->cdec);
  coefset_free(&w->cs0), coefset_free(&w->cs1);
}

static void output(work *w, const double *q, const double *qdd) {
  int nb = w->st->nb;
  for (int i = 0; i < w->npts; i++) {
    const double *ph = w->phi + (size_t)i * nb;
    w->wpt[i] = dot(ph, q, nb);
    w->apt[i] = dot(ph, qdd, nb);
  }
}

/* point outputs of one step to rec->push (bridge modes are q[0..nb)) */
static int record(work *w, const bl_recorder *rec, double t, const double *q, const double *qdd) {
  if (!rec || !rec->push) return 0;
  output(w, q, qdd);
  return rec->push(rec->ctx, t, w->wpt, w->apt, w->P);
}

/* all entries finite: a NaN or infinity makes the sum of the magnitudes
 * non-finite (so does an overflow of that sum, above 1e308: diverged too) */
static int finite_vec(const double *x, int n) {
  /* x * 0 is 0 for finite x and NaN for an infinity or a NaN: the sum is
   * NaN exactly when an entry is not finite (and cannot overflow) */
  v2d s = {0, 0}, z = {0, 0};
  int i = 0;
  for (; i + 1 < n; i += 2) s += ld2(x + i) * z;
  double t = s[0] + s[1];
  for (; i < n; i++) t += x[i] * 0.0;
  return !isnan(t);
}

int bl_engine_run(const bl_solver *s, const bl_structure *st, double v, const bl_run_opts *opt,
                  const bl_recorder *rec, bl_run_info *info, bl_error *err) {
  return bl_engine_run_x(s, st, v, opt, rec, info, NULL, err);
}

static double energy(const bl_structure *st, const double *d, const double *v, double *tmp) {
  double e = 0;
  bl_arrow_matvec(&st->M, v, tmp);
  e += dot(v, tmp, st->nq);
  bl_arrow_matvec(&st->K, d, tmp);
  e += dot(d, tmp, st->nq);
  return 0.5 * e;
}

int bl_engine_run_x(const bl_solver *s, const bl_structure *st, double v, const bl_run_opts *opt,
                    const bl_recorder *rec, bl_run_info *info, const bl_engine_extra *xtra, bl_error *err) {
  work w;
  memset(&w, 0, sizeof w);
  w.s = s, w.st = st, w.v = v, w.vc = (xtra && xtra->no_convective) ? 0.0 : v, w.sp = st->sparse_d, w.nb = st->nb, w.nq = st->nq, w.na = (xtra && xtra->no_train) ? 0 : s->axles.n, w.Pst = s->axles.load_N;
  w.no_forces = opt->no_forces;
  w.full_elim = xtra && xtra->full_elimination;
  w.n_dec = xtra ? xtra->n_decoupled : NULL;
  int na = w.na, nq = w.nq, rc = 0;
  size_t nan_ = (size_t)na + 1, gq = (size_t)na * nq + 1;
  w.axle_car = calloc(nan_, sizeof(int));
  w.mass = calloc(nan_, sizeof(double));
  w.dyn = calloc(nan_, sizeof(int));
  w.x = calloc(nan_, sizeof(double)), w.r0 = calloc(nan_, sizeof(double));
  w.r1 = calloc(nan_, sizeof(double)), w.r2 = calloc(nan_, sizeof(double));
  w.on = calloc(nan_, 1), w.slot = calloc(nan_, sizeof(int)), w.sax = calloc(nan_, sizeof(int));
  w.gz = calloc(nan_, 1), w.hz = calloc(nan_, 1), w.bz = calloc(nan_, 1);
  w.G = calloc(gq, sizeof(double)), w.G1 = calloc(gq, sizeof(double)), w.G2 = calloc(gq, sizeof(double));
  w.H = calloc(gq, sizeof(double)), w.Y = calloc(gq, sizeof(double));
  w.ut = calloc(nan_, sizeof(double)), w.udt = calloc(nan_, sizeof(double)), w.uddc = calloc(nan_, sizeof(double));
  w.sc = calloc(nan_, sizeof(double)), w.sk = calloc(nan_, sizeof(double)), w.kap = calloc(nan_, sizeof(double));
  w.rhs = calloc((size_t)nq + 1, sizeof(double)), w.tmpq = calloc((size_t)nq + 1, sizeof(double));
  w.cap = calloc(nan_ * nan_, sizeof(double)), w.capb = calloc(nan_, sizeof(double));
  w.cappiv = calloc(nan_, sizeof(int));
  w.T = calloc((size_t)nq * (nan_ + 8) + 1, sizeof(double)), w.Tt = calloc((size_t)st->nb * (nan_ + 8) + 1, sizeof(double));
  w.capx = calloc(nan_ * (nan_ + 8), sizeof(double));
  w.P = calloc(nan_, sizeof(double));
  {
    size_t nn = (size_t)st->nb + nan_;
    w.bcol = calloc(nan_ * 3 * ((size_t)st->nb + 1), sizeof(double));
    w.dense = calloc(nn * nn, sizeof(double)), w.dense_b = calloc(nn, sizeof(double));
    w.dense_piv = calloc(nn, sizeof(int));
    w.zs = calloc(nan_ * ((size_t)st->nb + 2), sizeof(double));
    w.ub = calloc((size_t)st->nb * 8 + 1, sizeof(double)), w.bm = calloc(64, sizeof(double));
  }
  w.npts = opt->npoints;
  w.wpt = calloc((size_t)w.npts + 1, sizeof(double)), w.apt = calloc((size_t)w.npts + 1, sizeof(double));
  w.phi = calloc((size_t)w.npts * st->nb + 1, sizeof(double));
  double *d = NULL, *vel = NULL, *a = NULL, *dt_ = NULL, *vt = NULL, *k1 = NULL, *k2 = NULL, *k3 = NULL, *k4 = NULL;
  if (!w.axle_car || !w.mass || !w.x || !w.gz || !w.hz || !w.bz || !w.sax || !w.G || !w.H || !w.Y || !w.cap || !w.phi || !w.P || !w.bcol || !w.T ||
      !w.Tt || !w.capx ||
      !w.dense || !w.dense_b || !w.dense_piv || !w.zs || !w.ub || !w.bm) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory (integrator workspace)");
    goto done;
  }
  if (st->border && !st->sparse_d) { /* internal contract, see engine.h */
    rc = bl_error_set(err, BL_EINVAL, "structure with a moving border but dense contacts is not supported");
    goto done;
  }
  if (cars_init(&w)) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory (train blocks)");
    goto done;
  }
  w.ez = calloc((size_t)w.nz + 1, sizeof(double));
  w.bmlu = calloc(64 * ((size_t)w.ncar + 1), sizeof(double)), w.bmpiv = calloc(8 * ((size_t)w.ncar + 1), sizeof(int));
  w.bmkey = calloc((size_t)w.ncar + 1, sizeof(unsigned)), w.bmcs = calloc((size_t)w.ncar + 1, sizeof(coefset *));
  w.cm = calloc((size_t)w.ncar + 1, sizeof(int)), w.cdec = calloc((size_t)w.ncar + 1, 1);
  if (!w.bmlu || !w.bmpiv || !w.bmkey || !w.bmcs || !w.cm || !w.cdec) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory (train blocks)");
    goto done;
  }
  int n = nq + w.nz;
  d = calloc((size_t)n, sizeof(double)), vel = calloc((size_t)n, sizeof(double)), a = calloc((size_t)n, sizeof(double));
  dt_ = calloc((size_t)n, sizeof(double)), vt = calloc((size_t)n, sizeof(double));
  k1 = calloc((size_t)n * 2, sizeof(double)), k2 = calloc((size_t)n * 2, sizeof(double));
  k3 = calloc((size_t)n * 2, sizeof(double)), k4 = calloc((size_t)n * 2, sizeof(double));
  if (!w.ez || !d || !vel || !a || !dt_ || !vt || !k1 || !k2 || !k3 || !k4) {
    rc = bl_error_set(err, BL_ENOMEM, "out of memory (state vectors)");
    goto done;
  }
  for (int i = 0; i < w.npts; i++)
    for (int m = 0; m < st->nb; m++) bl_bridge_mode_eval(st->bm, m, opt->x[i], &w.phi[(size_t)i * st->nb + m], NULL, NULL);

  if ((st->kernel[0] || st->kernel[1]) && !w.sp && !(xtra && xtra->direct_woodbury)) {
    size_t n8 = nan_ * 8;
    w.kth = calloc(nan_, sizeof(double)), w.kW = calloc(3 * nan_ * nan_, sizeof(double));
    w.kscr = calloc(4 * nan_ * ((size_t)st->nb + 1), sizeof(double));
    w.ky0 = calloc((size_t)nq + 1, sizeof(double)), w.kz = calloc((size_t)nq + 1, sizeof(double));
    w.kp = calloc(3 * nan_, sizeof(double)), w.kq = calloc(4 * nan_, sizeof(double));
    w.ka0 = calloc(n8, sizeof(double)), w.ka1 = calloc(n8, sizeof(double)), w.ka2 = calloc(nan_, sizeof(double));
    w.kl = calloc(n8, sizeof(int)), w.kn = calloc(nan_, sizeof(int)), w.kax = calloc(nan_, sizeof(int));
    if (!w.kth || !w.kW || !w.kscr || !w.ky0 || !w.kz || !w.kp || !w.kq || !w.ka0 || !w.ka1 || !w.ka2 || !w.kl ||
        !w.kn || !w.kax) {
      rc = bl_error_set(err, BL_ENOMEM, "out of memory (integrator workspace)");
      goto done;
    }
  }
  double dt = s->model.solver.dt;
  int rk4 = s->model.solver.integrator == BL_INTEG_RK4;
  const double beta = 0.25, gamma = 0.5;
  int e0 = coefset_init(&w, &w.cs0, 0.0, 0.0);
  int e1 = rk4 ? 0 : coefset_init(&w, &w.cs1, gamma * dt, beta * dt * dt);
  if (e0 || e1) {
    rc = bl_error_set(err, (e0 == -1 || e1 == -1) ? BL_ENOMEM : BL_ENUM,
                      "cannot factor the system matrices at speed %g m/s", v);
    goto done;
  }
  double t_after = opt->t_after >= 0 ? opt->t_after : s->model.solver.t_after;
  bl_run_times(s, v, t_after, info);
  long nsteps;
  if ((rc = bl_run_steps(info->t_end, dt, &nsteps, err))) goto done;
  info->nsteps = nsteps, info->dt = dt;
  int modal = rec && rec->push_modal, rs = 0;
  if ((rec && rec->begin && (rs = rec->begin(rec->ctx, w.npts, opt->x, na, dt, nsteps + 1))) ||
      (modal && rec->begin_modal && (rs = rec->begin_modal(rec->ctx, st->nb, w.phi)))) {
    rc = bl_recorder_stopped(rs, v, 0.0, err);
    goto done;
  }
  if (xtra && xtra->d0) memcpy(d, xtra->d0, sizeof(double) * (size_t)nq);
  if (xtra && xtra->energy && xtra->energy_cap > 0) xtra->energy[0] = energy(st, d, vel, w.tmpq);
  /* t = 0: at rest, static equilibrium of the train */
  if (accel(&w, &w.cs0, 0.0, d, vel, a)) {
    rc = bl_error_set(err, BL_ENUM, "singular system at t = 0 s (speed %g m/s)", v);
    goto done;
  }
  if ((rs = modal ? rec->push_modal(rec->ctx, 0.0, d, a) : record(&w, rec, 0.0, d, a))) {
    rc = bl_recorder_stopped(rs, v, 0.0, err);
    goto done;
  }
  /* growth guard: no bridge deflection can exceed 100 times that of all the
   * train's static loads at midspan of the simply supported beam */
  double wref = 0;
  for (int k = 0; k < na; k++) wref += fabs(w.Pst[k]);
  wref *= pow(s->model.bridge.L, 3) / (48.0 * s->model.bridge.EI);
  for (long step = 1; step <= nsteps; step++) {
    double t0 = (step - 1) * dt, t1 = step * dt;
    int bad = 0, fin = -1; /* fin: d and a finite (1), not (0), not yet known (-1) */
    if (!rk4) {
      /* two entries at a time (simd2.h), the same operations per entry */
      const v2d c0 = bc2(dt), c1 = bc2(dt * dt * (0.5 - beta)), c2 = bc2(dt * (1 - gamma));
      const v2d c3 = bc2(beta * dt * dt), c4 = bc2(gamma * dt), zero = {0, 0};
      int i = 0;
      for (; i + 1 < n; i += 2) {
        v2d ai = ld2(a + i);
        st2(dt_ + i, ld2(d + i) + c0 * ld2(vel + i) + c1 * ai);
        st2(vt + i, ld2(vel + i) + c2 * ai);
      }
      for (; i < n; i++) {
        dt_[i] = d[i] + dt * vel[i] + dt * dt * (0.5 - beta) * a[i];
        vt[i] = vel[i] + dt * (1 - gamma) * a[i];
      }
      bad = accel(&w, &w.cs1, t1, dt_, vt, a);
      v2d chk = zero; /* x * 0 is NaN exactly for a non-finite x (finite_vec) */
      for (i = 0; i + 1 < n; i += 2) {
        v2d ai = ld2(a + i), di = ld2(dt_ + i) + c3 * ai;
        st2(d + i, di), st2(vel + i, ld2(vt + i) + c4 * ai);
        chk += di * zero + ai * zero;
      }
      double ck = chk[0] + chk[1];
      for (; i < n; i++) {
        d[i] = dt_[i] + beta * dt * dt * a[i], vel[i] = vt[i] + gamma * dt * a[i];
        ck += d[i] * 0.0 + a[i] * 0.0;
      }
      fin = !isnan(ck);
    } else {
      /* classical RK4 on y = (d, v); a at t0 is known (FSAL) */
      double h = dt;
      for (int i = 0; i < n; i++) k1[i] = vel[i], k1[n + i] = a[i];
      for (int i = 0; i < n; i++) dt_[i] = d[i] + 0.5 * h * k1[i], vt[i] = vel[i] + 0.5 * h * k1[n + i];
      bad |= accel(&w, &w.cs0, t0 + 0.5 * h, dt_, vt, k2 + n);
      memcpy(k2, vt, (size_t)n * sizeof(double));
      for (int i = 0; i < n; i++) dt_[i] = d[i] + 0.5 * h * k2[i], vt[i] = vel[i] + 0.5 * h * k2[n + i];
      bad |= accel(&w, &w.cs0, t0 + 0.5 * h, dt_, vt, k3 + n);
      memcpy(k3, vt, (size_t)n * sizeof(double));
      for (int i = 0; i < n; i++) dt_[i] = d[i] + h * k3[i], vt[i] = vel[i] + h * k3[n + i];
      bad |= accel(&w, &w.cs0, t1, dt_, vt, k4 + n);
      memcpy(k4, vt, (size_t)n * sizeof(double));
      for (int i = 0; i < n; i++) {
        d[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        vel[i] += h / 6 * (k1[n + i] + 2 * k2[n + i] + 2 * k3[n + i] + k4[n + i]);
      }
      bad |= accel(&w, &w.cs0, t1, d, vel, a);
    }
    double qsum = 0;
    for (int i = 0; i < st->nb; i++) qsum += fabs(d[i]);
    if (!bad && wref > 0 && qsum > 100 * wref) {
      rc = bl_error_set(err, BL_ENUM,
                        "time integration unstable at speed %g m/s, t = %.6f s: bridge deflection %.3g m exceeds 100 "
                        "times the static deflection of the whole train (%.3g m); reduce solver.dt (now %g s)",
                        v, t1, qsum, wref, dt);
      goto done;
    }
    if (bad || (fin < 0 ? !finite_vec(d, n) || !finite_vec(a, n) : !fin)) {
      rc = bl_error_set(err, BL_ENUM,
                        "time integration diverged at speed %g m/s, t = %.6f s (non-finite state); try a smaller "
                        "solver.dt (now %g s)",
                        v, t1, dt);
      goto done;
    }
    if (xtra && xtra->energy && step < xtra->energy_cap) xtra->energy[step] = energy(st, d, vel, w.tmpq);
    if ((rs = modal ? rec->push_modal(rec->ctx, t1, d, a) : record(&w, rec, t1, d, a))) {
      rc = bl_recorder_stopped(rs, v, t1, err);
      goto done;
    }
    if (opt->cancel && (step & 255) == 0 && *opt->cancel) {
      rc = bl_error_set(err, BL_ECANCEL, "cancelled at speed %g m/s, t = %.4f s", v, t1);
      goto done;
    }
  }
done:
  free(d), free(vel), free(a), free(dt_), free(vt), free(k1), free(k2), free(k3), free(k4);
  work_free(&w);
  return rc;
}

