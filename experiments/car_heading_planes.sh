#!/usr/bin/env bash
# The heading encoding chosen on validation, resumably (rerun it after any interruption; finished
# steps are skipped):
#   nohup experiments/car_heading_planes.sh > runs/car_heading_planes.log 2>&1 &
# 1. planes: experiments/configs/car_heading_planes.yaml (configs/car.yaml with the headings also
#    as cos/sin planes) trained on data/car_lattice into runs/car_heading_planes and calibrated on
#    data/car's validation split (experiments/car_model.sh's steps 1-3,
#    results/car_heading_planes/calibrate);
# 2. strokes: the same recipe without the planes, the bundled car model's first run
#    (runs/car_lattice), calibrated the same way (experiments/car_heading_strokes.sh,
#    results/car_heading_strokes/calibrate);
# then prints both chosen rows (threshold, connectivity, ...). Pause it while timing anything:
# pkill -STOP -f 'cganrrt-bin'.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
CAR_CONFIG=experiments/configs/car_heading_planes.yaml CAR_RUN=runs/car_heading_planes \
  CAR_RESULTS=results/car_heading_planes CAR_UNTIL=calibrate PORT=${PORT:-29660} \
  experiments/car_model.sh
experiments/car_heading_strokes.sh
for e in planes strokes; do
  echo "car_heading_planes: $e: $(grep -m1 '^| \*\*' "results/car_heading_$e/calibrate/calibrate.md")"
done
