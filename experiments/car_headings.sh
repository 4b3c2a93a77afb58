#!/usr/bin/env bash
# The heading output compared on validation, resumably (rerun it after any interruption; finished
# steps are skipped):
#   nohup experiments/car_headings.sh > runs/car_headings.log 2>&1 &
# experiments/car_model.sh's steps 1-4 for experiments/configs/car_headings.yaml: the bundled car
# model's 1,000 lattice maps with their heading targets (configs/datagen_car_lattice.yaml,
# data/car_headings), trained into runs/car_headings, calibrated on data/car's validation split
# with its own headings, then the connectivity test and the planning benchmark there with
# --region-headings own (the model's headings) and flow (the region's way to the goal, as the
# bundled model plans) (results/car_headings/val_headings_{own,flow}_*). The bundled model's own
# figures are results/car_learned/val_headings_flow_* and models/car/calibrate.md.
# Pause it while timing anything: pkill -STOP -f 'cganrrt-bin' (-CONT goes on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
CAR_CONFIG=experiments/configs/car_headings.yaml CAR_DATA=data/car_headings CAR_MAPS=1000 \
  CAR_RUN=runs/car_headings CAR_RESULTS=results/car_headings CAR_HEADINGS="own flow" \
  CAR_UNTIL=validation PORT=${PORT:-29680} experiments/car_model.sh
for table in results/car_headings/calibrate/calibrate.md models/car/calibrate.md; do
  echo "car_headings: $table: $(grep -m1 '^| \*\*' "$table")"
done
