#!/usr/bin/env bash
# The full run, end to end and resumable (rerun it after any interruption):
#   nohup experiments/full_run.sh > runs/full_run.log 2>&1 &
# 1. the 128 px paper-preset dataset it trains on (data/paper128_full; datagen keeps what an
#    earlier run wrote) and the 256 px one it is scored on (data/paper), when missing;
# 2. experiments/configs/full_winners.yaml as 2 ranks x 1 thread at nice 19 into runs/full_winners
#    (experiments/train_local.sh continues its checkpoint);
# 3. its threshold calibrated on the validation split, as the default model's was
#    (runs/full_winners/calibrated.pt and results/full_winners/calibrate.md; compare with
#    models/default/calibrate.md).
# It replaces models/default only if its calibrated connectivity is higher; that step is by hand.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
[[ -f data/paper128_full/done ]] || {
  nice -n 19 "$bin" datagen --config configs/datagen.yaml --size 128 --out data/paper128_full
  touch data/paper128_full/done
}
[[ -f data/paper/manifest.jsonl ]] ||
  nice -n 19 "$bin" datagen --config configs/datagen.yaml --out data/paper
[[ -f runs/full_winners/done ]] || {
  CGANRRT=$bin PORT=29610 experiments/train_local.sh experiments/configs/full_winners.yaml runs/full_winners
  touch runs/full_winners/done
}
mkdir -p results/full_winners
nice -n 19 "$bin" calibrate --model runs/full_winners/gen.pt --data data/paper \
  --out runs/full_winners/calibrated.pt --report results/full_winners
