#!/usr/bin/env bash
# hostile_num_test.sh BALLAST SRCDIR - regression tests of the numeric hostile
# inputs of issue 25 (items 3, 4, 6, 7, 16, 26 and their variants): each must
# give a clear "ballast: " message naming the parameter, its value and what is
# allowed, with the documented exit status, and never a verdict or a number
# computed from a corrupted count.  The FE presets: fe_presets_test.sh; the
# Lua side: tests/lua_api/errors.lua.
set -u
ballast=$(readlink -f "$1")
here=$(dirname "$(readlink -f "$0")")
tmp=$(mktemp -d /tmp/ballast-hostile-num.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
export BALLAST_PLUGIN_PATH=
fails=0

# case_ NAME STATUS WORD SECONDS -- ARGS... (hostile_lib.sh); no verdict on stdout
NO_VERDICT=1
. "$here/hostile_lib.sh"

A=paper-application
V=paper-verification
# 3. the check's speed count: tiny, subnormal, at the 100000 edge, zero,
# negative, above the 10 m/s limit (the count was a (long) overflow: PASS after
# two speeds, one uninitialised).  1.2 x 250 km/h = 83.33 m/s from 40 m/s.
for st in 1e-300 1e-30 1e-10 1e-4 4.3e-4; do
  case_ "check-step-$st" 2 "at most 100000" 30 -- check $A --line-speed 250 --speeds-step $st
done
case_ check-step-subnormal 2 "too small" 30 -- check $A --line-speed 250 --speeds-step 4.9e-324
case_ check-step-zero 2 "0 < step <= 10" 30 -- check $A --line-speed 250 --speeds-step 0
case_ check-step-neg 2 "0 < step <= 10" 30 -- check $A --line-speed 250 --speeds-step -1
case_ check-step-above 2 "10.000000001 m/s (36 km/h) is not allowed" 30 -- check $A --line-speed 250 --speeds-step 10.000000001
# the same for spectrum ranges: beyond 100000 speeds, a step larger than the range
case_ speeds-tiny 2 "at most 100000" 30 -- spectrum $V --speeds 60:90:1e-300
case_ speeds-edge 2 "at most 100000" 30 -- spectrum $V --speeds 60:90:0.00029
case_ speeds-long 2 "at most 100000" 30 -- spectrum $V --speeds 1:500:0.004
case_ speeds-wide 2 "larger than the range" 30 -- spectrum $V --speeds 60:90:31
case_ speeds-zero 2 "STEP = 0 m/s is not allowed" 30 -- spectrum $V --speeds 60:90:0
case_ speeds-sub 2 "too small" 30 -- spectrum $V --speeds 60:90:4.9e-324

# 4. two points are the supports only: refused everywhere the points are set
case_ check-points-2 2 "allowed 3 .. 10001" 30 -- check $A --line-speed 250 --points 2
case_ spectrum-points-2 2 "allowed 3 .. 10001" 30 -- spectrum $V --points 2 --speeds 60
case_ spectrum-points-1 2 "allowed 3 .. 10001" 30 -- spectrum $V --points 1 --speeds 60
case_ study-points-2 2 "[3, 10001]" 30 -- spectrum $V --set study.points=2 --speeds 60
case_ seeds-points-2 2 "allowed 3 .. 10001" 30 -- spectrum $V --set irregularity.kind=psd --seeds 1:2 --points 2 --speeds 60
printf 'return { study = { points = 2 } }\n' >p2.lua
case_ model-points-2 2 "study.points" 30 -- spectrum p2.lua --speeds 60

# 6. fe_h small enough to overflow the element count
for h in 1e-9 1e-12 1e-300; do
  case_ "fe-h-$h" 2 "more than 2e6 elements" 30 -- history $V --approach fe --set solver.fe_h=$h
done
# 7. a degenerate approach element: the message comes before the free (ASan)
for L in 1e-300 1e-30; do
  case_ "fe-L0-$L" 1 "not positive definite" 60 -- history $V --approach fe --set rail.L0=$L
done
case_ fe-L0-subnormal 2 "too small" 30 -- history $V --approach fe --set rail.L0=4.9e-324
case_ fe-L0-1e-320 2 "too small" 30 -- history $V --approach fe --set rail.L0=1e-320

# 16. refused values print with the digits that make them differ from the limit;
# subnormals are "too small", not "not finite"
case_ bridge-L-above 2 "1000.00000001 m is out of range" 30 -- info $V --set bridge.L=1000.00000001
case_ line-speed-above 2 "600.0000001 km/h is not allowed" 30 -- check $A --line-speed 600.0000001
case_ speed-sub 2 "too small" 30 -- history $V --speed 5e-324
case_ speed-huge 2 "too large" 30 -- history $V --speed 1e999

# 26. decimal numbers only, in options, --set and profile files
for x in 0x10 0X1p4 inf -inf nan NaN infinity 1e5x; do
  case_ "speed-$x" 2 "not a decimal number" 30 -- history $V --speed "$x"
done
case_ set-hex 2 "ballast.kx = \"0x10\"" 30 -- info $V --set ballast.kx=0x10
case_ set-inf 2 "not a number" 30 -- info $V --set ballast.kx=inf
case_ set-nan 2 "not a number" 30 -- info $V --set rail.L0=nan
python3 - <<'PY'
rows = ["%g,%g" % (0.5 * i, 1e-4 * ((i * 37) % 11 - 5)) for i in range(100)]
for name, bad in (("hex", "0x10,0.0001"), ("inf", "20,inf"), ("nan", "nan,0"), ("hexr", "20,0x1p-10")):
    r = list(rows)
    r[40] = bad
    open(name + ".csv", "w").write("\n".join(r) + "\n")
PY
F="--set irregularity.kind=file --set irregularity.file"
for f in hex inf nan hexr; do
  case_ "csv-$f" 2 "irregularity" 30 -- info $V $F=$tmp/$f.csv
done

# 21. check --seeds notes too few seeds for the fractile, once (the core's
# note, in the report; no second warning of the CLI)
rc=0; timeout 60 "$ballast" check $A --line-speed 250 --solver 2 --vehicle dynamic --seeds 1:3 --trains ice3 \
  --speeds-step 10 >"$tmp/out" 2>"$tmp/err" || rc=$?
n=$(cat "$tmp/out" "$tmp/err" | grep -c "the 95 % fractile needs at least 21 seeds")
[ "$rc" -eq 0 ] && [ "$n" -eq 1 ] && grep -q "^# note: the 95 % fractile needs at least 21 seeds" "$tmp/out" ||
  { echo "FAIL [check-seeds-warning] exit $rc, $n notes: $(head -c 300 "$tmp/err")"; fails=$((fails + 1)); }
rc=0; timeout 60 "$ballast" check $A --line-speed 250 --solver 2 --vehicle dynamic --seeds 1:3 --fractile 50 \
  --trains ice3 --speeds-step 10 >"$tmp/out" 2>"$tmp/err" || rc=$?
[ "$rc" -eq 0 ] && ! cat "$tmp/out" "$tmp/err" | grep -q "fractile needs at least" ||
  { echo "FAIL [check-seeds-median] exit $rc or a note for the median"; fails=$((fails + 1)); }

# 23. --vary labels stay unique after rounding; equal values are refused
rc=0; timeout 60 "$ballast" spectrum $V --approach 2 --speeds 60 --points 11 \
  --vary ballast.kx=x1,1.00001,1.0000100001 --csv "$tmp/vary.csv" >"$tmp/out" 2>"$tmp/err" || rc=$?
u=$(head -1 "$tmp/vary.csv" | tr ',' '\n' | grep 'kx = .*: max|w_b|' | sort -u | wc -l)
[ "$rc" -eq 0 ] && [ "$u" -eq 3 ] || { echo "FAIL [vary-labels] exit $rc, $u distinct labels of 3"; fails=$((fails + 1)); }
case_ vary-twice 2 "is given twice" 30 -- spectrum $V --approach 2 --speeds 60 --vary ballast.kx=x1,1
case_ vary-twice-abs 2 "is given twice" 30 -- spectrum $V --approach 2 --speeds 60 --vary ballast.kx=1e6,1000000

# 27. the load per metre of track: stacked zero-length cars, two heavy axles close (30000 cars: a plugin holds at most 100000 tables)
# together; at the edge (10 MN on 1 m, two 10 MN axles 1 m apart) accepted
mkdir -p pl/trains
python3 - <<'PY'
car = '{ kind = "loads", length = 0, front = 0, axles = { {offset = 0, load = 1e7} } }'
def train(name, cars):
    open("pl/trains/%s.lua" % name, "w").write('return { kind = "train", name = "%s", cars = { %s } }\n' % (name, cars))
train("stack", ", ".join([car] * 30000))
train("stack2", ", ".join(['{ kind = "loads", length = 0, axles = { {offset = 0, load = 1} } }'] * 3) + ", " +
      '{ kind = "loads", axles = { {offset = 0, load = 1e7} } }')
train("close", '{ kind = "loads", axles = { {offset = 0, load = 6e6}, {offset = 0.999, load = 6e6} } }')
train("edge", '{ kind = "loads", axles = { {offset = 0, load = 5e6}, {offset = 0.5, load = 5e6} } }')
train("apart", '{ kind = "loads", axles = { {offset = 0, load = 1e7}, {offset = 1, load = 1e7} } }')
PY
for t in stack stack2 close; do
  BALLAST_PLUGIN_PATH=$tmp/pl case_ "load-per-m-$t" 2 "N on 1 m of track" 60 -- history $V --set train.name=$t --set train.vehicle=loads
done
for t in edge apart; do
  rc=0; BALLAST_PLUGIN_PATH=$tmp/pl timeout 60 "$ballast" history $V --approach 2 --set train.name=$t \
    --set train.vehicle=loads --set solver.dt=1e-3 >"$tmp/out" 2>"$tmp/err" || rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL [load-per-m-$t] exit $rc: $(head -c 300 "$tmp/err")"; fails=$((fails + 1)); }
done

[ "$fails" -eq 0 ] && echo "hostile_num_test: all passed"
exit $((fails > 0))
