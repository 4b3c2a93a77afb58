#!/usr/bin/env bash
# The car model, end to end and resumable (rerun it after any interruption):
#   nohup experiments/car_model.sh > runs/car_model.log 2>&1 &
# 1. the car dataset of configs/datagen_car.yaml (data/car; datagen keeps what an earlier run
#    wrote), at nice 19 on 2 threads;
# 2. configs/car.yaml as 2 ranks x 1 thread at nice 19 into runs/car
#    (experiments/train_local.sh continues its checkpoint).
# Pause it while timing anything: pkill -STOP -f 'cganrrt-bin' (-CONT goes on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
mkdir -p runs
[[ -f data/car/done ]] || {
  nice -n 19 "$bin" datagen --config configs/datagen_car.yaml --out data/car --threads 2
  touch data/car/done
}
[[ -f runs/car/done ]] || {
  CGANRRT=$bin PORT=29620 experiments/train_local.sh configs/car.yaml runs/car
  touch runs/car/done
}
