#!/usr/bin/env bash
# The two reference races, pinned bit for bit: `race --json` (the paper's stack) and
# `race --preset slipstream --json` on the training scenario against tests/golden/*.json, every key
# but the wall-clock ones (wall time, the raceline's solve time, compute latencies). A change that
# moves a race must rewrite the golden files on purpose (tests/golden/README.md).
# Usage: race_golden_test.sh PATH/TO/slipstream SOURCE_DIR
set -u
bin=$1
src=$2
# shellcheck source=tests/test_lib.sh
source "$(dirname "$0")/test_lib.sh"
compare() {  # compare GOLDEN ACTUAL: exit 0 when equal but for the clock keys
  node "$src/tests/json_equal.mjs" "$1" "$2"
}
for preset in paper slipstream; do
  if "$bin" race --preset "$preset" --json >"$tmp/$preset.json"; then ok; else bad "race --preset $preset"; fi
  if compare "$src/tests/golden/race_$preset.json" "$tmp/$preset.json" >"$tmp/diff.txt" 2>&1; then ok
  else bad "race --preset $preset differs from tests/golden/race_$preset.json: $(head -5 "$tmp/diff.txt")"; fi
done
echo "race_golden_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
