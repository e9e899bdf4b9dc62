#!/usr/bin/env bash
# hostile_lua_test.sh BALLAST SRCDIR - regression tests of the Lua and
# sandbox items of issue 25 (1, 2, 8, 10, 17, 18, 20, 25) and the variants
# around them: each input must give a clear "ballast: " message with the
# documented exit status within its timeout, and no crash, hang, sanitizer
# report or silently changed value.  Same conventions as hostile_test.sh.
set -u
ballast=$(readlink -f "$1")
here=$(dirname "$(readlink -f "$0")")
tmp=$(mktemp -d /tmp/ballast-hostile-lua.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
export BALLAST_PLUGIN_PATH=
fails=0
fail() { echo "FAIL [$1] $2"; fails=$((fails + 1)); }

. "$here/hostile_lib.sh" || exit 1 # case_
# lua_ NAME STATUS WORD TEXT: a model file holding TEXT (a printf format) run by `info`
lua_() {
  printf -- "$4\n" >"$1.lua"
  case_ "$1" "$2" "$3" 20 -- info "$1.lua"
}
# run_ NAME SECONDS SCRIPT: `ballast run SCRIPT` must exit 0 (its asserts hold)
run_() {
  local rc=0
  timeout "$2" "$ballast" run "$3" >"$tmp/out.txt" 2>&1 || rc=$?
  if [ $rc -ne 0 ] || grep -q 'runtime error:\|ERROR: AddressSanitizer\|LeakSanitizer' "$tmp/out.txt"; then
    fail "$1" "run $3: exit $rc"
    head -c 800 "$tmp/out.txt" | sed 's/^/    /'
  fi
}
M=paper-verification
LIMIT="instruction limit exceeded"

# ---- 1. budget escapes: the message handler of xpcall ran with hooks off --------------
lua_ xpcall-error 2 "$LIMIT" 'xpcall(function() error("x") end, function(m) while true do end end)\nreturn {}'
lua_ xpcall-loop 2 "$LIMIT" 'xpcall(function() while true do end end, function(m) while true do end end)\nreturn {}'
cat >xp-pcall.lua <<'LUA'
xpcall(function() while true do end end, function(m)
  pcall(function() while true do end end)
  xpcall(function() while true do end end, function() while true do end end)
  while true do end
end)
return {}
LUA
case_ xpcall-pcall-in-handler 2 "$LIMIT" 20 -- info xp-pcall.lua
cat >xp-nested.lua <<'LUA'
local function loop() while true do end end
while true do xpcall(function() xpcall(loop, loop) end, function() xpcall(loop, loop) loop() end) end
LUA
case_ xpcall-nested 2 "$LIMIT" 20 -- info xp-nested.lua
# a handler that errors itself ends with "error in error handling"; the file goes on
printf 'local ok, e = xpcall(error, function(m) error(m) end)\nassert(not ok)\nreturn {}\n' >xp-reerror.lua
rc=0; timeout 20 "$ballast" info xp-reerror.lua >/dev/null 2>"$tmp/stderr" || rc=$?
[ $rc -eq 0 ] || { fail xpcall-reerror "exit $rc"; head -3 "$tmp/stderr"; }
# xpcall still returns the values of the function and the handler's value
printf 'local a, b, c = xpcall(function(x, y) return x + y, "k" end, tostring, 1, 2)\nassert(a and b == 3 and c == "k")\nlocal ok, e = xpcall(error, function(m) return "h:" .. m end, "e")\nassert(not ok and e == "h:e", e)\nreturn {}\n' >xp-values.lua
rc=0; timeout 20 "$ballast" info xp-values.lua >/dev/null 2>"$tmp/stderr" || rc=$?
[ $rc -eq 0 ] || { fail xpcall-values "exit $rc"; head -3 "$tmp/stderr"; }
# metamethods: each runs as Lua under the budget
lua_ mm-index 2 "$LIMIT" 'local t = setmetatable({}, {__index = function(t, k) while true do end end})\nlocal _ = t.x'
lua_ mm-index-recursive 2 "model file" 'local t = setmetatable({}, {__index = function(t, k) return t[k .. "x"] end})\nlocal _ = t.x'
lua_ mm-eq 2 "$LIMIT" 'local mt = {__eq = function() while true do end end}\nlocal a, b = setmetatable({}, mt), setmetatable({}, mt)\nlocal _ = a == b'
lua_ mm-lt-sort 2 "$LIMIT" 'local mt = {__lt = function() while true do end end}\nlocal t = {} for i = 1, 10 do t[i] = setmetatable({}, mt) end\ntable.sort(t)'
lua_ mm-tostring 2 "$LIMIT" 'local t = setmetatable({}, {__tostring = function() while true do end end})\nlocal _ = tostring(t)'
lua_ gsub-callback 2 "$LIMIT" 'local _ = ("x"):gsub(".", function() while true do end end)'
lua_ rep-huge 2 "memory limit" 'local s = ("x"):rep(1 << 30)'
lua_ rep-huge-sep 2 "memory limit" 'local s = ("x"):rep(1 << 10, ("y"):rep(1 << 20))'
lua_ close 2 "__close" 'local x <close> = setmetatable({}, {__close = function() while true do end end})\nreturn {}'
lua_ error-object-tostring 2 "model file" 'error(setmetatable({}, {__tostring = function() while true do end end}))'

# plugins (every standard library): coroutines, xpcall, __close, at load and per call
mkdir -p pp/psd pp/trains
cat >pp/trains/xp.lua <<'LUA'
xpcall(function() error("x") end, function(m) while true do end end)
return { kind = "train", name = "xp", cars = {} }
LUA
cat >pp/trains/co.lua <<'LUA'
local f = coroutine.wrap(function()
  xpcall(function() while true do coroutine.yield() end end, function() while true do end end)
end)
while true do f() end
LUA
cat >pp/trains/coclose.lua <<'LUA'
local f = coroutine.wrap(function()
  local x <close> = setmetatable({}, {__close = function() while true do end end})
  while true do end
end)
f()
LUA
cat >pp/psd/xpcall.lua <<'LUA'
return { kind = "psd", name = "xpcall", lambda_min = 1, lambda_max = 80,
         S = function(Omega) xpcall(error, function() while true do end end) return 1e-6 end }
LUA
# (generous timeouts: four budgets of up to 200 M instructions on a machine that may be busy)
rc=0; BALLAST_PLUGIN_PATH=$tmp/pp timeout 400 "$ballast" plugins >"$tmp/out.txt" 2>&1 || rc=$?
for f in xp co; do
  grep -q "trains/$f.lua.*instruction limit" "$tmp/out.txt" || { fail "plugin-$f" "not reported (exit $rc)"; grep -A2 "$f.lua" "$tmp/out.txt" | head -4; }
done
grep -q "coclose.lua.*__close" "$tmp/out.txt" || { fail plugin-coclose "not reported (exit $rc)"; head -5 "$tmp/out.txt"; }
grep -q "psd 'xpcall': S(.*instruction limit" "$tmp/out.txt" || { fail plugin-psd-xpcall "not reported (exit $rc)"; grep -A2 "xpcall" "$tmp/out.txt" | head -4; }
# every other command still works, within its budget (3 plugin files of 200 M instructions)
rc=0; BALLAST_PLUGIN_PATH=$tmp/pp timeout 400 "$ballast" info $M >/dev/null 2>"$tmp/stderr" || rc=$?
[ $rc -eq 0 ] || { fail plugin-xpcall-info "info exit $rc"; head -3 "$tmp/stderr"; }
rm -rf pp/trains/* pp/psd/*
# plugin tables are read outside a protected call: metatables anywhere in them
# (an __index that fails or loops, __len, on keys too) are refused, not run
cat >pp/trains/mt-index.lua <<'LUA'
return setmetatable({}, {__index = function(t, k) error("boom " .. k) end})
LUA
cat >pp/trains/mt-loop.lua <<'LUA'
return setmetatable({kind = "train", name = "mtl"}, {__index = function() while true do end end})
LUA
cat >pp/trains/mt-nested.lua <<'LUA'
return { kind = "train", name = "mtn", cars = setmetatable({}, {__len = function() error("len") end}) }
LUA
cat >pp/trains/mt-key.lua <<'LUA'
return { kind = "train", name = "mtk", [setmetatable({}, {__tostring = function() error("k") end})] = 1 }
LUA
cat >pp/psd/nul.lua <<'LUA'
return { kind = "psd", name = "nulpsd", family = "german\0-low" }
LUA
rc=0; BALLAST_PLUGIN_PATH=$tmp/pp timeout 60 "$ballast" plugins >"$tmp/out.txt" 2>&1 || rc=$?
for f in mt-index mt-loop mt-nested mt-key; do
  grep -q "trains/$f.lua, line 1: wrong shape: the returned tables must be plain tables" "$tmp/out.txt" ||
    { fail "plugin-$f" "not reported (exit $rc)"; grep -A2 "$f.lua" "$tmp/out.txt" | head -3; }
done
grep -q "psd/nul.lua.*family contains a NUL byte" "$tmp/out.txt" || { fail plugin-nul "not reported (exit $rc)"; grep -A2 "nul.lua" "$tmp/out.txt" | head -3; }
rc=0; BALLAST_PLUGIN_PATH=$tmp/pp timeout 60 "$ballast" info $M >/dev/null 2>"$tmp/stderr" || rc=$?
[ $rc -eq 0 ] || { fail plugin-metatables-info "info exit $rc"; head -3 "$tmp/stderr"; }
# a train whose plugin failed to load is named as such, with the reason, not
# as "no train plugin of that name" (review of issue 25): refused as a whole
# (a metatable, over 100000 tables) or failed before it returned (a file
# named for the train)
BALLAST_PLUGIN_PATH=$tmp/pp case_ plugin-failed-mt 2 'train.name = "mtl": its plugin failed to load: ' 60 -- \
  info $M --set train.name=mtl
python3 - <<'PY'
car = '{ kind = "loads", length = 20, axles = { {offset = 0, load = 1e5}, {offset = 3, load = 1e5} } }'
open("pp/trains/huge.lua", "w").write('return { kind = "train", name = "huge", cars = { %s } }\n' % ", ".join([car] * 40000))
PY
printf 'return { kind = "train", name = "oops" no train here\n' >pp/trains/oops.lua
BALLAST_PLUGIN_PATH=$tmp/pp case_ plugin-failed-huge 2 'train.name = "huge": its plugin failed to load: ' 60 -- \
  info $M --set train.name=huge
grep -q "more than 100000 tables (it defines train 'huge')" "$tmp/stderr" || fail plugin-failed-huge "no reason: $(head -c 300 "$tmp/stderr")"
BALLAST_PLUGIN_PATH=$tmp/pp case_ plugin-failed-check 2 'train "huge": its plugin failed to load: ' 60 -- \
  check $M --line-speed 200 --trains hslm-a1,huge
BALLAST_PLUGIN_PATH=$tmp/pp case_ plugin-failed-file 2 "trains/oops.lua failed to load: " 60 -- \
  info $M --set train.name=oops
grep -q "oops.lua:1:" "$tmp/stderr" || fail plugin-failed-file "no reason: $(head -c 300 "$tmp/stderr")"
BALLAST_PLUGIN_PATH=$tmp/pp case_ plugin-none 2 "no train plugin of that name; available: " 60 -- \
  info $M --set train.name=nosuch
rm -rf pp/trains/* pp/psd/*

# Ctrl-C, SIGTERM and SIGHUP end a slow start at once: 20 plugin files that
# each run ~0.7 s inside their budget of 200 M instructions
for i in $(seq 20); do
  printf 'local x = 0 for i = 1, 3.5e7 do x = x + i end\nreturn { kind = "train", name = "slow%d", cars = { { kind = "loads", axles = { {offset = 0, load = 1e5} } } } }\n' $i >pp/trains/slow$i.lua
done
for sig in INT TERM HUP; do
  BALLAST_PLUGIN_PATH=$tmp/pp timeout 120 "$ballast" info $M >/dev/null 2>&1 &
  pid=$!
  sleep 1
  t0=$(date +%s%N)
  kill -$sig $pid 2>/dev/null
  rc=0; { wait $pid; } 2>/dev/null || rc=$?
  ms=$((($(date +%s%N) - t0) / 1000000))
  [ "$ms" -lt 5000 ] || fail "sig$sig-slow-load" "exit after $ms ms (rc $rc), want < 5 s"
  [ $rc -ge 128 ] || fail "sig$sig-slow-load" "exit $rc, want a signal status (was the load slow?)"
done
rm -f pp/trains/slow*.lua
# the same for a study: one Ctrl-C ends it, though an xpcall handler loops
printf 'while true do xpcall(function() while true do end end, function() while true do end end) end\n' >xp-study.lua
timeout 60 "$ballast" run xp-study.lua >/dev/null 2>&1 &
pid=$!
sleep 1
kill -INT $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 130 ] || fail ctrl-c-xpcall-study "exit $rc after one Ctrl-C, want 130"

# ---- 2. keys (and values) with metamethods in model tables ---------------------------
cat >k-error.lua <<'LUA'
local k = setmetatable({}, {__tostring = function() error("boom") end})
return { [k] = 1 }
LUA
case_ key-tostring-error 2 "key [a table] in the model table is not a parameter name" 20 -- info k-error.lua
cat >k-loop.lua <<'LUA'
local k = setmetatable({}, {__tostring = function() while true do end end})
return { bridge = { [k] = 1 } }
LUA
case_ key-tostring-loop 2 "key [a table] in bridge" 20 -- info k-loop.lua
cat >k-big.lua <<'LUA'
local k = setmetatable({}, {__tostring = function() return ("x"):rep(60 << 20) end})
return { bridge = { L = 17.5 }, [k] = 1 }
LUA
case_ key-tostring-60MB 2 "key [a table]" 20 -- info k-big.lua
lua_ key-number 2 "key [1.5]" 'return { [1.5] = 1 }'
lua_ key-boolean 2 "key [true]" 'return { [true] = 1 }'
lua_ key-function 2 "key [a function]" 'return { [print or tostring] = 1 }'
cat >mt-index.lua <<'LUA'
local loop = function() while true do end end
return setmetatable({ bridge = setmetatable({ L = 17.5 }, { __index = loop, __pairs = loop, __tostring = loop }) },
                    { __index = loop, __pairs = loop, __newindex = loop, __len = loop, __tostring = loop })
LUA
rc=0; timeout 20 "$ballast" info mt-index.lua >"$tmp/out.txt" 2>"$tmp/stderr" || rc=$?
{ [ $rc -eq 0 ] && grep -q "L = 17.5 m" "$tmp/out.txt"; } || { fail table-metamethods "exit $rc"; head -3 "$tmp/stderr"; }
cat >v-tostring.lua <<'LUA'
return { bridge = { L = setmetatable({}, { __tostring = function() error("boom") end }) } }
LUA
case_ value-tostring 2 "bridge.L = table: wrong type, expected a number" 20 -- info v-tostring.lua
cat >v-string-tostring.lua <<'LUA'
return { train = { name = setmetatable({}, { __tostring = function() return "hslm-a1" end, __name = "x" }) } }
LUA
case_ value-string-tostring 2 "train.name: wrong type" 20 -- info v-string-tostring.lua
# the same files through ballast.load in a study, under pcall; and a table given directly
cat >load-keys.lua <<LUA
for _, f in ipairs{"k-error.lua", "k-loop.lua", "k-big.lua", "v-tostring.lua"} do
  local ok, e = pcall(ballast.load, "$tmp/" .. f)
  assert(not ok and (e:find("is not a parameter name") or e:find("wrong type")), tostring(e))
end
LUA
run_ load-keys 60 load-keys.lua

# ---- 8. ballast.check{trains = {...}}: the list buffer; 20. fractile = 0, trains = {} ---
cat >check-trains.lua <<'LUA'
local function refused(opts, want)
  opts.model, opts.line_speed = "paper-verification", 200
  local ok, e = pcall(ballast.check, opts)
  assert(not ok, "accepted: " .. want)
  assert(e:find(want, 1, true), e)
  assert(not e:find("[\1-\8\14-\31\127-\255]"), "garbage in the message: " .. e)
end
refused({trains = {("x"):rep(1024)}}, "too long")
refused({trains = {("y"):rep(200), ("z"):rep(5000)}}, "too long")
local many = {} for i = 1, 100000 do many[i] = "hslm-a1" end
refused({trains = many}, "more than 64 trains")
refused({trains = {}}, "empty list")
refused({trains = ""}, "empty list")
refused({trains = " , ,"}, "empty list")
refused({trains = {"hslm-a1", 7}}, "field 'trains'[2]: a train name (string) expected, got number")
refused({trains = {"hslm-a1,hslm-a2"}}, "cannot contain a comma")
refused({trains = {"hslm\0-a1"}}, "NUL byte")
refused({trains = "hslm-a1\0,hslm-a2"}, "NUL byte")
refused({trains = {""}}, "an empty name")
refused({trains = {"hslm-a1", "hslm-a1"}}, "given twice")
refused({trains = {"no-such-train"}}, "no-such-train")
refused({fractile = 0}, "field 'fractile': 0.0 % is not allowed")
refused({fractile = -5}, "0 < P <= 100")
refused({fractile = 100.5}, "0 < P <= 100")
refused({fractile = 0/0}, "0 < P <= 100")
-- what is allowed still runs: two trains given as a table, named in the result in order
local r = ballast.check{model = "paper-verification", line_speed = 160, trains = {"hslm-a1", "hslm-a2"},
                        speeds_step = 10}
assert(#r.trains == 2 and r.trains[1].name == "hslm-a1" and r.trains[2].name == "hslm-a2")
LUA
run_ check-trains 300 check-trains.lua

# ---- 10. os.setlocale in a plugin or a study never changes how numbers are written ----
loc=$tmp/locale
mkdir -p "$loc"
if command -v localedef >/dev/null && localedef -i de_DE -f UTF-8 "$loc/de_DE.UTF-8" >/dev/null 2>&1; then
  export LOCPATH=$loc
  D=de_DE.UTF-8
  # the locale really has a decimal comma (else this part would test nothing)
  [ "$(LC_ALL=$D /usr/bin/printf '%.1f' 0.5 2>/dev/null)" = "0,5" ] || fail locale-setup "de_DE does not print 0,5"
  cat >pp/trains/setlocale.lua <<'LUA'
assert(os.setlocale("") == nil and os.setlocale("de_DE.UTF-8", "numeric") == nil, "the locale was changed")
assert(os.setlocale() == "C" and string.format("%.1f", 0.5) == "0.5")
return { kind = "train", name = "locale-train", cars = { { kind = "loads", axles = { {offset = 0, load = 1.5e5} } } } }
LUA
  rc=0; LC_ALL=$D BALLAST_PLUGIN_PATH=$tmp/pp timeout 120 "$ballast" spectrum $M --speeds 60:62:0.5 --set bridge.zeta=0.025 \
    --csv "$tmp/l.csv" --json "$tmp/l.json" >/dev/null 2>"$tmp/stderr" || rc=$?
  [ $rc -eq 0 ] || { fail locale-plugin "spectrum exit $rc"; head -3 "$tmp/stderr"; }
  grep -q '^60.5,0\.' l.csv 2>/dev/null || { fail locale-plugin-csv "no decimal points"; head -3 l.csv; }
  python3 -c "import json; json.load(open('l.json'))" 2>/dev/null || fail locale-plugin-json "invalid JSON"
  rc=0; LC_ALL=$D BALLAST_PLUGIN_PATH=$tmp/pp timeout 20 "$ballast" info $M --set bridge.zeta=0.025 >out.txt 2>&1 || rc=$?
  { [ $rc -eq 0 ] && grep -q "zeta = 2.5 %" out.txt; } || { fail locale-plugin-parse "info exit $rc"; head -3 out.txt; }
  rc=0; LC_ALL=$D BALLAST_PLUGIN_PATH=$tmp/pp timeout 20 "$ballast" plugins >out.txt 2>&1 || rc=$?
  grep -q "^  locale-train " out.txt || { fail locale-plugin-load "the plugin failed"; grep -A3 setlocale.lua out.txt; }
  # the plugin digs out the real os.setlocale: numbers on the main thread stay C
  cat >pp/trains/setlocale.lua <<'LUA'
local _, real = debug.getupvalue(os.setlocale, 1)
assert(real("", "numeric"), "the real setlocale did not change the locale")
return { kind = "train", name = "locale-train", cars = { { kind = "loads", axles = { {offset = 0, load = 1.5e5} } } } }
LUA
  rc=0; LC_ALL=$D BALLAST_PLUGIN_PATH=$tmp/pp timeout 120 "$ballast" spectrum $M --speeds 60:61:0.5 --set bridge.zeta=0.025 \
    --csv "$tmp/l2.csv" --json "$tmp/l2.json" >/dev/null 2>"$tmp/stderr" || rc=$?
  [ $rc -eq 0 ] || { fail locale-real-setlocale "spectrum exit $rc"; head -3 "$tmp/stderr"; }
  grep -q '^60.5,0\.' l2.csv 2>/dev/null || { fail locale-real-setlocale-csv "no decimal points"; head -3 l2.csv; }
  rc=0; LC_ALL=$D BALLAST_PLUGIN_PATH=$tmp/pp timeout 20 "$ballast" plugins >out.txt 2>&1 || rc=$?
  grep -q "^  locale-train " out.txt || { fail locale-real-setlocale-load "the plugin failed"; grep -A3 setlocale.lua out.txt; }
  python3 -c "import json; json.load(open('l2.json'))" 2>/dev/null || fail locale-real-setlocale-json "invalid JSON"
  rm -f pp/trains/setlocale.lua
  # a study: CSV, saved model loaded back, numbers parsed from text
  cat >study-locale.lua <<LUA
assert(os.setlocale("") == nil and os.setlocale("$D") == nil)
assert(tostring(0.5) == "0.5" and tonumber("0.5") == 0.5)
ballast.write_csv("$tmp/s.csv", {"x", "y"}, {{0.5, 1.25}})
local m = ballast.load("$M"):set("bridge.L", 17.25):set("bridge.zeta", "0.025")
m:save("$tmp/saved.lua")
local back = ballast.load("$tmp/saved.lua")
assert(back:get("bridge.L") == 17.25 and back:get("bridge.zeta") == 0.025)
LUA
  LC_ALL=$D run_ locale-study 60 study-locale.lua
  grep -q '^0.5,1.25$' s.csv 2>/dev/null || { fail locale-study-csv "s.csv"; cat s.csv; }
  unset LOCPATH
else
  echo "hostile_lua_test: no de_DE locale could be built (localedef): the decimal-comma cases are skipped"
fi

# ---- 17. NUL bytes in string parameters are refused, not cut -------------------------
lua_ nul-train-name 2 "train.name: the text contains a NUL byte" 'return { train = { name = "hslm\\0-a1" } }'
lua_ nul-irregularity-file 2 "irregularity.file: the text contains a NUL byte" 'return { irregularity = { kind = "file", file = "/etc/passwd\\0.csv" } }'
lua_ nul-enum 2 "NUL byte" 'return { solver = { approach = "2\\0" } }'
cat >nul-set.lua <<'LUA'
local m = ballast.load("paper-verification")
local ok, e = pcall(m.set, m, "train.name", "hslm\0-a1")
assert(not ok and e:find("NUL byte"), tostring(e))
assert(m:get("train.name") ~= "hslm")
LUA
run_ nul-lua-set 60 nul-set.lua

# ---- 18. double -> integer conversions are range-checked as doubles first ------------
for v in 1e300 -1e300 9.3e18 -9.3e18 "2^63" "-2^63" "0/0" "math.huge"; do
  printf 'return { solver = { Nb = %s } }\n' "$v" >nb.lua
  case_ "Nb=$v" 2 "solver.Nb" 20 -- info nb.lua
done
for v in math.maxinteger math.mininteger "math.maxinteger + 0.0" "1e300"; do
  printf 'return { irregularity = { seed = %s } }\n' "$v" >seed.lua
  case_ "seed=$v" 2 "irregularity.seed" 20 -- info seed.lua
done
for v in 1e300 -1e300 9223372036854775807 -9223372036854775808 9223372036854775808; do
  case_ "--set Nb=$v" 2 "solver.Nb" 20 -- info $M --set solver.Nb=$v
  case_ "--set seed=$v" 2 "irregularity.seed" 20 -- info $M --set irregularity.seed=$v
done
cat >nb-set.lua <<'LUA'
local m = ballast.load("paper-verification")
for _, v in ipairs{1e300, -1e300, 2^63, math.maxinteger, math.mininteger} do
  assert(not pcall(m.set, m, "solver.Nb", v), v)
end
LUA
run_ nb-lua-set 60 nb-set.lua

# ---- 25. irregularity.file quotes nothing of a file that is not a profile ------------
printf 'header line\n0,0\nsecret-token-1234 in a file\n' >secret.csv
printf 'return { irregularity = { kind = "file", file = "%s/secret.csv" } }\n' "$tmp" >read-secret.lua
case_ irr-file-quote 2 "line 3: not two numbers x [m], r [m]" 20 -- info read-secret.lua
grep -q "secret-token" "$tmp/stderr" && fail irr-file-quote "the line was quoted"
printf 'first\nroot:x:0:0:root:/root:/bin/bash\n' >passwd-like
case_ irr-file-passwd 2 "not two numbers" 20 -- info $M --set irregularity.kind=file --set irregularity.file=$tmp/passwd-like
grep -q "root" "$tmp/stderr" && fail irr-file-passwd "the line was quoted"
printf 'x,r\n0,0\n1,2,3\n' >three.csv
case_ irr-file-fields 2 "(3 fields; the line is not shown)" 20 -- info $M --set irregularity.kind=file --set irregularity.file=$tmp/three.csv

if [ $fails -ne 0 ]; then
  echo "hostile_lua_test: $fails failure(s)"
  exit 1
fi
echo "hostile_lua_test: all cases passed"
