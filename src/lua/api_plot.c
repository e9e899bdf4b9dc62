/* api_plot.c - ballast.plot{...}: one or several series through gnuplot
 * (plot.h), to a PNG file or as a text plot.  Every string and number goes
 * to plot.h, which passes them to gnuplot as data, never as commands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ballast/info.h"
#include "ballast/plot.h"
#include "api_internal.h"

static const char *opt_label(lua_State *L, int t, const char *name) {
  const char *s = NULL;
  bl_api_opt_string(L, t, 1, name, &s);
  return s;
}

/* ballast.plot{ series = { {label=, x=, y=, ylo=, yhi=, style=}, ... }, title=, xlabel=,
 *               ylabel=, png=path | dumb=true, vmarks={x... or {x=, label=}...},
 *               vmarks_key=, resonance=MODEL, markers="coupled"|"rigid"|"none",
 *               hline= y or {y=, label=}, legend=, width=, height=, yrange={lo, hi} }
 * resonance: markers at the resonance speeds v_i = d_c f1 / i of eq. (45)
 * of that model (in m/s), f1 as `markers` says (default coupled: the
 * track-bridge system as ballast.modes; rigid: eq. 46), with a legend
 * entry naming f1 (instead of vmarks); vmarks_key: legend entry of vmarks.
 * style: "lines", "dashed", "dotted", "points", "linespoints" (default:
 * lines, with point symbols in images of more than four series); legend:
 * "below" (default), "columns" (below, side by side), "right" (outside),
 * "inside" or "none".
 * Returns nothing for PNG; the text for dumb (also printed on stdout unless
 * quiet=true). */
static int api_plot(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  static const char *const keys[] = {"series", "title", "xlabel", "ylabel", "png", "dumb", "vmarks",
                                     "hline", "width", "height", "quiet", "legend", "vmarks_key", "resonance",
                                     "markers", "yrange", NULL};
  bl_api_opt_keys(L, 1, 1, keys);
  bl_plot pl;
  memset(&pl, 0, sizeof pl);
  pl.title = opt_label(L, 1, "title");
  pl.xlabel = opt_label(L, 1, "xlabel");
  pl.ylabel = opt_label(L, 1, "ylabel");
  bl_api_opt_int(L, 1, 1, "width", &pl.width);
  bl_api_opt_int(L, 1, 1, "height", &pl.height);
  if (pl.width < 0 || pl.width > 10000 || pl.height < 0 || pl.height > 10000)
    return luaL_argerror(L, 1, "fields 'width', 'height': expected 0..10000");
  const char *png = opt_label(L, 1, "png");
  int dumb = 0, quiet = 0;
  bl_api_opt_bool(L, 1, 1, "dumb", &dumb);
  bl_api_opt_bool(L, 1, 1, "quiet", &quiet);
  if (!png && !dumb) return luaL_argerror(L, 1, "give png = \"file.png\" or dumb = true");
  const char *legend = opt_label(L, 1, "legend");
  if (legend) {
    static const char *const LEG[] = {"below", "columns", "right", "inside", "none", NULL};
    int k = 0;
    while (LEG[k] && strcmp(LEG[k], legend) != 0) k++;
    if (!LEG[k])
      return luaL_argerror(L, 1, lua_pushfstring(L, "field 'legend': '%s' is not a placement (allowed: below, "
                                                    "columns, right, inside, none)", legend));
    pl.key = (bl_key_pos)k; /* same order as bl_key_pos */
  }
  if (png && dumb) return luaL_argerror(L, 1, "give either png or dumb, not both");

  if (lua_getfield(L, 1, "series") != LUA_TTABLE)
    return luaL_argerror(L, 1, lua_pushfstring(L, "field 'series': table expected, got %s", luaL_typename(L, -1)));
  int st = lua_gettop(L);
  lua_Integer ns = luaL_len(L, st);
  if (ns < 1 || ns > 64) return luaL_argerror(L, 1, "field 'series': give 1..64 series");
  bl_series *ser = lua_newuserdatauv(L, (size_t)ns * sizeof *ser, 0);
  memset(ser, 0, (size_t)ns * sizeof *ser);
  for (lua_Integer i = 1; i <= ns; i++) {
    luaL_checkstack(L, 8, "too many series");
    if (lua_geti(L, st, i) != LUA_TTABLE)
      return luaL_argerror(L, 1, lua_pushfstring(L, "series[%I]: table expected, got %s", i, luaL_typename(L, -1)));
    int t = lua_gettop(L);   /* stays on the stack: anchors its label and arrays */
    bl_series *s = &ser[i - 1];
    s->label = opt_label(L, t, "label");
    int nx = 0, ny = 0, nlo = 0, nhi = 0;
    s->x = bl_api_opt_numbers(L, t, 1, "x", &nx);
    s->y = bl_api_opt_numbers(L, t, 1, "y", &ny);
    if (!s->x || !s->y)
      return luaL_argerror(L, 1, lua_pushfstring(L, "series[%I]: needs x and y lists", i));
    if (nx != ny)
      return luaL_argerror(L, 1, lua_pushfstring(L, "series[%I]: x has %d values, y has %d", i, nx, ny));
    s->n = nx;
    const char *style = opt_label(L, t, "style");
    if (style) {
      static const char *const ST[] = {"auto", "lines", "dashed", "dotted", "points", "linespoints", NULL};
      int k = 0;
      while (ST[k] && strcmp(ST[k], style) != 0) k++;
      if (!ST[k])
        return luaL_argerror(L, 1, lua_pushfstring(L, "series[%I]: style '%s' is not one of lines, dashed, dotted, "
                                                      "points, linespoints", i, style));
      s->style = (bl_style)k; /* same order as bl_style */
    }
    s->ylo = bl_api_opt_numbers(L, t, 1, "ylo", &nlo);
    s->yhi = bl_api_opt_numbers(L, t, 1, "yhi", &nhi);
    if ((s->ylo != NULL) != (s->yhi != NULL) || (s->ylo && (nlo != nx || nhi != nx)))
      return luaL_argerror(L, 1, lua_pushfstring(L, "series[%I]: ylo and yhi go together, as long as x", i));
  }
  pl.nseries = (int)ns;
  pl.series = ser;

  /* vertical markers: numbers, or {x=, label=} */
  if (lua_getfield(L, 1, "vmarks") != LUA_TNIL) {
    if (!lua_istable(L, -1)) return luaL_argerror(L, 1, "field 'vmarks': table expected");
    int vt = lua_gettop(L);
    lua_Integer nv = luaL_len(L, vt);
    if (nv > 64) return luaL_argerror(L, 1, "field 'vmarks': at most 64 markers");
    double *vx = lua_newuserdatauv(L, (size_t)(nv ? nv : 1) * sizeof *vx, 0);
    const char **vl = lua_newuserdatauv(L, (size_t)(nv ? nv : 1) * sizeof *vl, 0);
    for (lua_Integer i = 1; i <= nv; i++) {
      int ty = lua_geti(L, vt, i);
      vl[i - 1] = NULL;
      if (ty == LUA_TNUMBER) {
        vx[i - 1] = lua_tonumber(L, -1);
      } else if (ty == LUA_TTABLE) {
        int mt = lua_gettop(L);
        if (!bl_api_opt_number(L, mt, 1, "x", &vx[i - 1]))
          return luaL_argerror(L, 1, lua_pushfstring(L, "vmarks[%I]: needs x", i));
        vl[i - 1] = opt_label(L, mt, "label");
      } else {
        return luaL_argerror(L, 1, lua_pushfstring(L, "vmarks[%I]: number or {x=, label=} expected, got %s", i,
                                                   luaL_typename(L, -1)));
      }
      lua_pop(L, 1);   /* the marker table stays anchored in vmarks */
    }
    pl.nvmarks = (int)nv;
    pl.vmarks = vx;
    pl.vmark_labels = vl;
  } else {
    lua_pop(L, 1);
  }
  pl.vmark_key = opt_label(L, 1, "vmarks_key");
  /* resonance markers of a model, eq. (45) */
  const char *markers = opt_label(L, 1, "markers");
  if (lua_getfield(L, 1, "resonance") != LUA_TNIL) {
    if (pl.nvmarks > 0) return luaL_argerror(L, 1, "give vmarks or resonance, not both");
    const bl_model *m = bl_api_ready_model(L, lua_gettop(L));
    struct {
      bl_resonance r;
      double x[BL_RES_SPEEDS];
      char text[BL_RES_SPEEDS][32], key[160];
      const char *lab[BL_RES_SPEEDS];
    } *rm = lua_newuserdatauv(L, sizeof *rm, 0);
    bl_api_resonance(L, m, m->solver.approach, markers, 1, &rm->r);
    for (int i = 0; i < rm->r.n; i++) {
      rm->x[i] = rm->r.v[i];
      bl_resonance_label(&rm->r, i, 1, rm->text[i], sizeof rm->text[i]);
      rm->lab[i] = rm->text[i];
    }
    bl_resonance_key(&rm->r, rm->key, sizeof rm->key);
    pl.nvmarks = rm->r.n;
    pl.vmarks = rm->x;
    pl.vmark_labels = rm->lab;
    pl.vmark_key = rm->r.n > 0 ? rm->key : NULL;
  } else if (markers) {
    return luaL_argerror(L, 1, "field 'markers' needs resonance = MODEL");
  }
  /* a fixed y range (default: from 0 for values >= 0, else automatic) */
  if (lua_getfield(L, 1, "yrange") != LUA_TNIL) {
    int yt = lua_gettop(L);
    if (!lua_istable(L, yt) || luaL_len(L, yt) != 2 || lua_geti(L, yt, 1) != LUA_TNUMBER ||
        lua_geti(L, yt, 2) != LUA_TNUMBER)
      return luaL_argerror(L, 1, "field 'yrange': expected {lo, hi} (two numbers)");
    pl.ymin = lua_tonumber(L, -2), pl.ymax = lua_tonumber(L, -1);
    if (!(pl.ymax > pl.ymin) || !isfinite(pl.ymin) || !isfinite(pl.ymax))
      return luaL_argerror(L, 1, "field 'yrange': expected finite lo < hi");
    pl.has_yrange = 1;
    lua_pop(L, 2);
  }
  lua_pop(L, 1);
  /* horizontal line: a number, or {y=, label=} */
  int ht = lua_getfield(L, 1, "hline");
  if (ht == LUA_TNUMBER) {
    pl.has_hline = 1;
    pl.hline = lua_tonumber(L, -1);
  } else if (ht == LUA_TTABLE) {
    int t = lua_gettop(L);
    if (!bl_api_opt_number(L, t, 1, "y", &pl.hline)) return luaL_argerror(L, 1, "field 'hline': needs y");
    pl.has_hline = 1;
    pl.hline_label = opt_label(L, t, "label");
  } else if (ht != LUA_TNIL) {
    return luaL_argerror(L, 1, "field 'hline': number or {y=, label=} expected");
  }

  bl_error err;
  bl_error_clear(&err);
  if (png) {
    if (bl_plot_png(&pl, png, &err)) return bl_api_raise(L, &err);
    return 0;
  }
  size_t cap = 1 << 18;
  char *buf = lua_newuserdatauv(L, cap, 0);
  if (bl_plot_dumb(&pl, buf, cap, &err)) return bl_api_raise(L, &err);
  if (!quiet) {
    fputs(buf, stdout);
    fflush(stdout);
  }
  lua_pushstring(L, buf);
  return 1;
}

static int api_have_gnuplot(lua_State *L) {
  lua_pushboolean(L, bl_gnuplot_available());
  return 1;
}

void bl_api_plot_register(lua_State *L) {
  static const luaL_Reg funcs[] = {{"plot", api_plot}, {"have_gnuplot", api_have_gnuplot}, {NULL, NULL}};
  luaL_setfuncs(L, funcs, 0);
}
