#!/usr/bin/env bash
# The README's two commands, in one script, run from the repository root as root:
#   bash scripts/bootstrap.sh figures   install what is missing, build, render scenes/ into figures/
#   bash scripts/bootstrap.sh test      install what is missing, build, run the whole test suite,
#                                       then again built by clang with ASan + UBSan, with a 60 s
#                                       fuzz run of the file parsers among its tests
#                                       (CMakePresets.json)
# The install step installs only missing Debian packages and is silent when nothing is missing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

usage() { echo "usage: bash scripts/bootstrap.sh figures|test" >&2; exit 2; }
[ $# -eq 1 ] || usage
case "$1" in figures|test) ;; *) usage ;; esac

# Every Debian package the build, the figures and the tests need (README, "Dependencies").
packages=(
  cmake ninja-build g++ clang libclang-rt-14-dev
  libeigen3-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libssl-dev
  libvtk9-dev libosmesa6-dev fonts-dejavu-core libcairo2-dev zlib1g-dev
  libgtest-dev libbenchmark-dev qpdf poppler-utils libxml2-utils
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "bootstrap: missing Debian packages: ${missing[*]}; run as root to install them" >&2
    exit 1
  fi
  echo "bootstrap: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake --preset release >/dev/null
cmake --build --preset release

unset DISPLAY
case "$1" in
  figures)
    ./build/loci render scenes/*.toml -o figures -j 2
    ;;
  test)
    ctest --preset release -j 2
    # The same suite again, built by clang with AddressSanitizer and UndefinedBehaviorSanitizer,
    # and with it a bounded fuzz run of the scene, manipulator and path parsers (libFuzzer).
    cmake --preset asan >/dev/null
    cmake --build --preset asan
    ctest --preset asan -j 2
    ;;
esac
