#!/usr/bin/env bash
# How far the predicted region should grow before CGAN-RRT* samples from it (--region-grow), on
# the validation split only (the test splits stay unseen by this choice):
#   experiments/region_grow_sweep.sh [MODEL] [DATA] [GROWS]
# For each growth in GROWS ("0 1 2 3 4 6 8"): `cganrrt eval` on 300 validation maps and
# `cganrrt bench` (predict first, no overlap) on 30 of them per family x 2 seeds; prints one
# markdown table. Timings need an otherwise idle machine; the node counts do not.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
model=${1:-$root/models/default/gen.pt}
data=${2:-$root/data/paper}
grows=${3:-0 1 2 3 4 6 8}
out=$root/results/region_grow
mkdir -p "$out"
for g in $grows; do
  "$bin" eval --data "$data" --model "$model" --splits val --limit 300 --grid 0 \
    --region-grow "$g" --out "$out/eval_$g" >/dev/null
  "$bin" bench --data "$data" --model "$model" --splits val --problems 30 --seeds 2 \
    --no-overlap --region-grow "$g" --out "$out/bench_$g" >/dev/null
done
python3 - "$out" $grows <<'PY'
import json, sys
from pathlib import Path
out, grows = Path(sys.argv[1]), sys.argv[2:]
families = None
rows = []
for g in grows:
    ev = json.loads((out / f"eval_{g}/eval.json").read_text())["splits"]["val"]
    fams = json.loads((out / f"bench_{g}/bench.json").read_text())["families"]
    families = families or sorted(fams)
    nodes = " | ".join(f"{fams[f]['cgan-rrtstar']['nodes_1pct'][1] / fams[f]['rrtstar']['nodes_1pct'][1]:.2f}"
                       for f in families)
    init = " | ".join(f"{fams[f]['cgan-rrtstar']['initial_over_optimum'][1]:.3f}" for f in families)
    rows.append(f"| {g} | {100 * ev['connectivity']:.1f}% | {100 * ev['optimal_path_share']:.1f}% | "
                f"{100 * ev['region_area']:.1f}% | {nodes} | {init} |")
nodes_head = " | ".join(f"{f}: nodes to 1%, CGAN / RRT*" for f in families)
init_head = " | ".join(f"{f}: initial length / optimum" for f in families)
print(f"| grow (px) | connectivity | optimal path inside | region / free space | {nodes_head} | "
      f"{init_head} |")
print("|---|---|---|---|" + "---|" * (2 * len(families)))
print("\n".join(rows))
PY
