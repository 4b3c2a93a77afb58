#!/usr/bin/env bash
# Configures and builds cganrrt into build/ (Release, Ninja, ccache). Extra arguments go to CMake,
# e.g. scripts/build.sh -DTorch_DIR=/opt/libtorch/share/cmake/Torch
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CGANRRT_BUILD_DIR:-$root/build}
mkdir -p "$build"
if [[ ! -f $build/CMakeCache.txt || $# -gt 0 ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >"$build/configure.log" 2>&1 || {
    cat "$build/configure.log" >&2
    echo "build: cmake configure failed (log above)" >&2
    exit 1
  }
fi
cmake --build "$build" -j "$(nproc)"
