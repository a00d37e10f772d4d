#!/usr/bin/env bash
# docs/cli.md is what the command's --help says (scripts/cli_doc.sh writes it).
# Usage: cli_doc_test.sh PATH/TO/slipstream SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash "$src/scripts/cli_doc.sh" "$bin" "$tmp/cli.md" || { echo "FAIL: scripts/cli_doc.sh"; exit 1; }
if diff -u "$src/docs/cli.md" "$tmp/cli.md" >"$tmp/diff"; then
  echo "cli_doc_test: docs/cli.md is current"
else
  head -30 "$tmp/diff"
  echo "FAIL: docs/cli.md differs from --help: run bash scripts/cli_doc.sh"
  exit 1
fi
