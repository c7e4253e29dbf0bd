#!/usr/bin/env bash
# Start-up of the whole process (docs/commands.md, "Start-up"): `loci pose 30 130 230`, `loci --version`,
# `loci schema` and `loci render scenes/fig08.toml`, each RUNS times; prints the median wall
# time (ms, bash's clock around each run: from exec to exit, loading included) and the median
# peak RSS (MB, GNU time -v, a run of its own).
#   bash bench/startup.sh [RUNS] [LOCI]
# LOCI is build/loci by default (the front); build/libexec/loci/loci-render is the executable
# that loads VTK, as every command did before the front (every subcommand runs in it too).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source bench/gnu_time.sh
runs=${1:-50}
loci=${2:-build/loci}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
unset DISPLAY
printf '| command | runs | wall (ms, median) | peak RSS (MB, median) |\n|---|---|---|---|\n'
measure() {  # measure RUNS ARGUMENTS...
  local n=$1
  shift
  local walls=() rsss=() k t0 t1
  for ((k = 0; k < n; ++k)); do
    t0=$EPOCHREALTIME
    "$loci" "$@" >/dev/null 2>&1 || true
    t1=$EPOCHREALTIME
    walls+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", (b - a) * 1000}')")
    /usr/bin/time -v -o "$out/time" "$loci" "$@" >/dev/null 2>&1 || true
    rsss+=("$(peakMiB "$out/time")")
  done
  local shown="$*"
  printf '| `%s %s` | %d | %.1f | %.1f |\n' "$(basename "$loci")" "${shown//$out/TMP}" "$n" \
    "$(median "${walls[@]}")" "$(median "${rsss[@]}")"
}
measure "$runs" pose 30 130 230
measure "$runs" --version
measure "$runs" schema
measure "$(( (runs + 9) / 10 ))" render scenes/fig08.toml -o "$out/figures"
