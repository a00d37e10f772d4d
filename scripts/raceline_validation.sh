#!/usr/bin/env bash
# The raceline tables of docs/results.md: our line against TUM's own minimum-curvature racelines on
# every track of a TUM racetrack-database directory that has both tracks/NAME.csv and
# racelines/NAME.csv (the six in ../shared/data/tracks, or all 25 in a clone of the database), plus
# Suzuka (tests/data/tum, the database's one circuit that crosses itself), both lines through
# `slipstream laptime` with the same car, ours both as the lap-time blend (the default objective)
# and the minimum-time line (--objective min-time); then the lines of the IMS race map.
# Usage: scripts/raceline_validation.sh [PATH/TO/slipstream] [TRACKS_DIR]
set -euo pipefail
bin=${1:-build/slipstream}
tracks=${2:-../shared/data/tracks}
here=$(dirname "$0")/..
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { awk -F': ' -v key="\"$2\"" '$1 ~ "^  " key "$" { gsub(/[",]/, "", $2); print $2 }' "$1"; }

# NAME TRACK_CSV RACELINE_CSV, one per line.
{
  for track in "$tracks"/tracks/*.csv; do
    name=$(basename "$track" .csv)
    [ -f "$tracks/racelines/$name.csv" ] && echo "$name $track $tracks/racelines/$name.csv"
  done
  [ -f "$tracks/tracks/Suzuka.csv" ] ||
    echo "Suzuka $here/tests/data/tum/Suzuka.csv $here/tests/data/tum/Suzuka_raceline.csv"
} >"$tmp/list"

echo "| track | TUM line: lap time | TUM's closest edge = our keep-out | ours, lap-time blend | blend − TUM | ours, min-time | min-time − TUM | solve: blend / min-time (steps) | blends skipped | smoothing | crossings |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
while read -r t track line; do
  "$bin" track info --track "$track" --json 2>/dev/null >"$tmp/info.json"
  smoothing=$(field "$tmp/info.json" centerlineTolerance)
  crossings=$(grep -c '"sFirst"' "$tmp/info.json" || true)
  # TUM's Catalunya line crosses its right limit by a few centimetres, so allow 0.1 m for it.
  "$bin" laptime --track "$track" --line "$line" --edge-tolerance 0.1 --json 2>/dev/null >"$tmp/tum.json"
  tum=$(field "$tmp/tum.json" lapTime)
  edge=$(field "$tmp/tum.json" minEdgeDistance)
  # The same corridor: our line's centre keeps at least TUM's closest approach from the edges
  # (never less than 1 cm).
  width=$(awk -v e="$edge" 'BEGIN { if (e < 0.01) e = 0.01; printf "%.2f", 2 * (int(e * 100 + 0.999) / 100) }')
  "$bin" raceline --track "$track" --vehicle-width "$width" --margin 0 ${STEP:+--step $STEP} \
    --out "$tmp/ours.csv" --json 2>/dev/null >"$tmp/ours_rl.json"
  "$bin" laptime --track "$track" --line "$tmp/ours.csv" --json 2>/dev/null >"$tmp/ours.json"
  ours=$(field "$tmp/ours.json" lapTime)
  solve=$(field "$tmp/ours_rl.json" solveTime)
  skipped=$(grep -c '"reason"' "$tmp/ours_rl.json" || true)
  "$bin" raceline --track "$track" --vehicle-width "$width" --margin 0 ${STEP:+--step $STEP} \
    --objective min-time --out "$tmp/mt.csv" --json 2>/dev/null >"$tmp/mt_rl.json"
  "$bin" laptime --track "$track" --line "$tmp/mt.csv" --json 2>/dev/null >"$tmp/mt.json"
  mt=$(field "$tmp/mt.json" lapTime)
  mt_solve=$(awk -F': ' '/^    "solveTime"/ { gsub(/[",]/, "", $2); print $2 }' "$tmp/mt_rl.json")
  mt_steps=$(awk -F': ' '/^    "steps"/ { gsub(/[",]/, "", $2); print $2 }' "$tmp/mt_rl.json")
  awk -v t="$t" -v tum="$tum" -v e="$edge" -v ours="$ours" -v s="$solve" -v w="$width" \
    -v k="$skipped" -v m="$smoothing" -v c="$crossings" -v mt="$mt" -v ms="$mt_solve" -v n="$mt_steps" \
    'BEGIN { printf "| %s | %.3f s | %.2f m / %.2f m | %.3f s | %+.3f s | %.3f s | %+.3f s | %.0f / %.0f ms (%d) | %d | %.2f m | %d |\n", t, tum, e, w / 2, ours, ours - tum, mt, mt - tum, s * 1000, ms * 1000, n, k, m, c }'
done <"$tmp/list"
echo
echo "| IMS race map (AV-21, banking) | lap time | length | min speed | max curvature |"
echo "|---|---|---|---|---|"
"$bin" raceline --out "$tmp/ims.csv" >/dev/null
"$bin" raceline --objective min-curvature --out "$tmp/ims_mc.csv" >/dev/null
"$bin" raceline --objective min-time --out "$tmp/ims_mt.csv" >/dev/null
for line in "$tmp/ims_mt.csv" "$tmp/ims.csv" "$tmp/ims_mc.csv" centerline lane:inner lane:center lane:outer; do
  "$bin" laptime --line "$line" --json >"$tmp/l.json"
  name=$line
  [ "$line" = "$tmp/ims.csv" ] && name="raceline (lap-time, default)"
  [ "$line" = "$tmp/ims_mc.csv" ] && name="raceline (min-curvature)"
  [ "$line" = "$tmp/ims_mt.csv" ] && name="raceline (min-time)"
  awk -v n="$name" -v t="$(field "$tmp/l.json" lapTime)" -v l="$(field "$tmp/l.json" length)" \
    -v v="$(field "$tmp/l.json" minSpeed)" -v k="$(field "$tmp/l.json" maxAbsKappa)" \
    'BEGIN { printf "| %s | %.3f s | %.1f m | %.2f m/s | %.5f 1/m |\n", n, t, l, v, k }'
done
"$bin" laptime --line "$tmp/ims.csv" --ignore-banking --json >"$tmp/l.json"
awk -v t="$(field "$tmp/l.json" lapTime)" -v l="$(field "$tmp/l.json" length)" \
  -v v="$(field "$tmp/l.json" minSpeed)" -v k="$(field "$tmp/l.json" maxAbsKappa)" \
  'BEGIN { printf "| raceline, speed profile ignoring banking | %.3f s | %.1f m | %.2f m/s | %.5f 1/m |\n", t, l, v, k }'
