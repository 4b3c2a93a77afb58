#!/usr/bin/env bash
# Regenerates docs/RESULTS.md with the bundled default model (or $1):
#   scripts/results.sh [MODEL] [DATA]
# DATA defaults to data/paper and is generated (paper preset, ~6 min on 2 cores) when missing.
# Writes, under results/:
#   eval             the connectivity test on the 500 + 500 test maps (the defaults)
#   eval_corridor    the same for the classical corridor (guided::CorridorSource)
#   eval_paper       the same for the paper-faithful model (models/paper_cpu), and eval_paper_grow0
#                    with its region not grown
#   eval_grow0       the same with the paper's region, not grown
#   eval_samples4    4 dropout samples merged per prediction
#   eval_mirrored8   8 samples through the 8 symmetries of the square, merged
#   bench            Table I, BENCH_PROBLEMS problems per family (100) x BENCH_SEEDS seeds (2)
#   bench_mirrored4  the same with 4 mirrored samples merged per prediction
#   ompl             when the OMPL benchmark is built: OMPL's planners on the first OMPL_PROBLEMS
#                    (20) of those problems
#   bench1024        Table I on the same test maps scaled x4 to 1024x1024 (`bench --scale 4`),
#                    SCALE_PROBLEMS (10) problems per family, 10 s limit
#   ompl1024         OMPL's RRT* (r-disc), BIT* and BIT* + CGAN region on the first
#                    SCALE_OMPL_PROBLEMS (3) of those, 5 s limit
# then copies the eval grid to docs/images and writes docs/RESULTS.md and its matplotlib charts
# (scripts/results_doc.py).
# Timings need an otherwise idle machine.
# RESULTS_ONLY=ompl reruns only the OMPL benchmark and rewrites the page from the other sections'
# existing outputs; each section keeps the commit it was measured at (results/*/commit.txt).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
ompl=$root/build/apps/bench_ompl/cganrrt-bench-ompl
model=${1:-$root/models/default/gen.pt}
paper_model=$root/models/paper_cpu/gen.pt
data=${2:-$root/data/paper}
only=${RESULTS_ONLY:-}
[[ -z $only || $only == ompl ]] || { echo "RESULTS_ONLY must be empty or 'ompl', got '$only'" >&2; exit 2; }
mkdir -p "$root/results"
# The code the figures come from (a "+changes" suffix when the tree had uncommitted edits), read
# once before any run, so that edits made while the runs go on do not count.
code=$(git -C "$root" describe --always --dirty=+changes 2>/dev/null || echo unknown)
stamp() { echo "$code" >"$1/commit.txt"; }
[[ -f $data/manifest.jsonl ]] || "$bin" datagen --config "$root/configs/datagen.yaml" --out "$data"
if [[ -z $only ]]; then
  stamp "$root/results"
  # The sizes this run used, quoted on the page with the command.
  settings=""
  for v in BENCH_PROBLEMS BENCH_SEEDS OMPL_PROBLEMS SCALE_PROBLEMS SCALE_OMPL_PROBLEMS; do
    [[ -n ${!v:-} ]] && settings+="$v=${!v} "
  done
  printf '%s\n' "$settings" >"$root/results/settings.txt"
  "$bin" eval --data "$data" --model "$model" --out "$root/results/eval"
  "$bin" eval --data "$data" --guidance corridor --grid 0 --out "$root/results/eval_corridor"
  # The paper-faithful model (configs/cpu.yaml) keeps its connectivity rows beside the default.
  "$bin" eval --data "$data" --model "$paper_model" --grid 0 --out "$root/results/eval_paper"
  "$bin" eval --data "$data" --model "$paper_model" --region-grow 0 --grid 0 \
    --out "$root/results/eval_paper_grow0"
  "$bin" eval --data "$data" --model "$model" --samples 4 --grid 0 --out "$root/results/eval_samples4"
  "$bin" eval --data "$data" --model "$model" --region-grow 0 --grid 0 --out "$root/results/eval_grow0"
  "$bin" eval --data "$data" --model "$model" --samples 8 --mirrored-samples --grid 0 \
    --out "$root/results/eval_mirrored8"
  "$bin" bench --data "$data" --model "$model" --out "$root/results/bench" \
    --problems "${BENCH_PROBLEMS:-100}" --seeds "${BENCH_SEEDS:-2}" --time-limit 3
  "$bin" bench --data "$data" --model "$model" --out "$root/results/bench_mirrored4" \
    --problems "${BENCH_PROBLEMS:-100}" --seeds "${BENCH_SEEDS:-2}" --time-limit 3 \
    --samples 4 --mirrored-samples --no-overlap
  "$bin" bench --data "$data" --model "$model" --out "$root/results/bench1024" --scale 4 \
    --problems "${SCALE_PROBLEMS:-10}" --seeds "${BENCH_SEEDS:-2}" --time-limit 10
fi
if [[ -x $ompl ]]; then
  mkdir -p "$root/results/ompl"
  stamp "$root/results/ompl"
  # The records (every run, and the printed table) are what the page is made from.
  "$ompl" --data "$data" --problems "${OMPL_PROBLEMS:-20}" --seeds "${BENCH_SEEDS:-2}" \
    --seconds 1 --json "$root/results/ompl/ompl.json" >"$root/results/ompl/ompl.md"
  if [[ -z $only ]]; then
    mkdir -p "$root/results/ompl1024"
    "$ompl" --data "$data" --scale 4 --problems "${SCALE_OMPL_PROBLEMS:-3}" --seeds "${BENCH_SEEDS:-2}" \
      --seconds 5 --planners "cganrrt RRT*,r-disc),BIT*" --model "$model" \
      --json "$root/results/ompl1024/ompl.json" >"$root/results/ompl1024/ompl.md"
  fi
fi
if [[ -z $only ]]; then
  cp "$root/results/eval/grid.png" "$root/docs/images/eval_grid.png"
fi
# Debian's python3 has matplotlib (python3-matplotlib); a python3 of its own may not.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
"$python" "$root/scripts/results_doc.py" "$root/results" "$root/docs"
