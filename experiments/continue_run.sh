#!/usr/bin/env bash
# Trains CONFIG into OUT from the weights of the checkpoint INIT (a run's checkpoint.pt or
# best.pt; a fresh optimiser and schedule), then calibrates OUT's threshold on the validation split
# of CALIBRATE_DATA (data/paper unless set) as the default model's was (OUT/calibrated.pt,
# results/NAME/calibrate.md with NAME OUT's last component). Resumable: rerun it after any
# interruption (--init on the first start only; experiments/train_local.sh continues OUT's
# checkpoint after that). Further arguments go to `cganrrt train` (--data DIR trains on another
# dataset than the config's). Shipping is by hand.
#   [PORT=29612] [CALIBRATE_DATA=DIR] nohup experiments/continue_run.sh CONFIG INIT OUT [ARGS...] \
#     > OUT.log 2>&1 &
set -euo pipefail
[[ $# -ge 3 ]] || {
  echo "usage: experiments/continue_run.sh CONFIG INIT OUT [ARGS...]" >&2
  exit 2
}
config=$1 parent=$2 out=$3
shift 3
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
[[ -f $parent ]] || { echo "continue_run: $parent is missing; train that run first" >&2; exit 1; }
source experiments/freeze_cganrrt.sh  # sets bin
init=()
[[ -f $out/checkpoint.pt ]] || init=(--init "$parent")
[[ -f $out/done ]] || {
  CGANRRT=$bin PORT=${PORT:-29612} experiments/train_local.sh "$config" "$out" "${init[@]}" "$@"
  touch "$out/done"
}
name=$(basename "$out")
mkdir -p "results/$name"
nice -n 19 "$bin" calibrate --model "$out/gen.pt" --data "${CALIBRATE_DATA:-data/paper}" \
  --out "$out/calibrated.pt" --report "results/$name"
