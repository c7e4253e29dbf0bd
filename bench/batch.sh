#!/usr/bin/env bash
# Times the whole 12-figure batch of the paper, `loci render scenes/fig*.toml` in one process, N
# runs, and prints the median wall time, CPU time (user + system) and peak RSS (GNU time -v).
#   bash bench/batch.sh [RUNS] [extra loci render arguments, e.g. -j 2]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source bench/gnu_time.sh
runs=${1:-5}
shift || true
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
unset DISPLAY
walls=() cpus=() rsss=()
for ((k = 0; k < runs; ++k)); do
  /usr/bin/time -v -o "$out/time" ./build/loci render scenes/fig*.toml -o "$out/figures" "$@" 2>/dev/null
  wall=$(wallSeconds "$out/time")
  cpu=$(cpuSeconds "$out/time")
  rss=$(peakMiB "$out/time")
  walls+=("$wall") cpus+=("$cpu") rsss+=("$rss")
done
printf '| runs | wall (s, median) | CPU (s, median) | peak RSS (MB, median) | arguments |\n'
printf '|---|---|---|---|---|\n'
printf '| %d | %.2f | %.2f | %.0f | %s |\n' "$runs" "$(median "${walls[@]}")" "$(median "${cpus[@]}")" \
  "$(median "${rsss[@]}")" "${*:-(none)}"
