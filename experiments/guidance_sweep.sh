#!/usr/bin/env bash
# The 2-D guidance settings, chosen on validation maps only, measured into records and rendered
# into docs/lab/experiments.md ("The guidance settings"):
#   experiments/guidance_sweep.sh [MODEL]      (default: the bundled models/default/gen.pt)
# On data/paper's validation split, as the bundled model was calibrated:
#   threshold    cganrrt calibrate's sweep (every threshold's maps)
#   joint_*      the connectivity test at growths 0-6 px x thresholds 0.40-0.70
#   threshold_*  Table I (cgan-rrtstar) at three thresholds, 40 problems a family x 3 seeds
# On data/val2 (500 validation maps of the paper preset at seed 2, made when missing: no model
# was trained or calibrated on them), cgan-rrtstar's Table I on 30 problems a family x 2 seeds:
#   grow_*       the region grown by 0-8 px (--region-grow): eval and Table I
#   low*         0 px at threshold 0.40 (the joint sweep's best at the area cap): eval and Table I
#   samples_*    2 and 8 generator samples merged (--samples, --mirrored-samples; 1 is grow 2): eval
#   reduction_*  a map of 384 px reduced to the model's 256 (--reduction): eval on 200 maps
#   view_*       a map of 1024 px seen reduced, whole or in tiles (--model-view): eval on 150 maps
#   connect_off  the bridge off (--region-connect; on is grow 2): Table I
#   slack_*      the classical corridor's slack (--corridor-slack): eval and corridor-rrtstar's Table I
# Records go to results/guidance_sweep/; a step whose records exist is kept (FORCE=1 measures
# again), so a stopped run resumes. Timings need an otherwise idle machine (about 12 minutes on
# 2 cores); connectivity and node counts do not.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/experiments/freeze_cganrrt.sh"  # sets bin
model=${1:-$root/models/default/gen.pt}
paper=$root/data/paper
val2=$root/data/val2
out=$root/results/guidance_sweep
mkdir -p "$out"
if [[ ! -f $val2/manifest.jsonl ]]; then
  sed -e 's/^seed: 1/seed: 2/' -e '/^  train:/,/^  val:/ s/maps: 12000/maps: 1/' \
    -e '/^  test_seen:/,/^problem:/ s/maps: 500/maps: 0/' "$root/configs/datagen.yaml" \
    >"$out/datagen_val2.yaml"
  "$bin" datagen --config "$out/datagen_val2.yaml" --out "$val2"
fi
# step NAME FILE COMMAND...: runs COMMAND (which writes $out/NAME/FILE) unless that file exists.
step() {
  local name=$1 file=$2
  shift 2
  [[ -s $out/$name/$file && ${FORCE:-0} != 1 ]] && return 0
  "$@" >"$out/$name.log" 2>&1 || { echo "guidance_sweep: $name failed (see $out/$name.log)" >&2; exit 1; }
}
ev() {  # ev NAME DATA [OPTION...]: the connectivity test on the validation split
  step "$1" maps.jsonl "$bin" eval --data "$2" --model "$model" --splits val --grid 0 \
    --out "$out/$1" "${@:3}"
}
bench() {  # bench NAME DATA PROBLEMS SEEDS PLANNER [OPTION...]: one row of Table I
  step "$1" records.jsonl "$bin" bench --data "$2" --model "$model" --splits val --problems "$3" \
    --seeds "$4" --planners "$5" --out "$out/$1" "${@:6}"
}
thresholds=(0.45 0.55 0.7)
grows=(0 1 2 3 4 6 8)
slacks=(0.02 0.05 0.1 0.2)
step threshold maps.jsonl "$bin" calibrate --model "$model" --data "$paper" \
  --out "$out/calibrated.pt" --report "$out/threshold"
joint=()
for g in 0 2 4 6; do  # growth and threshold together
  for t in 0.40 0.45 0.50 0.55 0.60 0.65 0.70; do
    ev "joint_${g}_$t" "$paper" --region-grow "$g" --region-threshold "$t"
    joint+=("grow $g, threshold $t=$out/joint_${g}_$t/maps.jsonl")
  done
done
bench threshold_rrtstar "$paper" 40 3 rrtstar
for t in "${thresholds[@]}"; do
  bench "threshold_$t" "$paper" 40 3 cgan-rrtstar --region-threshold "$t"
done
bench rrtstar "$val2" 30 2 rrtstar
for g in "${grows[@]}"; do
  ev "grow_eval_$g" "$val2" --region-grow "$g"
  bench "grow_$g" "$val2" 30 2 cgan-rrtstar --region-grow "$g"
done
# The joint sweep's best connectivity at the area cap elsewhere than 2 px, on data/val2.
ev low_eval "$val2" --region-grow 0 --region-threshold 0.40
bench low "$val2" 30 2 cgan-rrtstar --region-grow 0 --region-threshold 0.40
ev samples_2 "$val2" --samples 2 --mirrored-samples
ev samples_8 "$val2" --samples 8 --mirrored-samples
for r in any majority free; do
  ev "reduction_$r" "$val2" --limit 200 --scale 1.5 --reduction "$r"
done
for v in reduced native tiled; do
  ev "view_$v" "$val2" --limit 150 --scale 4 --model-view "$v"
done
bench connect_off "$val2" 30 2 cgan-rrtstar --region-connect off
for s in "${slacks[@]}"; do
  ev "slack_eval_$s" "$val2" --guidance corridor --corridor-slack "$s"
  bench "slack_$s" "$val2" 30 2 corridor-rrtstar --corridor-slack "$s"
done

# Debian's python3 has matplotlib (python3-matplotlib); a python3 of its own may not.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
report() {
  "$python" "$root/scripts/report.py" --out "$root/docs/lab/results" \
    --doc "$root/docs/lab/experiments.md" "$@"
}
labelled() {  # labelled LABEL NAME FILE VALUE...: "LABEL VALUE=$out/NAME_VALUE/FILE" for each VALUE
  local label=$1 name=$2 file=$3
  shift 3
  for v in "$@"; do echo "$label $v=$out/${name}_$v/$file"; done
}
report "$out/threshold/maps.jsonl" --name threshold --by none
# Each family's sweep, linked from the page (docs/lab/results/threshold_families.md).
"$python" "$root/scripts/report.py" "$out/threshold/maps.jsonl" --out "$root/docs/lab/results" \
  --name threshold_families --by family
report "${joint[@]}" --name joint --by none
mapfile -t rows < <(labelled threshold threshold records.jsonl "${thresholds[@]}")
report "rrtstar=$out/threshold_rrtstar/records.jsonl" "${rows[@]}" --name threshold_bench \
  --by family --within 0.01
mapfile -t rows < <(labelled grow grow_eval maps.jsonl "${grows[@]}")
report "${rows[@]}" --name grow --by none
mapfile -t rows < <(labelled grow grow records.jsonl "${grows[@]}")
report "rrtstar=$out/rrtstar/records.jsonl" "${rows[@]}" --name grow_bench --by family --within 0.01
low=("grow 2, threshold 0.55=$out/grow_eval_2/maps.jsonl"
  "grow 0, threshold 0.40=$out/low_eval/maps.jsonl")
report "${low[@]}" --name low --by none
report "rrtstar=$out/rrtstar/records.jsonl" "grow 2, threshold 0.55=$out/grow_2/records.jsonl" \
  "grow 0, threshold 0.40=$out/low/records.jsonl" --name low_bench --by family --within 0.01
mapfile -t rows < <(labelled samples samples maps.jsonl 2 8)
report "samples 1=$out/grow_eval_2/maps.jsonl" "${rows[@]}" --name samples --by none
mapfile -t rows < <(labelled reduction reduction maps.jsonl any majority free)
report "${rows[@]}" --name reduction --by none
mapfile -t rows < <(labelled view view maps.jsonl reduced native tiled)
report "${rows[@]}" --name view --by family
report "rrtstar=$out/rrtstar/records.jsonl" "bridge off=$out/connect_off/records.jsonl" \
  "bridge on=$out/grow_2/records.jsonl" --name connect --by family --within 0.01
mapfile -t rows < <(labelled slack slack_eval maps.jsonl "${slacks[@]}")
report "${rows[@]}" --name slack --by none
mapfile -t rows < <(labelled slack slack records.jsonl "${slacks[@]}")
report "rrtstar=$out/rrtstar/records.jsonl" "${rows[@]}" --name slack_bench --by family \
  --within 0.01
