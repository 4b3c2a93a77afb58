#!/usr/bin/env bash
# Regenerates docs/images/family_<name>.png: one dataset sample (input | 50-RRT ground truth) per
# map family, from a small run of the paper preset.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" datagen --maps 48 --seed 3 --out "$tmp/ds" >/dev/null 2>&1
mkdir -p "$root/docs/images"
for family in rectangles walls maze bugtraps blobs; do
  file=$(grep "\"family\":\"$family\"" "$tmp/ds/manifest.jsonl" | head -n 1 |
         sed 's/.*"file":"\([^"]*\)".*/\1/')
  cp "$tmp/ds/$file" "$root/docs/images/family_$family.png"
  echo "docs/images/family_$family.png <- $file"
done
