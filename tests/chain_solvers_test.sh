#!/usr/bin/env bash
# chain_solvers_test.sh BALLAST SRCDIR - the track-coupled solvers on a chain
# of decks (issue 22): Approach 2 and Approach 1 against the FE reference on the
# three-span-chain preset (three 17.5 m decks with joints, the rail and
# ballast over all of them, kx = 10.4e6 N/m^2, cx = 5e4 N s/m^2, ICE 3 with
# its car dynamics) at three speeds: max|w_b| within 0.5 % and the filtered
# max|a_b| within 3 % at the midspan of every deck (the issue's tolerances).
# The FE is the independent value: its own beam elements on every deck, no
# modes (share/doc/fe.md "A chain of decks").  Step and mesh inside the FE's
# stability limit v dt <= h/8: h = 24.5 cm, dt = 0.5 ms, v <= 60 m/s.
# Approach 1 with Nr = 150 rail modes: the rail-mode density of the single
# span's default (100 sines on 77.5 m of rail; the chain's rail is 112.5 m).
# With Nr = 100 its filtered acceleration at 60 m/s is 6.5 % above the FE's,
# with 150, 200, 300 within 0.6 % (measured).
set -u
ballast=$(readlink -f "$1")
export BALLAST_PLUGIN_PATH=
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
tmp=$(mktemp -d /tmp/ballast-chain-solvers.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

S=(--set solver.fe_h=0.245 --set solver.dt=5e-4 --set solver.Nb=9)
X=8.75,26.25,43.75
# rows of a history table: x, max|w_b| [mm], filtered max|a_b| [m/s2]
rows() { awk '$1 ~ /^[0-9.]+$/ && NF >= 6 { print $1, $2, $5 }'; }

for v in 40 50 60; do
  fe=$("$ballast" history three-span-chain --approach fe --speed $v --at $X "${S[@]}" 2>"$tmp/err" | rows) ||
    fail "FE at $v m/s: $(head -c 300 "$tmp/err")"
  for a in 2 1; do
    extra=()
    [ $a = 1 ] && extra=(--set solver.Nr=150)
    ap=$("$ballast" history three-span-chain --approach $a --speed $v --at $X "${S[@]}" "${extra[@]}" 2>"$tmp/err" | rows) ||
      fail "Approach $a at $v m/s: $(head -c 300 "$tmp/err")"
    [ "$(echo "$fe" | wc -l)" -eq 3 ] && [ "$(echo "$ap" | wc -l)" -eq 3 ] ||
      { fail "v = $v m/s: not three rows (FE '$fe', A$a '$ap')"; continue; }
    paste <(echo "$fe") <(echo "$ap") | awk -v v=$v -v a=$a '{
      dw = ($5 - $2) / $2; if (dw < 0) dw = -dw; da = ($6 - $3) / $3; if (da < 0) da = -da;
      printf "v = %s m/s, x = %s m: w FE %s A%s %s (%.3f %%), filtered a FE %s A%s %s (%.3f %%)\n",
        v, $1, $2, a, $5, 100 * dw, $3, a, $6, 100 * da;
      if (!(dw <= 0.005 && da <= 0.03)) bad = 1 } END { exit bad }' ||
      fail "Approach $a deviates from the FE at $v m/s beyond w 0.5 %, a 3 %"
  done
done
[ "$fails" -eq 0 ] && echo "chain_solvers_test: all passed"
exit $((fails > 0))
