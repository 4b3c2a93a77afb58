#!/usr/bin/env bash
# configs/experiments/full_b_continue.yaml end to end and resumable (rerun it after any
# interruption):
#   nohup scripts/full_b_continue.sh > runs/full_b_continue.log 2>&1 &
# 1. 6 more epochs from runs/full_b's weights into runs/full_b2 (2 ranks x 1 thread at nice 19;
#    --init on the first start only, scripts/train_local.sh continues the checkpoint after that);
# 2. its threshold calibrated on the validation split of data/paper, as the default model's was:
#    runs/full_b2/calibrated.pt and results/full_b2/calibrate.md, to compare with
#    models/default/calibrate.md. Shipping it is by hand.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source scripts/freeze_cganrrt.sh  # sets bin
[[ -f runs/full_b/checkpoint.pt ]] || {
  echo "full_b_continue: runs/full_b/checkpoint.pt is missing; train it first:" \
    "scripts/train_local.sh configs/experiments/full_b.yaml runs/full_b" >&2
  exit 1
}
init=()
[[ -f runs/full_b2/checkpoint.pt ]] || init=(--init runs/full_b/checkpoint.pt)
[[ -f runs/full_b2/done ]] || {
  CGANRRT=$bin PORT=29611 scripts/train_local.sh configs/experiments/full_b_continue.yaml \
    runs/full_b2 "${init[@]}"
  touch runs/full_b2/done
}
mkdir -p results/full_b2
nice -n 19 "$bin" calibrate --model runs/full_b2/gen.pt --data data/paper \
  --out runs/full_b2/calibrated.pt --report results/full_b2
