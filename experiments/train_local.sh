#!/usr/bin/env bash
# Trains CONFIG into OUT as RANKS data-parallel processes on this machine (127.0.0.1, Gloo, one
# thread each unless the config says otherwise) at nice 19, continuing OUT's checkpoint when it
# has one, with a checkpoint every 5 minutes; further arguments go to every rank's
# `cganrrt train`. Rank R logs to OUT.rankR.log. Exits non-zero when a rank fails.
#   [RANKS=2] [PORT=29500] experiments/train_local.sh CONFIG OUT [ARGS...]
# It runs a copy of build/'s cganrrt and its libraries (experiments/freeze_cganrrt.sh), or CGANRRT
# with LD_LIBRARY_PATH set by the caller. Pause it for timing runs with:
#   pkill -STOP -f 'train --config CONFIG'  (-CONT goes on).
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: experiments/train_local.sh CONFIG OUT [ARGS...]" >&2; exit 2; }
config=$1 out=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
[[ -f $config ]] || { echo "train_local: no such config $config" >&2; exit 2; }
if [[ -n ${CGANRRT:-} ]]; then
  bin=$CGANRRT
else
  source "$root/experiments/freeze_cganrrt.sh"  # sets bin
fi
ranks=${RANKS:-2}
resume=()
[[ -f $out/checkpoint.pt ]] && resume=(--resume)
mkdir -p "$(dirname "$out")"
pids=()
for ((r = 0; r < ranks; r++)); do
  RANK=$r WORLD_SIZE=$ranks MASTER_ADDR=127.0.0.1 MASTER_PORT=${PORT:-29500} nice -n 19 \
    "$bin" train --config "$config" --out "$out" --checkpoint-minutes 5 "${resume[@]}" "$@" \
    >>"$out.rank$r.log" 2>&1 &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
exit "$status"
