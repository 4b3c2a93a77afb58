#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit + integration + format).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "${CGANRRT_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"
