#!/usr/bin/env bash
# fe_presets_test.sh BALLAST SRCDIR - the FE reference on every shipped preset
# (issue 25 item 5): at its default dt it either runs and agrees with
# Approach 2, or refuses the speed with the step it needs (exit 1, message),
# never a diverging number; at a step inside its stability limit
# (v dt <= h/8, fe_solver.c) it agrees with Approach 2 within the stated
# tolerances.  Approach 2 is the independent value (modal, Sect. 3.2).
set -u
ballast=$(readlink -f "$1")
src=$2
export BALLAST_PLUGIN_PATH=
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# row X of a history table: max|w_b| [mm] and filtered max|a_b| [m/s2]
peaks() { awk -v x="$1" '$1 == x { print $2, $5 }'; }

# compare NAME TOLW TOLA -- ARGS: FE and Approach 2 with the same ARGS
compare() {
  local name=$1 tolw=$2 tola=$3
  shift 4
  local fe a2 rc=0
  fe=$("$ballast" history "$@" --approach fe 2>"$tmp/err" | peaks 8.7500) || rc=$?
  grep -q 'runtime error\|AddressSanitizer' "$tmp/err" && fail "[$name] sanitizer report"
  a2=$("$ballast" history "$@" --approach 2 2>/dev/null | peaks 8.7500)
  if [ -z "$fe" ] || [ -z "$a2" ]; then fail "[$name] no result (fe '$fe', a2 '$a2'): $(head -c 300 "$tmp/err")"; return; fi
  echo "$name: FE $fe  A2 $a2 (max|w_b| mm, filtered max|a_b| m/s2 at Lb/2)"
  awk -v f="$fe" -v a="$a2" -v tw="$tolw" -v ta="$tola" 'BEGIN {
    split(f, F, " "); split(a, A, " ");
    dw = (F[1] - A[1]) / A[1]; if (dw < 0) dw = -dw;
    da = (F[2] - A[2]) / A[2]; if (da < 0) da = -da;
    printf "  deviation: w %.3f %%, a %.3f %%\n", 100 * dw, 100 * da;
    exit !(dw <= tw && da <= ta) }' || fail "[$name] FE deviates from Approach 2 beyond w $tolw, a $tola"
}

# refused NAME -- ARGS: exit 1, the stability message, within 60 s
refused() {
  local name=$1
  shift 2
  local rc=0
  timeout 60 "$ballast" "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  [ "$rc" -eq 1 ] || fail "[$name] exit status $rc, want 1"
  grep -q '^ballast: .*more than an eighth of the FE element length.*use solver.dt <=' "$tmp/err" ||
    fail "[$name] no stability message: $(head -c 300 "$tmp/err")"
  grep -q 'e+0[5-9]\|e+[1-9][0-9]' "$tmp/out" && fail "[$name] a diverged number on stdout"
}

tmp=$(mktemp -d /tmp/ballast-fe-presets.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

# every preset of share/ballast/models at its default dt
for f in "$src"/share/ballast/models/*.lua; do
  p=$(basename "$f" .lua)
  case $p in
    paper-verification)
      # dt = 1e-4 s, h = 6.125 cm: 70 m/s is inside v dt <= h/8; 2-DOF car, smooth
      compare "$p default dt, 70 m/s" 0.005 0.02 -- "$p" --speed 70 ;;
    paper-application | paper-full)
      # dt = 1 ms: the FE allows 7.6 m/s; the issue's cases are refused
      refused "$p history 60 m/s" -- history "$p" --approach fe --speed 60
      refused "$p spectrum" -- spectrum "$p" --approach fe --speeds 60:61:1 ;;
    three-span-chain)
      # the FE takes the chain (issue 22); dt = 1 ms as paper-application: 60 m/s refused
      refused "$p history 60 m/s" -- history "$p" --approach fe --speed 60 ;;
    *) fail "[$p] preset without an FE case in fe_presets_test.sh" ;;
  esac
done
# the same presets inside the limit: h = 24.5 cm, dt = 0.5 ms, 60 m/s (v dt / h = 0.12).
# Measured deviations: verification 0.02 % / 0.01 %, application 0.16 % / 0.35 %,
# full (irregular track) 0.14 % / 4.7 %: the tolerances are 1 % on w and 2 % on the
# filtered acceleration, 8 % for the irregular track.
S=(--speed 60 --set solver.fe_h=0.245 --set solver.dt=5e-4)
compare "paper-verification inside the limit" 0.01 0.02 -- paper-verification "${S[@]}"
compare "paper-application inside the limit" 0.01 0.02 -- paper-application "${S[@]}"
compare "paper-full inside the limit" 0.01 0.08 -- paper-full "${S[@]}"
# the growth guard: the default dt with the limit lifted is not reachable from
# the CLI; a diverging run is stopped by the guard (test_fe.c, test_growth_guard).

[ "$fails" -eq 0 ] && echo "fe_presets_test: all passed"
exit $((fails > 0))
