#!/usr/bin/env bash
# Benchmarks (not part of the test suite).  Builds Release, then runs each
# case several times and prints the median wall time, the median CPU time
# (user + system) and the largest peak resident memory of the runs.  Results
# are recorded in share/doc/performance.md.
#   scripts/bench.sh            # all cases, 3 runs each (the seeds case once)
#   RUNS=5 scripts/bench.sh a2  # only the cases whose name contains "a2"
#   SEED_RUNS=3 scripts/bench.sh seeds
#   OLD=/path/to/old/ballast scripts/bench.sh a2   # A/B: the old and the built
#       program alternately on each case (the machine's speed drifts; an
#       interleaved comparison separates the code from the machine)
# The issue-14 targets are the first four cases; all cases take ~10 min on
# the idle 2-core machine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/scripts/deps.sh"
ballast_install_pkgs "${BALLAST_PKGS[@]}" time
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" >/dev/null
B="$root/build/ballast"
RUNS=${RUNS:-3}
SEED_RUNS=${SEED_RUNS:-1}
filter=${1:-}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
IRR=(--set irregularity.kind=psd --set irregularity.psd=german-high --set irregularity.seed=1)
SEEDIRR=(--set irregularity.kind=psd --set irregularity.psd=german-high)

# name | target | command...
# issue 14: paper-application (ICE 3, dt = 1 ms), German high-disturbance
# track, 161 speeds 10:90:0.5 m/s x 101 points; every case <= 50 MB
cases=(
  "a2-spectrum-ice3|<= 2.0 s wall|$B spectrum paper-application --approach 2 ${IRR[*]} --csv $out/s.csv"
  "a1-spectrum-ice3|<= 6 s wall|$B spectrum paper-application --approach 1 --set solver.Nb=6 --set solver.Nr=100 ${IRR[*]} --csv $out/s1.csv"
  "a2-seeds-100-ice3|<= 210 s wall|$B spectrum paper-application --approach 2 ${SEEDIRR[*]} --seeds 1:100 --csv $out/seeds.csv"
  "fe-crossing-msd2|<= 2 s|$B history paper-verification --approach fe --speed 70 --csv $out/h.csv"
  "fe-crossing-ice3|<= 20 s|$B history paper-application --approach fe ${IRR[*]} --set solver.dt=1e-4 --speed 60 --csv $out/h3.csv"
)
# ---- issue 11 (helper check): `ballast check` end to end --------------------
# ten HSLM-A trains x 121 speeds (40..100 m/s = 1.2 x 300 km/h) on the paper's
# bridge, whole command: start-up, plugins, static solves, runs, JSON
cases+=(
  "check-bridge-hslm|<= 2 s wall|$B check paper-application --line-speed 300 --json $out/cb.json"
  "check-a2-hslm|<= 60 s wall|$B check paper-application --line-speed 300 --solver 2 --json $out/c2.json"
)
# ---- issue 20 (helper ladder): the decomposition ladder ---------------------
# rungs 0-3 and 5 (three Approach 2 checks, two bridge-only ones and the root
# finding of the equivalent damping) and, with the kx rule, rungs 4 and 5 with
# the per-speed kx; targets as CPU-time ratios to check-a2-hslm
cases+=(
  "check-ladder-hslm|<= 4 x check-a2 (cpu)|$B check paper-application --line-speed 300 --explain --json $out/cl.json"
  "check-ladder-kx-hslm|rung 4 <= 3 x check-a2|$B check paper-application --line-speed 300 --explain --kx-rule stollwitzer-kx --json $out/clk.json"
)
# ---- issue 21 (helper en-steps): the check with its EN 1991-2 steps ----------
# bridge-only, lower and upper mass bound (bridge.rhoA_ballast = 4000 kg/m, an
# illustration: the paper does not split rhoA) and the default refinement;
# target: CPU time <= 4 x check-bridge-hslm-today (today: no bounds, no
# refinement); compare CPU time, the machine is shared
cases+=(
  "check-bridge-hslm-today|(reference)|$B check paper-application --line-speed 300 --mass-bounds off --refine off --json $out/ct.json"
  "check-bridge-hslm-en|<= 4 x today CPU|$B check paper-application --line-speed 300 --set bridge.rhoA_ballast=4000 --json $out/ce.json"
)
# ---- issue 22 (helper chain): Approach 2 on a chain of decks -----------------
# three-span-chain (three 17.5 m decks, the rail over all of them), the same
# train, irregularity and 161 speeds as a2-spectrum-ice3, 101 points per span
# (study.points = 301 over the 52.5 m deck: 100 intervals per span, the joints
# shared); target: CPU time <= 4 x a2-spectrum-ice3 (the machine is shared)
cases+=(
  "a2-spectrum-chain3|<= 4 x a2-spectrum cpu|$B spectrum three-span-chain --approach 2 ${IRR[*]} --set study.points=301 --csv $out/sc.csv"
  "a2-spectrum-chain3-nb18|(info: 6 modes per deck)|$B spectrum three-span-chain --approach 2 ${IRR[*]} --set study.points=301 --set solver.Nb=18 --csv $out/sc18.csv"
)
# ---- end of the check block -------------------------------------------------
# crossing timings without process start-up (ballast bench: median of 5)
micro=(
  "a2-crossing-ice3|<= 30 ms|$B bench paper-application --approach 2 ${IRR[*]} --set solver.dt=1e-3 --speed 60"
  "a1-crossing-msd2|<= 0.5 s|$B bench paper-verification --approach 1 --speed 70"
  "a1-crossing-ice3|(info)|$B bench paper-application --approach 1 ${IRR[*]} --set solver.dt=1e-3 --speed 60"
  "fe-crossing-msd2-solver|<= 2 s|$B bench paper-verification --approach fe --speed 70 --repeat 3"
  "fe-crossing-ice3-solver|<= 20 s|$B bench paper-application --approach fe ${IRR[*]} --set solver.dt=1e-4 --speed 60 --repeat 1"
  "a2-whatif-msd2|(TUI, < 0.1 s)|$B bench paper-verification --approach 2 --speed 70 --points 3"
)

# ---- issue 11 (helper ml): the standard's bridge-only check -----------------
# ten HSLM-A trains x 121 speeds (40..100 m/s = 1.2 x 300 km/h) on the paper's
# bridge, Nigam-Jennings moving-load solver; wall and CPU time of the check
# itself (plans, static maxima, runs), printed by `ballast bench --moving-loads`.
micro+=(
  "ml-check-hslm-bridge|<= 2 s wall|$B bench paper-application --moving-loads"
)
# (the end-to-end `ballast check` case is check-bridge-hslm in the block above)
# ---- end of issue 11 block ---------------------------------------------------

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

if [[ -n ${OLD:-} ]]; then
  printf '%-24s %12s %12s %12s %12s %8s\n' case "old wall" "new wall" "old cpu" "new cpu" ratio
  for c in "${cases[@]}"; do
    IFS='|' read -r name target cmd <<<"$c"
    [[ -n "$filter" && "$name" != *"$filter"* ]] && continue
    n=$RUNS
    [[ $name == *seeds* ]] && n=$SEED_RUNS
    : >"$out/old" && : >"$out/new"
    for ((r = 0; r < n; r++)); do
      for which in old new; do
        prog=$B
        [[ $which == old ]] && prog=$OLD
        /usr/bin/time -f "%e %U %S" -o "$out/one" ${cmd/#$B/$prog} >/dev/null 2>"$out/err" || { cat "$out/err" >&2; exit 1; }
        cat "$out/one" >>"$out/$which"
      done
    done
    ow=$(awk '{print $1}' "$out/old" | median) nw=$(awk '{print $1}' "$out/new" | median)
    oc=$(awk '{print $2+$3}' "$out/old" | median) nc=$(awk '{print $2+$3}' "$out/new" | median)
    printf '%-24s %12.2f %12.2f %12.2f %12.2f %8.2f\n' "$name" "$ow" "$nw" "$oc" "$nc" "$(awk -v a="$nw" -v b="$ow" 'BEGIN {print a / b}')"
  done
  exit 0
fi
printf '%-24s %-22s %10s %10s %10s\n' case target "wall [s]" "cpu [s]" "RSS [MB]"
for c in "${cases[@]}"; do
  IFS='|' read -r name target cmd <<<"$c"
  [[ -n "$filter" && "$name" != *"$filter"* ]] && continue
  : >"$out/t"
  n=$RUNS
  [[ $name == *seeds* ]] && n=$SEED_RUNS
  for ((r = 0; r < n; r++)); do
    /usr/bin/time -f "%e %U %S %M" -o "$out/one" $cmd >/dev/null 2>"$out/err" || { cat "$out/err" >&2; exit 1; }
    cat "$out/one" >>"$out/t"
  done
  wall=$(awk '{print $1}' "$out/t" | median)
  cpu=$(awk '{print $2+$3}' "$out/t" | median)
  rss=$(awk '{print $4/1024}' "$out/t" | sort -g | tail -1)
  printf '%-24s %-22s %10.2f %10.2f %10.1f\n' "$name" "$target" "$wall" "$cpu" "$rss"
done
echo
printf '%-24s %-12s %s\n' case target "ballast bench output"
for c in "${micro[@]}"; do
  IFS='|' read -r name target cmd <<<"$c"
  [[ -n "$filter" && "$name" != *"$filter"* ]] && continue
  res=$($cmd 2>/dev/null | tail -1)
  printf '%-24s %-12s %s\n' "$name" "$target" "$res"
done
echo
echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), load $(cut -d' ' -f1-3 /proc/loadavg)"
