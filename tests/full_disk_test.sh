#!/usr/bin/env bash
# Every writer on a full disk (issue 25 item 9): CSV, JSON, report.md, PNG,
# the per-train CSV of the check, the seeds CSVs, verify's report, from Lua ballast.plot,
# m:save and ballast.write_csv, and the workbench's PNG export.  A
# failed write exits 1, keeps the old file byte for byte and leaves no
# temporary file.  gnuplot exits 0 when its write fails, so the PNG cases
# are the ones that need the PNG check (signature and IEND trailer).
# Runs in a small tmpfs, so it needs root (mount); otherwise a ctest skip
# (exit 77, SKIP_RETURN_CODE).
set -u
B=$1
tmp=$(mktemp -d)
d=$tmp/disk
mkdir -p "$d"
cleanup() { umount "$d" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
if [ "$(id -u)" -ne 0 ] || ! mount -t tmpfs -o size=2m,nr_inodes=4096 tmpfs "$d" 2>/dev/null; then
  echo "SKIP: needs root to mount a small tmpfs"
  exit 77
fi
pass=0 fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { pass=$((pass + 1)); }
# fill the disk, leaving about $1 KiB free
fill() {
  rm -f "$d/fill" "$d/fill2"
  dd if=/dev/zero of="$d/fill" bs=4k 2>/dev/null
  [ "${1:-0}" -gt 0 ] && { rm -f "$d/fill"; local avail; avail=$(df -k --output=avail "$d" | tail -1)
    dd if=/dev/zero of="$d/fill" bs=1k count=$((avail - $1)) 2>/dev/null; }
  sync
}
unfill() { rm -f "$d/fill" "$d/fill2"; }
# case NAME FILE... -- COMMAND...: old content in every FILE, a full disk, COMMAND must exit 1
# with a message, every FILE unchanged, no temporary file left
case_() {
  local name=$1 free=$2
  shift 2
  local files=()
  while [ "$1" != "--" ]; do files+=("$1"); shift; done
  shift
  unfill
  for f in "${files[@]}"; do mkdir -p "$(dirname "$f")"; echo "old $f" >"$f"; done
  fill "$free"
  local rc=0
  "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
  unfill
  if [ "$rc" -ne 1 ]; then fail "$name: exit $rc (want 1)"; cat "$tmp/err"; return; fi
  grep -q "ballast: .*\(No space left\|incomplete image\|wrote no image\)" "$tmp/err" ||
    { fail "$name: no message naming the full disk"; cat "$tmp/err"; return; }
  for f in "${files[@]}"; do
    [ "$(cat "$f")" = "old $f" ] || { fail "$name: $f changed on a full disk"; return; }
  done
  if find "$d" -name '.ballast-*.tmp' -o -name '*.tmp.*' | grep -q .; then
    fail "$name: temporary file left: $(find "$d" -name '.ballast-*.tmp')"; return
  fi
  ok
}
sp=(spectrum paper-application --approach bridge --speeds 50:60:0.1)
case_ "spectrum CSV" 0 "$d/s.csv" -- "$B" "${sp[@]}" --csv "$d/s.csv"
case_ "spectrum JSON" 0 "$d/s.json" -- "$B" "${sp[@]}" --json "$d/s.json"
case_ "history CSV" 0 "$d/h.csv" -- "$B" history paper-verification --speed 70 --csv "$d/h.csv"
if command -v gnuplot >/dev/null; then
  case_ "spectrum PNG, full" 0 "$d/s.png" -- "$B" "${sp[@]}" --png "$d/s.png"
  # room for part of the image: gnuplot writes a truncated PNG and exits 0
  case_ "spectrum PNG, truncated" 12 "$d/s.png" -- "$B" "${sp[@]}" --png "$d/s.png"
  cat >"$tmp/plot.lua" <<LUA
ballast.plot{png = "$d/l.png", title = "t", series = {{label = "a", x = {1, 2, 3}, y = {1, 4, 9}}}}
LUA
  case_ "Lua ballast.plot PNG, truncated" 12 "$d/l.png" -- "$B" run "$tmp/plot.lua"
fi
cat >"$tmp/save.lua" <<LUA
ballast.load("paper-verification"):save("$d/m.lua")
LUA
case_ "Lua m:save" 0 "$d/m.lua" -- "$B" run "$tmp/save.lua"
cat >"$tmp/wcsv.lua" <<LUA
local rows = {}
for i = 1, 2000 do rows[i] = {i, i * i} end
ballast.write_csv("$d/w.csv", {"i", "i2"}, rows)
LUA
case_ "Lua ballast.write_csv" 0 "$d/w.csv" -- "$B" run "$tmp/wcsv.lua"
ck=(check paper-application --line-speed 150 --speeds-step 5 --trains hslm-a1)
case_ "check report.md and per-train CSV" 0 "$d/rep/report.md" "$d/rep/check-bridge-hslm-a1.csv" -- \
  "$B" "${ck[@]}" --out "$d/rep"
case_ "check JSON" 0 "$d/c.json" -- "$B" "${ck[@]}" --json "$d/c.json"
if command -v gnuplot >/dev/null; then
  # the CSV and the report fit, the plots do not: the old plots stay
  case_ "check plots, truncated" 16 "$d/rep/envelope.png" "$d/rep/trains-bridge.png" -- "$B" "${ck[@]}" --out "$d/rep"
fi
sd=(spectrum paper-application --approach 2 --speeds 50:51 --seeds 1:2 --set irregularity.kind=psd
    --set irregularity.psd=german-high)
case_ "seeds CSV" 0 "$d/st.csv" -- "$B" "${sd[@]}" --csv "$d/st.csv"
case_ "per-seed CSV" 0 "$d/ps.csv" -- "$B" "${sd[@]}" --per-seed "$d/ps.csv"
case_ "verify report" 0 "$d/ver/verification.md" -- "$B" verify --quick --no-plots --case a-smooth --out "$d/ver"
# the workbench's PNG export (p) on a truncated disk: the status names the
# failure, the old file stays, no temporary file (and the workbench goes on)
if command -v gnuplot >/dev/null && command -v tmux >/dev/null; then
  T="tmux -L ballast-fd-$$"
  scr() { $T capture-pane -p -t w 2>/dev/null; }
  waitscr() { local i=0; while [ $i -lt $(($2 * 10)) ]; do scr | grep -Eq -- "$1" && return 0; sleep 0.1; i=$((i + 1)); done; return 1; }
  unfill
  echo "old tui" >"$d/t.png"
  $T new-session -d -s w -x 100 -y 30 "cd $tmp && '$(readlink -f "$B")' tui paper-verification; sleep 60"
  if waitscr "ballast workbench" 30 && { $T send-keys -t w r; waitscr "run #1:" 300; }; then
    fill 12
    $T send-keys -t w p C-u
    $T send-keys -t w -l -- "$d/t.png"
    $T send-keys -t w Enter
    if waitscr "PNG: .*(incomplete image|No space left|wrote no image)" 60; then ok; else
      fail "workbench PNG on a full disk: no error in the status"; scr | tail -3; fi
    unfill
    [ "$(cat "$d/t.png")" = "old tui" ] && ok || fail "workbench PNG on a full disk: the old file changed"
    find "$d" -name '.ballast-*' | grep -q . && fail "workbench PNG: temporary file left" || ok
  else
    fail "workbench PNG on a full disk: the workbench did not run"; scr | tail -5
  fi
  $T kill-server 2>/dev/null
fi
echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
