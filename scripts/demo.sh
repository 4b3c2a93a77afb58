#!/usr/bin/env bash
# The main job on an embedded default: installs what is missing, builds, plans with CGAN-RRT*
# (the bundled generator models/default/gen.pt predicts where paths go; RRT* draws half its
# samples there) on the bundled example map until within 1% of the exact optimum, and writes
# out/demo.png (map, predicted region, tree, path, optimum), out/demo_heatmap.png and
# out/demo.json.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
mkdir -p "$root/out"
"$root/build/apps/cganrrt/cganrrt" plan --map "$root/maps/example.png" --start 12,12 --goal 244,244 \
  --planner cgan-rrtstar --seed 1 --stop-within 1 --image "$root/out/demo.png" \
  --heatmap "$root/out/demo_heatmap.png" --json "$root/out/demo.json"
echo "demo: wrote $root/out/demo.png, $root/out/demo_heatmap.png and $root/out/demo.json"
