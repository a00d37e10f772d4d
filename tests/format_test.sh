#!/usr/bin/env bash
# Every C++ source is formatted as .clang-format says (clang-format --dry-run --Werror), so that a
# diff shows changes, not reformatting. Usage: format_test.sh SOURCE_DIR
set -u
src=$1
cd "$src" || exit 1
command -v clang-format >/dev/null || { echo "FAIL: clang-format missing: run scripts/setup.sh"; exit 1; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- 'src/*.cc' 'src/*.h' 'bench/*.cc' 'bench/*.h' 'fuzz/*.cc' 'fuzz/*.h' 'python/*.cc' 'python/*.h')
else
  mapfile -t files < <(find src bench fuzz python -name '*.cc' -o -name '*.h')
fi
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
if clang-format --dry-run --Werror "${existing[@]}" 2>"${TMPDIR:-/tmp}/format_test.$$"; then
  echo "format_test: ${#existing[@]} files formatted"
  rm -f "${TMPDIR:-/tmp}/format_test.$$"
else
  grep -o '^[^ :]*:[0-9]*:[0-9]*: ' "${TMPDIR:-/tmp}/format_test.$$" | cut -d: -f1,2 | sort -u | head -20
  echo "FAIL: not formatted: run clang-format -i on the files above"
  rm -f "${TMPDIR:-/tmp}/format_test.$$"
  exit 1
fi
