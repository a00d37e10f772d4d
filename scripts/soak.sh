#!/usr/bin/env bash
# A soak of `slipstream sweep` (docs/sweep.md): RACES short races (generated scenarios cut to a
# 12 s time limit: the sweep's bookkeeping is soaked, not the races), one in ten made to fail on
# purpose by a wrapper (a crash, an exit 3, garbage on stdout, in turn), through one sweep process
# whose resident memory (VmRSS) and open file descriptors are sampled every second. Prints a table of
# samples at every tenth of the races and the spread after the first tenth; exits 1 if the sweep
# stored fewer rows than it ran races. Usage: scripts/soak.sh BIN [RACES] [--record FILE]
set -euo pipefail
bin=$(realpath "${1:?usage: scripts/soak.sh BIN [RACES] [--record FILE]}")
races=${2:-500}
record=
[ "${3:-}" = --record ] && record=${4:?--record needs a file}
[[ $races =~ ^[0-9]+$ ]] && [ "$races" -ge 10 ] || { echo "soak.sh: RACES must be a whole number >= 10" >&2; exit 2; }
cd "$(dirname "$0")/.."
command -v sqlite3 >/dev/null || { echo "soak.sh: sqlite3 missing: run scripts/setup.sh" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/scenarios"
for seed in $(seq 1 "$races"); do
  "$bin" scenario generate --seed "$seed" | sed 's/^time_limit: 300$/time_limit: 12/' >"$work/scenarios/s$seed.yaml"
done
cat >"$work/flaky.sh" <<WRAPPER
#!/bin/sh
n=\$(basename "\$3" .yaml | tr -d s)
case \$((n % 30)) in
  10) kill -SEGV \$\$ ;;
  20) echo "failing on purpose" >&2; exit 3 ;;
  0) echo "not a race summary"; exit 0 ;;
esac
exec "$bin" "\$@"
WRAPPER
chmod +x "$work/flaky.sh"
"$bin" sweep --scenarios "$work/scenarios" --jobs 2 --db "$work/soak.sqlite" --race-exe "$work/flaky.sh" \
  >"$work/sweep.out" 2>"$work/sweep.err" &
pid=$!
start=$SECONDS
: >"$work/samples"
while kill -0 $pid 2>/dev/null; do
  rss=$(sed -n 's/^VmRSS:[[:space:]]*\([0-9]*\) kB/\1/p' /proc/$pid/status 2>/dev/null || true)
  fds=$(ls /proc/$pid/fd 2>/dev/null | wc -l)
  done_now=$(sqlite3 "$work/soak.sqlite" "SELECT (SELECT COUNT(*) FROM races) + (SELECT COUNT(*) FROM errors)" 2>/dev/null || echo 0)
  [ -n "$rss" ] && echo "$((SECONDS - start)) $done_now $rss $fds" >>"$work/samples"
  sleep 1
done
wait $pid || true
stored=$(sqlite3 "$work/soak.sqlite" "SELECT COUNT(*) FROM races")
failed=$(sqlite3 "$work/soak.sqlite" "SELECT COUNT(*) FROM errors")
table=$(awk -v total="$races" -v stored="$stored" -v failed="$failed" '
  { t[NR] = $1; d[NR] = $2; r[NR] = $3; f[NR] = $4 }
  END {
    print "| races done | time | VmRSS | open fds |"; print "|---|---|---|---|"
    next_tenth = 0
    for (i = 1; i <= NR; ++i) {
      if (d[i] >= next_tenth * total / 10 || i == NR) {
        printf "| %d | %d s | %.1f MB | %d |\n", d[i], t[i], r[i] / 1024, f[i]
        while (next_tenth * total / 10 <= d[i]) ++next_tenth
      }
      if (d[i] >= total / 10) {
        if (!seen || r[i] < rmin) rmin = r[i]; if (!seen || r[i] > rmax) rmax = r[i]
        if (!seen || f[i] < fmin) fmin = f[i]; if (!seen || f[i] > fmax) fmax = f[i]
        seen = 1
      }
    }
    printf "\n%d races: %d stored, %d error rows (one in ten failed on purpose). After the first tenth: VmRSS %.1f to %.1f MB, open fds %d to %d.\n", total, stored, failed, rmin / 1024, rmax / 1024, fmin, fmax
  }' "$work/samples")
echo "$table"
if [ -n "$record" ]; then
  {
    echo "# Soak: one sweep of $races races"
    echo
    echo "Written by \`bash scripts/soak.sh BIN $races --record $record\` (docs/sweep.md, \"Races that fail\")."
    echo "Measured $(date -u +%Y-%m-%d) with \`$("$bin" --version)\` on $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)."
    echo "The sweep process's VmRSS and open file descriptors, sampled every second, at each tenth of the races."
    echo
    echo "$table"
  } >"$record"
fi
[ "$((stored + failed))" = "$races" ]
