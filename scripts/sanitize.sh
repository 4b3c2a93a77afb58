#!/usr/bin/env bash
# Builds everything but the GAN with AddressSanitizer + UndefinedBehaviorSanitizer (CMake preset
# "asan", build-asan/) and runs the test suite there; any sanitizer report fails the run. The GAN
# is left out because LibTorch is not built with the sanitizers (its own allocations would report).
#   scripts/sanitize.sh [ctest arguments...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root"
# Configured every time, so that an older build-asan/ takes the preset's current settings.
cmake --preset asan >build-asan.configure.log 2>&1 || { cat build-asan.configure.log >&2; exit 1; }
rm -f build-asan.configure.log
cmake --build --preset asan -j "$(nproc)"
ctest --preset asan -j "$(nproc)" "$@"
