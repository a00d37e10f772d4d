#!/usr/bin/env bash
# The raceline tables of docs/results.md: our line against TUM's own minimum-curvature racelines on the six
# TUM racetrack-database tracks (both through `slipstream laptime`, same car), and the lines of the
# IMS race map. Usage: scripts/raceline_validation.sh [PATH/TO/slipstream] [TRACKS_DIR]
set -euo pipefail
bin=${1:-build/slipstream}
tracks=${2:-../shared/data/tracks}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { awk -F': ' -v key="\"$2\"" '$1 ~ "^  " key "$" { gsub(",", "", $2); print $2 }' "$1"; }

echo "| track | TUM line: lap time | TUM's closest edge | ours: lap time (same corridor) | ours − TUM | solve (lap-time search) |"
echo "|---|---|---|---|---|---|"
for t in Budapest Catalunya IMS Monza Silverstone Spa; do
  # TUM's Catalunya line crosses its right limit by a few centimetres, so allow 0.1 m for it.
  "$bin" laptime --track "$tracks/tracks/$t.csv" --line "$tracks/racelines/$t.csv" --edge-tolerance 0.1 \
    --json >"$tmp/tum.json"
  tum=$(field "$tmp/tum.json" lapTime)
  edge=$(field "$tmp/tum.json" minEdgeDistance)
  # The same corridor: our line's centre keeps at least TUM's closest approach from the edges
  # (never less than 1 cm).
  width=$(awk -v e="$edge" 'BEGIN { if (e < 0.01) e = 0.01; printf "%.2f", 2 * (int(e * 100 + 0.999) / 100) }')
  "$bin" raceline --track "$tracks/tracks/$t.csv" --vehicle-width "$width" --margin 0 ${STEP:+--step $STEP} \
    --out "$tmp/ours.csv" --json >"$tmp/ours_rl.json"
  "$bin" laptime --track "$tracks/tracks/$t.csv" --line "$tmp/ours.csv" --json >"$tmp/ours.json"
  ours=$(field "$tmp/ours.json" lapTime)
  solve=$(field "$tmp/ours_rl.json" solveTime)
  awk -v t="$t" -v tum="$tum" -v e="$edge" -v ours="$ours" -v s="$solve" -v w="$width" \
    'BEGIN { printf "| %s | %.3f s | %.2f m | %.3f s (keep-out %.2f m) | %+.3f s | %.0f ms |\n", t, tum, e, ours, w / 2, ours - tum, s * 1000 }'
done

echo
echo "| IMS race map (AV-21, banking) | lap time | length | min speed | max curvature |"
echo "|---|---|---|---|---|"
"$bin" raceline --out "$tmp/ims.csv" >/dev/null
"$bin" raceline --objective min-curvature --out "$tmp/ims_mc.csv" >/dev/null
for line in "$tmp/ims.csv" "$tmp/ims_mc.csv" centerline lane:inner lane:center lane:outer; do
  "$bin" laptime --line "$line" --json >"$tmp/l.json"
  name=$line
  [ "$line" = "$tmp/ims.csv" ] && name="raceline (lap-time, default)"
  [ "$line" = "$tmp/ims_mc.csv" ] && name="raceline (min-curvature)"
  awk -v n="$name" -v t="$(field "$tmp/l.json" lapTime)" -v l="$(field "$tmp/l.json" length)" \
    -v v="$(field "$tmp/l.json" minSpeed)" -v k="$(field "$tmp/l.json" maxAbsKappa)" \
    'BEGIN { printf "| %s | %.3f s | %.1f m | %.2f m/s | %.5f 1/m |\n", n, t, l, v, k }'
done
"$bin" laptime --line "$tmp/ims.csv" --ignore-banking --json >"$tmp/l.json"
awk -v t="$(field "$tmp/l.json" lapTime)" -v l="$(field "$tmp/l.json" length)" \
  -v v="$(field "$tmp/l.json" minSpeed)" -v k="$(field "$tmp/l.json" maxAbsKappa)" \
  'BEGIN { printf "| raceline, speed profile ignoring banking | %.3f s | %.1f m | %.2f m/s | %.5f 1/m |\n", t, l, v, k }'
