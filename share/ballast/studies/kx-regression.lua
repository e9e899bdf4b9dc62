-- kx-regression.lua - the kx estimate of paper Sect. 5.4.3 and, beyond the
-- paper, its self-consistent version.
--
-- Paper procedure: w_b0 = average of the displacement peaks of the Fig. 10
-- spectra with the lowest (0.5 x) and highest (10 x) kx; then
-- u0eq = pi w_b0 (rr + rb) / (sqrt(2) Lb) (eq. 48 as read in share/doc/model.md,
-- eb = 0) and kx = -9.03 ln(u0eq [mm]) + 23.92 kN/mm/m (eq. 47), both inside
-- the stollwitzer-kx regression plugin.  The paper gets w_b0 ~ 6 mm,
-- u0eq ~ 0.76 mm, kx ~ 26.4e6 N/m^2.
--
-- Self-consistent version: kx <- kx(u0eq(w_b0(kx))), where w_b0(kx) is the
-- displacement peak of the spectrum computed with that kx, until the change
-- is below --tol (default 0.5 %), printing the iteration history.
--   ballast run share/ballast/studies/kx-regression.lua [--approach 2] [--speeds A:B:S] [--out DIR]
--       [--from DIR_OF_FIG10] [--model paper-application] [--tol 0.005] [--maxit 15]
local ballast = require "ballast"
local fig = require "figlib"

local o = fig.args{name = "kx-regression", usage = "kx-regression.lua: Sect. 5.4.3 kx estimate and its fixed point",
                   extra = {["--from"] = "folder of a finished fig10.lua run (reuse its kx x0.5 and x10 peaks)",
                            ["--model"] = "model of the spectra (default paper-application, smooth track)",
                            ["--tol"] = "relative change that ends the iteration (default 0.005)",
                            ["--maxit"] = "most iterations (default 15)"}}
if o.help then return end
o.approach = o.approach or 1
local tol = tonumber(o.tol or "0.005") or error("--tol: expected a number", 0)
local maxit = tonumber(o.maxit or "15") or error("--maxit: expected a number", 0)

local reg = ballast.regression("stollwitzer-kx")
local m = ballast.load(o.model or "paper-application")
if not o.model then m:set("irregularity.kind", "none") end
local kx_base = m:get("ballast.kx")
local Lb, rr, rb = m:get("bridge.L"), m:get("ballast.rr"), m:get("ballast.rb")

-- eq. (48) with eb = 0, for the printed history (the plugin applies its own)
local function u0eq(w_b0) return math.pi * w_b0 * (rr + rb) / (math.sqrt(2) * Lb) end
-- The plugin's input: the centre deflection w_b0 [m] or u0 itself.
local function kx_of(w_b0)
  if reg.input:find("u0") then return reg(m, u0eq(w_b0)) end
  return reg(m, w_b0)
end

-- Displacement peak of a spectrum with kx (reads a fig10 CSV when asked).
local function peak_from_fig10(factor)
  local f = io.open(string.format("%s/fig10_peaks.csv", o.from))
  if not f then error("--from: no fig10_peaks.csv in " .. o.from, 0) end
  f:read("l")
  for line in f:lines() do
    local label, w_mm, v = line:match('^"?(.-)"?,([^,]+),([^,]+)')
    if label and (label:find(string.format("kx = %g x base", factor), 1, true) or
                  (factor == 1 and label:find("(base)", 1, true))) then
      f:close()
      return tonumber(w_mm) * 1e-3, tonumber(v)
    end
  end
  f:close()
  error(string.format("--from: no kx x %g row in %s/fig10_peaks.csv", factor, o.from), 0)
end

local function peak_with_kx(kx, tag)
  local s = ballast.spectrum(m:copy():set("ballast.kx", kx), {speeds = o.speeds, approach = o.approach,
                                                              threads = o.threads, points = o.points,
                                                              progress = true, cutoff = "paper"})
  s:write_csv(string.format("%s/kx-regression_%s.csv", o.out, tag))
  if s.cancelled then error("interrupted", 0) end
  local w, v = s:peak("disp")
  local vs = s:column("v")
  if #vs > 2 and (v == vs[1] or v == vs[#vs]) then
    io.stderr:write(string.format("warning: the displacement peak lies at the end of the speed range " ..
                                  "(%g m/s): w_b0 may be underestimated; widen --speeds\n", v))
  end
  return w, v
end

-- 1. the paper's estimate
local w_lo, v_lo, w_hi, v_hi
if o.from then
  w_lo, v_lo = peak_from_fig10(0.5)
  w_hi, v_hi = peak_from_fig10(10)
else
  w_lo, v_lo = peak_with_kx(0.5 * kx_base, "kx_x0.5")
  w_hi, v_hi = peak_with_kx(10 * kx_base, "kx_x10")
end
local w_b0 = 0.5 * (w_lo + w_hi)
local kx_paper = kx_of(w_b0)
print("Sect. 5.4.3 procedure (" .. reg.name .. ", target " .. reg.target .. "):")
ballast.table({"quantity", "value", "unit", "paper"}, {
  {"max|w_b| at 0.5 kx", w_lo * 1e3, "mm", ""},
  {"  at speed", v_lo, "m/s", ""},
  {"max|w_b| at 10 kx", w_hi * 1e3, "mm", ""},
  {"  at speed", v_hi, "m/s", ""},
  {"w_b0 (average)", w_b0 * 1e3, "mm", "~6"},
  {"u0eq (eq. 48, eb = 0)", u0eq(w_b0) * 1e3, "mm", "~0.76"},
  {"kx (eq. 47)", kx_paper, "N/m^2", "26.40e6"}})

-- 2. the fixed point kx = kx(u0eq(w_b0(kx)))
print(string.format("\nself-consistent kx (stop when the change is below %g %%):", tol * 100))
local header = {"iteration", "kx_N_per_m2", "w_b0_mm", "v_peak_mps", "u0eq_mm", "kx_next_N_per_m2", "change_pct"}
local hist = {}
local kx = kx_paper
local converged = false
for it = 1, maxit do
  local w, v = peak_with_kx(kx, string.format("iter%d", it))
  local kx_next = kx_of(w)
  local change = math.abs(kx_next - kx) / kx
  hist[#hist + 1] = {it, kx, w * 1e3, v, u0eq(w) * 1e3, kx_next, change * 100}
  io.stderr:write(string.format("  iteration %d: kx %.4g -> %.4g N/m^2 (%.3g %%)\n", it, kx, kx_next, change * 100))
  kx = kx_next
  if change < tol then converged = true break end
end
ballast.table(header, hist)
ballast.write_csv(o.out .. "/kx-regression_history.csv", header, hist)
ballast.write_csv(o.out .. "/kx-regression_paper.csv", {"w_lo_m", "v_lo", "w_hi_m", "v_hi", "w_b0_m", "u0eq_m", "kx_N_per_m2"},
                  {{w_lo, v_lo, w_hi, v_hi, w_b0, u0eq(w_b0), kx_paper}})
print(string.format("\npaper procedure: kx = %.4g N/m^2; self-consistent: kx = %.4g N/m^2 (%s after %d iterations)",
                    kx_paper, kx, converged and "converged" or "NOT converged", #hist))
if ballast.have_gnuplot() and #hist > 0 then
  -- kx in 10^6 N/m^2 on an axis around the values: the iteration moves kx
  -- by about 2 %, invisible on an axis from 0
  local xs, ys = {}, {}
  for i, r in ipairs(hist) do xs[i], ys[i] = r[1], r[2] * 1e-6 end
  xs[#xs + 1], ys[#ys + 1] = #hist + 1, kx * 1e-6
  local lo, hi = math.min(kx_paper * 1e-6, table.unpack(ys)), math.max(kx_paper * 1e-6, table.unpack(ys))
  local pad = math.max(0.25 * (hi - lo), 0.05)
  ballast.plot{series = {{label = "kx of iteration i (eq. 47 with w_b0 of the spectrum computed with that kx)",
                          x = xs, y = ys, style = "linespoints"}},
               title = "self-consistent kx (Sect. 5.4.3 rule): kx <- kx(u0eq(w_b0(kx)))",
               xlabel = "iteration i", ylabel = "kx [10^6 N/m^2]", png = o.out .. "/kx-regression.png",
               yrange = {lo - pad, hi + pad},
               hline = {y = kx_paper * 1e-6, label = string.format("paper procedure (one step): kx = %.2fe6 N/m^2",
                                                                    kx_paper * 1e-6)}}
end
