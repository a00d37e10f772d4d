#!/usr/bin/env bash
# Writes docs/cli.md from the command's own --help, so that the document is the program's word:
# tests/cli_doc_test.sh fails when they differ (rerun this script after changing an option).
# Usage: scripts/cli_doc.sh [PATH/TO/slipstream] [OUT.md]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/slipstream}")
out=${2:-docs/cli.md}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ln -s "$bin" "$tmp/slipstream"
help() {  # help CMD...: one section with the command's --help
  echo "## \`slipstream $*\`"
  echo
  echo '```'
  (cd "$tmp" && ./slipstream "$@" --help) | sed 's#\./slipstream#slipstream#'
  echo '```'
  echo
}
{
  echo "# The \`slipstream\` command"
  echo
  echo "Every command and option, as \`--help\` prints them (this file is written by"
  echo "\`bash scripts/cli_doc.sh\`; do not edit it by hand). Bad input — a malformed file, an unknown"
  echo "option or config key, a value out of range, a missing file — prints one line naming the file, line"
  echo "or option and the rule broken, and exits with 2. \`race\` and \`sweep\` exit with 130 when"
  echo "interrupted (Ctrl-C); a sweep with failed races exits with 1."
  echo
  echo "The race's options that set one config key are shorthands of \`--set\` (docs/config.md):"
  echo "\`--grip-scale 0.9\` is \`--set planning.lines.grip_scale=0.9\`."
  echo
  help
  for cmd in "track info" "track export" "scenario generate" "scenario list" "sim" "lidar" \
             "perception-eval" "raceline" "laptime" "race" "sweep" "sweep report" "bench"; do
    # shellcheck disable=SC2086
    help $cmd
  done
} >"$tmp/cli.md"
mv "$tmp/cli.md" "$out"
