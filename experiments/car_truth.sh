#!/usr/bin/env bash
# The car model's recipe (configs/car.yaml) trained on a car dataset with another truth than the
# RRT runs' overlay, and compared with the bundled car model on the same validation maps,
# resumably (rerun it after any interruption; finished steps are skipped):
#   nohup experiments/car_truth.sh TRUTH > runs/car_TRUTH.log 2>&1 &
# TRUTH is lattice (the car lattice's corridor) or union (5 RRT runs and the corridor), the
# dataset experiments/configs/datagen_car_TRUTH.yaml.
# 1. its training and validation splits (data/car_TRUTH), at nice 19 on 2 threads;
# 2. configs/car.yaml trained on it, 2 ranks x 1 thread at nice 19, into runs/car_TRUTH (its
#    epochs chosen by validation IoU against that truth);
# 3. its threshold calibrated on data/car's validation split, the bundled model's
#    (runs/car_TRUTH/calibrated.pt, results/car_TRUTH/calibrate/calibrate.md), so that the truths
#    are judged on the same maps, cars and area cap (1.5x the RRT truth's area); data/car's
#    validation and test splits are made first where missing, as experiments/car_model.sh does;
# 4. the dataset's own truth scored as a region on its validation split
#    (results/car_TRUTH/val_truth): the ceiling of a model trained on it.
# Pause it while timing anything: pkill -STOP -f 'cganrrt-bin' (-CONT goes on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
[[ $# -eq 1 && ($1 == lattice || $1 == union) ]] || {
  echo "usage: experiments/car_truth.sh lattice|union" >&2
  exit 2
}
data=data/car_$1 run=runs/car_$1 out=results/car_$1
mkdir -p runs "$out"
[[ -f $data/done ]] || {
  nice -n 19 "$bin" datagen --config experiments/configs/datagen_car_$1.yaml --out "$data" \
    --splits train,val --threads 2
  touch "$data/done"
}
[[ -f $run/done ]] || {
  CGANRRT=$bin PORT=${PORT:-29640} experiments/train_local.sh configs/car.yaml "$run" --data "$data"
  touch "$run/done"
}
[[ -f data/car/eval_splits.done || -f data/car/done ]] || {
  nice -n 19 "$bin" datagen --config configs/datagen_car.yaml --out data/car \
    --splits val,test_seen,test_unseen --threads 2
  touch data/car/eval_splits.done
}
[[ -f $out/calibrate.done ]] || {
  nice -n 19 "$bin" calibrate --model "$run/gen.pt" --data data/car --split val \
    --out "$run/calibrated.pt" --report "$out/calibrate"
  touch "$out/calibrate.done"
}
[[ -f $out/val_truth.done ]] || {
  nice -n 19 "$bin" eval --data "$data" --splits val --guidance truth --grid 0 \
    --out "$out/val_truth"
  touch "$out/val_truth.done"
}
echo "car_truth: done; $out/calibrate/calibrate.md against models/car/calibrate_flow.md"
