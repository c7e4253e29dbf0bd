#!/usr/bin/env bash
# Times the whole 12-figure batch of the paper, `loci render scenes/fig*.toml` in one process, N
# runs, and prints the median wall time, CPU time (user + system) and peak RSS (GNU time -v).
#   bash bench/batch.sh [RUNS] [extra loci render arguments, e.g. -j 2]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs=${1:-5}
shift || true
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
unset DISPLAY
walls=() cpus=() rsss=()
for ((k = 0; k < runs; ++k)); do
  /usr/bin/time -v -o "$out/time" ./build/loci render scenes/fig*.toml -o "$out/figures" "$@" 2>/dev/null
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + t[i]; print s}' "$out/time")
  cpu=$(awk -F': ' '/User time/ {u = $2} /System time/ {s = $2} END {print u + s}' "$out/time")
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2 / 1024}' "$out/time")
  walls+=("$wall") cpus+=("$cpu") rsss+=("$rss")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
printf '| runs | wall (s, median) | CPU (s, median) | peak RSS (MB, median) | arguments |\n'
printf '|---|---|---|---|---|\n'
printf '| %d | %.2f | %.2f | %.0f | %s |\n' "$runs" "$(median "${walls[@]}")" "$(median "${cpus[@]}")" \
  "$(median "${rsss[@]}")" "${*:-(none)}"
