# The golden commands: a fixed, fast set of runs whose CSV/JSON outputs are
# kept in tests/golden/expected/ and compared byte for byte by
# tests/golden_test.sh.  Sourced by tests/golden/run.sh, which defines
#   g NAME ARGS...   run "ballast ARGS..." in the output folder (files named
#                    in ARGS land there); stdout is kept as NAME.out when
#                    NAME ends in .json or .txt, otherwise discarded.
# Keep it well under a minute on one core: few speeds, short runs.  HSLM
# trains are left out on purpose (their geometry is being fixed).

# Spectra: every preset with every time-domain solver at three speeds.  The
# golden runs test the solvers, so they keep the paper's filter (--cutoff
# paper, the cutoff at the EN 1991-2 frequency limit) the files were made with;
# the default EN low-pass (gain 0.995 at the limit) is tested in
# cli_spectrum_test against `ballast check`.
for p in paper-verification paper-application paper-full; do
  for a in 1 2 bridge; do
    g - spectrum "$p" --approach "$a" --speeds 40:80:20 --cutoff paper --csv "spectrum-$p-a$a.csv"
  done
  # the FE reference is slow: one speed.  With the ten-DOF cars of the ICE 3
  # the FE needs v dt <= h/8 (share/doc/fe.md): a coarser mesh and a shorter
  # step than the presets' 1 ms (which diverged, issue 25 item 5)
  fe=()
  [ "$p" = paper-verification ] || fe=(--set solver.fe_h=0.245 --set solver.dt=4e-4)
  g - spectrum "$p" --approach fe --speeds 70:70:1 --cutoff paper "${fe[@]}" --csv "spectrum-$p-fe.csv"
done
g - spectrum paper-verification --approach 2 --speeds 50:70:10 --points 11 \
    --accel-cutoff 40 --json spectrum-verification-json.json
g - spectrum paper-application --approach 1,2 --speeds 60:70:10 --cutoff paper --csv spectrum-overlay.csv

# One crossing: histories and per-point peaks.
g - history paper-verification --speed 90 --approach 2 --at 4.375,8.75 --cutoff paper \
    --set solver.dt=1e-3 --csv history-verification-a2.csv --json history-verification-a2.json
g - history paper-verification --speed 70 --approach 1 --cutoff paper --json history-verification-a1.json
g - history paper-application --speed 70 --approach 2 --cutoff paper --json history-application-a2.json
g - history paper-full --speed 60 --approach bridge --cutoff paper --json history-full-bridge.json

# Coupled modes and the model summary.
g modes-verification.json modes paper-verification --json
g modes-full.json modes paper-full --n 6 --json
g info-application.json info paper-application --json
g info-full.json info paper-full --json

# Monte Carlo over irregularity seeds.
g - spectrum paper-verification --set irregularity.kind=psd --approach 2 \
    --speeds 40:80:20 --seeds 1:2 --cutoff paper --csv seeds-verification-a2.csv
g - spectrum paper-full --approach 1 --speeds 60:70:10 --seeds 3:4 --cutoff paper --csv seeds-full-a1.csv

# The Lua figure scripts at two speeds (PNG files are not compared).
g - run "$SRC/share/ballast/studies/fig10.lua" --approach 2 --speeds 60,70 --out fig10
g - run "$SRC/share/ballast/studies/fig12.lua" --speeds 60,70 --out fig12
g - run "$SRC/share/ballast/studies/fig14.lua" --approach 2 --speeds 60,70 --out fig14
