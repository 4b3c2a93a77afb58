#!/usr/bin/env bash
# Builds `cganrrt train` against the CUDA LibTorch of a GPU machine's PyTorch and times
# configs/paper.yaml on the GPU; with time left it trains further and leaves gen.pt in $OUT.
#
#   scripts/gpu_check.sh pack [DIR]    here (Debian, apt): copy the headers and shared libraries the
#                                      build needs besides LibTorch into DIR (default .gpu) and
#                                      print their size
#   scripts/gpu_check.sh run [SECONDS] there: build, time ~300 training steps, train on until
#                                      SECONDS (default 540) are used, copy gen.pt and the log to
#                                      $OUT (or out/gpu)
#
# The GPU machine needs python3 with a CUDA PyTorch, cmake, a C++17 compiler, and OpenCV
# (core, imgproc, imgcodecs), yaml-cpp, spdlog, fmt, CLI11 and nlohmann-json: installed, or
# packed into .gpu/ by `pack` (they are then found through CMAKE_PREFIX_PATH and LD_LIBRARY_PATH).
#
# What was verified (2026-12-15): `pack` on this Debian 12 machine. `run` has NOT been run on a GPU
# (no GPU machine was lent to this task yet). A pack is 219 MB (144 files), because Debian's
# OpenCV imgcodecs pulls in GDAL, HDF5 and more. That is over the 64 MiB that may travel to this
# project's GPU machines, and those have no OpenCV for C++. On them `run` stops at the configure
# step and says so, until core's image I/O has a backend without OpenCV (docs/distributed.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-}

pack() {
  local dir=${1:-$root/.gpu}
  local L=/usr/lib/x86_64-linux-gnu
  rm -rf "$dir"
  mkdir -p "$dir/include" "$dir/lib"
  for h in opencv4 yaml-cpp spdlog fmt CLI nlohmann; do cp -r "/usr/include/$h" "$dir/include/"; done
  # CMake packages of the libraries, pointed at the packed prefix.
  for c in opencv4 yaml-cpp spdlog fmt CLI11 nlohmann_json; do
    [[ -d $L/cmake/$c ]] && cp -r "$L/cmake/$c" "$dir/lib/"
    [[ -d /usr/share/cmake/$c ]] && cp -r "/usr/share/cmake/$c" "$dir/lib/"
  done
  # The libraries and everything they load, less the C and C++ runtimes.
  for f in libopencv_core.so.406 libopencv_imgproc.so.406 libopencv_imgcodecs.so.406 \
           libyaml-cpp.so.0.7 libspdlog.so.1.10 libfmt.so.9; do
    echo "$L/$f"
    ldd "$L/$f" | awk '$3 ~ /^\// { print $3 }'
  done | sort -u | grep -v -E '/(libc|libm|libstdc\+\+|libgcc_s|ld-linux|libpthread|libdl|librt)\.' |
    xargs -I{} cp -L {} "$dir/lib/"
  local mb
  mb=$(du -sm "$dir" | cut -f1)
  echo "gpu_check pack: $dir holds $(ls "$dir/lib" | wc -l) files, $mb MB"
  if (( mb > 60 )); then
    echo "gpu_check pack: over the 64 MiB a device call may carry; the build needs OpenCV's closure" >&2
    return 1
  fi
}

run() {
  local budget=${1:-540}
  local out=${OUT:-$root/out/gpu}
  local start=$SECONDS
  mkdir -p "$out"
  exec > >(tee "$out/gpu_check.log") 2>&1
  nvidia-smi --query-gpu=name,memory.total --format=csv,noheader || { echo "gpu_check: no GPU (nvidia-smi failed)"; exit 1; }
  local torch_prefix
  torch_prefix=$(python3 -c "import torch; assert torch.cuda.is_available(); print(torch.utils.cmake_prefix_path)") ||
    { echo "gpu_check: python3 has no CUDA PyTorch"; exit 1; }
  local abi
  abi=$(python3 -c "import torch; print(int(torch._C._GLIBCXX_USE_CXX11_ABI))")
  [[ $abi == 1 ]] || { echo "gpu_check: this PyTorch uses the old C++ ABI; Debian's C++ libraries cannot link with it"; exit 1; }
  local prefix=$torch_prefix
  if [[ -d $root/.gpu/lib ]]; then
    prefix="$root/.gpu;$root/.gpu/lib;$torch_prefix"
    export LD_LIBRARY_PATH=$root/.gpu/lib:${LD_LIBRARY_PATH:-}
  fi
  local build=$root/build-gpu
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
        -DCGANRRT_WITH_OMPL=OFF -DCGANRRT_WITH_PYTHON=OFF -DCGANRRT_BUILD_TESTS=OFF \
        >"$out/configure.log" 2>&1 ||
    { grep -E "Could not find|not found|Error" "$out/configure.log" | head -5; echo "gpu_check: configure failed (above; full log $out/configure.log)"; exit 1; }
  cmake --build "$build" --target cganrrt -j "$(nproc)" >"$out/build.log" 2>&1 ||
    { tail -20 "$out/build.log"; echo "gpu_check: build failed"; exit 1; }
  local bin=$build/apps/cganrrt/cganrrt
  echo "gpu_check: built in $((SECONDS - start)) s"
  # A small paper-preset dataset on all cores.
  local data=/tmp/cganrrt-gpu-data
  sed -e 's/maps: 12000/maps: 1200/' -e 's/maps: 500/maps: 50/' "$root/configs/datagen.yaml" >/tmp/gpu_datagen.yaml
  "$bin" datagen --config /tmp/gpu_datagen.yaml --out "$data" --threads "$(nproc)" >"$out/datagen.log" 2>&1
  # ~300 steps of configs/paper.yaml (batch 1): one epoch of 300 maps, timed.
  sed -e 's/^  epochs: .*/  epochs: 1/' -e 's/^  epochs_decay: .*/  epochs_decay: 0/' "$root/configs/paper.yaml" >/tmp/gpu_time.yaml
  echo "  max_train_samples: 300" >>/tmp/gpu_time.yaml
  "$bin" train --config /tmp/gpu_time.yaml --data "$data" --out /tmp/gpu-time --device cuda >"$out/time.log" 2>&1 ||
    { tail -5 "$out/time.log"; echo "gpu_check: training on cuda failed"; exit 1; }
  echo "gpu_check: configs/paper.yaml on $(nvidia-smi --query-gpu=name --format=csv,noheader): $(tail -1 /tmp/gpu-time/losses.csv | cut -d, -f9) samples/s (300 steps, batch 1)"
  # Train on with the time left, checkpointing every minute, and bring gen.pt back.
  local left=$((budget - (SECONDS - start) - 30))
  if (( left > 60 )); then
    sed -e 's/^  epochs_decay: .*/  epochs_decay: 0/' "$root/configs/paper.yaml" >/tmp/gpu_train.yaml
    timeout --signal=INT "$left" "$bin" train --config /tmp/gpu_train.yaml --data "$data" \
      --out /tmp/gpu-train --device cuda --checkpoint-minutes 1 >"$out/train.log" 2>&1 || true
    [[ -f /tmp/gpu-train/gen.pt ]] && cp /tmp/gpu-train/gen.pt /tmp/gpu-train/losses.csv "$out/"
    echo "gpu_check: trained $(($(wc -l </tmp/gpu-train/losses.csv 2>/dev/null || echo 1) - 1)) epochs further; gen.pt in $out if one finished"
  fi
}

case $mode in
  pack) shift; pack "$@" ;;
  run) shift; run "$@" ;;
  *) echo "usage: scripts/gpu_check.sh pack [DIR] | run [SECONDS]" >&2; exit 2 ;;
esac
