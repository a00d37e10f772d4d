#!/usr/bin/env bash
# Writes docs/results.md: every figure the docs quote, measured by this script, each table with
# the command that made it, the date and the commit. Rerun it when a change moves the figures
# (expect ~40 minutes on 2 cores with the defaults).
# Usage: scripts/results.sh [PATH/TO/slipstream] [SEEDS] [OUT.md]
#   SEEDS: generated scenarios 1..SEEDS for the sweep (default 20); TRACK_SEEDS=K (default 10)
#   those for the tracking table; PREDICTIVE_SEEDS=K (default 100) those of the race-craft sweep
#   (400 races, ~12 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/slipstream}")
seeds=${2:-20}
out=${3:-docs/results.md}
track_seeds=${TRACK_SEEDS:-10}  # generated scenarios for the tracking table
predictive_seeds=${PREDICTIVE_SEEDS:-100}  # generated scenarios for the race-craft sweep
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for tool in node sqlite3; do
  command -v $tool >/dev/null || { echo "results.sh: $tool missing: run scripts/setup.sh" >&2; exit 1; }
done
version=$("$bin" --version)
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
stamp() { echo "Measured $(date -u +%Y-%m-%d) with \`$version\` (commit $commit) on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."; }
# json FILE EXPR: a value of the JSON file (EXPR in JavaScript, the object is j).
json() { node -e "const j = JSON.parse(require('fs').readFileSync('$1', 'utf8')); console.log($2)"; }
progress() { echo "results.sh: $*" >&2; }
# sweep_failed DB ERR: a sweep that stored a failed race stops the script saying which race and
# why (the end of the sweep's stderr, the database's error rows), not silently.
sweep_failed() {
  echo "results.sh: a sweep failed ($1); the end of its output and its error rows:" >&2
  tail -5 "$2" >&2
  sqlite3 "$1" "SELECT * FROM errors" >&2 || true
  exit 1
}

{
echo "# Results"
echo
echo "Written by \`bash scripts/results.sh\` (do not edit by hand: rerun it). Timings are this machine's"
echo "and vary from run to run; a benchmark's ratio is against its baseline in the same run. Races are"
echo "deterministic: the same build, scenario and config give the same figures on any run."
echo
echo "Two long measurements have files of their own, written by their scripts: the fuzzers' executions"
echo "per target, docs/fuzz-results.md (\`bash scripts/fuzz.sh --runs 1000000 --record docs/fuzz-results.md\`),"
echo "and a 500-race sweep's memory and file descriptors, docs/soak-results.md"
echo "(\`bash scripts/soak.sh BIN 500 --record docs/soak-results.md\`)."
echo

# --- The two reference races -----------------------------------------------------------------
progress "reference races"
echo "## The training race and the blind-zone case"
echo
echo "\`slipstream race --preset P --scenario S --perception-latency L --json\` for each row."
stamp
echo
echo "| config | scenario | latency | finished | contacts | overtakes | time | off track | free lap | time / free lap |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for preset in paper slipstream; do
  for scenario in aichallenge2021-train blind-zone; do
    for latency in 0.02 0.7; do
      "$bin" race --preset $preset --scenario $scenario --perception-latency $latency --json >"$tmp/r.json"
      json "$tmp/r.json" "\`| $preset | $scenario | $latency s | \${j.hasFinished ? 'yes' : 'no'} | \${j.contacts} | \${j.overtakes}/\${j.npcs} | \${j.time.toFixed(3)} s | \${j.trackLimitPenalty.toFixed(2)} s | \${j.freeLapTime.toFixed(3)} s | \${j.timeOverFreeLap.toFixed(4)} |\`"
    done
  done
done
echo

# --- The car's envelope: the plan against what the car drives ------------------------------------
progress "vehicle envelope"
echo "## The car's envelope: what it holds, and free laps against their plan"
echo
echo "\`slipstream ggv --json\`: the steady lateral limit of the simulator's single-track model (the"
echo "AV-21, μ = 0.5) on a flat road and on IMS's 9.2° bank, and on the flat road as a fraction of the"
echo "point mass the profiles used before (docs/vehicle-envelope.md)."
stamp
echo
"$bin" ggv --json >"$tmp/ggv.json"
echo "| speed | a_y,max flat | a_y,max 9.2° bank | flat / point mass | a_x max straight | a_x min straight |"
echo "|---|---|---|---|---|---|"
node -e "
const j = JSON.parse(require('fs').readFileSync('$tmp/ggv.json', 'utf8'));
for (const r of j.speeds) {
  if (![10, 20, 30, 40, 46].includes(r.speed)) continue;
  console.log('| ' + r.speed + ' m/s | ' + r.lateralMaxFlat.toFixed(3) + ' m/s² | ' + r.lateralMaxBanked.toFixed(3) +
    ' m/s² | ' + (r.lateralMaxFlat / r.pointMassLateralFlat).toFixed(3) + ' | ' + r.accelMax.toFixed(3) + ' m/s² | ' +
    r.accelMin.toFixed(3) + ' m/s² |');
}"
echo
echo "Free laps (\`race --preset slipstream --no-npcs --json\` with the keys in the table set), the"
echo "vehicle file's μ as shipped and ±10 % (the file changed, nothing else; the lines and profiles"
echo "recomputed from it), against the same line's lap from the race's grid slot at rest on the full"
echo "envelope (\`raceline --vehicle V --speed-model envelope --margin 1\`, then \`laptime --vehicle V"
echo "--line L --speed-model envelope --standing-start --start-s S\`). Lateral and heading error: the"
echo "true car against its published trajectory at every control step once it first reached 10 m/s."
stamp
echo
echo "| μ | speed model | grip_scale | free lap | off track | standing start, full envelope | free / standing | lateral error p95 | max | heading error p95 |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for mu in 0.45 0.5 0.55; do
  sed "s/^friction: .*/friction: $mu/" data/vehicles/dallara_av21.yaml >"$tmp/av21-$mu.yaml"
  rm -rf "$tmp/train-$mu"
  cp -r data/scenarios/aichallenge2021-train "$tmp/train-$mu"
  sed -i "s|^vehicle: .*|vehicle: $tmp/av21-$mu.yaml|" "$tmp/train-$mu/scenario.yaml"
  scenario="$tmp/train-$mu/scenario.yaml"
  "$bin" race --preset slipstream --scenario "$scenario" --no-npcs --trace "$tmp/trace.csv" --json >/dev/null
  start_s=$(awk -F, 'NR == 2 {print $9}' "$tmp/trace.csv")
  "$bin" raceline --vehicle "$tmp/av21-$mu.yaml" --speed-model envelope --margin 1 --out "$tmp/line.csv" --json >/dev/null
  "$bin" laptime --vehicle "$tmp/av21-$mu.yaml" --line "$tmp/line.csv" --speed-model envelope --standing-start \
    --start-s "$start_s" --json >"$tmp/standing.json"
  standing=$(json "$tmp/standing.json" "j.lapTime")
  if [ "$mu" = 0.5 ]; then standing_05=$standing; fi
  for model_scale in point-mass:0.9 envelope:0.96 envelope:0.98 envelope:1.0; do
    model=${model_scale%%:*}
    scale=${model_scale##*:}
    "$bin" race --preset slipstream --scenario "$scenario" --no-npcs --set planning.lines.speed_model=$model \
      --set planning.lines.grip_scale=$scale --json >"$tmp/r.json"
    json "$tmp/r.json" "\`| $mu | $model | $scale\${'$model' === 'envelope' && $scale === 0.98 ? ' (preset)' : ''} | \${j.time.toFixed(3)} s | \${j.trackLimitPenalty.toFixed(2)} s | $(printf %.3f "$standing") s | \${(j.time / $standing).toFixed(4)} | \${j.control.lateralError.p95.toFixed(2)} m | \${j.control.lateralError.max.toFixed(2)} m | \${(j.control.headingError.p95 * 180 / Math.PI).toFixed(1)}° |\`"
  done
done
echo
# The bound issue 21's "<= 97 s" meets: the fastest line the tool finds for the shipped car (the
# minimum-time objective, which starts from the lap-time blend above), lapped from the same grid
# slot at rest on the full envelope.
"$bin" raceline --speed-model envelope --margin 1 --objective min-time --out "$tmp/mt.csv" --json >"$tmp/mt.json"
"$bin" laptime --line "$tmp/mt.csv" --speed-model envelope --json >"$tmp/mt-flying.json"
"$bin" laptime --line "$tmp/mt.csv" --speed-model envelope --standing-start --start-s "$start_s" --json >"$tmp/mt-standing.json"
echo "The fastest line \`raceline\` finds for the shipped car (μ 0.5; \`raceline --speed-model envelope"
echo "--margin 1 --objective min-time\`, then \`laptime --speed-model envelope [--standing-start --start-s S]\`"
echo "on it): $(printf %.3f "$(json "$tmp/mt-flying.json" "j.lapTime")") s flying, $(printf %.3f "$(json "$tmp/mt-standing.json" "j.lapTime")") s from rest at the grid slot on the full"
echo "envelope, against $(printf %.3f "$standing_05") s for the lap-time line the stack races. A free lap starts from rest, so it cannot beat these."
echo

# --- Generated scenarios: both configs, both latencies, one sweep ---------------------------------
progress "sweep of seeds 1..$seeds (4 sets)"
db="$tmp/sweep.sqlite"
"$bin" sweep --generate "$seeds" --seed 1 --jobs "$(nproc)" --db "$db" \
  --set latency.perception=0.02 --set preset=slipstream,latency.perception=0.02 \
  --set latency.perception=0.7 --set preset=slipstream,latency.perception=0.7 >"$tmp/sweep.out" 2>"$tmp/sweep.err" ||
  sweep_failed "$db" "$tmp/sweep.err"
echo "## Generated scenarios: the paper's stack and slipstream's, in one sweep"
echo
echo "\`slipstream sweep --generate $seeds --seed 1 --set latency.perception=0.02 --set preset=slipstream,latency.perception=0.02 --set latency.perception=0.7 --set preset=slipstream,latency.perception=0.7 --db DB\`"
echo "(seeds 1–$seeds of \`scenario generate\`). A race meets the bar when it finishes with no contact, no"
echo "time off the track and within 3 % of its free lap."
stamp
echo
echo "| config | latency | races | finished | without contact | contacts | with time off the track | time / free lap (mean, finished) | meet the bar | cars passed |"
echo "|---|---|---|---|---|---|---|---|---|---|"
sqlite3 -separator ' ' "$db" "SELECT params, COUNT(*), SUM(has_finished), SUM(contacts = 0), SUM(contacts), SUM(track_limit_penalty > 0),
    AVG(CASE WHEN has_finished THEN time_over_free_lap END),
    SUM(has_finished AND contacts = 0 AND track_limit_penalty = 0 AND time_over_free_lap <= 1.03), SUM(overtakes), SUM(npcs)
  FROM races GROUP BY params ORDER BY params LIKE 'preset%', params" |
  while read -r params n fin clean contacts off mean bar passed npcs; do
    config=paper; case $params in *preset=slipstream*) config=slipstream ;; esac
    latency=$(echo "$params" | sed 's/.*latency.perception=\([0-9.]*\).*/\1/')
    printf '| %s | %s s | %d | %d | %d | %d | %d | %.2f %% | %d | %d/%d |\n' "$config" "$latency" "$n" "$fin" "$clean" "$contacts" "$off" \
      "$(awk -v m="$mean" 'BEGIN { print 100 * (m - 1) }')" "$bar" "$passed" "$npcs"
  done
echo
echo "Per seed (time / free lap, contacts in brackets):"
echo
echo "| seed | paper 0.02 s | slipstream 0.02 s | paper 0.7 s | slipstream 0.7 s |"
echo "|---|---|---|---|---|"
cell() { echo "MAX(CASE WHEN params = '$1' THEN printf('%.4f (%d)', time_over_free_lap, contacts) END)"; }
sqlite3 "$db" "SELECT '| ' || seed || ' | ' || $(cell latency.perception=0.02) || ' | ' ||
    $(cell latency.perception=0.02,preset=slipstream) || ' | ' || $(cell latency.perception=0.7) || ' | ' ||
    $(cell latency.perception=0.7,preset=slipstream) || ' |' FROM races GROUP BY seed ORDER BY seed"
echo
echo "\`sweep report\` of the same database:"
echo
"$bin" sweep report --db "$db" | tail -n +3
echo

# --- Race craft: the predictive strategy against the paper's, one sweep ------------------------------
progress "predictive sweep of seeds 1..$predictive_seeds (2 strategies x 2 latencies)"
pdb="$tmp/predictive.sqlite"
"$bin" sweep --generate "$predictive_seeds" --seed 1 --jobs "$(nproc)" --db "$pdb" --strategy paper,predictive \
  --set preset=slipstream,latency.perception=0.02 --set preset=slipstream,latency.perception=0.7 >"$tmp/predictive.out" 2>"$tmp/predictive.err" ||
  sweep_failed "$pdb" "$tmp/predictive.err"
echo "## Race craft: the predictive strategy against the paper's, in one sweep"
echo
echo "\`slipstream sweep --generate $predictive_seeds --seed 1 --strategy paper,predictive --set preset=slipstream,latency.perception=0.02 --set preset=slipstream,latency.perception=0.7 --db DB\`"
echo "(seeds 1–$predictive_seeds): both planners on the same car, controller and perception (\`preset=slipstream\`'s"
echo "dynamic MPC on profiles at 98 % of the car's envelope; the predictive one on perception's tracks). Clean: no"
echo "contact and no time off the track; the bar: clean and within 3 % of the free lap."
stamp
echo
echo "| strategy | latency | races | finished | clean | contacts | with contact | with time off the track | time / free lap p50 | mean | meet the bar | cars passed |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for strategy in paper predictive; do
  for latency in 0.02 0.7; do
    where="strategy = '$strategy' AND params = 'latency.perception=$latency,preset=slipstream'"
    p50=$(sqlite3 "$pdb" "SELECT time_over_free_lap FROM races WHERE $where AND has_finished ORDER BY time_over_free_lap" |
      awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else if (NR % 2) printf "%.4f", v[(NR + 1) / 2]; else printf "%.4f", (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
    sqlite3 -separator ' ' "$pdb" "SELECT COUNT(*), SUM(has_finished), SUM(contacts = 0 AND track_limit_penalty = 0), SUM(contacts),
        SUM(contacts > 0), SUM(track_limit_penalty > 0), AVG(CASE WHEN has_finished THEN time_over_free_lap END),
        SUM(has_finished AND contacts = 0 AND track_limit_penalty = 0 AND time_over_free_lap <= 1.03), SUM(overtakes), SUM(npcs)
      FROM races WHERE $where" |
      while read -r n fin clean contacts touched off mean bar passed npcs; do
        printf '| %s | %s s | %d | %d | %d (%.0f %%) | %d | %d | %d | %s | %.4f | %d | %d/%d |\n' "$strategy" "$latency" "$n" "$fin" \
          "$clean" "$(awk -v a="$clean" -v b="$n" 'BEGIN { print 100 * a / b }')" "$contacts" "$touched" "$off" "$p50" "$mean" "$bar" "$passed" "$npcs"
      done
  done
done
echo
echo "Per seed, the predictive strategy against the paper's on the same scenario and latency:"
echo
echo "| latency | predictive faster | slower | predictive clean, paper not | paper clean, predictive not |"
echo "|---|---|---|---|---|"
for latency in 0.02 0.7; do
  sqlite3 -separator ' | ' "$pdb" "SELECT '$latency s', SUM(p.time_over_free_lap < a.time_over_free_lap), SUM(p.time_over_free_lap > a.time_over_free_lap),
      SUM(p.contacts = 0 AND p.track_limit_penalty = 0 AND NOT (a.contacts = 0 AND a.track_limit_penalty = 0)),
      SUM(a.contacts = 0 AND a.track_limit_penalty = 0 AND NOT (p.contacts = 0 AND p.track_limit_penalty = 0))
    FROM races p JOIN races a ON p.seed = a.seed AND p.params = a.params
    WHERE p.strategy = 'predictive' AND a.strategy = 'paper' AND p.params = 'latency.perception=$latency,preset=slipstream'" |
    sed 's/^/| /; s/$/ |/'
done
echo
echo "The races of the predictive strategy that were not clean (seed, latency, contacts, time off the track):"
echo
sqlite3 "$pdb" "SELECT group_concat(seed || ' at ' || replace(replace(params, 'latency.perception=', ''), ',preset=slipstream', '') || ' s (' || contacts || ', ' || printf('%.2f', track_limit_penalty) || ' s)', '; ')
  FROM races WHERE strategy = 'predictive' AND (contacts > 0 OR track_limit_penalty > 0)" >"$tmp/unclean.txt"
if [ -n "$(tr -d '[:space:]' <"$tmp/unclean.txt")" ]; then cat "$tmp/unclean.txt"; else echo "none."; fi
echo
echo "The reference races with the paper's rules on the same car (\`race --preset slipstream --set planning.strategy=paper --scenario S --perception-latency L --json\`;"
echo "the predictive strategy's are the slipstream rows of the first table):"
echo
echo "| scenario | latency | finished | contacts | overtakes | time | off track | free lap | time / free lap |"
echo "|---|---|---|---|---|---|---|---|---|"
for scenario in aichallenge2021-train blind-zone; do
  for latency in 0.02 0.7; do
    "$bin" race --preset slipstream --set planning.strategy=paper --scenario $scenario --perception-latency $latency --json >"$tmp/r.json"
    json "$tmp/r.json" "\`| $scenario | $latency s | \${j.hasFinished ? 'yes' : 'no'} | \${j.contacts} | \${j.overtakes}/\${j.npcs} | \${j.time.toFixed(3)} s | \${j.trackLimitPenalty.toFixed(2)} s | \${j.freeLapTime.toFixed(3)} s | \${j.timeOverFreeLap.toFixed(4)} |\`"
  done
done
echo

# --- Faults ----------------------------------------------------------------------------------------
# One set per fault, and one that changes nothing (faults.seed=1 is the default) as the reference.
faults=(faults.seed=1 faults.lidar_dropout=0.5 faults.scan_loss=0.3 faults.latency_spike=0.05
  faults.latency_spike=0.2 faults.odometry_noise=0.3 faults.odometry_jump=5 faults.odometry_loss=2
  faults.qp_iteration_cap=3 faults.controller_nan=0.05)
progress "fault sweep of seeds 1..$seeds (${#faults[@]} sets)"
fdb="$tmp/faults.sqlite"
fault_sets=()
for f in "${faults[@]}"; do fault_sets+=(--set "$f"); done
"$bin" sweep --generate "$seeds" --seed 1 --jobs "$(nproc)" --db "$fdb" "${fault_sets[@]}" >"$tmp/faults.out" 2>"$tmp/faults.err" ||
  sweep_failed "$fdb" "$tmp/faults.err"
echo "## Faults: what each costs"
echo
echo "\`slipstream sweep --generate $seeds --seed 1 $(printf -- '--set %s ' "${faults[@]}")--db DB\`"
echo "(the paper's stack; docs/faults.md). Each fault is injected into the race only: the free lap it is"
echo "measured against runs without. 'extra time' is the mean over the seeds of the race's time with the"
echo "fault minus the same seed's without (faults.seed=1 changes nothing: it is the reference)."
stamp
echo
echo "| fault | races | finished | contacts | races with time off the track | time / free lap (mean, finished) | extra time (mean) | worst seed |"
echo "|---|---|---|---|---|---|---|---|"
sqlite3 -separator ' ' "$fdb" "SELECT f.params, COUNT(*), SUM(f.has_finished), SUM(f.contacts), SUM(f.track_limit_penalty > 0),
    AVG(CASE WHEN f.has_finished THEN f.time_over_free_lap END), AVG(f.time - n.time), MAX(f.time - n.time)
  FROM races f JOIN races n ON n.seed = f.seed AND n.params = 'faults.seed=1'
  GROUP BY f.params ORDER BY f.params = 'faults.seed=1' DESC, f.params" |
  while read -r params n fin contacts off ratio extra worst; do
    name=${params#faults.}; [ "$params" = faults.seed=1 ] && name="none"
    printf '| %s | %d | %d | %d | %d | %.2f %% | %+.2f s | %+.2f s |\n' "$name" "$n" "$fin" "$contacts" "$off" \
      "$(awk -v m="$ratio" 'BEGIN { print 100 * (m - 1) }')" "$extra" "$worst"
  done
echo
echo "What was injected and what the stack did, on the training race (\`slipstream race --fault KIND=VALUE --json\`, its \`faults\` object):"
echo
echo "| fault | time | contacts | injected | handled |"
echo "|---|---|---|---|---|"
for f in "${faults[@]:1}"; do
  "$bin" race --set "$f" --json >"$tmp/fault.json"
  json "$tmp/fault.json" "(({injected: i, handled: h}) => {
    const list = o => Object.entries(o).filter(([, v]) => v > 0).map(([k, v]) => k + ' ' + v).join(', ') || '–';
    const handled = j.control.qpNotConverged > 0 ? {qpNotConverged: j.control.qpNotConverged, ...h} : h;
    return '| ${f#faults.} | ' + j.time.toFixed(3) + ' s | ' + j.contacts + ' | ' + list(i) + ' | ' + list(handled) + ' |';
  })(j.faults)"
done
echo

# --- Sweep throughput ------------------------------------------------------------------------------
progress "sweep throughput"
echo "## Sweep throughput"
echo
echo "\`slipstream sweep --generate 20 --jobs 2 --db DB\` into a new database (its cache empty: the first"
echo "races run the free lap and the lines), its races in workers that stay up between races (the"
echo "default); against the same with \`--races-per-worker 0\` (a \`slipstream race\` process per race) and"
echo "with \`--no-cache\` (every race runs its free lap and solves its lines); alternated, twice each. The"
echo "rate is the sweep's own line."
stamp
echo
echo "| run | races | cache | races per minute |"
echo "|---|---|---|---|"
for i in 1 2; do
  for mode in workers processes no-cache; do
    rm -rf "$tmp/tp.sqlite"*
    flag=""; races="workers"; cache="cache"
    [ $mode = processes ] && { flag="--races-per-worker 0"; races="a process each"; }
    [ $mode = no-cache ] && { flag=--no-cache; cache="no-cache"; }
    # shellcheck disable=SC2086
    rate=$("$bin" sweep --generate 20 --jobs 2 $flag --db "$tmp/tp.sqlite" 2>/dev/null | sed -n 's/.*, \([0-9.]*\) races per minute/\1/p')
    echo "| $i | $races | $cache | $rate |"
  done
done
echo

# --- Perception accuracy ---------------------------------------------------------------------------
progress "perception-eval"
echo "## Lane occupancy against the simulator's truth"
echo
echo "\`slipstream perception-eval --lidar L --ground G --json\`: the training race with the centerline test"
echo "driver in the outer lane, the three lane methods at every scan (paper and frenet count points,"
echo "tracks reads the tracker's cars: docs/stack.md), after the ray-ground filter (ray, the paper's) or"
echo "the map's road surface (map); a lane is truly occupied when an NPC the sensor saw has its"
echo "footprint within 1.4 m of the lane's line inside the crop box."
stamp
echo
echo "| sensor | ground | method | scans | TP | FP | FN | TN | precision | recall | accuracy | FP points on road / car |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for lidar in competition vlp32 os128; do
  for ground in ray map; do
    "$bin" perception-eval --lidar $lidar --ground $ground --json >"$tmp/pe-$lidar-$ground.json"
    for method in paper frenet tracks; do
      json "$tmp/pe-$lidar-$ground.json" "(m => \`| $lidar | $ground | $method | \${j.scans} | \${m.truePositive} | \${m.falsePositive} | \${m.falseNegative} | \${m.trueNegative} | \${m.precision.toFixed(3)} | \${m.recall.toFixed(3)} | \${m.accuracy.toFixed(3)} | \${m.falsePositivePoints.road} / \${m.falsePositivePoints.car} |\`)(j.methods.$method)"
    done
  done
done
echo
echo "The ground labels themselves, over the points inside the crop box of the ego's lane (positive:"
echo "the truth is road or ground surface; a false negative is road left as an obstacle for the lane"
echo "counts, \"car as ground\" car points lost from them); from the same runs."
echo
echo "| sensor | ground | TP | FP | FN | TN | precision | recall | car as ground |"
echo "|---|---|---|---|---|---|---|---|---|"
for lidar in competition vlp32 os128; do
  for ground in ray map; do
    json "$tmp/pe-$lidar-ray.json" "(g => \`| $lidar | $ground | \${g.truePositive} | \${g.falsePositive} | \${g.falseNegative} | \${g.trueNegative} | \${g.precision.toFixed(4)} | \${g.recall.toFixed(4)} | \${g.carAsGround} |\`)(j.ground.$ground)"
  done
done
echo
# awk reads to the end: an early exit would break the pipe under pipefail.
min_points=$("$bin" race --print-config | awk '/^  detector:/{d=1} d && /min_points:/ && !n {print $2; n=1}')
echo "The detector's car boxes (clusters of the non-ground points over the road, L-shape fits:"
echo "perception/object_detector.h) against the NPCs with at least $min_points LiDAR points on them"
echo "(\`perception.detector.min_points\`), matched greedily within 2.5 m; single scans, no tracking;"
echo "from the same runs."
echo
echo "| sensor | ground | TP | FP | FN | precision | recall | centre RMSE | heading RMSE |"
echo "|---|---|---|---|---|---|---|---|---|"
for lidar in competition vlp32 os128; do
  for ground in ray map; do
    json "$tmp/pe-$lidar-$ground.json" "(d => \`| $lidar | $ground | \${d.truePositive} | \${d.falsePositive} | \${d.falseNegative} | \${d.precision.toFixed(3)} | \${d.recall.toFixed(3)} | \${d.positionRmse.toFixed(3)} m | \${d.headingRmseDeg.toFixed(2)}° |\`)(j.detections)"
  done
done
echo
echo "The tracker (perception/object_tracker.h) against the NPCs present in the crop region, seen or"
echo "occluded (\"seen\": only those with LiDAR points on them), CLEAR MOT with a 2 m gate; FDE of the"
echo "5 s predictions of lane-keeping NPCs over the race and from 10 s (after the standing start,"
echo "whose launch a constant-speed model lags); range90: the distance up to which 90 % of the NPCs"
echo "within the sensor's range are tracked (every 10 m bin from 0), present or seen; from the same runs."
echo
echo "| sensor | ground | MOTA present / seen | MOTP | id switches | fragmentations | position RMSE | speed RMSE (from 10 s) | FDE 1 / 3 s | from 10 s | range90 present / seen |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for lidar in competition vlp32 os128; do
  for ground in ray map; do
    json "$tmp/pe-$lidar-$ground.json" "(t => \`| $lidar | $ground | \${t.mota.toFixed(3)} / \${t.seen.mota.toFixed(3)} | \${t.motp.toFixed(3)} m | \${t.idSwitches} | \${t.fragmentations} | \${t.positionRmse.toFixed(3)} m | \${t.speedRmse.toFixed(2)} (\${t.racing.speedRmse.toFixed(2)}) m/s | \${t.fde1s.toFixed(2)} / \${t.fde3s.toFixed(2)} m | \${t.racing.fde1s.toFixed(2)} / \${t.racing.fde3s.toFixed(2)} m | \${t.range90.toFixed(0)} / \${t.seen.range90.toFixed(0)} m |\`)(j.tracking)"
  done
done
echo
progress "perception-eval over seeds 1..$track_seeds"
echo "The tracks method and the tracker over generated scenarios 1..$track_seeds (\`slipstream scenario"
echo "generate --seed K\`, then \`slipstream perception-eval --scenario FILE --ground G --json\`), the"
echo "competition sensor: the worst and the mean over the seeds."
stamp
echo
echo "| ground | occupancy precision min / mean | recall min / mean | MOTA min / mean | position RMSE max | speed RMSE max (from 10 s) | FDE 3 s from 10 s max |"
echo "|---|---|---|---|---|---|---|"
for ground in ray map; do
  for k in $(seq 1 "$track_seeds"); do
    "$bin" scenario generate --seed "$k" --out "$tmp/seed-$k.yaml" >/dev/null 2>&1
    "$bin" perception-eval --scenario "$tmp/seed-$k.yaml" --ground $ground --json >"$tmp/pe-seed-$k-$ground.json"
  done
  node -e "
    const fs = require('fs');
    const runs = [...Array($track_seeds).keys()].map(k => JSON.parse(fs.readFileSync('$tmp/pe-seed-' + (k + 1) + '-$ground.json', 'utf8')));
    const col = f => runs.map(f);
    const min = a => Math.min(...a).toFixed(3), max = a => Math.max(...a).toFixed(3);
    const mean = a => (a.reduce((x, y) => x + y, 0) / a.length).toFixed(3);
    const p = col(j => j.methods.tracks.precision), r = col(j => j.methods.tracks.recall);
    const m = col(j => j.tracking.mota);
    console.log('| $ground | ' + min(p) + ' / ' + mean(p) + ' | ' + min(r) + ' / ' + mean(r) + ' | ' + min(m) + ' / ' + mean(m) + ' | ' +
      max(col(j => j.tracking.positionRmse)) + ' m | ' + max(col(j => j.tracking.speedRmse)) + ' (' + max(col(j => j.tracking.racing.speedRmse)) + ') m/s | ' + max(col(j => j.tracking.racing.fde3s)) + ' m |');
  "
done
echo
echo "The tracks method's lane occupancy with \`--set perception.track_occupancy.tentative=true\` (a"
echo "tentative track seen in the scan occupies its lane too; not the default: docs/config.md), map"
echo "ground, against the default's: the training race per sensor, and the same seeds as above"
echo "(competition sensor; pooled over the seeds)."
stamp
echo
echo "| sensor | scenarios | precision default / tentative | recall default / tentative |"
echo "|---|---|---|---|"
for lidar in competition vlp32 os128; do
  "$bin" perception-eval --lidar $lidar --ground map --set perception.track_occupancy.tentative=true --json >"$tmp/pe-tent.json"
  node -e "
    const fs = require('fs');
    const a = JSON.parse(fs.readFileSync('$tmp/pe-$lidar-map.json', 'utf8')).methods.tracks;
    const b = JSON.parse(fs.readFileSync('$tmp/pe-tent.json', 'utf8')).methods.tracks;
    console.log('| $lidar | training race | ' + a.precision.toFixed(3) + ' / ' + b.precision.toFixed(3) + ' | ' + a.recall.toFixed(3) + ' / ' + b.recall.toFixed(3) + ' |');
  "
done
for k in $(seq 1 "$track_seeds"); do
  "$bin" perception-eval --scenario "$tmp/seed-$k.yaml" --ground map --set perception.track_occupancy.tentative=true --json >"$tmp/pe-tent-$k.json"
done
node -e "
  const fs = require('fs');
  const sum = f => { let tp = 0, fp = 0, fn = 0; for (let k = 1; k <= $track_seeds; ++k) { const t = JSON.parse(fs.readFileSync(f(k), 'utf8')).methods.tracks; tp += t.truePositive; fp += t.falsePositive; fn += t.falseNegative; } return [tp / (tp + fp), tp / (tp + fn)]; };
  const a = sum(k => '$tmp/pe-seed-' + k + '-map.json'), b = sum(k => '$tmp/pe-tent-' + k + '.json');
  console.log('| competition | seeds 1..$track_seeds | ' + a[0].toFixed(3) + ' / ' + b[0].toFixed(3) + ' | ' + a[1].toFixed(3) + ' / ' + b[1].toFixed(3) + ' |');
"
echo

# --- Benchmarks ------------------------------------------------------------------------------------
progress "benchmarks"
echo "## Benchmarks"
echo
echo "\`slipstream bench --json\`: medians of 7 repetitions after a warm-up, one core; \`ratio\` is the"
echo "baseline's median over this one's, both in the same run."
stamp
echo
"$bin" bench --json >"$tmp/bench.json"
echo "| benchmark | median | baseline | ratio | figures |"
echo "|---|---|---|---|---|"
json "$tmp/bench.json" "j.benchmarks.map(b => {
  const t = b.median >= 1e-3 ? (1e3 * b.median).toFixed(2) + ' ms' : (1e6 * b.median).toFixed(2) + ' µs';
  const skip = new Set(['name', 'median', 'unit', 'min', 'max', 'repetitions', 'iterations', 'baseline', 'ratio']);
  const extra = Object.entries(b).filter(([k]) => !skip.has(k)).map(([k, v]) => k + ' ' + (Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3))).join(', ');
  return '| \`' + b.name + '\` | ' + t + ' | ' + (b.baseline ? '\`' + b.baseline + '\`' : '') + ' | ' + (b.ratio ? (b.ratio >= 0.1 ? b.ratio.toFixed(1) : b.ratio.toPrecision(2)) + '×' : '') + ' | ' + extra + ' |';
}).join('\n')"
echo

# --- Python -----------------------------------------------------------------------------------------
progress "python module"
echo "## Python: environment steps"
echo
echo "\`build/python/python scripts/python_bench.py --markdown\` (docs/python.md): one RaceEnv"
echo "on one core, stepped through Python and by the same loop in C++ in the same process (a lap of"
echo "the training race, 6 cars, one step = one 50 Hz control tick), medians of 5; then"
echo "VectorRaceEnv's environment steps per second over 1 and 2 threads."
stamp
echo
# The build's launcher: the interpreter the module was built for, with the package on its path.
"$(dirname "$bin")/python/python" scripts/python_bench.py --markdown
echo

# --- Racelines -------------------------------------------------------------------------------------
progress "raceline validation"
echo "## Racelines against TUM's"
echo
echo "\`bash scripts/raceline_validation.sh BIN\`: TUM's own minimum-curvature line and ours through"
echo "\`slipstream laptime\` with the AV-21 on every TUM racetrack-database track at hand (the six in"
echo "../shared/data/tracks and Suzuka, which crosses itself, from tests/data/tum; pass a clone of the"
echo "database as the second argument for all 25), ours given TUM's corridor, as the lap-time blend"
echo "(the default objective) and as the minimum-time line (\`--objective min-time\`, which starts"
echo "from the blend; its solve time excludes the blend's), with the blends the search skipped, the"
echo "centerline smoothing the track needed and its crossings; then the lines of the IMS race map."
stamp
echo
bash scripts/raceline_validation.sh "$bin"
} >"$tmp/results.md"
mv "$tmp/results.md" "$out"
progress "wrote $out"
