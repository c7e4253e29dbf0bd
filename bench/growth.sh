#!/usr/bin/env bash
# How the 12-figure batch grows: `loci render` of the paper's scenes with every plane sampled at
# 2°, 1°, 0.5° and 0.25°, and at 1×, 2× and 4× the pixels (each side × √2, × 2), RUNS runs each
# (default 3): median wall time, CPU time and peak RSS (GNU time -v). Prints a table.
#   bash bench/growth.sh [RUNS]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source bench/gnu_time.sh
runs=${1:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
unset DISPLAY
batch() {  # LABEL STEP SCALE: the scenes rewritten with that step and size scale, timed
  local label=$1 step=$2 scale=$3 dir="$out/$1"
  mkdir -p "$dir/scenes"
  for scene in scenes/fig*.toml; do
    awk -v step="$step" -v scale="$scale" '
      /^step = / { print "step = " step; next }
      /^size = \[/ { line = $0; gsub(/[^0-9,]/, "", line); split(line, s, ",")
                      printf "size = [%d, %d]\n", s[1] * scale + 0.5, s[2] * scale + 0.5; next }
      { print }' "$scene" >"$dir/scenes/$(basename "$scene")"
  done
  local walls=() cpus=() rsss=()
  for ((k = 0; k < runs; ++k)); do
    /usr/bin/time -v -o "$dir/time" ./build/loci render "$dir"/scenes/*.toml -o "$dir/figures" >/dev/null 2>&1
    walls+=("$(wallSeconds "$dir/time")")
    cpus+=("$(cpuSeconds "$dir/time")")
    rsss+=("$(peakMiB "$dir/time")")
  done
  printf '| %s | %s° | %s | %.2f | %.2f | %.0f |\n' "$label" "$step" "$scale" "$(median "${walls[@]}")" \
    "$(median "${cpus[@]}")" "$(median "${rsss[@]}")"
  rm -rf "$dir"
}
printf '| batch | step | size × | wall (s, median) | CPU (s, median) | peak RSS (MB = 2^20 bytes, median) |\n'
printf '|---|---|---|---|---|---|\n'
batch step-2 2 1
batch step-1 1 1
batch step-0.5 0.5 1
batch step-0.25 0.25 1
batch pixels-2x 1 1.41421356
batch pixels-4x 1 2
