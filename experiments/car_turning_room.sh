#!/usr/bin/env bash
# What a car region's turning room buys (--turning-room: the free pixels within 3 px of the four
# turning circles at start and goal), on data/car's validation split, and renders it into
# docs/lab/car_model.md ("The turning room"):
#   experiments/car_turning_room.sh [MODEL]     (default: the bundled models/car/gen.pt)
# The connectivity test (cganrrt eval, each map's own car) of the model's region, the 2-D
# corridor and the heading-aware corridor (its first 50 maps: its searches take about a second a
# map), each with the room off and on, and of the whole free space (the test's own ceiling).
# Records in results/car_turning_room/; a step whose records exist is kept (FORCE=1 measures
# again). Needs data/car (experiments/car_model.sh makes it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
model=${1:-$root/models/car/gen.pt}
out=$root/results/car_turning_room
[[ -f $root/data/car/manifest.jsonl ]] || { echo "car_turning_room: no data/car (experiments/car_model.sh makes it)" >&2; exit 1; }
mkdir -p "$out"
ev() {  # ev NAME [OPTION...]
  [[ -s $out/$1/maps.jsonl && ${FORCE:-0} != 1 ]] && return 0
  "$bin" eval --data "$root/data/car" --splits val --grid 0 --out "$out/$1" "${@:2}" \
    >"$out/$1.log" 2>&1 || { echo "car_turning_room: $1 failed (see $out/$1.log)" >&2; exit 1; }
}
rows=()
for source in model corridor corridor_se2; do
  case $source in
    model) options=(--model "$model") label="car model" ;;
    corridor) options=(--guidance corridor) label="2-D corridor" ;;
    corridor_se2) options=(--guidance corridor-se2 --limit 50) label="heading-aware corridor (50 maps)" ;;
  esac
  for room in off on; do
    ev "${source}_$room" "${options[@]}" --turning-room "$room"
    rows+=("$label, room $room=$out/${source}_$room/maps.jsonl")
  done
done
ev free --guidance free
python=/usr/bin/python3
[[ -x $python ]] || python=python3
for by in none motion; do
  "$python" "$root/scripts/report.py" "${rows[@]}" "whole free space=$out/free/maps.jsonl" \
    --by "$by" --out "$root/docs/results" --doc "$root/docs/lab/car_model.md" \
    --name "turning_room$([[ $by == motion ]] && echo _motion)"
done
