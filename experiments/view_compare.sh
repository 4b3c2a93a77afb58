#!/usr/bin/env bash
# The comparison of what the generator sees of a large map: the reduced view (one pass on
# the map reduced to the model's size, the default), one fully convolutional pass at the map's own
# resolution, and one pass per model-sized tile; on validation maps scaled x4 (1024 px).
#   experiments/view_compare.sh [DATA] [MODEL] [LIMIT]     (data/paper, the bundled model, 150 maps)
# Prints a markdown table (docs/gan.md). Pause training runs first: guidance ms is timed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
data=${1:-$root/data/paper}
model=${2:-$root/models/default/gen.pt}
limit=${3:-150}
out=$root/results/view_compare
mkdir -p "$out"
for m in reduced native tiled; do
  "$bin" eval --data "$data" --model "$model" --splits val --limit "$limit" --scale 4 --grid 0 \
    --model-view "$m" --out "$out/$m" >/dev/null
done
python3 - "$out" <<'PY'
import json, sys
from pathlib import Path
out = Path(sys.argv[1])
def pct(v):
    return f"{100 * v:.1f}%"
fams = sorted(json.loads((out / "reduced" / "eval.json").read_text())["families"])
print("| view (maps x4, 1024 px) | maps | connectivity | " + " | ".join(f"{f}" for f in fams) +
      " | bridged | optimal path inside | region / free | IoU | guidance ms |")
print("|---|---|---|" + "---|" * len(fams) + "---|---|---|---|---|")
for m in ["reduced", "native", "tiled"]:
    e = json.loads((out / m / "eval.json").read_text())
    v = e["splits"]["val"]
    per = " | ".join(pct(e["families"][f]["connectivity"]) for f in fams)
    print(f"| {m} | {v['maps']} | {pct(v['connectivity'])} | {per} | {pct(v['connectivity_bridged'])} | "
          f"{pct(v['optimal_path_share'])} | {pct(v['region_area'])} | {v['iou']:.3f} | {v['guidance_ms']:.1f} |")
PY
