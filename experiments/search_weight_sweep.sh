#!/usr/bin/env bash
# The hybrid-astar planners' heuristic weight, chosen on validation problems (problem seed 101,
# not the benchmark's seed 1): the search rows of cganrrt-bench-ompl for Reeds-Shepp and Dubins
# cars at turning radii 12 and 25 px, 2 problems per family, 1 s per run, for each weight.
#   experiments/search_weight_sweep.sh [WEIGHT ...]     (default: 1 1.15 1.3 1.6)
# Writes the records results/validation/hybrid_w<W>_<vehicle>.jsonl (and the printed table, .md);
# compare the weights with
#   scripts/report.py W1=results/validation/hybrid_w1_reeds_shepp.jsonl ... --out DIR --by motion,radius
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=$root/build/apps/bench_ompl/cganrrt-bench-ompl
mkdir -p "$root/results/validation"
weights=("$@")
[[ ${#weights[@]} -gt 0 ]] || weights=(1 1.15 1.3 1.6)
for w in "${weights[@]}"; do
  for v in reeds-shepp dubins; do
    out=$root/results/validation/hybrid_w${w}_${v//-/_}
    "$bench" --vehicle "$v" --turning-radii 12,25 --problems 2 --seeds 1 --seconds 1 \
      --reference-seconds 2 --problem-seed 101 --planners hybrid-astar --heuristic-weight "$w" \
      --records "$out.jsonl" >"$out.md" 2>"$out.log"
  done
done
