#!/usr/bin/env bash
# Regenerates docs/RESULTS_cars.md: Table I for cars (cganrrt-bench-ompl --vehicle) for a
# Reeds-Shepp and a Dubins car at turning radii 12 and 25 px, and a picture of a car's plan.
#   scripts/cars_results.sh            # CAR_PROBLEMS (2) per family, CAR_SEEDS (2), CAR_SECONDS (3)
# Writes results/car_bench_{reeds_shepp,dubins}.{json,md} and docs/images/car_plan.png, then runs
# scripts/cars_doc.py. About 40 minutes on 2 cores with the defaults; timings need an idle machine.
# The BIT* region rows use the bundled car model (or $CGANRRT_CAR_MODEL).
# Where experiments/car_model.sh has finished (results/car_learned) and the car model is bundled
# (models/car), the page ends with the learned-guidance section from those records.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=$root/build/apps/bench_ompl/cganrrt-bench-ompl
bin=$root/build/apps/cganrrt/cganrrt
[[ -x $bench ]] || { echo "cars_results: $bench is not built (it needs libompl-dev)" >&2; exit 1; }
mkdir -p "$root/results" "$root/docs/images"
for vehicle in reeds-shepp dubins; do
  name=car_bench_${vehicle//-/_}
  "$bench" --vehicle "$vehicle" --turning-radii 12,25 --problems "${CAR_PROBLEMS:-2}" \
    --seeds "${CAR_SEEDS:-2}" --seconds "${CAR_SECONDS:-3}" \
    --reference-seconds "${CAR_REFERENCE_SECONDS:-12}" --json "$root/results/$name.json" \
    >"$root/results/$name.md"
done
"$bin" plan --map "$root/maps/example.png" --start 12,12,0 --goal 244,244,90 \
  --vehicle reeds-shepp --turning-radius 12 --robot-radius 2 --iterations 20000 \
  --image "$root/docs/images/car_plan.png" --image-scale 2
learned=()
if [[ -f $root/results/car_learned/bench/bench.json && -f $root/models/car/gen.pt ]]; then
  learned=(--learned "$root/results/car_learned" --model "$root/models/car")
fi
python3 "$root/scripts/cars_doc.py" "$root/docs/RESULTS_cars.md" \
  "$root/results/car_bench_reeds_shepp.json" "$root/results/car_bench_dubins.json" "${learned[@]}"
