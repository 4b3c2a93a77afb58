#!/usr/bin/env bash
# The route fields chosen on validation, resumably (rerun it after any interruption; finished
# steps are skipped):
#   nohup experiments/car_route_fields.sh > runs/car_route_fields.log 2>&1 &
# 1. fields: experiments/configs/car_route_fields.yaml (configs/car.yaml with the start and goal
#    route fields as two more input channels) trained on data/car_lattice into
#    runs/car_route_fields and calibrated on data/car's validation split (experiments/car_model.sh's
#    steps 1-3, results/car_route_fields/calibrate);
# 2. the bundled car model to compare with: the same recipe on the first 1,000 of those maps
#    (FIELDS_MAPS=1000's pilot, which runs first), calibrated the same way;
# then renders both calibrations at their chosen thresholds into docs/lab/car_model.md ("The
# route fields on all 4,000 maps"); the run replaces the bundled model only if its validation
# connectivity leads by more than the noise.
# FIELDS_MAPS=N runs the comparison as a pilot on N training maps (data/car_lattice_N, its
# validation split N/20 maps), both arms trained alike: runs/car_{route_fields,strokes}_N,
# results/car_{route_fields,strokes}_N; FIELDS_MAPS=1000 renders "The route fields".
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
if [[ -n ${FIELDS_MAPS:-} ]]; then
  env "${pilot[@]}" CAR_RUN="runs/$strokes" CAR_RESULTS="results/$strokes" CAR_UNTIL=calibrate \
    PORT=${PORT:-29670} experiments/car_model.sh
  rows=("route fields=results/$fields/calibrate" "without them=results/$strokes/calibrate")
else
  rows=("route fields, 4,000 maps=results/$fields/calibrate"
    "route fields, 1,000 maps, bundled=results/car_route_fields_1000/calibrate")
fi
# Each calibration's maps at its chosen threshold, overall and by family.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
files=() keep=()
for row in "${rows[@]}"; do
  label=${row%%=*} dir=${row#*=}
  files+=("$label=$dir/maps.jsonl")
  keep+=("$("$python" -c 'import json, sys; print("threshold %.2f" % json.load(open(sys.argv[1]))["chosen"])' "$dir/calibrate.json") ($label)")
done
name=route_fields_${FIELDS_MAPS:-4000}
for by in none family; do
  "$python" scripts/report.py "${files[@]}" --rows "${keep[@]}" --by "$by" --out docs/results \
    --doc docs/lab/car_model.md --name "$name$([[ $by == family ]] && echo _family)"
done
