#!/usr/bin/env bash
# Data-parallel training throughput on this machine, side by side, measured into records and
# rendered into docs/distributed.md:
#   experiments/bench_distributed.sh [DATA]     (default: data/paper)
# configs/cpu.yaml's model and batch, one epoch of N training maps (N = 96, 192, 384), as
#   1 process x 2 threads   and   2 ranks x 1 thread (127.0.0.1, Gloo),
# each `cganrrt train --records`: the wall time a sample and, for the ranks, rank 0's time in the
# gradient all-reduce (waiting for the other rank and the transfer apart); and the gradients a
# step of configs/paper.yaml (2 ranks, 4 maps). Records in results/distributed/; a step whose
# records exist is kept (FORCE=1 measures again). Keep the machine otherwise idle.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
data=${1:-$root/data/paper}
res=$root/results/distributed
work=$(mktemp -d /tmp/cganrrt-bench-dist.XXXXXX)
trap 'rm -rf "$work"' EXIT
[[ -f $data/manifest.jsonl ]] || { echo "bench_distributed: no dataset at $data (cganrrt datagen --config configs/datagen.yaml --out $data)" >&2; exit 1; }
mkdir -p "$res"

config() {  # config BASE THREADS SAMPLES > yaml: BASE, one epoch of SAMPLES maps, no validation
  grep -v -e '^  threads:' -e '^  epochs:' -e '^  epochs_decay:' -e '^  val_samples:' \
    "$root/configs/$1.yaml"  # train: is the last section
  printf '  threads: %s\n  epochs: 1\n  epochs_decay: 0\n  val_samples: 0\n  max_train_samples: %s\n' \
    "$2" "$3"
}
stale() { [[ ! -s $res/$1.jsonl || ${FORCE:-0} == 1 ]]; }  # stale NAME: to measure (again)
one() {  # one NAME BASE SAMPLES: 1 process x 2 threads
  stale "$1" || return 0
  config "$2" 2 "$3" >"$work/$1.yaml"
  "$bin" train --config "$work/$1.yaml" --data "$data" --out "$work/$1" \
    --records "$res/$1.jsonl" >"$res/$1.log" 2>&1
}
two() {  # two NAME BASE SAMPLES PORT: 2 ranks x 1 thread; rank 0 writes the record
  stale "$1" || return 0
  config "$2" 1 "$3" >"$work/$1.yaml"
  for r in 0 1; do
    RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$4 OPENBLAS_NUM_THREADS=1 \
      "$bin" train --config "$work/$1.yaml" --data "$data" --out "$work/$1" \
      --records "$res/$1.jsonl" >"$res/$1.rank$r.log" 2>&1 &
  done
  wait
}
port=29811
for n in 96 192 384; do
  one "one_$n" cpu "$n"
  two "two_$n" cpu "$n" "$port"
  port=$((port + 1))
done
two two_paper paper 4 "$port"

python=/usr/bin/python3
[[ -x $python ]] || python=python3
report() {
  "$python" "$root/scripts/report.py" --out "$root/docs/results" --doc "$root/docs/distributed.md" \
    --by none "$@"
}
report --name distributed "1 process x 2 threads=$res/one_192.jsonl" \
  "2 ranks x 1 thread=$res/two_192.jsonl" "configs/paper.yaml, 2 ranks=$res/two_paper.jsonl"
report --name distributed_maps "96 maps=$res/two_96.jsonl" "192 maps=$res/two_192.jsonl" \
  "384 maps=$res/two_384.jsonl" "96 maps, 1 process=$res/one_96.jsonl" \
  "192 maps, 1 process=$res/one_192.jsonl" "384 maps, 1 process=$res/one_384.jsonl"
