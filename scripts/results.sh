#!/usr/bin/env bash
# Measures the point robot's results and renders them into docs/RESULTS.md:
#   scripts/results.sh [MODEL] [DATA]
# MODEL defaults to the bundled models/default/gen.pt; DATA to data/paper, generated with the
# paper preset (configs/datagen.yaml, ~6 min on 2 cores) when missing. Writes records under
# results/ (docs/records.md):
#   eval_{default,mirrored8,paper,corridor}/maps.jsonl   the connectivity test on the 500 + 500
#       test maps: the model, the model with 8 mirrored samples merged, the paper-faithful model
#       (models/paper_cpu), the classical corridor
#   bench/records.jsonl      Table I: BENCH_PROBLEMS (100) problems per family x BENCH_SEEDS (2)
#   ompl/records.jsonl       OMPL's planners on the first OMPL_PROBLEMS (20) of those, 1 s
#   bench1024, ompl1024      the same maps scaled x4 (SCALE_PROBLEMS 10, SCALE_OMPL_PROBLEMS 3)
# A step whose records exist is kept (FORCE=1 measures again), so a stopped run resumes. Then
# scripts/report.py fills the page's markers and writes the plots to docs/results/. Timings need
# an otherwise idle machine: about 35 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
ompl=$root/build/apps/bench_ompl/cganrrt-bench-ompl
model=${1:-$root/models/default/gen.pt}
data=${2:-$root/data/paper}
res=$root/results
seeds=${BENCH_SEEDS:-2}
mkdir -p "$res"
[[ -f $data/manifest.jsonl ]] || "$bin" datagen --config "$root/configs/datagen.yaml" --out "$data"
# step OUTPUT COMMAND...: runs COMMAND unless OUTPUT exists.
step() {
  local out=$1
  shift
  [[ -s $out && ${FORCE:-0} != 1 ]] && return 0
  mkdir -p "$(dirname "$out")"
  "$@"
}
step "$res/eval_default/maps.jsonl" "$bin" eval --data "$data" --model "$model" \
  --out "$res/eval_default"
step "$res/eval_mirrored8/maps.jsonl" "$bin" eval --data "$data" --model "$model" --samples 8 \
  --mirrored-samples --grid 0 --out "$res/eval_mirrored8"
step "$res/eval_paper/maps.jsonl" "$bin" eval --data "$data" \
  --model "$root/models/paper_cpu/gen.pt" --grid 0 --out "$res/eval_paper"
step "$res/eval_corridor/maps.jsonl" "$bin" eval --data "$data" --guidance corridor --grid 0 \
  --out "$res/eval_corridor"
step "$res/bench/records.jsonl" "$bin" bench --data "$data" --model "$model" \
  --problems "${BENCH_PROBLEMS:-100}" --seeds "$seeds" --time-limit 3 --out "$res/bench"
step "$res/bench1024/records.jsonl" "$bin" bench --data "$data" --model "$model" --scale 4 \
  --problems "${SCALE_PROBLEMS:-10}" --seeds "$seeds" --time-limit 10 --out "$res/bench1024"
if [[ -x $ompl ]]; then
  step "$res/ompl/records.jsonl" "$ompl" --data "$data" --problems "${OMPL_PROBLEMS:-20}" \
    --seeds "$seeds" --seconds 1 --records "$res/ompl/records.jsonl"
  step "$res/ompl1024/records.jsonl" "$ompl" --data "$data" --scale 4 \
    --problems "${SCALE_OMPL_PROBLEMS:-3}" --seeds "$seeds" --seconds 5 \
    --planners "cganrrt RRT*,r-disc),BIT*" --model "$model" --records "$res/ompl1024/records.jsonl"
fi
cp "$res/eval_default/grid.png" "$root/docs/images/eval_grid.png"
# Debian's python3 has matplotlib (python3-matplotlib); a python3 of its own may not.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
report() { "$python" "$root/scripts/report.py" --out "$root/docs/results" --doc "$root/docs/RESULTS.md" "$@"; }
evals=("default model=$res/eval_default/maps.jsonl"
  "8 mirrored samples=$res/eval_mirrored8/maps.jsonl"
  "paper model=$res/eval_paper/maps.jsonl" "classical corridor=$res/eval_corridor/maps.jsonl")
report "${evals[@]}" --name connectivity --by split
report "${evals[@]}" --name connectivity_families --by family
report "$res/bench/records.jsonl" --name table1 --by family --within 0.01
report "$res/bench1024/records.jsonl" --name table1_1024 --by family --within 0.01
if [[ -s $res/ompl/records.jsonl ]]; then
  report "$res/ompl/records.jsonl" --name ompl --by family --within 0.01
  report "$res/ompl1024/records.jsonl" --name ompl_1024 --by family --within 0.01
fi
