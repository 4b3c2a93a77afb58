#!/usr/bin/env bash
# The lattice truth's slack chosen on validation maps: for each SLACK (0.05, 0.1 and 0.2 unless
# given), configs/datagen_car_lattice.yaml's validation split with that
# ground_truth.lattice_slack (data/car_lattice_sSLACK; 0.05 is data/car_lattice's own) and its
# truth scored as a region (cganrrt eval --guidance truth, results/car_lattice_slack/sSLACK): the
# ceiling of a model trained on it, connectivity against area. Resumable.
#   nohup experiments/car_lattice_slack.sh [SLACK...] > runs/car_lattice_slack.log 2>&1 &
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
out=results/car_lattice_slack
mkdir -p "$out" runs
slacks=("$@")
[[ $# -gt 0 ]] || slacks=(0.05 0.1 0.2)
for s in "${slacks[@]}"; do
  data=data/car_lattice_s$s
  [[ $s == 0.05 ]] && data=data/car_lattice
  [[ -f $out/s$s.done ]] && continue
  config=$frozen/datagen_s$s.yaml
  sed "s/^  lattice_slack: .*/  lattice_slack: $s/" configs/datagen_car_lattice.yaml \
    >"$config"
  nice -n 19 "$bin" datagen --config "$config" --out "$data" --splits val --threads 2
  nice -n 19 "$bin" eval --data "$data" --splits val --guidance truth --grid 0 --out "$out/s$s"
  touch "$out/s$s.done"
done
echo "car_lattice_slack: done; $out/s*/eval.md"
