#!/usr/bin/env bash
# Regenerates the table and the plot of docs/RESULTS_cars_search.md: the search planners
# (hybrid-astar, hybrid-astar-rrtstar) beside our RRT*, corridor-RRT* and OMPL's BIT*, for a
# Reeds-Shepp car at turning radii 12 and 25 px and a Dubins car at 12 px, on the car dataset's
# five families (cganrrt-bench-ompl --vehicle). Timings need an idle machine: about 25 minutes on
# 2 cores with the defaults (SEARCH_PROBLEMS per family, SEARCH_SEEDS, 1 s per run).
#   scripts/cars_search_results.sh
# Writes results/car_search/<vehicle>_<radius>.json, one benchmark each; one already written is
# kept (FORCE=1 runs it again), so a stopped run resumes. Then docs/images/car_anytime.png and the
# table between the page's markers (scripts/car_anytime.py).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=$root/build/apps/bench_ompl/cganrrt-bench-ompl
[[ -x $bench ]] || { echo "cars_search_results: $bench is not built (it needs libompl-dev)" >&2; exit 1; }
out=$root/results/car_search
mkdir -p "$out" "$root/docs/images"
rows="cganrrt RRT*,corridor-RRT*,hybrid-astar,OMPL BIT*"
records=()
for run in reeds-shepp:12 reeds-shepp:25 dubins:12; do
  vehicle=${run%:*}
  radius=${run#*:}
  name=$out/${vehicle//-/_}_$radius
  records+=("$name.json")
  [[ -f $name.json && ${FORCE:-0} != 1 ]] && continue
  "$bench" --vehicle "$vehicle" --turning-radii "$radius" --problems "${SEARCH_PROBLEMS:-4}" \
    --seeds "${SEARCH_SEEDS:-2}" --seconds 1 --reference-seconds "${SEARCH_REFERENCE_SECONDS:-6}" \
    --planners "$rows" --json "$name.json" >"$name.md"
done
python3 "$root/scripts/car_anytime.py" "${records[@]}" --plot "$root/docs/images/car_anytime.png" \
  --fill "$root/docs/RESULTS_cars_search.md"
