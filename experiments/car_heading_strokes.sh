#!/usr/bin/env bash
# The car model's recipe without extra inputs (the headings as strokes in the image, the bundled
# car model's encoding), calibrated on data/car's validation split: the run the car input
# experiments compare against, resumably (a finished calibration is skipped):
#   experiments/car_heading_strokes.sh
# It trains runs/car_lattice first when missing (experiments/car_truth.sh lattice) and writes
# results/car_heading_strokes/calibrate. Pause it while timing anything: pkill -STOP -f 'cganrrt-bin'.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
strokes=results/car_heading_strokes
[[ -f $strokes/calibrate.done ]] && exit 0
[[ -f runs/car_lattice/gen.pt ]] || experiments/car_truth.sh lattice
source experiments/freeze_cganrrt.sh  # sets bin
mkdir -p "$strokes"
nice -n 19 "$bin" calibrate --model runs/car_lattice/gen.pt --data data/car --split val \
  --out "$strokes/calibrated.pt" --report "$strokes/calibrate"
touch "$strokes/calibrate.done"
