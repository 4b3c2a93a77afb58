#!/usr/bin/env bash
# The route fields chosen on validation, resumably (rerun it after any interruption; finished
# steps are skipped):
#   nohup experiments/car_route_fields.sh > runs/car_route_fields.log 2>&1 &
# 1. fields: experiments/configs/car_route_fields.yaml (configs/car.yaml with the start and goal
#    route fields as two more input channels) trained on data/car_lattice into
#    runs/car_route_fields and calibrated on data/car's validation split (experiments/car_model.sh's
#    steps 1-3, results/car_route_fields/calibrate);
# 2. the bundled car model to compare with: the same recipe on the first 1,000 of those maps
#    (FIELDS_MAPS=1000's pilot), calibrated the same way (models/car/calibrate.md);
# then prints both chosen rows (threshold, connectivity, ...); the run replaces the bundled model
# only if its validation connectivity is higher.
# FIELDS_MAPS=N runs the comparison as a pilot on N training maps (data/car_lattice_N, its
# validation split N/20 maps), both arms trained alike: runs/car_{route_fields,strokes}_N,
# results/car_{route_fields,strokes}_N.
# Pause it while timing anything: pkill -STOP -f 'cganrrt-bin'.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
fields=car_route_fields pilot=()
if [[ -n ${FIELDS_MAPS:-} ]]; then
  fields=car_route_fields_$FIELDS_MAPS strokes=car_strokes_$FIELDS_MAPS
  pilot=(CAR_MAPS="$FIELDS_MAPS" CAR_DATA="data/car_lattice_$FIELDS_MAPS")
fi
env "${pilot[@]}" CAR_CONFIG=experiments/configs/car_route_fields.yaml CAR_RUN="runs/$fields" \
  CAR_RESULTS="results/$fields" CAR_UNTIL=calibrate PORT=${PORT:-29670} experiments/car_model.sh
without=models/car/calibrate.md
if [[ -n ${FIELDS_MAPS:-} ]]; then
  env "${pilot[@]}" CAR_RUN="runs/$strokes" CAR_RESULTS="results/$strokes" CAR_UNTIL=calibrate \
    PORT=${PORT:-29670} experiments/car_model.sh
  without=results/$strokes/calibrate/calibrate.md
fi
for table in "results/$fields/calibrate/calibrate.md" "$without"; do
  echo "car_route_fields: $table: $(grep -m1 '^| \*\*' "$table")"
done
