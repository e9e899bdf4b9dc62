-- fig14.lua - paper Fig. 14 (Sect. 5.4.3): the full interaction model
-- (paper-full: Wolf-cone soil, kx = 26.4e6 N/m^2, cx = 62e3 N s/m^2,
-- zeta = 0.5 %, irregular track) without and with the absolute ballast
-- damping cob = 8.7e3 N s/m^2, and without and with the sleeper mass
-- 500 kg/m moved from the bridge to the rail.  Panel a shows the relative
-- displacement max |w_b,rel| of eq. (49), panel b the acceleration.
--   ballast run share/ballast/studies/fig14.lua [--approach 2] [--speeds 50:70:1] [--out DIR]
local ballast = require "ballast"
local fig = require "figlib"

local o = fig.args{name = "fig14", usage = "fig14.lua: Fig. 14, soil, with/without cob and sleeper mass"}
if o.help then return end
o.approach = o.approach or 1

local m = ballast.load("paper-full")
local cases = {}
for _, sl in ipairs({0, 500}) do
  for _, cob in ipairs({0, 8.7e3}) do
    cases[#cases + 1] = {
      tag = string.format("cob%g_sleeper%g", cob, sl),
      label = string.format("%s cob; %s sleeper mass", cob > 0 and "w." or "wo.", sl > 0 and "with" or "without"),
      model = m:copy():set("ballast.cob", cob):set("rail.sleeper_mass", sl),
      style = cob > 0 and "dashed" or nil}  -- with cob dashed: told apart without colour
  end
end
local results = fig.run("fig14", cases, o)
fig.peaks("fig14", results, o)
fig.plot("fig14", string.format("Fig. 14: full model with soil, Approach %d", o.approach), results, o, {
  {key = "wrel", file = "a", title = "max |w_b,rel| (eq. 49)", ylabel = "max |w_b,rel| [mm]"},
  fig.PANELS[2], fig.PANELS[3]})
