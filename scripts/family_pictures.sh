#!/usr/bin/env bash
# Regenerates docs/images/family_<name>.png: one dataset sample (input | 50-RRT ground truth) per
# map family, from a small run of the paper preset (and of the varied-layouts preset for rooms
# and caves).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" datagen --maps 48 --seed 3 --out "$tmp/ds" >/dev/null 2>&1
"$bin" datagen --config "$root/experiments/configs/datagen_varied.yaml" --maps 48 --seed 3 \
  --out "$tmp/varied" >/dev/null 2>&1
mkdir -p "$root/docs/images"
for family in rectangles walls maze bugtraps blobs rooms caves; do
  ds=$tmp/ds
  [[ $family == rooms || $family == caves ]] && ds=$tmp/varied
  file=$(grep -m 1 "\"family\":\"$family\"" "$ds/manifest.jsonl" |
         sed 's/.*"file":"\([^"]*\)".*/\1/')
  cp "$ds/$file" "$root/docs/images/family_$family.png"
  echo "docs/images/family_$family.png <- $file"
done
