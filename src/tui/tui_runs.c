/* tui_runs.c - kept runs, baseline, overlay and sweep families. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "tui_fields.h"
#include "tui_runs.h"

tui_run *tui_run_new(tui_run_kind kind, const bl_model *m) {
  tui_run *r = calloc(1, sizeof *r);
  if (!r) return NULL;
  r->kind = kind;
  r->complete = 1;
  r->L = bl_model_deck_length(m); /* a chain: the whole deck */
  for (const bl_param *p = bl_params(); p->path && r->nsnap < TUI_SNAP_MAX; p++) {
    r->snap_path[r->nsnap] = p->path;
    tui_value_display(m, p, r->snap_val[r->nsnap], TUI_SNAP_LEN);
    r->nsnap++;
  }
  r->key = tui_model_key(m, 1); /* NULL only means the run is never reused */
  return r;
}

char *tui_model_key(const bl_model *m, int with_study) {
  size_t cap = 4096, n = 0;
  char *k = malloc(cap);
  if (!k) return NULL;
  k[0] = '\0';
  for (const bl_param *p = bl_params(); p->path; p++) {
    if (with_study ? strcmp(p->path, "study.speed") == 0 : strncmp(p->path, "study.", 6) == 0) continue;
    char v[600];
    tui_value_edit(m, p, v, sizeof v);
    size_t need = strlen(p->path) + strlen(v) + 3;
    if (n + need >= cap) {
      char *nk = realloc(k, cap = 2 * (n + need));
      if (!nk) return free(k), NULL;
      k = nk;
    }
    n += (size_t)snprintf(k + n, cap - n, "%s=%s\n", p->path, v);
  }
  return k;
}

tui_run *tui_run_clone(const tui_run *r) {
  tui_run *c = malloc(sizeof *c);
  if (!c) return NULL;
  *c = *r;
  c->rows = NULL, c->t = c->w3 = c->a3 = c->af_mid = NULL, c->key = NULL, c->nt = 0;
  c->rows = malloc(sizeof *c->rows * (size_t)(r->nrows > 0 ? r->nrows : 1));
  c->key = r->key ? strdup(r->key) : NULL;
  int bad = !c->rows || (r->key && !c->key);
  if (!bad && r->nrows > 0) memcpy(c->rows, r->rows, sizeof *c->rows * (size_t)r->nrows);
  if (!bad && r->t) {
    bad = tui_run_alloc_trace(c, r->nt) != 0;
    if (!bad) {
      memcpy(c->t, r->t, sizeof(double) * (size_t)r->nt);
      memcpy(c->w3, r->w3, sizeof(double) * 3 * (size_t)r->nt);
      memcpy(c->a3, r->a3, sizeof(double) * 3 * (size_t)r->nt);
      memcpy(c->af_mid, r->af_mid, sizeof(double) * (size_t)r->nt);
    }
  }
  if (bad) {
    tui_run_free(c);
    return NULL;
  }
  return c;
}

void tui_run_free(tui_run *r) {
  if (!r) return;
  free(r->rows);
  free(r->t);
  free(r->w3);
  free(r->a3);
  free(r->af_mid);
  free(r->key);
  free(r);
}

int tui_run_alloc_trace(tui_run *r, long nt) {
  free(r->t), free(r->w3), free(r->a3), free(r->af_mid);
  r->t = malloc(sizeof(double) * (size_t)(nt > 0 ? nt : 1));
  r->w3 = malloc(sizeof(double) * 3 * (size_t)(nt > 0 ? nt : 1));
  r->a3 = malloc(sizeof(double) * 3 * (size_t)(nt > 0 ? nt : 1));
  r->af_mid = malloc(sizeof(double) * (size_t)(nt > 0 ? nt : 1));
  r->nt = nt;
  if (!r->t || !r->w3 || !r->a3 || !r->af_mid) {
    free(r->t), free(r->w3), free(r->a3), free(r->af_mid);
    r->t = r->w3 = r->a3 = r->af_mid = NULL;
    r->nt = 0;
    return BL_ENOMEM;
  }
  return 0;
}

void tui_runs_init(tui_runs *rs) {
  memset(rs, 0, sizeof *rs);
  rs->next_id = 1;
  rs->next_sweep = 1;
  rs->overlay = 3;
}

void tui_runs_free(tui_runs *rs) {
  for (int i = 0; i < rs->n; i++) tui_run_free(rs->r[i]);
  rs->n = 0;
}

const tui_run *tui_runs_get(const tui_runs *rs, int id) {
  for (int i = 0; i < rs->n; i++)
    if (rs->r[i]->id == id) return rs->r[i];
  return NULL;
}

const tui_run *tui_runs_last(const tui_runs *rs) { return rs->n ? rs->r[rs->n - 1] : NULL; }

int tui_runs_new_sweep(tui_runs *rs) { return rs->next_sweep++; }

static const char *short_name(const char *path) {
  const char *dot = strrchr(path, '.');
  return dot ? dot + 1 : path;
}

void tui_run_make_label(const tui_run *r, const tui_run *ref, char *buf, size_t len) {
  size_t n = (size_t)snprintf(buf, len, "#%d", r->id);
  if (r->tag[0] && n < len) n += (size_t)snprintf(buf + n, len - n, " %s", r->tag);
  if (r->kind == TUI_RUN_HISTORY && n < len) n += (size_t)snprintf(buf + n, len - n, " v=%g", r->speed);
  if (ref && !r->tag[0]) {
    int shown = 0, more = 0;
    for (int i = 0; i < r->nsnap && i < ref->nsnap; i++) {
      if (strcmp(r->snap_path[i], ref->snap_path[i]) != 0) continue;
      if (strcmp(r->snap_val[i], ref->snap_val[i]) == 0) continue;
      /* the speed of a single run is already in the label; the study range
       * does not change what a curve means */
      if (strncmp(r->snap_path[i], "study.", 6) == 0) continue;
      /* the workbench picks the solver of its runs (a): against the model
       * as loaded that is no change of the model */
      if (ref->id == 0 && strcmp(r->snap_path[i], "solver.approach") == 0) continue;
      /* "train.name" reads better as "train" than as "name" */
      const char *nm = short_name(r->snap_path[i]);
      int nl = (int)strlen(nm);
      if (strcmp(nm, "name") == 0) nm = r->snap_path[i], nl = (int)strcspn(nm, ".");
      if (shown < 2 && n < len)
        n += (size_t)snprintf(buf + n, len - n, " %.*s=%s", nl, nm, r->snap_val[i]), shown++;
      else
        more++;
    }
    if (more && n < len) n += (size_t)snprintf(buf + n, len - n, " +%d", more);
  }
  if (!r->complete && n < len) snprintf(buf + n, len - n, " (part)");
}

static const tui_run *previous_of_kind(const tui_runs *rs, tui_run_kind kind) {
  for (int i = rs->n - 1; i >= 0; i--)
    if (rs->r[i]->kind == kind) return rs->r[i];
  return NULL;
}

void tui_runs_label(const tui_runs *rs, const tui_run *r, char *buf, size_t len) {
  const tui_run *base = tui_runs_get(rs, rs->baseline);
  const tui_run *ref = base && base->kind == r->kind ? base : previous_of_kind(rs, r->kind);
  if (!ref) ref = rs->origin;
  tui_run_make_label(r, ref, buf, len);
  /* nothing differs from the model as loaded: say so rather than a bare "#1" */
  const char *sp = strchr(buf, ' ');
  if (ref && ref == rs->origin && (!sp || strcmp(sp, " (part)") == 0)) {
    char tail[16];
    snprintf(tail, sizeof tail, "%s", sp ? sp : "");
    size_t n = strlen(buf) - strlen(tail);
    snprintf(buf + n, len - n, " model as loaded%s", tail);
  }
}

const tui_run *tui_runs_find_key(const tui_runs *rs, const char *key) {
  if (!key) return NULL;
  for (int i = rs->n - 1; i >= 0; i--) {
    const tui_run *r = rs->r[i];
    if (r->kind == TUI_RUN_SPECTRUM && r->complete && r->key && strcmp(r->key, key) == 0) return r;
  }
  return NULL;
}

int tui_runs_add(tui_runs *rs, tui_run *r) {
  if (rs->n == TUI_RUNS_MAX) {
    int drop = 0;
    while (drop < rs->n && rs->r[drop]->id == rs->baseline) drop++;
    tui_run_free(rs->r[drop]);
    memmove(&rs->r[drop], &rs->r[drop + 1], sizeof rs->r[0] * (size_t)(rs->n - drop - 1));
    rs->n--;
  }
  r->id = rs->next_id++;
  tui_runs_label(rs, r, r->label, sizeof r->label);
  rs->r[rs->n++] = r;
  return r->id;
}

int tui_runs_pin_last(tui_runs *rs) {
  const tui_run *last = tui_runs_last(rs);
  if (!last) return rs->baseline = 0;
  rs->baseline = rs->baseline == last->id ? 0 : last->id;
  return rs->baseline;
}

static int visible(const tui_runs *rs, const tui_run **out, int max);

int tui_runs_visible(const tui_runs *rs, const tui_run *extra, const tui_run **out, int max) {
  if (!extra) return visible(rs, out, max);
  /* a shallow copy with the run in progress as the latest */
  tui_runs c = *rs;
  if (c.n == TUI_RUNS_MAX) {
    int drop = 0;
    while (drop < c.n && c.r[drop]->id == c.baseline) drop++;
    memmove(&c.r[drop], &c.r[drop + 1], sizeof c.r[0] * (size_t)(c.n - drop - 1));
    c.n--;
  }
  c.r[c.n++] = (tui_run *)extra;
  return visible(&c, out, max);
}

static int visible(const tui_runs *rs, const tui_run **out, int max) {
  const tui_run *last = tui_runs_last(rs);
  if (!last || max <= 0) return 0;
  int n = 0;
  const tui_run *base = tui_runs_get(rs, rs->baseline);
  int start = rs->n;
  if (last->sweep) {
    while (start > 0 && rs->r[start - 1]->sweep == last->sweep) start--;
    /* the pinned baseline is drawn once: not beside the sweep member that
     * reused it (the x1 member of the model as loaded, same model key) */
    for (int i = start; base && i < rs->n; i++)
      if (rs->r[i] != base && rs->r[i]->key && base->key && rs->r[i]->kind == base->kind &&
          strcmp(rs->r[i]->key, base->key) == 0)
        base = NULL;
  } else {
    int k = 0;
    while (start > 0 && k < rs->overlay) {
      start--;
      if (rs->r[start]->kind == last->kind && rs->r[start] != base) k++;
    }
  }
  if (base && base->kind == last->kind) out[n++] = base;
  for (int i = start; i < rs->n && n < max; i++)
    if (rs->r[i]->kind == last->kind && rs->r[i] != base) out[n++] = rs->r[i];
  return n;
}
