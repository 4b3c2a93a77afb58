#!/usr/bin/env bash
# Data-parallel training throughput on this machine, side by side in one run: configs/cpu.yaml's
# model and batch on SAMPLES training maps of DATA, one epoch, as
#   1 process x 2 threads   and   2 ranks x 1 thread (127.0.0.1, Gloo)
# and the share of the 2-rank step time spent in the gradient all-reduce.
#   experiments/bench_distributed.sh [DATA] [SAMPLES]     (defaults: data/paper, 96)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
data=${1:-$root/data/paper}
samples=${2:-96}
work=$(mktemp -d /tmp/cganrrt-bench-dist.XXXXXX)
trap 'rm -rf "$work"' EXIT
[[ -f $data/manifest.jsonl ]] || { echo "bench_distributed: no dataset at $data (cganrrt datagen --config configs/datagen.yaml --out $data)" >&2; exit 1; }

config() {  # config THREADS > yaml: cpu.yaml, one epoch of $samples maps, no validation
  sed -e "s/^  threads: .*/  threads: $1/" -e 's/^  epochs: .*/  epochs: 1/' \
      -e 's/^  epochs_decay: .*/  epochs_decay: 0/' -e 's/^  val_samples: .*/  val_samples: 0/' \
      "$root/configs/cpu.yaml"
  echo "  max_train_samples: $samples"
}
rate() { tail -1 "$1/losses.csv" | cut -d, -f9 | awk '{ printf "%.1f", $1 }'; }

config 2 >"$work/one.yaml"
config 1 >"$work/two.yaml"
"$bin" train --config "$work/one.yaml" --data "$data" --out "$work/one" >"$work/one.log" 2>&1
for r in 0 1; do
  RANK=$r WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=29811 OPENBLAS_NUM_THREADS=1 \
    "$bin" train --config "$work/two.yaml" --data "$data" --out "$work/two" >"$work/two.$r.log" 2>&1 &
done
wait
one=$(rate "$work/one")
two=$(rate "$work/two")
comm=$(sed -n 's/.*; \([0-9.]*\) s of \([0-9.]*\) s in training steps were collectives (\([0-9.]*\)%: \([0-9.]*\)% waiting for the slowest rank, \([0-9.]*\)% transfer).*/\1 \2 \3 \4 \5/p' "$work/two.0.log")
mb=$(sed -n 's/.*all-reduced \([0-9.]*\) MB of gradients per step.*/\1/p' "$work/two.0.log")
echo "# configs/cpu.yaml (ngf 16, batch 4 per rank), $samples training maps, one epoch, $(nproc) cores"
echo "| setting | samples/s |"
echo "|---|---|"
echo "| 1 process x 2 threads | $one |"
echo "| 2 ranks x 1 thread (Gloo, loopback) | $two |"
echo
echo "2 ranks / 1 process: $(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.2fx", a / b }')"
read -r cs ts pct wait transfer <<<"$comm"
echo "gradient all-reduce per step and rank: $mb MB; rank 0 spent $cs s of $ts s of step time in collectives ($pct%)"
echo "  of which waiting for rank 1 to finish its backward pass: $wait%; the transfer itself: $transfer% (target <= 10%)"
