-- figlib.lua - shared pieces of the paper-reproduction studies (fig10.lua ...
-- fig14.lua, kx-regression.lua): argument parsing, running a set of spectra,
-- writing each CSV as soon as it is finished, peak tables and the two
-- panels (a: displacement, b: acceleration) of a figure as PNG files.
-- Used through `require "figlib"` (ballast run puts the script's folder on
-- package.path).
local ballast = require "ballast"
local M = {}

local function split(s, sep)
  local out = {}
  for item in string.gmatch(s, "[^" .. sep .. "]+") do out[#out + 1] = item end
  return out
end

local function number_list(text, what)
  local out = {}
  for _, item in ipairs(split(text, ",")) do
    local v = tonumber(item)
    if not v then error(string.format("%s: '%s' is not a number", what, item), 0) end
    out[#out + 1] = v
  end
  if #out == 0 then error(what .. ": empty list", 0) end
  return out
end

-- Speeds from "vmin:vmax:step" or "v1,v2,...".
function M.parse_speeds(text)
  if text:find(":") then
    local p = split(text, ":")
    local a, b, c = tonumber(p[1]), tonumber(p[2]), tonumber(p[3])
    if #p ~= 3 or not (a and b and c) then
      error("--speeds: expected vmin:vmax:step (m/s), got '" .. text .. "'", 0)
    end
    return {vmin = a, vmax = b, step = c}
  end
  return number_list(text, "--speeds")
end

-- Parse ballast.args.  spec: { name = "fig10", usage = "...", extra = {flag = "help"} }.
-- Returns opts with out, approach, speeds, threads, points and the extra flags.
function M.args(spec)
  local o = {out = "out/" .. spec.name, threads = 0}
  local a = ballast.args
  local i = 1
  local function value(flag)
    i = i + 1
    if a[i] == nil then error(flag .. ": missing value (see --help)", 0) end
    return a[i]
  end
  while i <= #a do
    local f = a[i]
    if f == "--help" or f == "-h" then
      print(spec.usage)
      print("options:\n  --out DIR            output folder (default out/" .. spec.name .. ")\n" ..
            "  --approach 1|2       solver (default: the figure's)\n" ..
            "  --speeds A:B:STEP    speed range in m/s, or a list v1,v2,... (default 10:90:0.5)\n" ..
            "  --threads N          threads for the spectra (default: all)\n" ..
            "  --points N           evaluation points along the bridge (default 101)\n" ..
            "  --markers WHICH      resonance markers v_i = d_c f1/i (eq. 45): rigid (eq. 46, as in the\n" ..
            "                       paper; default), coupled (track-bridge f1, ballast.modes) or none")
      for flag, help in pairs(spec.extra or {}) do print(string.format("  %-20s %s", flag, help)) end
      o.help = true
      return o
    elseif f == "--out" then o.out = value(f)
    elseif f == "--approach" then
      local v = value(f)
      if v ~= "1" and v ~= "2" then error("--approach: expected 1 or 2, got '" .. v .. "'", 0) end
      o.approach = tonumber(v)
    elseif f == "--speeds" then o.speeds = M.parse_speeds(value(f))
    elseif f == "--threads" then
      o.threads = tonumber(value(f)) or error("--threads: expected a number", 0)
    elseif f == "--markers" then
      local v = value(f)
      if v ~= "coupled" and v ~= "rigid" and v ~= "none" then
        error("--markers: '" .. v .. "' is not a choice (allowed: rigid, coupled, none)", 0)
      end
      o.markers = v
    elseif f == "--points" then
      o.points = tonumber(value(f)) or error("--points: expected a number", 0)
    elseif spec.extra and spec.extra[f] then
      o[f:sub(3)] = value(f)
    else
      error("unknown argument '" .. f .. "' (see --help)", 0)
    end
    i = i + 1
  end
  ballast.mkdir(o.out)
  return o
end

-- Run the spectra of cases = { {tag=, label=, model=, approach=}, ... }.
-- Each CSV goes to OUT/<name>_<tag>.csv when its spectrum finishes.  After
-- Ctrl-C the finished speeds of the interrupted spectrum are written too.
function M.run(name, cases, o)
  local results = {}
  for k, c in ipairs(cases) do
    local t0 = os.time()
    io.stderr:write(string.format("[%s] %d/%d %s\n", name, k, #cases, c.label))
    -- the paper's filter: cutoff at the EN 1991-2 frequency limit itself (the
    -- spectra's default, cutoff = "en", is the check's low-pass)
    local s = ballast.spectrum(c.model, {speeds = o.speeds, approach = c.approach or o.approach,
                                         threads = o.threads, points = o.points, progress = true,
                                         cutoff = "paper"})
    local csv = string.format("%s/%s_%s.csv", o.out, name, c.tag)
    if s.ndone > 0 then s:write_csv(csv) end
    results[#results + 1] = {case = c, s = s, csv = csv, seconds = os.time() - t0}
    if s.cancelled then
      io.stderr:write(string.format("[%s] interrupted: %d of %d speeds of '%s' kept in %s\n", name,
                                    s.ndone, s.n, c.label, csv))
      break
    end
  end
  return results
end

-- Peaks of every result: printed as a table and written to OUT/<name>_peaks.csv.
function M.peaks(name, results, o)
  local header = {"case", "max_w_mm", "v_w", "x_w", "max_a", "v_a", "max_af", "v_af", "max_wrel_mm", "v_wrel",
                  "speeds", "solver"}
  local rows = {}
  for _, r in ipairs(results) do
    local s = r.s
    local w, vw, xw = s:peak("w")
    local a, va = s:peak("a")
    local af, vaf = s:peak("af")
    local wr, vwr = s:peak("wrel")
    rows[#rows + 1] = {r.case.label, w * 1e3, vw, xw, a, va, af, vaf, wr * 1e3, vwr,
                       string.format("%d/%d", s.ndone, s.n), s.solver}
    r.peak = {w = w, v_w = vw, a = a, v_a = va, af = af, v_af = vaf, wrel = wr, v_wrel = vwr}
  end
  print(string.format("%s: peaks of the response spectra (w in mm, a in m/s^2, v in m/s, x in m; " ..
                      "af low-pass filtered at %.1f Hz)", name, results[1] and results[1].s.cutoff_Hz or 0))
  ballast.table(header, rows)
  ballast.write_csv(string.format("%s/%s_peaks.csv", o.out, name), header, rows)
  return rows
end

local function scaled(list, f)
  local out = {}
  for i, v in ipairs(list) do out[i] = v * f end
  return out
end

-- Panels a and b (and c: filtered acceleration) of a figure.
-- panels: { {key = "w" | "wrel" | "a" | "af", file = "a", ylabel = ...}, ... }
function M.plot(name, title, results, o, panels)
  if not ballast.have_gnuplot() then
    io.stderr:write("gnuplot not found: no PNG written (CSV files are complete)\n")
    return
  end
  -- resonance markers v_i = d_c f1 / i of eq. (45), labelled as in the CLI
  -- plots; the paper's figures use the rigid bridge f1 of eq. (46), so
  -- these scripts do too unless --markers coupled|none is given
  local markers = o.markers or "rigid"
  local r1 = ballast.resonance(results[1].case.model, markers)
  local key = #r1.marks > 0 and r1.key or nil
  for _, r in ipairs(results) do
    -- one set of markers for the figure: when the cases differ in f1 (a kx
    -- family moves the coupled f1, Sect. 5.4.1; the sleeper mass moved to
    -- the rail lightens the bridge of eq. 46) the legend says whose they are
    local ri = ballast.resonance(r.case.model, markers)
    if key and (math.abs(ri.f1_Hz - r1.f1_Hz) > 1e-9 * r1.f1_Hz or ri.d_c ~= r1.d_c) then
      key = key .. " (" .. results[1].case.label .. ")"
      break
    end
  end
  for _, p in ipairs(panels) do
    local series = {}
    for _, r in ipairs(results) do
      if r.s.ndone > 0 then
        local scale = (p.key == "w" or p.key == "wrel") and 1e3 or 1
        series[#series + 1] = {label = r.case.label, x = r.s:column("v"), y = scaled(r.s:column(p.key), scale),
                               style = r.case.style}
      end
    end
    if #series > 0 then
      local png = string.format("%s/%s%s.png", o.out, name, p.file)
      -- acceleration panels: the EN 1990 A2 limit for ballasted decks
      local accel = p.key == "a" or p.key == "af"
      -- the filtered panel names its cutoff (EN 1991-2 rule or the model's)
      local ylabel = p.key == "af" and string.format("max |w_b''| filtered %.1f Hz [m/s^2]", results[1].s.cutoff_Hz)
                     or p.ylabel
      ballast.plot{series = series, title = title .. " - " .. p.title, xlabel = "train speed v [m/s]",
                   ylabel = ylabel, png = png, vmarks = r1.marks, vmarks_key = key,
                   legend = #series > 4 and "columns" or "below",
                   hline = accel and {y = 3.5, label = "EN 1990 A2 limit 3.5 m/s^2 (ballasted)"} or nil}
      print("wrote " .. png)
    end
  end
end

M.PANELS = {
  {key = "w", file = "a", title = "max |w_b|", ylabel = "max |w_b| [mm]"},
  {key = "a", file = "b", title = "max |w_b''| (raw)", ylabel = "max |w_b''| [m/s^2]"},
  {key = "af", file = "c", title = "max |w_b''| (low-pass filtered)", ylabel = "max |w_b''| filtered [m/s^2]"},
}

-- Cases for a factor family on one parameter: base model m, path, factors.
function M.family(m, path, factors, symbol, unit)
  local base = m:get(path)
  local cases = {}
  for _, f in ipairs(factors) do
    local mc = m:copy():set(path, base * f)
    local lab = (f == 1) and string.format("%s = %g %s (base)", symbol, base, unit)
                or string.format("%s = %g x base = %g %s", symbol, f, base * f, unit)
    cases[#cases + 1] = {tag = string.format("%s_x%g", symbol, f), label = lab, model = mc, factor = f}
  end
  return cases
end

-- Figs. 10 and 11: the paper-application model on a smooth track, one
-- ballast parameter scaled by factors (default 0.5, 1, 2, 5, 10), Approach 1
-- unless --approach is given.  sym/unit label the family (e.g. "kx", "N/m^2").
function M.smooth_sweep(name, path, sym, unit, title)
  local ballast = require "ballast"
  local o = M.args{name = name, usage = string.format("%s.lua: %s x {0.5, 1, 2, 5, 10}, smooth track", name, sym),
                   extra = {["--factors"] = "comma-separated " .. sym .. " factors (default 0.5,1,2,5,10)"}}
  if o.help then return end
  o.approach = o.approach or 1
  local factors = {0.5, 1, 2, 5, 10}
  if o.factors then
    factors = {}
    for f in o.factors:gmatch("[^,]+") do factors[#factors + 1] = assert(tonumber(f), "--factors: not a number") end
  end
  local m = ballast.load("paper-application"):set("irregularity.kind", "none")
  local cases = M.family(m, path, factors, sym, unit)
  local results = M.run(name, cases, o)
  M.peaks(name, results, o)
  M.plot(name, string.format("%s, smooth track, Approach %d", title, o.approach), results, o, M.PANELS)
end

-- Figs. 12 and 13: the paper-application model on the irregular track
-- (german-high, seed 1), one ballast parameter at 1 and 10 times its base,
-- Approach 1 against Approach 2 (or only --approach A).
function M.irregular_pair(name, path, sym, unit, title)
  local ballast = require "ballast"
  local o = M.args{name = name, usage = string.format("%s.lua: %s, irregular track, %s x {1, 10}, Approach 1 vs 2",
                                                      name, title, sym)}
  if o.help then return end
  local approaches = o.approach and {o.approach} or {1, 2}
  o.approach = nil
  local m = ballast.load("paper-application")
    :set("irregularity.kind", "psd"):set("irregularity.psd", "german-high"):set("irregularity.seed", 1)
  local cases = {}
  for _, c in ipairs(M.family(m, path, {1, 10}, sym, unit)) do
    for _, a in ipairs(approaches) do
      cases[#cases + 1] = {tag = c.tag .. "_A" .. a, label = c.label .. ", Approach " .. a, model = c.model,
                           approach = a, style = a == 2 and "dashed" or nil}
    end
  end
  local results = M.run(name, cases, o)
  M.peaks(name, results, o)
  M.plot(name, string.format("%s: irregular track (german-high, seed 1), %s x {1, 10}", title, sym), results, o,
         M.PANELS)
end

return M
