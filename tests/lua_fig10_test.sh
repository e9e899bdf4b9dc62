#!/usr/bin/env bash
# lua_fig10_test.sh - `ballast run` end to end (issue 6): a reduced
# share/ballast/studies/fig10.lua (Approach 2, speeds 50..70 step 1 around the main peak)
# must show the main displacement peak moving to higher speed and lower
# value as kx grows (paper Fig. 10a); Ctrl-C exits 130; a failing script
# exits non-zero with its traceback; ballast.table prints aligned columns.
#   bash tests/lua_fig10_test.sh <path-to-ballast> <source-dir>
set -euo pipefail
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. reduced Fig. 10
start=$(date +%s)
"$bin" run "$src/share/ballast/studies/fig10.lua" --approach 2 --speeds 50:70:1 --out "$tmp/fig10" >"$tmp/out.txt" 2>"$tmp/err.txt" ||
  { cat "$tmp/err.txt" >&2; fail "fig10.lua failed"; }
echo "fig10.lua (Approach 2, 21 speeds x 5 kx): $(( $(date +%s) - start )) s"
cat "$tmp/out.txt"
peaks=$tmp/fig10/fig10_peaks.csv
[ -f "$peaks" ] || fail "no $peaks"
[ "$(wc -l <"$peaks")" -eq 6 ] || fail "fig10_peaks.csv should have a header and 5 rows"
for f in 0.5 1 2 5 10; do
  csv=$tmp/fig10/fig10_kx_x$f.csv
  [ -f "$csv" ] || fail "no $csv"
  [ "$(wc -l <"$csv")" -eq 22 ] || fail "$csv should have a header and 21 speeds"
done
if command -v gnuplot >/dev/null; then
  for p in a b c; do [ -s "$tmp/fig10/fig10$p.png" ] || fail "no fig10$p.png"; done
fi
# rows are in kx order 0.5, 1, 2, 5, 10: columns 2 = max_w_mm, 3 = v_w
awk -F, 'NR > 1 { w[NR-1] = $2; v[NR-1] = $3 }
  END {
    for (i = 2; i <= 5; i++) {
      if (v[i] < v[i-1]) { printf "peak speed falls from %s to %s m/s (rows %d, %d)\n", v[i-1], v[i], i-1, i; exit 1 }
      if (w[i] >= w[i-1]) { printf "peak displacement does not fall: %s -> %s mm\n", w[i-1], w[i]; exit 1 }
    }
    if (v[5] <= v[1]) { printf "peak speed does not move up: %s -> %s m/s\n", v[1], v[5]; exit 1 }
    printf "main peak: %s m/s (%s mm) at 0.5 kx -> %s m/s (%s mm) at 10 kx\n", v[1], w[1], v[5], w[5]
  }' "$peaks" || fail "Fig. 10a trend"

# 2. Ctrl-C: exit status 130
printf 'local n = 0\nwhile true do n = n + 1 end\n' >"$tmp/loop.lua"
set +e
# --foreground: without it timeout sends SIGINT to the child and then to its whole process
# group, i.e. twice, and a second Ctrl-C ends a script at once without the message
timeout --foreground --preserve-status -s INT 1 "$bin" run "$tmp/loop.lua" >/dev/null 2>"$tmp/int.txt"
rc=$?
set -e
[ "$rc" -eq 130 ] || { cat "$tmp/int.txt" >&2; fail "Ctrl-C gave exit status $rc, want 130"; }
grep -q interrupted "$tmp/int.txt" || fail "no 'interrupted' message"

# 3. a runtime error: non-zero, file:line and traceback on stderr
printf 'local m = ballast.load("paper-verification")\nm:set("ballast.kxx", 1)\n' >"$tmp/bad.lua"
set +e
"$bin" run "$tmp/bad.lua" >/dev/null 2>"$tmp/bad.txt"
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "a failing script exited 0"
grep -q "bad.lua:2:" "$tmp/bad.txt" || { cat "$tmp/bad.txt" >&2; fail "no file:line in the error"; }
grep -q "ballast.kx" "$tmp/bad.txt" || fail "no nearby path suggested"
grep -q "traceback" "$tmp/bad.txt" || fail "no traceback"

# 4. ballast.table: aligned columns
printf 'ballast.table({"case", "value"}, {{"one", 1.5}, {"longer name", 22}})\n' >"$tmp/table.lua"
"$bin" run "$tmp/table.lua" >"$tmp/table.txt"
expected=$(printf '       case  value\n        one    1.5\nlonger name     22')
[ "$(cat "$tmp/table.txt")" = "$expected" ] || { cat "$tmp/table.txt" >&2; fail "table layout"; }
echo "lua_fig10_test: ok"
