#!/usr/bin/env bash
# Dependencies point one way (docs/architecture.md, DESIGN.md §2): every `#include "MODULE/..."` in
# src/ names a module on a lower layer than the including file's, or its own. The layers, top first:
#   cli python | bench | race dds | stack eval | io | sim planning control | perception raceline |
#   track optim msgs | geometry data | common
# Usage: layering_test.sh SOURCE_DIR
set -u
src=$1
cd "$src" || exit 1
layers=("cli python" "bench" "race dds" "stack eval" "io" "sim planning control" "perception raceline"
        "track optim msgs" "geometry data" "common")
declare -A layer_of
for i in "${!layers[@]}"; do
  for m in ${layers[$i]}; do layer_of[$m]=$i; done
done
failed=0
checked=0
for file in src/*/*.h src/*/*.cc bench/*.h bench/*.cc python/src/*.h python/src/*.cc; do
  case $file in bench/*) mine=bench ;; python/*) mine=python ;; *) mine=$(echo "$file" | cut -d/ -f2) ;; esac
  [ -n "${layer_of[$mine]:-}" ] || { echo "FAIL: $file: module '$mine' is in no layer"; failed=1; continue; }
  # Tests may use test support from their own layer or below, like the code they test.
  while read -r included; do
    [ -n "$included" ] || continue
    [ "$included" = "$mine" ] && continue
    [ -n "${layer_of[$included]:-}" ] || continue  # not a module (e.g. slipstream_version.h)
    checked=$((checked + 1))
    if [ "${layer_of[$included]}" -le "${layer_of[$mine]}" ]; then
      echo "FAIL: $file includes $included/, which is not below $mine (docs/architecture.md)"
      failed=1
    fi
  done < <(sed -n 's/^#include "\([a-z_]*\)\/.*/\1/p' "$file" | sort -u)
done
echo "layering_test: $checked module includes checked"
[ $failed -eq 0 ]
