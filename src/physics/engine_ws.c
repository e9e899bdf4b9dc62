/* engine_ws.c - the workspace of one crossing: every array of eng_ws and of
 * its coefficient sets in one zeroed allocation.  The sizes are computed
 * first (the same layout function run without a base), so the run checks
 * one pointer and nothing is allocated while it integrates.
 *
 * The moving coupling is of low rank: only the axles on the track
 * (x_lo <= x_k <= x_hi) have a row in G, H and the capacitance, so every
 * array indexed by slot has the size of the most axles on the track at one
 * time (nslot, from the axle spacings), not of the train: the workspace
 * grows linearly with the train's length, except the rail-mode tables of
 * Approach 1 (kd: the kernel at every axle pair's spacing, 3 na^2 per
 * coefficient set; a long train is refused before it is allocated). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "engine_impl.h"

typedef struct layout {
  char *base; /* NULL: only count */
  size_t off;
} layout;

/* n elements of size bytes, 64-byte aligned (a cache line: the per-step
 * arrays do not share lines) */
static void *take(layout *l, size_t n, size_t size) {
  size_t off = (l->off + 63) & ~(size_t)63;
  l->off = off + n * size;
  return l->base ? l->base + off : NULL;
}

static void take_arrow(layout *l, bl_arrow *a, int nb, int nd) {
  size_t b = (size_t)nb, d = (size_t)nd;
  a->nb = nb, a->nd = nd;
  a->Q = take(l, b * b + 1, sizeof(double)), a->U = take(l, b * d + 1, sizeof(double));
  a->L = take(l, d * b + 1, sizeof(double)), a->D = take(l, d + 1, sizeof(double));
}

static void take_arrow_lu(layout *l, bl_arrow_lu *f, int nb, int nd) {
  size_t b = (size_t)nb, d = (size_t)nd;
  f->nb = nb, f->nd = nd, f->A = NULL;
  f->S = take(l, b * b + 1, sizeof(double)), f->ipiv = take(l, b + 1, sizeof(int));
  f->Dinv = take(l, d + 1, sizeof(double)), f->tmp = take(l, b + 1, sizeof(double));
  f->Sinv = take(l, b * b + 1, sizeof(double));
  f->UD = take(l, b * d + 1, sizeof(double)), f->LT = take(l, b * d + 1, sizeof(double));
}

/* the per-car block sizes of a coefficient set: sum ni^2, ni na, na^2 */
static void car_sizes(const eng_ws *w, size_t *tot, size_t *tna, size_t *tnn, size_t *nz) {
  const bl_train *tr = &w->s->model.train.cars;
  *tot = *tna = *tnn = *nz = 0;
  for (int j = 0; j < w->ncar; j++) {
    size_t ni = (size_t)bl_eng_car_ni(w, j), na = (size_t)tr->cars[j].naxles;
    *tot += ni * ni, *tna += ni * na, *tnn += na * na, *nz += ni;
  }
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The most axles with x_lo <= x_k(t) <= x_hi at one time.  All axles move
 * together, x_k = -L0 + v t - d_k, so those on the track are the d_k in a
 * window of length x_hi - x_lo: the largest count over windows starting at
 * an axle (sorted d), with a margin for the rounding of x_k (a larger count
 * only costs memory; bl_eng_accel refuses a step with more); -1 when the
 * sorted copy cannot be allocated. */
static int max_on_track(const bl_solver *s, const bl_structure *st, int na) {
  double W = st->x_hi - st->x_lo;
  if (na <= 1 || !isfinite(W) || !(W >= 0)) return na;
  double *d = malloc(sizeof(double) * (size_t)na);
  if (!d) return -1;
  memcpy(d, s->axles.d_m, sizeof(double) * (size_t)na);
  qsort(d, (size_t)na, sizeof *d, cmp_double);
  double tol = 1e-9 * (W + fabs(st->x_lo) + fabs(st->x_hi) + fabs(d[0]) + fabs(d[na - 1])) + 1e-9;
  int best = 1;
  for (int i = 0, j = 0; i < na; i++) {
    if (j < i) j = i;
    while (j < na && d[j] - d[i] <= W + tol) j++;
    if (j - i > best) best = j - i;
  }
  free(d);
  return best;
}

static void place(eng_ws *w, layout *l, int ncs, int kern_tables) {
  const bl_structure *st = w->st;
  size_t tot, tna, tnn, nz;
  car_sizes(w, &tot, &tna, &tnn, &nz);
  /* na1: per axle; ns1: per slot (an axle on the track) */
  size_t na1 = (size_t)w->na + 1, ns1 = (size_t)w->nslot + 1, nq = (size_t)w->nq, nb = (size_t)st->nb,
         gq = (size_t)w->nslot * nq + 1;
  size_t nc1 = (size_t)w->ncar + 1, n = nq + nz, nn = nb + ns1, npts = (size_t)w->npts;
  const size_t D = sizeof(double), SI = sizeof(int);
  w->cars = take(l, nc1, sizeof(eng_car));
  w->idle = take(l, nc1, 1), w->gone = take(l, nc1, 1);
  w->axle_car = take(l, na1, SI), w->mass = take(l, na1, D);
  w->x = take(l, na1, D), w->r0 = take(l, na1, D), w->r1 = take(l, na1, D), w->r2 = take(l, na1, D);
  w->on = take(l, na1, 1), w->slot = take(l, na1, SI), w->sax = take(l, ns1, SI);
  w->gz = take(l, ns1, 1), w->hz = take(l, ns1, 1), w->bz = take(l, ns1, 1);
  w->G = take(l, gq, D), w->G1 = take(l, gq, D), w->G2 = take(l, gq, D), w->H = take(l, gq, D);
  w->ut = take(l, na1, D), w->udt = take(l, na1, D), w->uddc = take(l, na1, D);
  w->sc = take(l, na1, D), w->sk = take(l, na1, D), w->kap = take(l, na1, D);
  w->rhs = take(l, nq + 1, D), w->tmpq = take(l, nq + 1, D);
  w->cap = take(l, ns1 * ns1, D), w->capb = take(l, ns1, D), w->cappiv = take(l, ns1, SI);
  w->T = take(l, nq * (ns1 + 8) + 1, D), w->Tt = take(l, nb * (ns1 + 8) + 1, D);
  w->capx = take(l, ns1 * (ns1 + 8), D);
  w->P = take(l, na1, D);
  w->bcol = take(l, ns1 * 3 * (nb + 1), D);
  w->dense = take(l, nn * nn, D), w->dense_b = take(l, nn, D), w->dense_piv = take(l, nn, SI);
  w->zs = take(l, ns1 * (nb + 2), D), w->ub = take(l, nb * 8 + 1, D);
  w->wpt = take(l, npts + 1, D), w->apt = take(l, npts + 1, D), w->phi = take(l, npts * nb + 1, D);
  w->ez = take(l, nz + 1, D);
  w->bmlu = take(l, 64 * nc1, D), w->bmpiv = take(l, 8 * nc1, SI);
  w->bmkey = take(l, nc1, sizeof(unsigned)), w->bmcs = take(l, nc1, sizeof(eng_coefs *));
  w->cm = take(l, nc1, SI), w->cdec = take(l, nc1, 1);
  w->d = take(l, n, D), w->vel = take(l, n, D), w->a = take(l, n, D);
  w->dt_ = take(l, n, D), w->vt = take(l, n, D);
  w->k1 = take(l, 2 * n, D), w->k2 = take(l, 2 * n, D), w->k3 = take(l, 2 * n, D), w->k4 = take(l, 2 * n, D);
  if (kern_tables) {
    size_t n8 = ns1 * 8;
    w->kth = take(l, ns1, D), w->kW = take(l, 3 * ns1 * ns1, D), w->kscr = take(l, 4 * ns1 * (nb + 1), D);
    w->ky0 = take(l, nq + 1, D), w->kz = take(l, nq + 1, D);
    w->kp = take(l, 3 * ns1, D), w->kq = take(l, 4 * ns1, D);
    w->ka0 = take(l, n8, D), w->ka1 = take(l, n8, D), w->ka2 = take(l, ns1, D);
    w->kl = take(l, n8, SI), w->kn = take(l, ns1, SI), w->kax = take(l, ns1, SI);
  }
  for (int i = 0; i < ncs; i++) {
    eng_coefs *c = &w->cs[i];
    c->Alu = take(l, tot + 1, D), c->Ainv = take(l, tot + 1, D), c->AinvT = take(l, tot + 1, D);
    c->ET = take(l, tna + 1, D), c->piv = take(l, nz + 1, SI);
    c->YC = take(l, tna + 1, D), c->YK = take(l, tna + 1, D), c->E = take(l, tna + 1, D);
    c->PC = take(l, tnn + 1, D), c->PK = take(l, tnn + 1, D), c->PA = take(l, tnn + 1, D), c->PB = take(l, tnn + 1, D);
    take_arrow(l, &c->Ahat, st->nb, st->nd);
    take_arrow_lu(l, &c->lu, st->nb, st->nd);
    c->kd = kern_tables ? take(l, 3 * ((size_t)w->na * w->na + 1), D) : NULL;
  }
}

/* w->s, st, na, nq, npts set; sets ncar and every array */
int bl_eng_ws_alloc(eng_ws *w, int ncs, int kern_tables) {
  w->ncar = w->na == 0 ? 0 : w->s->model.train.cars.ncars;
  if ((w->nslot = max_on_track(w->s, w->st, w->na)) < 0) return BL_ENOMEM;
  w->ncs = ncs;
  layout l = {NULL, 0};
  place(w, &l, ncs, kern_tables);
  if (!(w->mem = calloc(1, l.off + 64))) return BL_ENOMEM;
  /* the offsets are relative to a 64-byte boundary */
  l.base = (char *)(((uintptr_t)w->mem + 63) & ~(uintptr_t)63), l.off = 0;
  place(w, &l, ncs, kern_tables);
  return 0;
}

size_t bl_eng_ws_bytes(const bl_solver *s, const bl_structure *st, int npts) {
  eng_ws w;
  memset(&w, 0, sizeof w);
  w.s = s, w.st = st, w.na = s->axles.n, w.nq = st->nq, w.npts = npts;
  w.ncar = w.na == 0 ? 0 : s->model.train.cars.ncars;
  if ((w.nslot = max_on_track(s, st, w.na)) < 0) return 0;
  double cg[BL_STEP_NCOEF], cb[BL_STEP_NCOEF];
  int ncs = bl_eng_step_for(s->model.solver.integrator)->coefs(s->model.solver.dt, cg, cb), kern = 0;
  if (!st->sparse_d)
    for (int i = 0; i < ncs; i++) kern |= st->kernel[i] != NULL;
  layout l = {NULL, 0};
  place(&w, &l, ncs, kern);
  return l.off + 64;
}

int bl_eng_ws_check(const bl_solver *s, const bl_structure *st, bl_error *err) {
  if (!st || s->axles.n <= 0) return 0;
  size_t need = bl_eng_ws_bytes(s, st, 0);
  if (need == 0) return bl_error_set(err, BL_ENOMEM, "out of memory (the size of the integrator workspace)");
  if (need <= BL_ENG_WS_MAX_BYTES) return 0;
  return bl_error_set(err, BL_EINVAL,
                      "the train (train.name = \"%s\": %d cars, %d axles) is too long for the time integration: "
                      "its workspace would need %.4g GiB, more than the limit of %.4g GiB (Approach 1's rail-mode "
                      "tables hold every pair of axles; the other arrays grow with the train's length and the "
                      "axles on the track at one time); use a shorter train",
                      s->model.train.name, s->model.train.cars.ncars, s->axles.n, (double)need / (1 << 30),
                      (double)BL_ENG_WS_MAX_BYTES / (1 << 30));
}

void bl_eng_ws_free(eng_ws *w) {
  free(w->mem);
  w->mem = NULL;
}
