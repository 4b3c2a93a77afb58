#!/usr/bin/env bash
# Regenerates the tables and the plot of docs/RESULTS_cars_search.md: the search planners
# (hybrid-astar, hybrid-astar-rrtstar) beside our RRT*, corridor-RRT* and OMPL's BIT*, for a
# Reeds-Shepp car at turning radii 12 and 25 px and a Dubins car at 12 px, on the car dataset's
# five families (cganrrt-bench-ompl --vehicle). Timings need an idle machine: about 30 minutes on
# 2 cores with the defaults (SEARCH_PROBLEMS per family, SEARCH_SEEDS, 1 s per run).
#   scripts/cars_search_results.sh
# Writes results/car_search_{reeds_shepp,dubins}.json, docs/images/car_anytime.png, and the table
# between the page's markers (scripts/car_anytime.py).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench=$root/build/apps/bench_ompl/cganrrt-bench-ompl
[[ -x $bench ]] || { echo "cars_search_results: $bench is not built (it needs libompl-dev)" >&2; exit 1; }
mkdir -p "$root/results" "$root/docs/images"
rows="cganrrt RRT*,corridor-RRT*,hybrid-astar,OMPL BIT*"
run() {  # vehicle radii
  "$bench" --vehicle "$1" --turning-radii "$2" --problems "${SEARCH_PROBLEMS:-4}" \
    --seeds "${SEARCH_SEEDS:-2}" --seconds 1 --reference-seconds "${SEARCH_REFERENCE_SECONDS:-6}" \
    --planners "$rows" --json "$root/results/car_search_${1//-/_}.json" \
    >"$root/results/car_search_${1//-/_}.md"
}
run reeds-shepp 12,25
run dubins 12
python3 "$root/scripts/car_anytime.py" "$root/results/car_search_reeds_shepp.json" \
  "$root/results/car_search_dubins.json" --plot "$root/docs/images/car_anytime.png" \
  --fill "$root/docs/RESULTS_cars_search.md"
