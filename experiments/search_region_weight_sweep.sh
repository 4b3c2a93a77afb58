#!/usr/bin/env bash
# The guided search's region weight (cgan-hybrid-astar with the bundled car model), chosen on
# data/car's validation split: cganrrt bench's search rows, 20 problems a family, each map's own
# car, 2 seeds (the model's dropout follows the seed), 3 s a run; the unguided search once.
#   experiments/search_region_weight_sweep.sh [WEIGHT ...]     (default: 1.6 2 3 5)
# Writes results/validation/search_region/{unguided,w<W>}/ (bench.json, records.jsonl) and renders
# the search rows side by side by family into results/validation/search_region/search_region.md.
# Pause other jobs first: the rows' times include the model's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
out=$root/results/validation/search_region
weights=("$@")
[[ ${#weights[@]} -gt 0 ]] || weights=(1.6 2 3 5)
run() {  # run DIR PLANNER [OPTION ...]
  [[ -f $out/$1/records.jsonl ]] && return
  "$bin" bench --data "$root/data/car" --splits val --model "$root/models/car/gen.pt" \
    --no-overlap --problems 20 --seeds 2 --time-limit 3 --planners "$2" --out "$out/$1" \
    "${@:3}" >"$out/$1.log" 2>&1
}
mkdir -p "$out"
run unguided hybrid-astar
rows=(unguided="$out/unguided/search.jsonl")
for w in "${weights[@]}"; do
  run "w$w" cgan-hybrid-astar --region-weight "$w"
  rows+=("w$w=$out/w$w/search.jsonl")
done
for d in unguided "${weights[@]/#/w}"; do  # the bench's lattice row is not a search
  grep -v '"planner":"lattice"' "$out/$d/records.jsonl" >"$out/$d/search.jsonl"
done
python3 "$root/scripts/report.py" "${rows[@]}" --out "$out" --name search_region --by family \
  --within 0.05
