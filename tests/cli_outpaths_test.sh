#!/usr/bin/env bash
# Output names and pipes (issue 24 items 3-4, issue 25 items 11, 13, 15, 22,
# 24): '-' is standard output, /dev/stdout and pipes work, a broken pipe is
# quiet; every output name is checked before the run (exit 2 at once);
# --out DIR is created as mkdir -p does; long names, ulimit -f, control
# characters in messages; Ctrl-C does not wait for gnuplot.
set -u
B=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
pass=0 fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { pass=$((pass + 1)); }
sp=(spectrum paper-application --approach bridge --speeds 50:60:1)

# --- '-' and pipes -------------------------------------------------------------
"$B" "${sp[@]}" --csv file.csv 2>/dev/null
"$B" "${sp[@]}" --csv - >std.csv 2>std.err
cmp -s file.csv std.csv && grep -q '^summary' std.err && ok || fail "--csv -: stdout is not the CSV alone"
[ ! -e ./- ] && ok || fail "--csv - wrote a file named '-'"
"$B" "${sp[@]}" --json - 2>/dev/null | python3 -c 'import json,sys; json.load(sys.stdin)' && ok ||
  fail "--json -: not valid JSON on stdout"
# /dev/stdout into a pipe (the link names pipe:[...]) and a broken pipe
for dest in - /dev/stdout; do
  # a history CSV is far larger than a pipe's buffer: head closes it early
  out=$("$B" history paper-verification --speed 70 --csv $dest 2>pipe.err | head -2)
  [ "$(printf '%s\n' "$out" | wc -l)" -eq 2 ] && [[ "$out" == "t [s]"* ]] && ok || fail "--csv $dest | head: got '$out'"
  grep -q "ballast:\|Broken pipe" pipe.err && fail "--csv $dest | head: messages: $(cat pipe.err)" || ok
  grep -q "^filtered:" pipe.err && ok || fail "--csv $dest: the table did not go to stderr"
done
"$B" "${sp[@]}" --csv - --json - >/dev/null 2>two.err; rc=$?
[ $rc -eq 2 ] && grep -q 'standard output' two.err && ok || fail "two outputs on '-': exit $rc"
"$B" "${sp[@]}" --csv - --dumb >/dev/null 2>dumb.err; rc=$?
[ $rc -eq 2 ] && ok || fail "--dumb with --csv -: exit $rc"
ck=(check paper-application --line-speed 150 --speeds-step 5 --trains hslm-a1)
"$B" "${ck[@]}" --json - >cj.out 2>cj.err
python3 -c 'import json,sys; json.load(open("cj.out"))' && grep -q '^envelope:' cj.err && ok ||
  fail "check --json -: JSON on stdout, tables on stderr"
"$B" "${ck[@]}" --out - >rep.out 2>rep.err
head -1 rep.out | grep -q '^# EN 1991-2 dynamic check' && grep -q '^envelope:' rep.err && ok ||
  fail "check --out -: report on stdout, tables on stderr"

# --- checked before the run (a long run that must not start) --------------------
long=(check paper-application --line-speed 300 --solver 2)
t0=$(date +%s)
touch afile
"$B" "${long[@]}" --out afile >/dev/null 2>e1; r1=$?
"$B" "${long[@]}" --out $'a\nb' >/dev/null 2>e2; r2=$?
ln -s loop1 loop2; ln -s loop2 loop1
"$B" "${long[@]}" --json loop1 >/dev/null 2>e3; r3=$?
mkdir ro; chmod 555 ro
if [ "$(id -u)" -ne 0 ]; then "$B" "${long[@]}" --out ro/x >/dev/null 2>e4; r4=$?; else r4=2; fi
"$B" "${long[@]}" --out afile/sub >/dev/null 2>e5; r5=$?
t1=$(date +%s)
[ $r1 -eq 2 ] && grep -q 'not a folder' e1 && ok || fail "check --out FILE: exit $r1 $(cat e1)"
[ $r2 -eq 2 ] && [ "$(wc -l <e2)" -eq 1 ] && grep -q 'a\\x0ab' e2 && [ ! -e $'a\nb' ] && ok ||
  fail "--out \$'a\\nb': exit $r2, $(cat e2)"
[ $r3 -eq 2 ] && [ -L loop1 ] && grep -q 'symbolic links' e3 && ok || fail "--json LOOP: exit $r3, $(cat e3)"
[ $r4 -eq 2 ] && ok || fail "--out in a read-only folder: exit $r4"
[ $r5 -eq 2 ] && ok || fail "--out under a file: exit $r5"
[ $((t1 - t0)) -le 10 ] && ok || fail "the refusals took $((t1 - t0)) s: checked after the run?"
# --out creates its missing parents (mkdir -p) before the run
"$B" "${ck[@]}" --out new/deep/rep >/dev/null 2>mk.err && [ -s new/deep/rep/report.md ] && ok ||
  fail "--out new/deep/rep: $(cat mk.err)"

# --- names, limits, messages -------------------------------------------------------
name=$(printf 'n%.0s' $(seq 251)).csv # 255 bytes, the longest valid name
"$B" "${sp[@]}" --csv "$name" 2>long.err && [ -s "$name" ] && ok || fail "255-byte output name: $(cat long.err)"
ls -A | grep -q '^\.ballast-' && fail "temporary file left" || ok
( ulimit -f 1; "$B" history paper-verification --speed 70 --csv big.csv >/dev/null 2>fz.err ); rc=$?
[ $rc -eq 1 ] && grep -q 'File too large' fz.err && [ ! -e big.csv ] && ! ls -A | grep -q '^\.ballast-' && ok ||
  fail "ulimit -f: exit $rc, $(cat fz.err)"
if command -v gnuplot >/dev/null; then
  # gnuplot inherits the ignored SIGXFSZ, writes a truncated PNG and exits 0: refused, the old file kept
  echo old >lim.png
  ( ulimit -f 8; "$B" "${sp[@]}" --png lim.png >/dev/null 2>lim.err ); rc=$?
  [ $rc -eq 1 ] && [ "$(cat lim.png)" = old ] && grep -q 'incomplete image' lim.err && ! ls -A | grep -q '^\.ballast-' &&
    ok || fail "ulimit -f with --png: exit $rc, $(cat lim.err)"
fi
"$B" info paper-application --set $'\e[31mbridge.L\r=9' >/dev/null 2>esc.err; rc=$?
[ $rc -eq 2 ] && ! grep -q $'\e' esc.err && ! grep -q $'\r' esc.err && grep -q '\\x1b' esc.err && ok ||
  fail "ESC/CR of an argument echoed raw: $(cat -v esc.err)"
"$B" spectrum paper-application --speeds $'1\e]0;x\a' >/dev/null 2>esc2.err
! grep -q $'\e' esc2.err && ok || fail "ESC in --speeds echoed raw"
# every message quoting an argument escapes its newline, ESC and CR, also the
# ones the core or Lua builds (cli_fail keeps only a traceback's newlines)
esc_case() { # name, then the arguments
  local name=$1; shift
  "$B" "$@" >/dev/null 2>escn.err; local rc=$?
  [ $rc -eq 2 ] && [ "$(wc -l <escn.err)" -eq 1 ] && ! grep -q $'\e\|\r' escn.err &&
    grep -q '\\x0a\|\\x1b' escn.err && ok || fail "$name: exit $rc, $(cat -v escn.err)"
}
esc_case "preset name" info $'a\nb'
esc_case "preset name ESC" info $'\e[31m\nx'
esc_case "model file" info $'./a\nb.lua'
esc_case "--kx-rule" spectrum paper-application --kx-rule $'a\nb'
esc_case "--trains item" check paper-application --line-speed 300 --trains $'hslm-a1,HSLM\nA1'
esc_case "--trains ESC" check paper-application --line-speed 300 --trains $'\e[31m\r'
esc_case "--set key" info paper-application --set $'bridge.L\n=3'
esc_case "--set value" info paper-application --set $'bridge.L=1\n2'
esc_case "--fe-set" verify --fe-set $'a\nb=1'
esc_case "run script" run $'x\ny.lua'
esc_case "--approach" spectrum paper-application --approach $'x\ny'
printf 'local function f() error("boom") end\nf()\n' >boom.lua
"$B" info ./boom.lua >/dev/null 2>tb.err
grep -q '^stack traceback:' tb.err && grep -q $'^\t' tb.err && ok || fail "a Lua traceback lost its lines: $(cat -v tb.err)"

# --- Ctrl-C while gnuplot renders: gnuplot is killed at once ---------------------
mkdir fakebin
cat >fakebin/gnuplot <<'GP'
#!/bin/sh
echo $$ >"$GP_PIDFILE"
exec sleep 120
GP
chmod +x fakebin/gnuplot
cat >slowplot.lua <<'LUA'
ballast.plot{png = "slowlua.png", title = "t", series = {{label = "a", x = {1, 2, 3}, y = {1, 4, 9}}}}
LUA
for what in spectrum check lua; do
  rm -f gp.pid
  case $what in
    spectrum) cmd=("${sp[@]}" --png slow.png) ;;
    check) cmd=("${ck[@]}" --out slowrep) ;;
    lua) cmd=(run slowplot.lua) ;;
  esac
  GP_PIDFILE=$tmp/gp.pid PATH=$tmp/fakebin:$PATH "$B" "${cmd[@]}" >/dev/null 2>int.err &
  pid=$!
  for _ in $(seq 100); do [ -s gp.pid ] && break; sleep 0.1; done
  t0=$(date +%s%N)
  kill -INT $pid
  rc=0; wait $pid || rc=$?
  ms=$((($(date +%s%N) - t0) / 1000000))
  [ $rc -eq 130 ] && [ $ms -lt 5000 ] && ok || fail "$what: Ctrl-C during the plot: exit $rc after $ms ms"
  gp=$(cat gp.pid 2>/dev/null)
  [ -n "$gp" ] && ! kill -0 "$gp" 2>/dev/null && ok || { fail "$what: gnuplot still running"; kill "$gp" 2>/dev/null; }
  ls -A . slowrep 2>/dev/null | grep -q '^\.ballast-' && fail "$what: temporary PNG left" || ok
done
[ -s slowrep/report.md ] && ok || fail "check: Ctrl-C during the plots lost report.md"

echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
