#!/usr/bin/env bash
# How much of the paper's 50-run truth the car preset's 20 runs draw: N validation-split maps of
# configs/datagen_car.yaml (40 unless set; not data/car's own, since the other splits are left
# out and the sample indices shift) made twice, with 20 and with 50 RRT runs. The runs are seeded
# per run index, so the 20 are the first 20 of the 50, on the same maps, starts and goals. Prints the share of the 50-run green that the 20-run green covers, and
# the area ratio, over the maps.
#   experiments/car_truth_runs.sh [N] [OUT]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-40}
out=${2:-$root/runs/car_truth_runs}
source "$root/experiments/freeze_cganrrt.sh"  # sets bin
mkdir -p "$out"
for runs in 20 50; do
  # Only the validation split: the training split at 0 maps, the test splits left out.
  sed -e "s/rrt_runs: 20/rrt_runs: $runs/" \
      -e "/^  train:/,/^  val:/ s/maps: 4000/maps: 0/" \
      -e "/^  val:/,/^  test_seen:/ s/maps: 200/maps: $n/" \
      -e "/^  test_seen:/,/^  test_unseen:/ s/maps: 200/maps: 0/" \
      -e "/^  test_unseen:/,/^problem:/ s/maps: 200/maps: 0/" \
      "$root/configs/datagen_car.yaml" >"$out/datagen_$runs.yaml"
  nice -n 19 "$bin" datagen --config "$out/datagen_$runs.yaml" --out "$out/runs$runs" --threads 2
done
# Debian's python3 has numpy and PIL (python3-numpy, python3-pil); a python3 of its own may not.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
"$python" - "$out/runs20" "$out/runs50" <<'PY'
import sys
from pathlib import Path

import numpy as np
from PIL import Image


def green(path):
    a = np.asarray(Image.open(path).convert("RGB"))
    t = a[:, a.shape[1] // 2:]
    return (t[..., 0] == 0) & (t[..., 1] == 255) & (t[..., 2] == 0)


covered, total, area20 = 0, 0, 0
maps = sorted(Path(sys.argv[2], "val").glob("*.png"))
for p in maps:
    g50, g20 = green(p), green(Path(sys.argv[1], "val", p.name))
    covered += int((g20 & g50).sum())
    total += int(g50.sum())
    area20 += int(g20.sum())
print(f"{len(maps)} validation maps: the 20-run truth covers {covered / total:.1%} of the 50-run "
      f"truth's green pixels, with {area20 / total:.2f}x its area")
PY
