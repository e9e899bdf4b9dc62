/* engine_impl.h - internal to the modal engine (engine*.c): its workspace,
 * the coefficient sets, the linear-solve strategies and the step types.
 *
 * The engine is cut along its seams, one translation unit each:
 *   engine.c          the run loop (start, steps, guards, recorder);
 *   engine_step.c     the integrators as step types (coefficients, apply);
 *   engine_accel.c    the acceleration evaluation for given predictors;
 *   engine_cars.c     the train blocks and their condensation per set;
 *   engine_ws.c       the workspace: sizes, one allocation;
 *   engine_woodbury.c, engine_kernel.c, engine_active.c
 *                     the linear-solve strategies (setup once per set, solve
 *                     at every evaluation).
 * The small kernels every strategy uses are static inline here. */
#ifndef BALLAST_ENGINE_IMPL_H
#define BALLAST_ENGINE_IMPL_H

#include "engine.h"
#include "rail_kernel.h"
#include "simd2.h"
#include "smalllu.h"

typedef struct eng_ws eng_ws;

typedef struct eng_car {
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
  size_t oa, on, onn;   /* offsets of its blocks in the eng_coefs arrays (ni^2, ni na, na^2 per car) */
} eng_car;

typedef struct eng_coefs {  /* everything that depends on (cg, cb) */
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
  const struct eng_solve *solve; /* the linear-solve strategy, chosen once for this set */
} eng_coefs;

struct eng_ws {
  const bl_solver *s;
  const bl_structure *st;
  double v, vc;               /* speed; speed in the convective terms (0 drops them) */
  int nq, nz, na, ncar;
  int nslot;                  /* the most axles on the track at one time: the rows of G and the
                               * size of every array indexed by slot (bl_eng_ws_alloc) */
  int n;                      /* nq + nz: the length of the state vectors */
  int sp, nb;                 /* sparse contact vectors (Approach 2): d-part of g_k is e_k */
  eng_car *cars;
  int *axle_car;
  const double *Pst;
  double *mass;              /* axle masses (0 for load cars / loads mode) */
  /* per-call scratch */
  double *x, *r0, *r1, *r2;  /* axle positions and irregularity */
  unsigned char *on;
  double *G, *G1, *G2, *H;   /* na x nq */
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
  double *rhs, *tmpq, *cap, *capb; /* tmpq: scratch of the energy (bl_engine_extra) */
  double *T, *Tt, *capx;     /* Approach 1 Woodbury: nq, nb, na rows of na + 1 columns padded to 8 */
  int *cappiv;
  double *bcol, *dense, *dense_b; /* Approach 2 active-set solve */
  double *zs, *ub;           /* its per-car blocks: na x nbz (nb + 1 rounded up to even), 8 x nb */
  int *dense_piv;
  eng_coefs cs[BL_STEP_NCOEF]; /* one per coefficient set of the step type (bl_step_coefs) */
  int ncs;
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
  const eng_coefs **bmcs;
  double *P;                 /* contact forces output */
  int no_forces;             /* bl_run_opts.no_forces */
  volatile const int *cancel; /* bl_run_opts.cancel: also looked at in the per-car set-up (-3) */
  int full_elim;             /* bl_engine_extra.full_elimination */
  long *n_dec;               /* bl_engine_extra.n_decoupled */
  unsigned char *idle;       /* per car: not integrated in this call (car_idle) */
  unsigned char *gone;       /* per car: has left the track for good, with no_forces (car_idle case 2;
                              * the axle positions only grow with t from call to call) */
  double *wpt, *apt, *phi;   /* output points */
  int npts;
  /* the state (n each): displacements, velocities, accelerations; the
   * predictors the step evaluates at; RK4's stages (2 n each) */
  double *d, *vel, *a, *dt_, *vt, *k1, *k2, *k3, *k4;
  void *mem;                 /* the one allocation all the arrays above live in */
};

/* A linear-solve strategy (SUNDIALS-like setup/solve): setup runs once per
 * coefficient set after Ahat is formed (0, or -1 when singular); solve finds
 * q'' from (Ahat + G H^T) q'' = rhs for the nr axles on the track (0, or -1
 * when singular). */
typedef struct eng_solve {
  const char *name;
  int (*setup)(eng_ws *w, eng_coefs *c);
  int (*solve)(eng_ws *w, const eng_coefs *c, int nr, double *qdd);
} eng_solve;

extern const eng_solve bl_eng_solve_woodbury; /* Approach 1, bridge only: engine_woodbury.c */
extern const eng_solve bl_eng_solve_kernel;   /* Approach 1 with the rail-mode tables: engine_kernel.c */
extern const eng_solve bl_eng_solve_active;   /* Approach 2, moving border: engine_active.c */

/* A step type (GSL ode-initval2 style): the coefficient sets (cg, cb) the
 * accelerations are solved with (bl_step_coefs), and apply, one step of
 * length dt from t0 to t1 (both given: t1 = step dt exactly, not t0 + dt)
 * of the state (w->d, w->vel, w->a); returns 0, or -1
 * when an evaluation failed; *fin: 1 the new state is finite, 0 it is not,
 * -1 not checked. */
typedef struct eng_step {
  const char *name;
  int (*coefs)(double dt, double cg[BL_STEP_NCOEF], double cb[BL_STEP_NCOEF]);
  int (*apply)(eng_ws *w, double t0, double t1, double dt, int *fin);
} eng_step;

extern const eng_step bl_eng_step_newmark, bl_eng_step_rk4;
const eng_step *bl_eng_step_for(bl_integrator integ);

/* The workspace (engine_ws.c): every array in one allocation, sized from
 * the solver, the structure and the run options; 0 or BL_ENOMEM. */
int bl_eng_ws_alloc(eng_ws *w, int ncs, int kern_tables);
/* The bytes bl_eng_ws_alloc takes for a crossing of s with npts output
 * points (0: out of memory finding it), and the check of that size against BL_ENG_WS_MAX_BYTES made when
 * a modal solver is prepared: a train whose workspace would exceed it is
 * refused (BL_EINVAL, naming its cars, axles, the size and the limit)
 * before anything of its size is allocated (a long train: Ctrl-C is seen within milliseconds). */
#define BL_ENG_WS_MAX_BYTES ((size_t)2 << 30)
size_t bl_eng_ws_bytes(const bl_solver *s, const bl_structure *st, int npts);
int bl_eng_ws_check(const bl_solver *s, const bl_structure *st, bl_error *err);
void bl_eng_ws_free(eng_ws *w);
/* The train blocks (engine_cars.c): the ni internal DOFs of car j, and the
 * blocks of every car filled in (0, or -1 when the train's axles differ
 * from the solver's axle list). */
int bl_eng_car_ni(const eng_ws *w, int j);
int bl_eng_cars_init(eng_ws *w);
/* The coefficient set (cg, cb): per-car condensation, Ahat and the set-up
 * of its solve strategy; 0, or -2 when a matrix is singular. */
int bl_eng_coefs_init(eng_ws *w, eng_coefs *c, double cg, double cb, const bl_rail_kernel *kern);
/* The accelerations acc = [q'', z''] at time t for predictors (d, v) (engine_accel.c); 0 or -1 (singular). */
int bl_eng_accel(eng_ws *w, const eng_coefs *c, double t, const double *d, const double *v, double *acc);

/* per-car offsets into the eng_coefs arrays */
static inline void car_offsets(const eng_ws *w, int j, size_t *oa, size_t *on, size_t *onn) {
  const eng_car *b = &w->cars[j];
  *oa = b->oa, *on = b->on, *onn = b->onn;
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

#endif
