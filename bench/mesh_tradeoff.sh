#!/usr/bin/env bash
# The display mesh's trade-off: a paper figure's surfaces drawn from N × N vertices (the surface
# panels' `mesh` key), each image compared by `loci compare`'s metric with the 361 × 361 render
# (one vertex per 1° sample), for N from 61 to 361. Prints a table; the draw times are
# BM_RenderSurfaceMesh in bench_pipeline.
#   bash bench/mesh_tradeoff.sh [SCENE...]      (default: scenes/fig02.toml scenes/fig05.toml)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
unset DISPLAY
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(scenes/fig02.toml scenes/fig05.toml)
printf '| scene | mesh | triangles a surface | local change (max over 20 × 20 windows) | pixels changed | RMS |\n'
printf '|---|---|---|---|---|---|\n'
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .toml)
  for n in 361 61 91 121 151 181 241 301; do
    mkdir -p "$out/$n"
    # The scene with `mesh = N` in each surface panel (the paper's scenes name no other file).
    sed "s/^kind = \"surface\"$/kind = \"surface\"\nmesh = $n/" "$scene" >"$out/$n/$name.toml"
    ./build/loci render "$out/$n/$name.toml" -o "$out/$n" >/dev/null 2>&1
    [ "$n" = 361 ] && continue
    line=$(./build/loci compare "$out/$n/$name.png" "$out/361/$name.png" || true)
    local=$(sed -n 's/.*local change \([0-9.]*\).*/\1/p' <<<"$line")
    changed=$(sed -n 's/.*; [0-9]* pixels changed (\([0-9.]* %\)).*/\1/p' <<<"$line")
    rms=$(sed -n 's/.*RMS \([0-9.]*\).*/\1/p' <<<"$line")
    printf '| %s | %d² | %d | %s | %s | %s |\n' "$name" "$n" $((2 * (n - 1) * (n - 1))) \
      "$local" "$changed" "$rms"
  done
done
