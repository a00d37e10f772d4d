#!/usr/bin/env bash
# Fuzzes every parser of user input (fuzz/, docs/fuzzing.md): builds the targets with clang-14,
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/, then runs each for
# SECONDS from its seed corpus (fuzz/corpus/T) and regression inputs (fuzz/regressions/T), the
# corpus it grows kept in build-fuzz/corpus/T between runs. A crash, a broken invariant, a hang
# (> 10 s on one input) or an input that needs over 2 GB is a finding: libFuzzer writes the input
# to build-fuzz/findings/T/ and the script exits 1 after the other targets ran. Prints one row per
# target: executions, time, executions per second, corpus size, findings.
# Usage: scripts/fuzz.sh [SECONDS | --runs N] [--record FILE] [TARGET...]
#   SECONDS       each target's time (default 60)
#   --runs N      each target runs N executions instead, however long that takes
#   --record FILE also writes the table to FILE with the command, date and commit (docs/fuzz-results.md)
set -euo pipefail
cd "$(dirname "$0")/.."
command_line="scripts/fuzz.sh $*"
limit=(-max_total_time=60)
record=
targets=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs)
      [[ ${2:-} =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --runs needs a whole number, got '${2:-}'" >&2; exit 2; }
      limit=(-runs="$2"); shift 2 ;;
    --record)
      [ -n "${2:-}" ] || { echo "fuzz.sh: --record needs a file" >&2; exit 2; }
      record=$2; shift 2 ;;
    -*) echo "fuzz.sh: unknown option '$1' (see the usage at the top of scripts/fuzz.sh)" >&2; exit 2 ;;
    *)
      if [[ $1 =~ ^[0-9]+$ ]]; then limit=(-max_total_time="$1"); else targets+=("$1"); fi
      shift ;;
  esac
done

missing=()
for p in clang-14 libfuzzer-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

# The commit the targets are built from, taken now: the run can outlast later commits.
built_from="$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src fuzz || echo ' (with uncommitted changes)')"
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DSLIPSTREAM_FUZZ=ON -DSLIPSTREAM_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz --target fuzz_all -j2

if [ ${#targets[@]} -eq 0 ]; then
  targets=($(ls fuzz/corpus))
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
found=0
table=$(mktemp)
row() { printf "$@" | tee -a "$table"; }
row '| target | executions | seconds | executions/s | corpus | findings |\n|---|---|---|---|---|---|\n'
for t in "${targets[@]}"; do
  [ -d "fuzz/corpus/$t" ] || { echo "fuzz.sh: no target '$t' (fuzz/corpus/ lists them)" >&2; exit 2; }
  work=build-fuzz/corpus/$t findings=build-fuzz/findings/$t log=build-fuzz/logs/$t.log
  mkdir -p "$work" "$findings" build-fuzz/logs
  dirs=("$work" "fuzz/corpus/$t")
  [ -d "fuzz/regressions/$t" ] && dirs+=("fuzz/regressions/$t")
  start=$SECONDS
  status=0
  "build-fuzz/fuzz/${t}_fuzz" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$findings/" "${dirs[@]}" >"$log" 2>&1 || status=$?
  elapsed=$((SECONDS - start))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(ls "$work" | wc -l)
  artifacts=$(ls "$findings" | wc -l)
  if [ $status -ne 0 ]; then
    found=1
    echo "fuzz.sh: $t found a problem (exit $status); its input is in $findings/, the log in $log:" >&2
    grep -m3 -E 'ERROR|invariant|SUMMARY' "$log" >&2 || tail -5 "$log" >&2
  fi
  row '| %s | %s | %s | %s | %s | %s |\n' "$t" "${runs:-?}" "$elapsed" "${rate:-?}" "$corpus" "$artifacts"
done
if [ -n "$record" ]; then
  {
    echo "# Fuzzing: executions per target"
    echo
    echo "Written by \`$command_line\` (docs/fuzzing.md). Measured $(date -u +%Y-%m-%d) at commit"
    echo "$built_from,"
    echo "clang $(clang++-14 -dumpversion), libFuzzer + ASan + UBSan, -O1, one core each, on $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)."
    echo "Each target started from its seed corpus and the corpus earlier runs grew; 'corpus' is its size after."
    echo
    cat "$table"
  } >"$record"
fi
rm -f "$table"
exit $found
