/* engine_cars.c - the train blocks of the modal engine: each car's matrices
 * split into internal DOFs z and axle DOFs (the axles are condensed by the
 * corresponding assumption, engine_accel.c), and, per coefficient set
 * (cg, cb), the condensation of the internal DOFs: the LU and inverse of
 * A = M_ii + cg C_ii + cb K_ii, Y = A^-1 [C_ia, K_ia], the Schur blocks
 * P = [C_aa, K_aa] - E Y with E = cg C_ai + cb K_ai, and the constant part
 * Ahat = M + cg C + cb K of the structure with the set-up of its solve. */
#include <stdlib.h>
#include "engine_impl.h"

/* the internal DOFs of car j: none for load cars and in loads mode */
int bl_eng_car_ni(const eng_ws *w, int j) {
  const bl_solver *s = w->s;
  const bl_car *car = &s->model.train.cars.cars[j];
  int ni, n = bl_car_dofs(car, &ni);
  if (s->model.train.vehicle == BL_VEHICLE_LOADS || car->kind == BL_CAR_LOADS || n == 0) return 0;
  return ni;
}

/* the blocks of every car (w->ncar set and w->cars allocated by the workspace) */
int bl_eng_cars_init(eng_ws *w) {
  const bl_solver *s = w->s;
  const bl_train *tr = &s->model.train.cars;
  int z0 = 0, ax = 0;
  for (int j = 0; j < w->ncar; j++) {
    if ((j & 1023) == 1023 && w->cancel && *w->cancel) return -3; /* a long train: Ctrl-C is seen within milliseconds */
    const bl_car *car = &tr->cars[j];
    eng_car *b = &w->cars[j];
    int ni, n = bl_car_dofs(car, &ni);
    int na = car->naxles;
    if (ax + na > w->na) return -1;
    b->ax0 = ax;
    b->na = na;
    if (bl_eng_car_ni(w, j) == 0) {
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
    eng_car *b = &w->cars[j];
    b->oa = oa, b->on = on, b->onn = onn;
    oa += (size_t)b->ni * b->ni, on += (size_t)b->ni * b->na, onn += (size_t)b->na * b->na;
  }
  return ax == w->na ? 0 : -1;
}

int bl_eng_coefs_init(eng_ws *w, eng_coefs *c, double cg, double cb, const bl_rail_kernel *kern) {
  const bl_structure *st = w->st;
  c->cg = cg, c->cb = cb;
  size_t oa = 0, on = 0, onn = 0;
  for (int j = 0; j < w->ncar; j++) {
    if ((j & 1023) == 1023 && w->cancel && *w->cancel) return -3; /* a long train: Ctrl-C is seen within milliseconds */
    eng_car *cb_ = &w->cars[j];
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
  c->kern = kern;
  c->solve = st->border ? &bl_eng_solve_active : kern ? &bl_eng_solve_kernel : &bl_eng_solve_woodbury;
  return c->solve->setup(w, c) ? -2 : 0;
}
