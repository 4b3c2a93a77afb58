#!/usr/bin/env bash
# The route fields chosen on validation, resumably (rerun it after any interruption; finished
# steps are skipped):
#   nohup experiments/car_route_fields.sh > runs/car_route_fields.log 2>&1 &
# 1. fields: experiments/configs/car_route_fields.yaml (configs/car.yaml with the start and goal
#    route fields as two more input channels) trained on data/car_lattice into
#    runs/car_route_fields and calibrated on data/car's validation split (experiments/car_model.sh's
#    steps 1-3, results/car_route_fields/calibrate);
# 2. without them: the same recipe's run without the fields, calibrated the same way
#    (experiments/car_heading_strokes.sh, results/car_heading_strokes/calibrate);
# then prints both chosen rows (threshold, connectivity, ...). Pause it while timing anything:
# pkill -STOP -f 'cganrrt-bin'.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
CAR_CONFIG=experiments/configs/car_route_fields.yaml CAR_RUN=runs/car_route_fields \
  CAR_RESULTS=results/car_route_fields CAR_UNTIL=calibrate PORT=${PORT:-29670} \
  experiments/car_model.sh
experiments/car_heading_strokes.sh
for e in results/car_route_fields results/car_heading_strokes; do
  echo "car_route_fields: $e: $(grep -m1 '^| \*\*' "$e/calibrate/calibrate.md")"
done
