#!/usr/bin/env bash
# The lattice truth's own ceiling on configs/datagen_car_lattice.yaml's validation split: its
# truth scored as the region (cganrrt eval --guidance truth), the connectivity a model trained on
# it could reach, under one varied setting. Resumable (finished settings are skipped).
#   nohup experiments/car_lattice_ceiling.sh slack [SLACK...] > runs/car_lattice_slack.log 2>&1 &
#   nohup [GROW=N] experiments/car_lattice_ceiling.sh budget [BUDGET...] \
#     > runs/car_truth_budget.log 2>&1 &
# slack: the truth made at each ground_truth.lattice_slack (0.05, 0.1 and 0.2 unless given; data
#   data/car_lattice_sSLACK, 0.05 being data/car_lattice's own), connectivity against area
#   (results/car_lattice_slack/sSLACK).
# budget: whether the ceiling is the car RRT's budget: data/car_lattice's truth with BUDGET
#   iterations (100000 unless given) instead of eval's 20,000, the region grown by GROW model
#   pixels (2 unless given: whether the corridor is too narrow for the car)
#   (results/car_truth_budget/iBUDGET, iBUDGET_gN with GROW). 20,000 is
#   experiments/car_truth.sh lattice's last step.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
[[ $# -ge 1 && ($1 == slack || $1 == budget) ]] || {
  echo "usage: experiments/car_lattice_ceiling.sh slack|budget [VALUE...]" >&2
  exit 2
}
mode=$1
shift
source experiments/freeze_cganrrt.sh  # sets bin
values=("$@")
if [[ $mode == slack ]]; then
  out=results/car_lattice_slack
  [[ $# -gt 0 ]] || values=(0.05 0.1 0.2)
else
  out=results/car_truth_budget
  [[ $# -gt 0 ]] || values=(100000)
  grow=${GROW:-2}
fi
mkdir -p "$out"
for v in "${values[@]}"; do
  data=data/car_lattice config=configs/datagen_car_lattice.yaml
  if [[ $mode == slack ]]; then
    name=s$v extra=()
    if [[ $v != 0.05 ]]; then
      data=data/car_lattice_s$v config=$frozen/datagen_s$v.yaml
      sed "s/^  lattice_slack: .*/  lattice_slack: $v/" configs/datagen_car_lattice.yaml \
        >"$config"
    fi
  else
    name=i$v extra=(--rrt-iterations "$v" --region-grow "$grow")
    [[ $grow == 2 ]] || name+=_g$grow
  fi
  [[ -f $out/$name.done ]] && continue
  nice -n 19 "$bin" datagen --config "$config" --out "$data" --splits val --threads 2
  nice -n 19 "$bin" eval --data "$data" --splits val --guidance truth --grid 0 "${extra[@]}" \
    --out "$out/$name"
  touch "$out/$name.done"
done
echo "car_lattice_ceiling: done; $out/*/eval.md"
