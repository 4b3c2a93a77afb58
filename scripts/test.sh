#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit + integration + format),
# then the same suite (less the GAN) under AddressSanitizer + UndefinedBehaviorSanitizer
# (scripts/sanitize.sh; CGANRRT_SKIP_SANITIZE=1 skips that part).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "${CGANRRT_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"
[[ ${CGANRRT_SKIP_SANITIZE:-0} == 1 ]] || "$root/scripts/sanitize.sh" "$@"
