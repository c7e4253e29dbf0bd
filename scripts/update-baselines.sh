#!/usr/bin/env bash
# Updating the image tests' baselines, deliberately (tests/README.md, "Image tests and baselines").
# Run from anywhere, after the release build (`cmake --preset release`):
#   bash scripts/update-baselines.sh                  render every scene of scenes/ and of
#       tests/data/scenes/referee/ (but large) into a temporary directory, and print, for each,
#       `loci compare`'s numbers against its baseline and whether its digest changed; nothing
#       in the repository is written
#   bash scripts/update-baselines.sh --write [NAME...]  the same, then copy the renders (all, or
#       those NAMEd: fig02, referee/six_panels) over their baselines in tests/baselines/, write
#       their digests into tests/baselines/digests.txt, and copy the scenes' renders into
#       figures/ too (what `bootstrap.sh figures` would write there), so that figures/ and the
#       digests agree
# Look at the renders and the difference pictures it keeps (the path is printed) before
# --write; afterwards commit tests/baselines/ and figures/ with a message that says why the
# figures changed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

write=0
if [ "${1:-}" = "--write" ]; then write=1; shift; fi
case "${1:-}" in -*) echo "usage: bash scripts/update-baselines.sh [--write [NAME...]]" >&2; exit 2 ;; esac
chosen=("$@")

cmake --build build --target loci loci_figure_digest >/dev/null
loci=build/loci digest=build/tests/loci_figure_digest
baselines=tests/baselines list=tests/baselines/digests.txt
unset DISPLAY

out=$(mktemp -d /tmp/loci-baselines.XXXXXX)
mkdir -p "$out/referee"
referee=()
for scene in tests/data/scenes/referee/*.toml; do
  [ "$(basename "$scene")" = large.toml ] || referee+=("$scene")
done
render() {  # loci's notes and warnings to render.log; its summary line here
  "$loci" render "$@" -j 2 2>>"$out/render.log" || { cat "$out/render.log" >&2; exit 1; }
  tail -n 1 "$out/render.log"
}
render scenes/*.toml -o "$out"
render "${referee[@]}" -o "$out/referee"

# NAME: fig02 or referee/six_panels, as digests.txt names them.
names=()
for scene in scenes/*.toml; do names+=("$(basename "$scene" .toml)"); done
for scene in "${referee[@]}"; do names+=("referee/$(basename "$scene" .toml)"); done
for name in "${chosen[@]}"; do
  [ -f "$out/$name.png" ] || { echo "update-baselines: no scene $name" >&2; exit 2; }
done

old_digest() { awk -v n="$1" '$2 == n { print $1 }' "$list" 2>/dev/null || true; }
printf '%-34s %-8s %s\n' NAME DIGEST "LOCAL CHANGE (loci compare, threshold 0.02)"
new_list=$(mktemp)
for name in "${names[@]}"; do
  new=$("$digest" "$out/$name.png" | cut -d' ' -f1)
  old=$(old_digest "$name")
  state=same
  [ "$new" = "$old" ] || state=changed
  if [ -f "$baselines/$name.png" ]; then
    report=$("$loci" compare "$out/$name.png" "$baselines/$name.png" --diff "$out/$name.diff.png" \
             | sed -e 's/.*: local change \([0-9.]*\).*(\([0-9.]* %\)).*/\1, \2 of the pixels changed/' \
                   -e 's/.*sizes differ/sizes differ/') || true
  else
    report="no baseline yet"
  fi
  printf '%-34s %-8s %s\n' "$name" "$state" "$report"
  take=0  # this render becomes the baseline
  if [ $write -eq 1 ]; then
    take=1
    if [ ${#chosen[@]} -gt 0 ]; then
      take=0
      for c in "${chosen[@]}"; do [ "$c" = "$name" ] && take=1; done
    fi
  fi
  if [ $take -eq 1 ]; then
    echo "$new  $name" >>"$new_list"
    cp "$out/$name.png" "$baselines/$name.png"
    case "$name" in referee/*) ;; *) cp "$out/$name.png" "figures/$name.png" ;; esac
  elif [ -n "$old" ]; then
    echo "$old  $name" >>"$new_list"
  fi
done

if [ $write -eq 1 ]; then
  { echo "# The digests of the image tests' renders (tests/README.md, \"Image tests and baselines\"):"
    echo "# SHA-256 of the pixels and the provenance but the version, by tests/image/figure_digest.cpp."
    echo "# Written by scripts/update-baselines.sh --write; do not edit by hand."
    cat "$new_list"; } >"$list"
  echo "update-baselines: baselines, $list and figures/ written; look at git diff --stat, commit with the reason"
else
  echo "update-baselines: nothing written; renders and difference pictures (NAME.diff.png) in $out"
fi
rm -f "$new_list"
