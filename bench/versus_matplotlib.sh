#!/usr/bin/env bash
# The paper's twelve figures by `loci render` and by the numpy + matplotlib script beside this
# one (bench/matplotlib_figures.py: the same scene files, the same 1° sampling), run
# alternately, PAIRS pairs (default 5): the median wall time, CPU time and peak RSS of each
# (GNU time -v) and the ratio of the median walls. Needs /usr/bin/time, python3 ≥ 3.11,
# numpy ≥ 1.24 and matplotlib ≥ 3.6 (Debian 12: apt-get install time python3-numpy
# python3-matplotlib).
#   bash bench/versus_matplotlib.sh [PAIRS]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source bench/gnu_time.sh
pairs=${1:-5}
python=${PYTHON:-/usr/bin/python3}
"$python" -c 'import matplotlib, numpy' 2>/dev/null ||
  { echo "versus_matplotlib.sh: $python lacks numpy or matplotlib (python3-numpy, python3-matplotlib)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
unset DISPLAY
scenes=(scenes/fig*.toml)
declare -A wall cpu rss
measure() {  # NAME COMMAND...: one run, appended to the NAME's lists
  local name=$1
  shift
  /usr/bin/time -v -o "$out/time" "$@" >/dev/null 2>&1
  wall[$name]+="$(wallSeconds "$out/time") "
  cpu[$name]+="$(cpuSeconds "$out/time") "
  rss[$name]+="$(peakMiB "$out/time") "
}
for ((k = 0; k < pairs; ++k)); do
  measure loci ./build/loci render "${scenes[@]}" -o "$out/loci"
  measure matplotlib "$python" bench/matplotlib_figures.py "$out/matplotlib" "${scenes[@]}"
done
printf '| program | pairs | wall (s, median) | CPU (s, median) | peak RSS (MB = 2^20 bytes, median) |\n'
printf '|---|---|---|---|---|\n'
for name in loci matplotlib; do
  printf '| %s | %d | %.2f | %.2f | %.0f |\n' "$name" "$pairs" "$(median ${wall[$name]})" \
    "$(median ${cpu[$name]})" "$(median ${rss[$name]})"
done
awk -v a="$(median ${wall[matplotlib]})" -v b="$(median ${wall[loci]})" \
  'BEGIN {printf "\nloci is %.1f× faster (median wall times, %s s against %s s)\n", a / b, b, a}'
