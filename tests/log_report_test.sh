#!/usr/bin/env bash
# The race's logs and report, read by independent tools: the MCAP log by npm @mcap/core and
# @foxglove/rosmsg2-serialization (web/test/mcap_log_test.mjs), the HTML report in headless
# Chromium driven by playwright-core (web/test/report_test.mjs), an interrupted race's log, the
# CSVs, and bad log options. Usage: log_report_test.sh PATH/TO/slipstream SOURCE_DIR
set -u
bin=$1
src=$2
# shellcheck source=tests/test_lib.sh
source "$(dirname "$0")/test_lib.sh"
run_node() {  # run_node WHAT script args...: a node test script must pass
  local what=$1
  shift
  if node "$@" >"$tmp/node.log" 2>&1; then ok; else bad "$what:"; cat "$tmp/node.log"; fi
}

if ! command -v node >/dev/null || [ ! -d "$src/web/node_modules/@mcap/core" ]; then
  echo "FAIL: node or web/node_modules missing: run scripts/setup.sh"
  exit 1
fi

# 1. The default race with --out: every file, each read back.
mkdir -p "$tmp/out"
if "$bin" race --out "$tmp/out" --json >"$tmp/out/result.json"; then ok; else bad "race --out"; fi
for f in race.mcap report.html ego.csv scans.csv; do
  if [ -s "$tmp/out/$f" ]; then ok; else bad "race --out wrote no $f"; fi
done
if grep -q '"report": ".*report.html"' "$tmp/out/result.json"; then ok; else bad "--json lists the files"; fi
run_node "MCAP log (zstd)" "$src/web/test/mcap_log_test.mjs" "$tmp/out/race.mcap" "$tmp/out/result.json"
run_node "report in Chromium" "$src/web/test/report_test.mjs" "$tmp/out/report.html" "$tmp/out/report.png"
if [ -n "${SLIPSTREAM_KEEP_REPORT:-}" ]; then cp "$tmp/out/report.png" "$SLIPSTREAM_KEEP_REPORT"; fi

# The CSVs: a header and one row per odometry tick / per scan.
if head -1 "$tmp/out/ego.csv" | grep -q '^t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,lane,cmd_steering,cmd_accel,planned_speed,lateral_error$' &&
  [ "$(wc -l <"$tmp/out/ego.csv")" -gt 4000 ]; then ok; else bad "ego.csv"; fi
scans=$(grep -o '"scans": [0-9]*' "$tmp/out/result.json" | head -1 | grep -o '[0-9]*$')
if head -1 "$tmp/out/scans.csv" | grep -q '^stamp,delivered,outer,center,inner,selected,effective,reason' &&
  [ "$(($(wc -l <"$tmp/out/scans.csv") - 1))" -eq "$scans" ]; then ok; else bad "scans.csv rows != $scans scans"; fi

# 2. lz4 chunks, the free lap alone.
if "$bin" race --no-npcs --log "$tmp/lz4.mcap" --log-compression lz4 --json >"$tmp/lz4.json"; then ok; else bad "race --log-compression lz4"; fi
run_node "MCAP log (lz4)" "$src/web/test/mcap_log_test.mjs" "$tmp/lz4.mcap" "$tmp/lz4.json"

# 2b. With the tracks method: the tracked and predicted objects, on the NPCs.
if "$bin" race --set perception.lanes.method=tracks --log "$tmp/tracks.mcap" --report "$tmp/tracks.html" --json >"$tmp/tracks.json"; then ok; else bad "race --set perception.lanes.method=tracks --log"; fi
run_node "MCAP log (tracks)" "$src/web/test/mcap_log_test.mjs" "$tmp/tracks.mcap" "$tmp/tracks.json" --tracks
run_node "report in Chromium (tracks)" "$src/web/test/report_test.mjs" "$tmp/tracks.html" "$tmp/tracks.png" --tracks
if [ -n "${SLIPSTREAM_KEEP_REPORT:-}" ]; then cp "$tmp/tracks.png" "${SLIPSTREAM_KEEP_REPORT%.png}-tracks.png"; fi

# 3. Ctrl-C mid-race: exit 130 and a complete, indexed log of what ran.
"$bin" race --no-npcs --log "$tmp/int.mcap" --report "$tmp/int.html" --json >"$tmp/int.json" 2>"$tmp/int.err" &
pid=$!
for _ in $(seq 1 600); do  # until the first megabytes are on disk (at most 60 s)
  [ "$(stat -c %s "$tmp/int.mcap" 2>/dev/null || echo 0)" -gt 3000000 ] && break
  sleep 0.1
done
kill -INT $pid
wait $pid
rc=$?
if [ $rc -eq 130 ] && grep -q "interrupted at t = " "$tmp/int.err"; then ok; else bad "SIGINT: rc=$rc $(cat "$tmp/int.err")"; fi
if grep -q '"interrupted": true' "$tmp/int.json" && grep -q '"interrupted":true' "$tmp/int.html"; then ok; else bad "interrupted run not marked"; fi
run_node "interrupted MCAP log" "$src/web/test/mcap_log_test.mjs" "$tmp/int.mcap" "$tmp/int.json" --partial

# 4. Bad log options: one line naming the option or file, exit 2, nothing written.
expect_error "/nonexistent-dir/x.mcap: cannot write" race --log /nonexistent-dir/x.mcap
expect_error "--log $tmp/x.txt: expected a .mcap file" race --log "$tmp/x.txt"
expect_error "--report $tmp/x.mcap: expected a .html file" race --report "$tmp/x.mcap"
expect_error "--log-compression gzip: logging.mcap_compression: must be zstd, lz4 or none, got 'gzip'" race --log "$tmp/y.mcap" --log-compression gzip
touch "$tmp/file"
expect_error "--out $tmp/file: cannot create the directory" race --out "$tmp/file"

echo "log_report_test: $passed passed, $failed failed"
[ $failed -eq 0 ]
