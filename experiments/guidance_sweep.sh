#!/usr/bin/env bash
# The guidance settings chosen on validation maps only (the test splits stay unseen by them):
#   experiments/guidance_sweep.sh [DATA] [MODEL]
# DATA: a dataset with a `val` split that no model was trained on (default data/val2, made by
#   cganrrt datagen with configs/datagen.yaml at seed 2 and 1 training map, see docs/gan.md).
# Prints three markdown tables:
#   1. the reduction of a map larger than the model (--reduction), on validation maps scaled by
#      1.5 (384 px, reduced back to the model's 256: block edges never line up with walls);
#   2. --region-connect off/on: the bench (predict first) on 20 problems per family x 2 seeds;
#   3. the corridor's slack (--corridor-slack): region scores and the bench.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
data=${1:-$root/data/val2}
model=${2:-$root/models/default/gen.pt}
out=$root/results/guidance_sweep
mkdir -p "$out"
for r in any majority free; do
  "$bin" eval --data "$data" --model "$model" --splits val --limit 200 --grid 0 --scale 1.5 \
    --reduction "$r" --out "$out/eval_reduction_$r" >/dev/null
done
for c in off on; do
  "$bin" bench --data "$data" --model "$model" --splits val --problems 20 --seeds 2 --no-overlap \
    --no-corridor --region-connect "$c" --out "$out/bench_connect_$c" >/dev/null
done
for s in 0.02 0.05 0.1 0.2; do
  "$bin" eval --data "$data" --guidance corridor --corridor-slack "$s" --splits val --limit 200 \
    --grid 0 --out "$out/eval_slack_$s" >/dev/null
  "$bin" bench --data "$data" --model "$model" --splits val --problems 20 --seeds 2 --no-overlap \
    --corridor-slack "$s" --out "$out/bench_slack_$s" >/dev/null
done
python3 - "$out" <<'PY'
import json, sys
from pathlib import Path
out = Path(sys.argv[1])
def ev(name):
    return json.loads((out / name / "eval.json").read_text())
def bench(name):
    return json.loads((out / name / "bench.json").read_text())["families"]
def pct(v):
    return f"{100 * v:.1f}%"
print("| reduction (maps x1.5) | connectivity | bridged | optimal path inside | region / free | IoU | guidance ms |")
print("|---|---|---|---|---|---|---|")
for r in ["any", "majority", "free"]:
    v = ev(f"eval_reduction_{r}")["splits"]["val"]
    print(f"| {r} | {pct(v['connectivity'])} | {pct(v['connectivity_bridged'])} | "
          f"{pct(v['optimal_path_share'])} | {pct(v['region_area'])} | {v['iou']:.3f} | {v['guidance_ms']:.1f} |")
print()
fams = sorted(bench("bench_connect_off"))
print("| --region-connect | " + " | ".join(f"{f}: CGAN/RRT* nodes to 1%, time to 1%" for f in fams) + " |")
print("|---|" + "---|" * len(fams))
for c in ["off", "on"]:
    b = bench(f"bench_connect_{c}")
    cells = []
    for f in fams:
        g, u = b[f]["cgan-rrtstar"], b[f]["rrtstar"]
        cells.append(f"{g['nodes_1pct'][1] / u['nodes_1pct'][1]:.2f}, {g['time_1pct_s'][1] / u['time_1pct_s'][1]:.2f}")
    print(f"| {c} | " + " | ".join(cells) + " |")
print()
print("| corridor slack | connectivity | optimal path inside | region / free | IoU | guidance ms | " +
      " | ".join(f"{f}: corridor/RRT* nodes to 1%, time to 1%" for f in fams) + " |")
print("|---|---|---|---|---|---|" + "---|" * len(fams))
for s in ["0.02", "0.05", "0.1", "0.2"]:
    v = ev(f"eval_slack_{s}")["splits"]["val"]
    b = bench(f"bench_slack_{s}")
    cells = []
    for f in fams:
        g, u = b[f]["corridor-rrtstar"], b[f]["rrtstar"]
        cells.append(f"{g['nodes_1pct'][1] / u['nodes_1pct'][1]:.2f}, {g['time_1pct_s'][1] / u['time_1pct_s'][1]:.2f}")
    print(f"| {s} | {pct(v['connectivity'])} | {pct(v['optimal_path_share'])} | {pct(v['region_area'])} | "
          f"{v['iou']:.3f} | {v['guidance_ms']:.1f} | " + " | ".join(cells) + " |")
PY
