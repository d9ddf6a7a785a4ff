#!/usr/bin/env bash
# Installs what soarsim needs from Debian 12 when it is missing (as root, with
# apt-get), or prints the one apt-get line to run; then configures build/ if it
# is not configured yet and builds it.
#
#   scripts/setup.sh [--build-dir DIR] [--cmake-option -DX=Y ...] [--results] [--bench]
#
# --results also installs what scripts/results.py needs (Debian's Python 3 with
# h5py, NumPy and Matplotlib); --bench what scripts/bench-compare.sh needs
# (Google Benchmark's compare.py and SciPy for its U test) and
# scripts/bench-windy-cost.sh needs (Valgrind's callgrind).
#
# Builds go through ccache, with the tree's root as its base folder, so that a
# second tree of the same sources (bench-compare.sh's build of another commit)
# compiles only the files that differ.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$root/build"
cmake_options=()
want_results=0
want_bench=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --cmake-option) cmake_options+=("$2"); shift 2 ;;
    --results) want_results=1; shift ;;
    --bench) want_bench=1; shift ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

# Build and test dependencies (models.md §6). OMPL's CMake config names Boost
# libraries that libompl-dev does not pull in, hence the three Boost packages.
packages=(
  g++ make cmake
  libeigen3-dev libsundials-dev libhdf5-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  libompl-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libopenmpi-dev openmpi-bin hdf5-tools python3 ccache
  # The Python module (python/) and its tests.
  pybind11-dev python3-dev python3-numpy python3-pytest
  # soarsim view's browser test and screenshot (headless Chromium, one font).
  chromium fonts-dejavu-core
)
if [[ $want_results -eq 1 ]]; then
  packages+=(python3 python3-h5py python3-numpy python3-matplotlib)
fi
if [[ $want_bench -eq 1 ]]; then
  packages+=(libbenchmark-tools python3-scipy valgrind)
fi

missing=()
for p in "${packages[@]}"; do
  if [[ "$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null)" != "ii " ]]; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -gt 0 ]]; then
  if [[ $(id -u) -eq 0 ]]; then
    echo "soarsim: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
  else
    echo "soarsim: missing Debian packages; install them with:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
fi

export CCACHE_BASEDIR="$root"
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    "${cmake_options[@]}" >&2
fi
cmake --build "$build_dir" -j "$(nproc)" >&2
