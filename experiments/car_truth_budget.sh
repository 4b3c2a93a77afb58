#!/usr/bin/env bash
# Whether the lattice truth's connectivity ceiling is the car's RRT budget: for each BUDGET
# (100000 unless given), configs/datagen_car_lattice.yaml's validation split (data/car_lattice,
# made where missing) with its own truth scored as the region and the car's RRT given BUDGET
# iterations instead of eval's 20,000 (cganrrt eval --guidance truth --rrt-iterations BUDGET,
# results/car_truth_budget/iBUDGET). 20,000 is experiments/car_truth.sh lattice's last step.
# GROW=N grows the region by N model pixels instead of 2, whether the corridor is too narrow for
# the car (results/car_truth_budget/iBUDGET_gN). Resumable.
#   nohup [GROW=N] experiments/car_truth_budget.sh [BUDGET...] > runs/car_truth_budget.log 2>&1 &
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
out=results/car_truth_budget
mkdir -p "$out"
budgets=("$@")
[[ $# -gt 0 ]] || budgets=(100000)
grow=${GROW:-2}
suffix=
[[ $grow == 2 ]] || suffix=_g$grow
nice -n 19 "$bin" datagen --config configs/datagen_car_lattice.yaml --out data/car_lattice \
  --splits val --threads 2
for b in "${budgets[@]}"; do
  name=i$b$suffix
  [[ -f $out/$name.done ]] && continue
  nice -n 19 "$bin" eval --data data/car_lattice --splits val --guidance truth --grid 0 \
    --rrt-iterations "$b" --region-grow "$grow" --out "$out/$name"
  touch "$out/$name.done"
done
echo "car_truth_budget: done; $out/i*/eval.md"
