#!/usr/bin/env bash
# The car model's recipe (configs/car.yaml) trained on a car dataset with another truth than the
# RRT runs' overlay, and compared with the bundled car model on the same validation maps,
# resumably (rerun it after any interruption; finished steps are skipped):
#   nohup experiments/car_truth.sh TRUTH > runs/car_TRUTH.log 2>&1 &
# TRUTH is lattice (the car lattice's corridor, configs/datagen_car_lattice.yaml, the first run of
# the bundled car model) or union (5 RRT runs and the corridor,
# experiments/configs/datagen_car_union.yaml). Steps 1-3 of experiments/car_model.sh:
# 1. its training and validation splits (data/car_TRUTH), at nice 19 on 2 threads;
# 2. configs/car.yaml trained on it, 2 ranks x 1 thread at nice 19, into runs/car_TRUTH (its
#    epochs chosen by validation IoU against that truth);
# 3. its threshold calibrated on data/car's validation split, the bundled model's
#    (runs/car_TRUTH/calibrated.pt, results/car_TRUTH/calibrate/calibrate.md), so that the truths
#    are judged on the same maps, cars and area cap (1.5x the RRT truth's area); data/car's
#    validation and test splits are made first where missing;
# then 4. the dataset's own truth scored as a region on its validation split
#    (results/car_TRUTH/val_truth): the ceiling of a model trained on it.
# Pause it while timing anything: pkill -STOP -f 'cganrrt-bin' (-CONT goes on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
[[ $# -eq 1 && ($1 == lattice || $1 == union) ]] || {
  echo "usage: experiments/car_truth.sh lattice|union" >&2
  exit 2
}
data=data/car_$1 out=results/car_$1 config=experiments/configs/datagen_car_$1.yaml
[[ $1 == lattice ]] && config=configs/datagen_car_lattice.yaml
CAR_DATAGEN=$config CAR_DATA=$data CAR_RUN=runs/car_$1 \
  CAR_RESULTS=$out CAR_UNTIL=calibrate PORT=${PORT:-29640} experiments/car_model.sh
[[ -f $out/val_truth.done ]] || {
  source experiments/freeze_cganrrt.sh  # sets bin
  nice -n 19 "$bin" eval --data "$data" --splits val --guidance truth --grid 0 \
    --out "$out/val_truth"
  touch "$out/val_truth.done"
}
echo "car_truth: done; $out/calibrate/calibrate.md"
