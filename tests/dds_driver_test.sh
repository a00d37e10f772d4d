#!/usr/bin/env bash
# `race --driver ros2` and `stack --ros2`: (1) a driving stack written with Cyclone DDS alone
# (tests/dds/ros2_test_driver: pure pursuit on the centreline) completes a lap in lockstep;
# (2) our stack as a ROS 2 node driving `race --driver ros2` races the race `race` races, bit
# for bit (every key of --json but the stack's own statistics and wall times); (3) a driver that
# stops publishing ends the race with a one-line error after the timeout, exit 1, the log
# complete; (4) no stack at all: exit 1 naming what is missing.
# Usage: dds_driver_test.sh SLIPSTREAM TEST_DRIVER SRC
set -u
bin=$1
driver=$2
src=$3
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
fails=0
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
. "$src/tests/dds/cyclone_env.sh"
# Under AddressSanitizer (.ci/run): Debian's Fast-DDS 2.9 deletes its statistics writer through a
# base pointer of another size when a participant goes (RTPSWriter::~RTPSWriter); not ours.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}new_delete_type_mismatch=0"
export ROS_DOMAIN_ID=$((160 + RANDOM % 70))  # 160..229: apart from dds_live_test's, which may run beside it
"$bin" track export --out "$tmp/ims.csv" >/dev/null 2>&1 || bad "track export"

# 1. The Cyclone driver's lap.
"$driver" "$ROS_DOMAIN_ID" "$tmp/ims.csv" 30 0 300 >"$tmp/driver.out" 2>&1 &
pid=$!
"$bin" race --driver ros2 --no-npcs --json >"$tmp/lap.json" 2>"$tmp/lap.err" ||
  bad "race --driver ros2 with the Cyclone driver: $(tail -1 "$tmp/lap.err")"
wait $pid || bad "the Cyclone driver got no score: $(cat "$tmp/driver.out")"
python3 - "$tmp/lap.json" <<'PY' || bad "the Cyclone driver's lap"
import json, sys
r = json.load(open(sys.argv[1]))
ok = r["hasFinished"] == 1 and r["trackLimitPenalty"] == 0 and 120 < r["time"] < 200
print(f"  Cyclone pure pursuit lap: {r['time']:.3f} s, finished {r['hasFinished']}")
sys.exit(0 if ok else 1)
PY

# 2. Our stack across ROS 2 == our stack in process.
"$bin" stack --ros2 >"$tmp/stack.out" 2>"$tmp/stack.err" &
pid=$!
"$bin" race --driver ros2 --json >"$tmp/ros2.json" 2>"$tmp/ros2.err" ||
  bad "race --driver ros2 with stack --ros2: $(tail -1 "$tmp/ros2.err")"
wait $pid || bad "stack --ros2: $(tail -1 "$tmp/stack.err")"
"$bin" race --json >"$tmp/local.json" || bad "race"
python3 - "$tmp/ros2.json" "$tmp/local.json" <<'PY' || bad "stack --ros2 + race --driver ros2 != race"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
# The external stack's perception and control statistics are its own; wall times are wall times.
skip = {"perception", "control", "racelineSolveTime", "wallTime"}
diff = [k for k in b if k not in skip and a.get(k) != b[k]]
for k in diff: print(f"  {k}: {a.get(k)} over ROS 2, {b[k]} in process")
print(f"  over ROS 2: {a['time']!r} s; in process: {b['time']!r} s")
sys.exit(1 if diff or set(a) != set(b) else 0)
PY

# 3. A driver that stops answering after 300 commands (6 s of racing at 50 Hz).
"$driver" "$ROS_DOMAIN_ID" "$tmp/ims.csv" 30 300 60 >/dev/null 2>&1 &
pid=$!
"$bin" race --driver ros2 --no-npcs --ros2-timeout 1 --log "$tmp/stopped.mcap" >/dev/null 2>"$tmp/stopped.err"
rc=$?
kill $pid 2>/dev/null
if [ $rc -eq 1 ] && grep -q "no command on /control/command/control_cmd for the odometry at t = 6.0[0-9]* s within 1 s" "$tmp/stopped.err"; then :; else
  bad "a driver that stops: rc $rc, $(cat "$tmp/stopped.err")"
fi
[ "$(grep -c . "$tmp/stopped.err")" -le 2 ] || bad "more than the wait line and one error line: $(cat "$tmp/stopped.err")"
if [ "$(tail -c 8 "$tmp/stopped.mcap" | od -An -c | tr -d ' ')" = "211MCAP0\r\n" ]; then :; else
  bad "the stopped race's log is not closed (no MCAP magic at its end)"
fi

# 4. No stack.
"$bin" race --driver ros2 --ros2-wait 1 >/dev/null 2>"$tmp/none.err"
rc=$?
if [ $rc -eq 1 ] && grep -q "no stack on domain $ROS_DOMAIN_ID after 1 s (missing a publisher of /control/command/control_cmd" "$tmp/none.err"; then :; else
  bad "no stack: rc $rc, $(cat "$tmp/none.err")"
fi
# 5. Options that need --driver ros2.
"$bin" race --ros2-timeout 1 --check >/dev/null 2>"$tmp/err"
rc=$?
[ $rc -eq 2 ] && grep -q -- "--ros2-timeout: only with --driver ros2" "$tmp/err" || bad "--ros2-timeout alone: rc $rc"

# 6. A topic that is not a ROS 2 name, for either side.
for cmd in "race --driver ros2 --check" "stack --ros2 --idle-timeout 0.1"; do
  $bin $cmd --command-topic control/cmd >/dev/null 2>"$tmp/err"
  rc=$?
  [ $rc -eq 2 ] && grep -q -- "--command-topic: topic 'control/cmd' must be absolute (start with '/')" "$tmp/err" ||
    bad "$cmd --command-topic control/cmd: rc $rc, $(cat "$tmp/err")"
done

[ $fails -eq 0 ] && echo "dds_driver_test: ok" || { echo "dds_driver_test: $fails failed"; exit 1; }
