#!/usr/bin/env bash
# The model pilots, one after another, resumable: each config of experiments/configs/pilot_*
# trains as 2 ranks x 1 thread at nice 19 into runs/<name> (continuing a run that was stopped),
# then is scored on the validation split with the bundled model's settings
# (results/pilots/<name>/maps.jsonl), and its training timed (train.jsonl: the run's rate;
# benchmark.jsonl: `cganrrt train --benchmark 20`, one thread, nothing else training); at the end
# scripts/report.py renders every pilot scored so far into results/pilots/ (pilots.md: the
# connectivity test by family; pilots_training.md: the time a sample, in the run and in the
# benchmark).
#   nohup experiments/pilots.sh [DATA] > runs/pilots.log 2>&1 &
# Each pilot trains on its config's train.data unless DATA is given; all are scored on the
# validation split of DATA (data/paper).
# PILOTS="c_focal f_transpose" runs (and tables) only those pilots, in that order.
# Pause it for timing runs with: pkill -STOP -f 'pilot_.*yaml'  (and -CONT to go on).
# The pilots run a copy of build/'s cganrrt and its libraries (experiments/freeze_cganrrt.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/experiments/freeze_cganrrt.sh"  # sets bin
cd "$root"  # the configs' train.data are relative to it
data_arg=()
[[ -n ${1:-} ]] && data_arg=(--data "$1")
data=${1:-$root/data/paper}
mkdir -p "$root/runs" "$root/results/pilots"
port=29600
configs=("$root"/experiments/configs/pilot_*.yaml)
if [[ -n ${PILOTS:-} ]]; then
  configs=()
  for p in $PILOTS; do configs+=("$root/experiments/configs/pilot_$p.yaml"); done
fi
for config in "${configs[@]}"; do
  [[ -f $config ]] || { echo "pilots: no such config $config" >&2; exit 1; }
  name=$(basename "$config" .yaml)
  run=$root/runs/$name
  if [[ ! -f $run/gen.pt || ! -f $run/done ]]; then
    mkdir -p "$root/results/pilots/$name"
    CGANRRT=$bin PORT=$port "$root/experiments/train_local.sh" "$config" "$run" "${data_arg[@]}" \
      --records "$root/results/pilots/$name/train.jsonl" ||
      { echo "pilots: $name failed (see $run.rank0.log)" >&2; exit 1; }
    touch "$run/done"
  fi
  out=$root/results/pilots/$name
  [[ -s $out/maps.jsonl ]] ||
    nice -n 19 "$bin" eval --data "$data" --splits val --model "$run/gen.pt" --grid 0 --out "$out" >"$out.log" 2>&1
  port=$((port + 1))
done
# Training cost side by side: 20 steps of each config on random data, one thread, nothing else
# training (cganrrt train --benchmark).
for config in "${configs[@]}"; do
  name=$(basename "$config" .yaml)
  b=$root/results/pilots/$name/benchmark.jsonl
  [[ -s $b ]] || "$bin" train --config "$config" --benchmark 20 --records "$b" >/dev/null 2>&1
done
# Every pilot scored so far.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
scored=() timed=()
for e in "$root"/results/pilots/pilot_*/maps.jsonl; do
  [[ -f $e ]] || continue
  name=$(basename "$(dirname "$e")")
  scored+=("${name#pilot_}=$e")
  for t in train benchmark; do
    [[ -s ${e%maps.jsonl}$t.jsonl ]] && timed+=("${name#pilot_}, $t=${e%maps.jsonl}$t.jsonl")
  done
done
[[ ${#scored[@]} -gt 0 ]] || exit 0
report() { "$python" "$root/scripts/report.py" --out "$root/results/pilots" "$@"; }
report "${scored[@]}" --name pilots --by family
if [[ ${#timed[@]} -gt 0 ]]; then report "${timed[@]}" --name pilots_training --by none; fi
echo "pilots: tables in results/pilots/pilots.md and pilots_training.md"
