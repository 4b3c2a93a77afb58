#!/usr/bin/env bash
# Measures the cars' results and renders them into docs/RESULTS_cars.md:
#   scripts/cars_results.sh
# Table I for cars (cganrrt-bench-ompl --vehicle): every planner row, for a Reeds-Shepp and a
# Dubins car at turning radii 12 and 25 px, CAR_PROBLEMS (2) generated problems per family,
# CAR_SEEDS (2), CAR_SECONDS (1.5) per run, each problem's reference from CAR_REFERENCE_SECONDS
# (6) runs; records in results/cars/{reeds_shepp,dubins}.jsonl (one kept when it exists, FORCE=1
# measures again). The BIT* region rows use the bundled car model (or $CGANRRT_CAR_MODEL). Then a
# picture of a car's plan (docs/images/car_plan.png) and, where experiments/car_model.sh has
# measured the bundled car model (results/car_learned), its connectivity test and Table I, and
# its validation comparison of headings into docs/lab/car_model.md.
# scripts/report.py fills the page's markers and writes the plots to docs/results/. Timings need
# an otherwise idle machine: about 30 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=$root/build/apps/bench_ompl/cganrrt-bench-ompl
bin=$root/build/apps/cganrrt/cganrrt
[[ -x $bench ]] || { echo "cars_results: $bench is not built (it needs libompl-dev)" >&2; exit 1; }
out=$root/results/cars
mkdir -p "$out" "$root/docs/images"
records=()
for vehicle in reeds-shepp dubins; do
  name=$out/${vehicle//-/_}.jsonl
  records+=("$name")
  [[ -s $name && ${FORCE:-0} != 1 ]] && continue
  "$bench" --vehicle "$vehicle" --turning-radii 12,25 --problems "${CAR_PROBLEMS:-2}" \
    --seeds "${CAR_SEEDS:-2}" --seconds "${CAR_SECONDS:-1.5}" \
    --reference-seconds "${CAR_REFERENCE_SECONDS:-6}" --records "$name"
done
"$bin" plan --map "$root/maps/example.png" --start 12,12,0 --goal 244,244,90 \
  --vehicle reeds-shepp --turning-radius 12 --robot-radius 2 --iterations 20000 \
  --image "$root/docs/images/car_plan.png" --image-scale 2
python=/usr/bin/python3
[[ -x $python ]] || python=python3
report() {
  "$python" "$root/scripts/report.py" --out "$root/docs/results" --doc "$root/docs/RESULTS_cars.md" \
    --within 0.05 "$@"
}
report "${records[@]}" --name cars --by motion,radius
report "${records[@]}" --name cars_search --by motion,radius --rows "cganrrt RRT*" \
  "cganrrt corridor-RRT* (2-D corridor)" "OMPL BIT*" "cganrrt hybrid-astar" \
  "cganrrt hybrid-astar-rrtstar"
report "${records[@]}" --name cars_bit --by motion,radius --within 0.10 --rows "OMPL BIT*" \
  "OMPL BIT* + 2-D corridor region" "OMPL BIT* + CGAN region"
learned=$root/results/car_learned
if [[ -s $learned/eval_cgan/maps.jsonl ]]; then
  evals=("car model=$learned/eval_cgan/maps.jsonl" "2-D corridor=$learned/eval_corridor/maps.jsonl"
    "heading-aware corridor=$learned/eval_corridor_se2/maps.jsonl"
    "whole free space=$learned/eval_free/maps.jsonl")
  report "${evals[@]}" --name cars_connectivity --by split
  report "${evals[@]}" --name cars_connectivity_motion --by motion
  report "$learned/bench/records.jsonl" --name cars_learned --by family
  report "$learned/bench_r25/records.jsonl" --name cars_learned_r25 --by family
  for search in search search_r25; do
    [[ -s $learned/$search/records.jsonl ]] || continue
    report "$learned/$search/records.jsonl" --name "cars_learned_$search" --by family --rows \
      hybrid-astar cgan-hybrid-astar corridor-hybrid-astar
  done
  for family in walls bugtraps; do
    cp "$learned/plan_$family.png" "$root/docs/images/car_learned_plan_$family.png"
  done
  # How a car takes its headings in the bundled model's region, on validation (the lab notebook).
  lab=("$python" "$root/scripts/report.py" --out "$root/docs/results"
    --doc "$root/docs/lab/car_model.md")
  heads=$learned/val_headings
  "${lab[@]}" "flow=${heads}_flow_eval/maps.jsonl" "uniform=${heads}_uniform_eval/maps.jsonl" \
    --name val_headings --by none
  for within in 0.05 0.10; do
    "${lab[@]}" "flow=${heads}_flow_bench/records.jsonl" \
      "uniform=${heads}_uniform_bench/records.jsonl" --name "val_headings_bench_$within" \
      --by family --within "$within" --rows "cgan-rrtstar (flow)" "cgan-rrtstar (uniform)" \
      "corridor-rrtstar (flow)" "corridor-rrtstar (uniform)"
  done
fi
