#!/usr/bin/env bash
# Whether the lattice truth's connectivity ceiling is the car's RRT budget: for each BUDGET
# (100000 unless given), configs/datagen_car_lattice.yaml's validation split (data/car_lattice,
# made where missing) with its own truth scored as the region and the car's RRT given BUDGET
# iterations instead of eval's 20,000 (cganrrt eval --guidance truth --rrt-iterations BUDGET,
# results/car_truth_budget/iBUDGET). 20,000 is experiments/car_truth.sh lattice's last step.
# Resumable.
#   nohup experiments/car_truth_budget.sh [BUDGET...] > runs/car_truth_budget.log 2>&1 &
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
out=results/car_truth_budget
mkdir -p "$out"
budgets=("$@")
[[ $# -gt 0 ]] || budgets=(100000)
nice -n 19 "$bin" datagen --config configs/datagen_car_lattice.yaml --out data/car_lattice \
  --splits val --threads 2
for b in "${budgets[@]}"; do
  [[ -f $out/i$b.done ]] && continue
  nice -n 19 "$bin" eval --data data/car_lattice --splits val --guidance truth --grid 0 \
    --rrt-iterations "$b" --out "$out/i$b"
  touch "$out/i$b.done"
done
echo "car_truth_budget: done; $out/i*/eval.md"
