#!/usr/bin/env bash
# Installs every Debian package cganrrt needs. Idempotent and quiet: does nothing when all are present.
# Usage: scripts/setup.sh [--fuzz]   (--fuzz adds clang and libFuzzer for scripts/fuzz.sh;
# CGANRRT_SKIP_SETUP=1 skips it entirely)
set -euo pipefail

[[ ${CGANRRT_SKIP_SETUP:-0} == 1 ]] && exit 0

packages=(
  build-essential cmake ninja-build ccache pkg-config clang-format
  libopencv-dev libpng-dev libeigen3-dev libcli11-dev libspdlog-dev libyaml-cpp-dev
  nlohmann-json3-dev libnanoflann-dev libgtest-dev
  libompl-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libtorch-dev libopenblas0-pthread python3-torch libgloo-dev
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-numpy python3-matplotlib
)
[[ ${1:-} == --fuzz ]] && packages+=(clang libclang-rt-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: error: not root and sudo is missing; install as root: apt-get install ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
log=$(mktemp /tmp/cganrrt-setup.XXXXXX.log)
export DEBIAN_FRONTEND=noninteractive
if ! { $sudo apt-get update -qq && $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  echo "setup: error: apt-get failed; the last lines of $log:" >&2
  tail -n 15 "$log" >&2
  echo "setup: fix the package source (apt-get update) or install these by hand: ${missing[*]}" >&2
  exit 1
fi
rm -f "$log"
echo "setup: done"
