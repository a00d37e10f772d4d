#!/usr/bin/env bash
# A race table per scenario (docs/experiments/race-study-*.md): the training scenario and
# generated scenarios (seeds 1..N) raced by the default stack (or the stack with the race options
# given after N), at the paper's two perception latencies. Usage:
#   scripts/race_study.sh [PATH/TO/slipstream] [N] [race options...]
#   e.g. scripts/race_study.sh build/slipstream 20 --mpc-model dynamic --grip-scale 0.9
set -euo pipefail
bin=${1:-build/slipstream}
count=${2:-20}
shift $(($# < 2 ? $# : 2))
extra=("$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { awk -F': ' -v key="\"$2\"" '$1 ~ "^  " key "$" { gsub(",", "", $2); print $2; exit }' "$1"; }

row() {  # row NAME JSON
  awk -v n="$1" -v f="$(field "$2" hasFinished)" -v c="$(field "$2" contacts)" \
      -v o="$(field "$2" overtakes)" -v k="$(field "$2" npcs)" -v t="$(field "$2" time)" \
      -v fl="$(field "$2" freeLapTime)" -v tl="$(field "$2" trackLimitPenalty)" \
      'BEGIN { printf "| %s | %s | %d | %d/%d | %.2f s | %.2f s | %.2f s | %s |\n", n, f == 1 ? "yes" : "no", c, o, k, t, tl, fl, (fl > 0 ? sprintf("%.4f", t / fl) : "-") }'
}

for latency in 0.02 0.7; do
  echo
  echo "perception latency $latency s"
  echo
  echo "| scenario | finished | contacts | overtakes | time | track-limit | free lap | time / free lap |"
  echo "|---|---|---|---|---|---|---|---|"
  "$bin" race "${extra[@]}" --perception-latency "$latency" --json >"$tmp/r.json"
  row aichallenge2021-train "$tmp/r.json"
  "$bin" race "${extra[@]}" --scenario blind-zone --perception-latency "$latency" --json >"$tmp/r.json"
  row blind-zone "$tmp/r.json"
  for seed in $(seq 1 "$count"); do
    "$bin" scenario generate --seed "$seed" --out "$tmp/s$seed.yaml" >/dev/null 2>&1
    "$bin" race "${extra[@]}" --scenario "$tmp/s$seed.yaml" --perception-latency "$latency" --json >"$tmp/r.json"
    row "seed $seed" "$tmp/r.json"
  done
done
