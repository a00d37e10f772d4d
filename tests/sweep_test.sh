#!/usr/bin/env bash
# `slipstream sweep` end to end: rows in SQLite, resume after kill -9 without losing or repeating a
# race, two sweeps sharing one database, the report, mpirun -np 2, races that crash, hang or print
# garbage (error rows, --retry-errors), and bad input.
# Usage: sweep_test.sh PATH/TO/slipstream
set -u
bin=$1
# shellcheck source=tests/test_lib.sh
source "$(dirname "$0")/test_lib.sh"
rows() { sqlite3 "$1" "SELECT COUNT(*) FROM races"; }
for tool in sqlite3 mpirun; do
  command -v $tool >/dev/null || { echo "FAIL: $tool missing: run scripts/setup.sh"; exit 1; }
done

# Short scenarios (generated, with a 12 s time limit) keep the races of this test quick: the
# sweep's bookkeeping is what is tested here, not the races.
mkdir -p "$tmp/short"
for seed in 1 2 3 4 5 6; do
  "$bin" scenario generate --seed $seed | sed 's/^time_limit: 300$/time_limit: 12/' >"$tmp/short/s$seed.yaml"
done

# 1. Two strategies x 2 scenarios from --generate (full races): 4 rows with the score fields.
if "$bin" sweep --generate 2 --seed 1 --strategy paper,lanes --jobs 2 --db "$tmp/a.sqlite" \
  >"$tmp/a.out" 2>"$tmp/a.err"; then ok; else bad "sweep --generate: $(cat "$tmp/a.err")"; fi
if [ "$(rows "$tmp/a.sqlite")" = 4 ]; then ok; else bad "4 rows expected, got $(rows "$tmp/a.sqlite")"; fi
if [ "$(sqlite3 "$tmp/a.sqlite" "SELECT COUNT(DISTINCT strategy) || ' ' || COUNT(DISTINCT scenario_hash) || ' ' || MIN(seed) || ' ' || MAX(seed) || ' ' || SUM(has_finished) FROM races")" = "2 2 1 2 4" ]; then ok; else bad "row contents"; fi
if sqlite3 "$tmp/a.sqlite" "SELECT version, params_hash, time, free_lap_time, wall_time FROM races" | grep -q '^slipstream 0\.'; then ok; else bad "version column"; fi
# The cache: a free lap per strategy (the generated scenarios share the start) and one set of lines
# (the strategies share the car and the lines' parameters), kept beside the db; and the same rows
# as when every race runs its own.
if [ "$(ls "$tmp/a.sqlite.cache"/free-lap-*.json | wc -l)" = 2 ] && [ "$(ls "$tmp/a.sqlite.cache"/lines-*.bin | wc -l)" = 1 ]; then ok
else bad "cache: $(ls "$tmp/a.sqlite.cache")"; fi
"$bin" sweep --generate 2 --seed 1 --strategy paper,lanes --jobs 2 --db "$tmp/nc.sqlite" --no-cache >/dev/null 2>&1
if [ ! -e "$tmp/nc.sqlite.cache" ] && diff <(sqlite3 "$tmp/a.sqlite" "SELECT key, time, free_lap_time FROM races ORDER BY key") \
     <(sqlite3 "$tmp/nc.sqlite" "SELECT key, time, free_lap_time FROM races ORDER BY key") >/dev/null; then ok
else bad "--no-cache gave other rows"; fi
# The races ran in workers that stay up between races; a process per race gives the same rows.
"$bin" sweep --generate 2 --seed 1 --strategy paper,lanes --jobs 2 --db "$tmp/pp.sqlite" --races-per-worker 0 >/dev/null 2>&1
if diff <(sqlite3 "$tmp/a.sqlite" "SELECT key, time, contacts, overtakes, free_lap_time FROM races ORDER BY key") \
     <(sqlite3 "$tmp/pp.sqlite" "SELECT key, time, contacts, overtakes, free_lap_time FROM races ORDER BY key") >/dev/null; then ok
else bad "--races-per-worker 0 gave other rows"; fi
# Rerun: nothing left to do.
"$bin" sweep --generate 2 --seed 1 --strategy paper,lanes --jobs 2 --db "$tmp/a.sqlite" >"$tmp/a2.out" 2>&1
if grep -q "4 already done, 0 claimed by another sweep, 0 run now" "$tmp/a2.out" && [ "$(rows "$tmp/a.sqlite")" = 4 ]; then ok; else bad "rerun: $(cat "$tmp/a2.out")"; fi

# 2. The report, table and JSON.
if "$bin" sweep report --db "$tmp/a.sqlite" >"$tmp/r.txt" && grep -q '^| paper | 2 | 100 % ' "$tmp/r.txt" &&
  grep -q '^| lanes | 2 | 100 % ' "$tmp/r.txt" && grep -q 'lanes: 2 scenarios, time/free lap' "$tmp/r.txt"; then ok; else bad "report: $(cat "$tmp/r.txt")"; fi
if "$bin" sweep report --db "$tmp/a.sqlite" --json >"$tmp/r.json" && grep -q '"finishRate": 1.0' "$tmp/r.json" &&
  grep -q '"p90"' "$tmp/r.json" && grep -q '"pairedScenarios": 2' "$tmp/r.json"; then ok; else bad "report --json"; fi

# 3. kill -9 mid-sweep, then the same command: every race once, none lost.
"$bin" sweep --scenarios "$tmp/short" --set planning.lines.grip_scale=0.85 --jobs 1 --db "$tmp/k.sqlite" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # until two rows are in (at most 60 s)
  [ "$(rows "$tmp/k.sqlite" 2>/dev/null || echo 0)" -ge 2 ] && break
  sleep 0.1
done
{ kill -9 $pid; wait $pid; } 2>/dev/null
before=$(rows "$tmp/k.sqlite")
if [ "$before" -ge 2 ] && [ "$before" -lt 6 ]; then ok; else bad "killed sweep left $before rows"; fi
sleep 1  # the orphaned race child ends when it finds its pipe closed
"$bin" sweep --scenarios "$tmp/short" --set planning.lines.grip_scale=0.85 --jobs 2 --db "$tmp/k.sqlite" >"$tmp/k.out" 2>&1
if grep -q "$before already done, 0 claimed by another sweep, $((6 - before)) run now: $((6 - before)) stored" "$tmp/k.out" &&
  [ "$(rows "$tmp/k.sqlite")" = 6 ] && [ "$(sqlite3 "$tmp/k.sqlite" "SELECT COUNT(*) FROM claims")" = 0 ]; then ok; else bad "resume: $(cat "$tmp/k.out")"; fi
if [ "$(sqlite3 "$tmp/k.sqlite" "SELECT COUNT(DISTINCT params) || params FROM races")" = "1planning.lines.grip_scale=0.85" ]; then ok; else bad "params column"; fi

# 4. Two sweeps of the same races into one database at once: each race run by one of them.
"$bin" sweep --scenarios "$tmp/short" --jobs 1 --db "$tmp/c.sqlite" >"$tmp/c1.out" 2>&1 &
p1=$!
"$bin" sweep --scenarios "$tmp/short" --jobs 1 --db "$tmp/c.sqlite" >"$tmp/c2.out" 2>&1 &
p2=$!
wait $p1; r1=$?
wait $p2; r2=$?
n1=$(grep -o 'run now: [0-9]* stored' "$tmp/c1.out" | grep -o '[0-9]*')
n2=$(grep -o 'run now: [0-9]* stored' "$tmp/c2.out" | grep -o '[0-9]*')
if [ $r1 -eq 0 ] && [ $r2 -eq 0 ] && [ "$(rows "$tmp/c.sqlite")" = 6 ] && [ $((n1 + n2)) -eq 6 ] &&
  [ "$(sqlite3 "$tmp/c.sqlite" "PRAGMA integrity_check")" = ok ]; then ok; else bad "concurrent sweeps: $n1 + $n2 stored, $(rows "$tmp/c.sqlite") rows"; fi

# Two parameter sets: a row per set and scenario, each set's canonical parameters.
"$bin" sweep --scenarios "$tmp/short" --set planning.selector.pause_scans=20,planning.lines.grip_scale=0.9 --set preset=slipstream --db "$tmp/s.sqlite" >/dev/null 2>&1
if [ "$(sqlite3 "$tmp/s.sqlite" "SELECT GROUP_CONCAT(params, ';') FROM (SELECT DISTINCT params FROM races ORDER BY params)")" = "planning.lines.grip_scale=0.9,planning.selector.pause_scans=20;preset=slipstream" ] &&
  [ "$(rows "$tmp/s.sqlite")" = 12 ]; then ok; else bad "two --set parameter sets"; fi
# Without --strategy each set races with its own config's strategy (the preset's is predictive);
# --strategy overrides it for every set.
if [ "$(sqlite3 "$tmp/s.sqlite" "SELECT GROUP_CONCAT(params || '=' || strategy, ';') FROM (SELECT DISTINCT params, strategy FROM races ORDER BY params)")" = "planning.lines.grip_scale=0.9,planning.selector.pause_scans=20=paper;preset=slipstream=predictive" ]
then ok; else bad "a sweep without --strategy: each set's own strategy"; fi
"$bin" sweep --scenarios "$tmp/short" --strategy paper --set preset=slipstream --db "$tmp/sp.sqlite" >/dev/null 2>&1
if [ "$(sqlite3 "$tmp/sp.sqlite" "SELECT GROUP_CONCAT(DISTINCT strategy) FROM races")" = paper ] && [ "$(rows "$tmp/sp.sqlite")" = 6 ]
then ok; else bad "--strategy paper over preset=slipstream"; fi

# The rows are what `race` itself prints for the same scenario and strategy.
expected=$("$bin" race --scenario "$tmp/short/s2.yaml" --json | grep '^  "distance"' | grep -o '[0-9.]*')
got=$(sqlite3 "$tmp/c.sqlite" "SELECT printf('%.17g', distance) FROM races WHERE scenario = 's2.yaml'")
if awk -v a="$expected" -v b="$got" 'BEGIN { exit !(a > 100 && a - b < 1e-9 && b - a < 1e-9) }'; then ok; else bad "row distance $got != race $expected"; fi

# 5. mpirun -np 2: the races split across both ranks, rank 0 writes them all.
# (OpenMPI's own allocations are not ours to leak-check under the sanitizer build.)
if ASAN_OPTIONS=detect_leaks=0 OMPI_MCA_mpi_warn_on_fork=0 mpirun --allow-run-as-root --oversubscribe -np 2 \
  "$bin" sweep --scenarios "$tmp/short" --jobs 1 --db "$tmp/m.sqlite" >"$tmp/m.out" 2>&1 &&
  [ "$(rows "$tmp/m.sqlite")" = 6 ] &&
  [ "$(sqlite3 "$tmp/m.sqlite" "SELECT COUNT(DISTINCT host) FROM races WHERE host LIKE '%/rank0' OR host LIKE '%/rank1'")" = 2 ] &&
  grep -q "(2 MPI ranks x --jobs 1)" "$tmp/m.out"; then ok; else bad "mpirun -np 2: $(cat "$tmp/m.out")"; fi

# 6. Races that fail: a child that crashes, hangs, prints garbage or exits non-zero becomes an
# error row and the sweep goes on; a rerun skips them, --retry-errors runs only them.
# The wrapper fails by scenario file, or runs the real race once FLAKY_FIXED is set.
cat >"$tmp/flaky.sh" <<EOF
#!/bin/sh
case "\$FLAKY_FIXED:\$3" in
  :*/s1.yaml) echo "about to crash" >&2; kill -SEGV \$\$ ;;
  :*/s2.yaml) echo "thinking" >&2; sleep 300 ;;
  :*/s3.yaml) echo "not a race summary" ;;
  :*/s4.yaml) printf 'first words\nlast words\n\n' >&2; exit 3 ;;
esac
exec "$bin" "\$@"
EOF
chmod +x "$tmp/flaky.sh"
errors() { sqlite3 "$1" "SELECT COUNT(*) FROM errors"; }
flaky=(sweep --scenarios "$tmp/short" --jobs 2 --db "$tmp/f.sqlite" --race-exe "$tmp/flaky.sh" --race-timeout 20)
"$bin" "${flaky[@]}" >"$tmp/f.out" 2>"$tmp/f.err"
status=$?
if [ $status = 1 ] && [ "$(rows "$tmp/f.sqlite")" = 2 ] && [ "$(errors "$tmp/f.sqlite")" = 4 ] &&
  [ "$(sqlite3 "$tmp/f.sqlite" "SELECT COUNT(*) FROM claims")" = 0 ] &&
  grep -q "6 run now: 2 stored, 4 failed" "$tmp/f.out" && grep -q "first failure: " "$tmp/f.err"; then ok
else bad "failing races: exit $status: $(cat "$tmp/f.out" "$tmp/f.err")"; fi
error_of() { sqlite3 "$tmp/f.sqlite" "SELECT exit_status || ' ' || signal || ' ' || timed_out || ' ' || message FROM errors WHERE scenario = '$1.yaml'"; }
if [ "$(error_of s1)" = "139 11 0 about to crash" ]; then ok; else bad "crash row: $(error_of s1)"; fi
# The wrapper's `sleep` is killed with it (the child's process group), so its pipes close.
if [ "$(error_of s2)" = "137 9 1 killed after the 20 s race timeout; last stderr line: thinking" ]; then ok; else bad "hang row: $(error_of s2)"; fi
if [[ "$(error_of s3)" == "0 0 0 unreadable output: "* ]]; then ok; else bad "garbage row: $(error_of s3)"; fi
if [ "$(error_of s4)" = "3 0 0 last words" ]; then ok; else bad "exit row: $(error_of s4)"; fi
"$bin" "${flaky[@]}" >"$tmp/f2.out" 2>&1
if grep -q "0 run now" "$tmp/f2.out" && grep -q "4 races stored as errors by an earlier run were skipped" "$tmp/f2.out"; then ok
else bad "rerun skips errors: $(cat "$tmp/f2.out")"; fi
if "$bin" sweep report --db "$tmp/f.sqlite" >"$tmp/fr.txt" && grep -q "2 races (.*), 4 stored as errors" "$tmp/fr.txt" &&
  grep -qF "| s1.yaml | paper | signal 11 (SIGSEGV): about to crash |" "$tmp/fr.txt" &&
  "$bin" sweep report --db "$tmp/f.sqlite" --json | grep -q '"timedOut": true'; then ok
else bad "report of errors: $(cat "$tmp/fr.txt")"; fi
FLAKY_FIXED=1 "$bin" "${flaky[@]}" --retry-errors >"$tmp/f3.out" 2>&1
if grep -q "2 already done, 0 claimed by another sweep, 4 run now: 4 stored, 0 failed" "$tmp/f3.out" &&
  [ "$(rows "$tmp/f.sqlite")" = 6 ] && [ "$(errors "$tmp/f.sqlite")" = 0 ]; then ok
else bad "--retry-errors: $(cat "$tmp/f3.out")"; fi

# A race past the timeout in a worker: killed, an error row, and the worker replaced for the next.
"$bin" sweep --scenarios "$tmp/short" --jobs 1 --db "$tmp/t.sqlite" --race-timeout 0.05 --races-per-worker 3 >"$tmp/t.out" 2>&1
if [ "$(errors "$tmp/t.sqlite")" = 6 ] && [ "$(sqlite3 "$tmp/t.sqlite" "SELECT COUNT(*) FROM errors WHERE timed_out = 1 AND signal = 9")" = 6 ] &&
  [ "$(sqlite3 "$tmp/t.sqlite" "SELECT COUNT(*) FROM claims")" = 0 ]; then ok
else bad "timeouts in workers: $(cat "$tmp/t.out")"; fi

# 7. Bad input: one line naming the option, exit 2, no race run.
expect_error "--set 'speed=3': unknown key 'speed' (allowed here: name, lidar, latency" sweep --generate 1 --set speed=3 --db "$tmp/x.sqlite"
expect_error "--set 'grip_scale': 'grip_scale' is not PATH=VALUE" sweep --generate 1 --set grip_scale --db "$tmp/x.sqlite"
expect_error "--set 'planning.lines.grip_scale=9': planning.lines.grip_scale: must be in (0, 1.5]" sweep --generate 1 --set planning.lines.grip_scale=9 --db "$tmp/x.sqlite"
expect_error "key 'lidar' given twice" sweep --generate 1 --set lidar=os128,lidar=vlp32 --db "$tmp/x.sqlite"
expect_error "--set 'preset=fast': config 'builtin:fast': no such built-in config" sweep --generate 1 --set preset=fast --db "$tmp/x.sqlite"
expect_error "--strategy 'fast': expected paper, lanes or predictive" sweep --generate 1 --strategy fast --db "$tmp/x.sqlite"
expect_error "give either --generate N (with --seed S) or --scenarios DIR" sweep --db "$tmp/x.sqlite"
expect_error "--scenarios $tmp/none: not a directory" sweep --scenarios "$tmp/none" --db "$tmp/x.sqlite"
expect_error "--db FILE is required" sweep --generate 1
expect_error "--jobs: Value 0 not in range" sweep --generate 1 --jobs 0 --db "$tmp/x.sqlite"
expect_error "--db $tmp/missing.sqlite: no such file" sweep report --db "$tmp/missing.sqlite"
head -c 200 /dev/urandom >"$tmp/junk.sqlite"
expect_error "$tmp/junk.sqlite: not a slipstream results database" sweep report --db "$tmp/junk.sqlite"
expect_error "--race-timeout: must be >= 0 s (0: no limit), got -1" sweep --generate 1 --race-timeout -1 --db "$tmp/x.sqlite"
expect_error "--races-per-worker: must be 0..100000 (0: a process per race), got -1" sweep --generate 1 --races-per-worker -1 --db "$tmp/x.sqlite"
expect_error "--race-exe $tmp/nothing: not an executable file" sweep --generate 1 --race-exe "$tmp/nothing" --db "$tmp/x.sqlite"
if [ ! -e "$tmp/x.sqlite" ]; then ok; else bad "a rejected sweep created its database"; fi

echo "sweep_test: $passed passed, $failed failed"
[ $failed -eq 0 ]
