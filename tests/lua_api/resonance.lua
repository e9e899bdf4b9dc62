-- ballast.resonance and ballast.plot{resonance = m, markers = ...}: the
-- resonance speeds of eq. (45), v_i = d_c f1 / i, with the coupled f1 (the
-- first eigenfrequency of ballast.modes) or the rigid f1 of eq. (46),
-- recomputed here from the closed form f = pi / (2 L^2) sqrt(EI / rhoA).
local C = require "check"
local m = ballast.load("paper-application")          -- ICE 3: d_c = 24.775 m (train data)
local modes = ballast.modes(m, 1)
local r = ballast.resonance(m)
C.eq(r.markers, "coupled", "default: coupled")
C.eq(r.what, "coupled", "what f1 is")
C.near(r.f1_Hz, modes[1].f_Hz, 1e-12, "coupled f1 = first mode of ballast.modes")
C.near(r.d_c, 24.775, 1e-12, "d_c of the ICE 3")
C.eq(#r.v, 4, "four speeds")
for i = 1, 4 do
  C.near(r.v[i], 24.775 * modes[1].f_Hz / i, 1e-12, "coupled v" .. i)
  C.eq(r.marks[i].x, r.v[i], "marks[" .. i .. "].x")
  C.eq(r.marks[i].label, string.format("v%d = %.1f m/s", i, r.v[i]), "marks[" .. i .. "].label")
end
C.truthy(r.key:find(string.format("f1 = %.2f Hz coupled", modes[1].f_Hz), 1, true), "key names the coupled f1")

local L, EI = m:get("bridge.L"), m:get("bridge.EI")
local rhoA = m:get("bridge.rhoA") - m:get("rail.sleeper_mass")
local f_rigid = math.pi / (2 * L * L) * math.sqrt(EI / rhoA)   -- eq. (46), m = 1
local rr = ballast.resonance(m, "rigid")
C.near(rr.f1_Hz, f_rigid, 1e-12, "rigid f1 = eq. (46)")
C.near(rr.f1_Hz, 6.749828578, 1e-9, "rigid f1 of Table 1 (6.75 Hz)")
for i = 1, 4 do C.near(rr.v[i], 24.775 * f_rigid / i, 1e-12, "rigid v" .. i) end
C.truthy(rr.key:find(string.format("f1 = %.2f Hz rigid", f_rigid), 1, true), "key names the rigid f1")
-- kx stiffens the coupled system (Sect. 5.4.1), not the bridge alone
local m10 = m:copy():set("ballast.kx", 10 * m:get("ballast.kx"))
C.near(ballast.resonance(m10).f1_Hz, ballast.modes(m10, 1)[1].f_Hz, 1e-12, "coupled f1 follows kx")
C.truthy(ballast.resonance(m10).f1_Hz > r.f1_Hz + 0.5, "kx x 10 raises the coupled f1 (7.44 vs 6.79 Hz)")
C.near(ballast.resonance(m10, "rigid").f1_Hz, f_rigid, 1e-12, "rigid f1 does not move with kx")
-- the bridge-only approach has no track: the bridge on its supports
local rb = ballast.resonance(m, {approach = "bridge"})
C.eq(rb.what, "bridge alone", "bridge-only approach")
C.near(rb.f1_Hz, f_rigid, 1e-9, "bridge alone on rigid supports = eq. (46)")
local full = ballast.load("paper-full")                -- Wolf-cone soil supports
local rs = ballast.resonance(full, {approach = "bridge"})
C.eq(rs.what, "bridge on soil", "bridge-only approach on soil")
C.near(rs.f1_Hz, ballast.info(full).f_Hz[1], 1e-12, "the first bridge-soil mode (Sect. 3.1)")
C.eq(#ballast.resonance(m, {markers = "none"}).marks, 0, "none: no markers")
C.eq(#ballast.resonance(ballast.load("paper-verification")).marks, 0, "no regular car length: no markers")
C.raises({"field 'markers': 'paper' is not a choice", "coupled", "rigid", "none"}, ballast.resonance, m, "paper")

if ballast.have_gnuplot() then
  local s = {{label = "curve", x = {40, 60, 90}, y = {1, 2, 3}}}
  local txt = ballast.plot{series = s, dumb = true, quiet = true, resonance = m, width = 120, height = 25}
  C.truthy(txt:find(string.format("v3 = %.1f m/s", 24.775 * modes[1].f_Hz / 3), 1, true), "plot: coupled v3 marker")
  C.truthy(txt:find(string.format("f1 = %.2f Hz coupled", modes[1].f_Hz), 1, true), "plot: legend names f1")
  txt = ballast.plot{series = s, dumb = true, quiet = true, resonance = m, markers = "rigid", width = 120, height = 25}
  C.truthy(txt:find(string.format("v3 = %.1f m/s", 24.775 * f_rigid / 3), 1, true), "plot: rigid v3 marker")
  txt = ballast.plot{series = s, dumb = true, quiet = true, resonance = m, markers = "none", width = 120, height = 25}
  C.truthy(not txt:find("resonance", 1, true), "plot: markers none")
  -- a small text plot (the workbench's pane): the marker labels are in the first row inside the
  -- frame, not hidden under its tic marks
  local xs, ys = {}, {}
  for v = 10, 90, 2 do xs[#xs + 1], ys[#ys + 1] = v, 4 + math.sin(v / 5) end
  txt = ballast.plot{series = {{label = "c", x = xs, y = ys}}, dumb = true, quiet = true, width = 44, height = 16,
                     vmarks = {{x = 42.1, label = "v4"}, {x = 56.1, label = "v3"}, {x = 84.1, label = "v2"}}}
  C.truthy(txt:find("v4", 1, true) and txt:find("v3", 1, true) and txt:find("v2", 1, true),
           "small plot: marker labels shown")
  C.raises({"field 'markers': 'x' is not a choice"}, ballast.plot, {series = s, dumb = true, resonance = m, markers = "x"})
  C.raises({"field 'markers' needs resonance"}, ballast.plot, {series = s, dumb = true, markers = "rigid"})
end
print("resonance.lua ok")
