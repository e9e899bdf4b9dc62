/* bridgeonly.c - the classical reference model: the bridge beam alone
 * (modes of Sect. 3.1, no track), loaded directly by the axles while they
 * are on the span (0 <= x_k <= Lb).  With train.vehicle = "loads" this is
 * the moving-constant-load model of Fryba; with dynamic cars the vehicles
 * ride directly on the beam.  A chain of decks (share/doc/model.md, multi-span decks): the chain's modes
 * on rigid supports (bridge.h), the axles on the whole deck. */
#include <stdlib.h>
#include <string.h>
#include "modal.h"

typedef struct bo {
  bl_structure st;
  bl_modal_base base;
} bo;

static int bo_contact(const bl_structure *st, int k, double x, double *g, double *g1, double *g2) {
  (void)k;
  for (int m = 0; m < st->nb; m++) bl_bridge_mode_eval(st->bm, m, x, &g[m], &g1[m], &g2[m]);
  return 0;
}

static int bo_prepare(bl_solver *s, bl_error *err) {
  const bl_model *m = &s->model;
  bo *p = calloc(1, sizeof *p);
  if (!p) return bl_error_set(err, BL_ENOMEM, "out of memory (bridge model)");
  s->impl = p;
  int rc = bl_modal_base_new(m, 0, &p->base, err);
  if (rc) return rc;
  int nb = p->base.nb;
  bl_structure *st = &p->st;
  st->nb = nb, st->nd = 0, st->nq = nb;
  st->x_lo = 0, st->x_hi = bl_model_deck_length(m); /* a chain: the whole deck */
  st->bm = p->base.bm, st->contact = bo_contact, st->data = p;
  if (bl_arrow_alloc(&st->M, nb, 0) || bl_arrow_alloc(&st->C, nb, 0) || bl_arrow_alloc(&st->K, nb, 0))
    return bl_error_set(err, BL_ENOMEM, "out of memory (bridge matrices)");
  bl_modal_bridge_blocks(m, &p->base, 0, st->M.Q, st->C.Q, st->K.Q);
  return 0;
}

static int bo_run(const bl_solver *s, double v, const bl_run_opts *opt, const bl_recorder *rec, bl_run_info *info,
                  bl_error *err) {
  const bo *p = s->impl;
  return bl_engine_run(s, &p->st, v, opt, rec, info, err);
}

static void bo_destroy(bl_solver *s) {
  bo *p = s->impl;
  if (!p) return;
  bl_arrow_free(&p->st.M), bl_arrow_free(&p->st.C), bl_arrow_free(&p->st.K);
  bl_modal_base_free(&p->base);
  free(p);
}

static const bl_structure *bo_structure(const bl_solver *s) { return &((const bo *)s->impl)->st; }

const bl_solver_ops bl_bridge_ops = {BL_APPROACH_BRIDGE, bo_prepare, bo_run, bo_destroy, bo_structure, NULL, NULL, NULL, NULL, 1};
