#!/usr/bin/env bash
# The model pilots, one after another, resumable: each config of experiments/configs/pilot_*
# trains as 2 ranks x 1 thread at nice 19 into runs/<name> (continuing a run that was stopped),
# then is scored on the validation split with the bundled model's settings
# (results/pilots/<name>/eval.md), and a table of all pilots is printed at the end.
#   nohup experiments/pilots.sh [DATA] > runs/pilots.log 2>&1 &
# Each pilot trains on its config's train.data unless DATA is given; all are scored on the
# validation split of DATA (data/paper).
# PILOTS="c_focal f_transpose" runs (and tables) only those pilots, in that order.
# Pause it for timing runs with: pkill -STOP -f 'pilot_.*yaml'  (and -CONT to go on).
# The pilots run a copy of build/'s cganrrt and its libraries (experiments/freeze_cganrrt.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/experiments/freeze_cganrrt.sh"  # sets bin
cd "$root"  # the configs' train.data are relative to it
data_arg=()
[[ -n ${1:-} ]] && data_arg=(--data "$1")
data=${1:-$root/data/paper}
mkdir -p "$root/runs" "$root/results/pilots"
port=29600
configs=("$root"/experiments/configs/pilot_*.yaml)
if [[ -n ${PILOTS:-} ]]; then
  configs=()
  for p in $PILOTS; do configs+=("$root/experiments/configs/pilot_$p.yaml"); done
fi
for config in "${configs[@]}"; do
  [[ -f $config ]] || { echo "pilots: no such config $config" >&2; exit 1; }
  name=$(basename "$config" .yaml)
  run=$root/runs/$name
  if [[ ! -f $run/gen.pt || ! -f $run/done ]]; then
    CGANRRT=$bin PORT=$port "$root/experiments/train_local.sh" "$config" "$run" "${data_arg[@]}" ||
      { echo "pilots: $name failed (see $run.rank0.log)" >&2; exit 1; }
    touch "$run/done"
  fi
  out=$root/results/pilots/$name
  [[ -f $out/eval.json ]] ||
    nice -n 19 "$bin" eval --data "$data" --splits val --model "$run/gen.pt" --grid 0 --out "$out" >"$out.log" 2>&1
  echo "== $name: $(tail -1 "$run/losses.csv" | cut -d, -f1,9 | sed 's/,/ epochs, /') samples/s"
  cat "$out/eval.md"
  port=$((port + 1))
done
# Training cost side by side: 20 steps of each config on random data, one thread, nothing else
# training (cganrrt train --benchmark).
for config in "${configs[@]}"; do
  name=$(basename "$config" .yaml)
  b=$root/results/pilots/$name/benchmark.txt
  [[ -f $b ]] || "$bin" train --config "$config" --benchmark 20 >"$b" 2>&1
done
# The table of docs/gan.md: every pilot scored so far.
python3 - "$root" <<'PY'
import csv, json, re, sys
from pathlib import Path
root = Path(sys.argv[1])
def pct(v):
    return f"{100 * v:.1f}%"
rows = []
for e in sorted((root / "results" / "pilots").glob("pilot_*/eval.json")):
    name = e.parent.name
    ev = json.loads(e.read_text())
    v = ev["splits"]["val"]
    fams = ev["families"]
    with open(root / "runs" / name / "losses.csv") as f:
        epochs = list(csv.DictReader(f))
    # Wall seconds per training sample on the machine (both ranks), over the whole run.
    seconds = sum(float(r["seconds"]) for r in epochs)
    rate = sum(float(r["samples_per_s"]) * float(r["seconds"]) for r in epochs) / seconds
    bench = e.parent / "benchmark.txt"
    one_thread = "-"
    if bench.exists():
        m = re.search(r"C\+\+ +training ([0-9.]+) s/sample", bench.read_text())
        one_thread = m.group(1) if m else "-"
    rows.append(f"| {name[len('pilot_'):]} | {pct(v['connectivity'])} | " +
                " | ".join(pct(fams[f]["connectivity"]) for f in sorted(fams)) +
                f" | {pct(v['connectivity_bridged'])} | {pct(v['optimal_path_share'])} | "
                f"{pct(v['region_area'])} ({v['region_area'] / v['truth_area']:.2f}x truth) | "
                f"{v['iou']:.3f} | {v['guidance_ms']:.1f} | {1 / rate:.3f} | {one_thread} |")
if rows:
    fams = sorted(json.loads(next((root / "results" / "pilots").glob("pilot_*/eval.json")).read_text())["families"])
    print("| pilot | connectivity | " + " | ".join(fams) +
          " | bridged | optimal path inside | region / free | IoU | inference ms | "
          "training s/sample (run, 2 ranks) | training s/sample (benchmark, 1 thread) |")
    print("|---|---|" + "---|" * len(fams) + "---|---|---|---|---|---|---|")
    print("\n".join(rows))
PY
