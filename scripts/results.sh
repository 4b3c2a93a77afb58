#!/usr/bin/env bash
# Regenerates the measured results of docs/RESULTS.md with the bundled model (or $1):
#   scripts/results.sh [MODEL] [DATA]
# DATA defaults to data/paper and is generated (paper preset, ~6 min on 2 cores) when missing.
# Writes results/eval (connectivity test on the 500 + 500 test maps) and results/bench (Table I,
# 20 problems per family x 2 seeds; pass BENCH_PROBLEMS / BENCH_SEEDS to change), and copies the
# pictures to docs/images.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
model=${1:-$root/models/default/gen.pt}
data=${2:-$root/data/paper}
[[ -f $data/manifest.jsonl ]] || "$bin" datagen --config "$root/configs/datagen.yaml" --out "$data"
"$bin" eval --data "$data" --model "$model" --out "$root/results/eval"
"$bin" bench --data "$data" --model "$model" --out "$root/results/bench" \
  --problems "${BENCH_PROBLEMS:-20}" --seeds "${BENCH_SEEDS:-2}" --time-limit 3
cp "$root/results/eval/grid.png" "$root/docs/images/eval_grid.png"
cp "$root/results/bench/convergence.png" "$root/docs/images/convergence.png"
echo "results: results/eval/eval.md, results/bench/bench.md, docs/images/{eval_grid,convergence}.png"
