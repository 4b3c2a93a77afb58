#!/usr/bin/env bash
# The heading output compared on validation, resumably (rerun it after any interruption; finished
# steps are skipped):
#   nohup experiments/car_headings.sh > runs/car_headings.log 2>&1 &
# 1. experiments/car_model.sh's steps 1-4 for experiments/configs/car_headings.yaml: the bundled
#    car model's 1,000 lattice maps with their heading targets (configs/datagen_car_lattice.yaml,
#    data/car_headings), trained into runs/car_headings, calibrated on data/car's validation
#    split with its own headings, then the connectivity test and the planning benchmark there with
#    --region-headings own (the model's headings) and flow (the region's way to the goal, as the
#    bundled model plans) (results/car_headings/val_headings_{own,flow}_*);
# 2. the guided search on the same split, as experiments/search_region_weight_sweep.sh measured
#    the bundled model (cgan-hybrid-astar, 20 problems a family, 2 seeds, 3 s), with the model's
#    headings and without (results/car_headings/val_search_{own,flow});
# 3. the connectivity test on data/car's test splits (cganrrt eval, as car_model.sh's step 5;
#    results/car_headings/eval_cgan), after the choice on validation;
# 4. the comparisons rendered into docs/lab/car_model.md ("A heading output") beside the
#    bundled model's figures of the same runs (results/car_learned/val_headings_flow_*,
#    results/validation/search_region, results/car_learned/eval_*).
# Steps 1 and 2 time planners: pause other jobs (kill -STOP) while they run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
CAR_CONFIG=experiments/configs/car_headings.yaml CAR_DATA=data/car_headings CAR_MAPS=1000 \
  CAR_RUN=runs/car_headings CAR_RESULTS=results/car_headings CAR_HEADINGS="own flow" \
  CAR_UNTIL=validation PORT=${PORT:-29680} experiments/car_model.sh
source experiments/freeze_cganrrt.sh  # sets bin
out=results/car_headings
for headings in own flow; do
  [[ -f $out/val_search_$headings.done ]] && continue
  nice -n 19 "$bin" bench --data data/car --splits val --model runs/car_headings/calibrated.pt \
    --no-overlap --problems 20 --seeds 2 --time-limit 3 --planners cgan-hybrid-astar \
    --region-headings "$headings" --out "$out/val_search_$headings"
  touch "$out/val_search_$headings.done"
done
if [[ ! -f $out/eval_cgan.done ]]; then
  nice -n 19 "$bin" eval --data data/car --model runs/car_headings/calibrated.pt --out "$out/eval_cgan"
  touch "$out/eval_cgan.done"
fi
# One planner's records of a bench run: planner FILE NAME
planner() { grep "\"planner\":\"$2\"" "$1" >"$out/$3.jsonl"; }
planner $out/val_headings_own_bench/records.jsonl cgan-rrtstar bench_own
planner $out/val_headings_flow_bench/records.jsonl cgan-rrtstar bench_flow
planner results/car_learned/val_headings_flow_bench/records.jsonl cgan-rrtstar bench_bundled
planner results/car_learned/val_headings_flow_bench/records.jsonl corridor-rrtstar bench_corridor
planner $out/val_search_own/records.jsonl cgan-hybrid-astar search_own
planner $out/val_search_flow/records.jsonl cgan-hybrid-astar search_flow
planner results/validation/search_region/w2/records.jsonl cgan-hybrid-astar search_bundled
planner results/validation/search_region/unguided/records.jsonl hybrid-astar search_unguided
python=/usr/bin/python3
[[ -x $python ]] || python=python3
report() { "$python" scripts/report.py --out docs/results --doc docs/lab/car_model.md "$@"; }
connectivity=("heading model, own=$out/val_headings_own_eval/maps.jsonl"
  "heading model, flow=$out/val_headings_flow_eval/maps.jsonl"
  "bundled model, flow=results/car_learned/val_headings_flow_eval/maps.jsonl")
report --name headings_connectivity --by split "${connectivity[@]}"
report --name headings_connectivity_family --by family "${connectivity[@]}"
report --name headings_bench --by family "heading model, own=$out/bench_own.jsonl" \
  "heading model, flow=$out/bench_flow.jsonl" "bundled model, flow=$out/bench_bundled.jsonl" \
  "2-D corridor=$out/bench_corridor.jsonl"
report --name headings_search --by family "heading model, own=$out/search_own.jsonl" \
  "heading model, flow=$out/search_flow.jsonl" "bundled model=$out/search_bundled.jsonl" \
  "unguided=$out/search_unguided.jsonl"
learned=results/car_learned
report --name headings_test --by split "heading model=$out/eval_cgan/maps.jsonl" \
  "bundled model=$learned/eval_cgan/maps.jsonl" "2-D corridor=$learned/eval_corridor/maps.jsonl" \
  "heading-aware corridor=$learned/eval_corridor_se2/maps.jsonl"
