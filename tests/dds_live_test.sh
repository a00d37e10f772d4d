#!/usr/bin/env bash
# `race --ros2` seen from an independent DDS: tests/dds/ros2_echo (Cyclone DDS, types from
# `slipstream ros2-idl` through Cyclone's idlc) subscribes by ROS 2 topic and type names with
# ROS 2 QoS and must receive and decode every topic; the score it decodes must be the race's.
# A second race on another domain must not be seen. Usage: dds_live_test.sh SLIPSTREAM ECHO SRC
set -u
bin=$1
echo_bin=$2
src=$3
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
fails=0
ok() { :; }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

. "$src/tests/dds/cyclone_env.sh"
# Under AddressSanitizer (.ci/run): Debian's Fast-DDS 2.9 deletes its statistics writer through a
# base pointer of another size when a participant goes (RTPSWriter::~RTPSWriter); not ours.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}new_delete_type_mismatch=0"
domain=$((100 + RANDOM % 50))  # 100..149 (and the next): apart from dds_driver_test's, which may run beside it

# 1. The training race with the tracker (so that the tracked and predicted objects go out too),
# live on domain $domain; the subscriber is up first (--ros2-wait). A
# second subscriber on the next domain must see nothing of it (domains keep races apart).
"$echo_bin" "$domain" 300 1 >"$tmp/echo.json" 2>"$tmp/echo.err" &
echo_pid=$!
"$echo_bin" $((domain + 1)) 15 0 >"$tmp/other.json" 2>/dev/null &
other_pid=$!
if ROS_DOMAIN_ID=$domain "$bin" race --ros2 --ros2-wait 30 --set perception.lanes.method=tracks --json >"$tmp/race.json" 2>"$tmp/race.err"; then
  ok
else
  bad "race --ros2: $(tail -2 "$tmp/race.err")"
fi
if wait "$echo_pid"; then ok; else bad "ros2_echo got no score: $(cat "$tmp/echo.err")"; fi
python3 - "$tmp/race.json" "$tmp/echo.json" <<'PY' || fails=$((fails + 1))
import json, math, sys
race = json.load(open(sys.argv[1]))
echo = json.load(open(sys.argv[2]))
failed = []
def check(cond, what):
    if not cond: failed.append(what)
for topic, n in echo["counts"].items():
    check(n > 0, f"no sample of {topic}")
check(echo["counts"]["/markers/track"] == 1, "the latched track markers once")
check(echo["trackMarkers"] > 0, "track markers decoded")
score = race
check(abs(echo["score"]["time"] - score["time"]) < 1e-9, f"score time {echo['score']} vs {score['time']}")
check(echo["score"]["contacts"] == score["contacts"], "score contacts")
check(echo["score"]["npcs"] == score["npcs"] == 5, "score npcs")
check(echo["score"]["finished"] == 1, "finished")
p = echo["points"]
check(p["fields"] == "x,y,z,intensity,ring,ground,lane", f"point fields {p['fields']}")
check(p["pointStep"] == 20 and p["width"] > 1000 and p["data"] == p["width"] * 20, f"cloud {p}")
o = echo["odometry"]
check(o["frame"] == "map" and o["child"] == "base_link", f"odometry frames {o}")
check(abs(o["qz"] ** 2 + o["qw"] ** 2 - 1) < 1e-5, "unit quaternion")
check(echo["clock"]["backwards"] == 0 and echo["clock"]["last"] > 60, f"clock {echo['clock']}")
check(echo["tf"] == 1 + score["npcs"], f"tf transforms {echo['tf']}")  # ego + NPCs
check(echo["trajectoryPoints"] > 10, "trajectory points")
check(0 < echo["steeringMax"] < 0.6, f"steering {echo['steeringMax']}")
check(1 <= echo["trackedMax"] <= 5, f"tracked objects {echo['trackedMax']}")
check(echo["predictedPathMax"] > 10, f"predicted path poses {echo['predictedPathMax']}")
check(echo["decision"] in ("outer", "center", "inner", "optimized"), f"decision {echo['decision']}")
for f in failed: print("FAIL:", f)
sys.exit(1 if failed else 0)
PY

# 2. The subscriber on the other domain.
if wait "$other_pid"; then bad "a subscriber on domain $((domain + 1)) got the score"; fi
python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['counts']; sys.exit(1 if any(c.values()) else 0)" \
  "$tmp/other.json" || bad "a subscriber on another domain received samples"

# 3. Bad input: a ROS_DOMAIN_ID that is not a domain, and --realtime without --ros2.
ROS_DOMAIN_ID=abc "$bin" race --ros2 --check >/dev/null 2>"$tmp/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "ROS_DOMAIN_ID: 'abc' is not an integer 0..232" "$tmp/err"; then ok; else
  bad "ROS_DOMAIN_ID=abc: rc $rc, $(cat "$tmp/err")"; fi
"$bin" race --realtime 1 --check >/dev/null 2>"$tmp/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "only with --ros2" "$tmp/err"; then ok; else bad "--realtime without --ros2: rc $rc"; fi

[ $fails -eq 0 ] && echo "dds_live_test: ok" || { echo "dds_live_test: $fails failed"; exit 1; }
