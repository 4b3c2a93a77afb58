#!/usr/bin/env bash
# Measures the figures of docs/benchmarks.md that come from records and renders them there:
#   scripts/benchmarks.sh
# Writes records under results/benchmarks/ (docs/records.md):
#   ompl_maps.jsonl   cganrrt-bench-ompl on its three built-in maps: our RRT* and OMPL's planners,
#       30 seeds, 1 s a run (its printed table beside it, ompl_maps.txt)
#   exact_movingai.jsonl   cganrrt-bench-exact on every map of ../shared/movingai (50 scenarios
#       each; the visibility graph on the 2 longest, 10 s each), its printed table beside it;
#       rendered whole into the page and map by map into docs/results/exact_maps.md
#   datagen_{paper,car,car_lattice,car_union}.jsonl   cganrrt datagen --benchmark on a slice of
#       each dataset config (450, 120, 60 and 60 training maps, 2 threads)
#   startup.jsonl   scripts/bench_startup.py: whole processes and the first prediction (10 runs)
#   guidance.jsonl   cganrrt-bench-guidance: the bundled model's region, its growth, the bridge's
#       worst case and the corridor at 256, 1024 and 4096 px (3 repeats)
#   train_{cpu,paper,default}.jsonl   cganrrt train --benchmark: a training step and inference of
#       configs/cpu.yaml, configs/paper.yaml and the default model's recipe, C++ against the Python
#       reference (bench/train_reference.py, where python3-torch is installed)
#   inference.jsonl   cganrrt-bench-inference: the paper-faithful model's decoder as exported and
#       rewritten, on 1 and 2 threads (40 passes)
#   executors.jsonl   cganrrt-bench-inference --first-pass: a new process's first passes of the
#       bundled model under each graph executor setting, 5 processes each
# A step whose records exist is kept (FORCE=1 measures again), so a stopped run resumes. Then
# scripts/report.py fills the page's markers. Timings need an otherwise idle machine: about
# 35 minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/apps/cganrrt/cganrrt
ompl=$root/build/apps/bench_ompl/cganrrt-bench-ompl
exact=$root/build/apps/bench_exact/cganrrt-bench-exact
guidance=$root/build/apps/bench_guidance/cganrrt-bench-guidance
inference=$root/build/apps/bench_inference/cganrrt-bench-inference
movingai=$root/../shared/movingai
res=$root/results/benchmarks
mkdir -p "$res"
stale() { [[ ! -s $res/$1 || ${FORCE:-0} == 1 ]]; }  # stale RECORDS: to measure (again)
if [[ -x $ompl ]] && stale ompl_maps.jsonl; then
  "$ompl" --seeds 30 --seconds 1 --records "$res/ompl_maps.jsonl" >"$res/ompl_maps.txt"
fi
if [[ -d $movingai ]] && stale exact_movingai.jsonl; then
  "$exact" --scenarios 50 --baseline 2 --baseline-seconds 10 --records "$res/exact_movingai.jsonl" \
    "$movingai"/*.map >"$res/exact_movingai.txt"
fi
datagen() {  # datagen NAME CONFIG MAPS
  stale "datagen_$1.jsonl" || return 0
  "$bin" datagen --config "$root/$2" --maps "$3" --benchmark --threads 2 \
    --records "$res/datagen_$1.jsonl"
}
datagen paper configs/datagen.yaml 450
datagen car configs/datagen_car.yaml 120
datagen car_lattice configs/datagen_car_lattice.yaml 60
datagen car_union experiments/configs/datagen_car_union.yaml 60
python=/usr/bin/python3
[[ -x $python ]] || python=python3
if stale startup.jsonl; then
  "$python" "$root/scripts/bench_startup.py" --runs 10 --records "$res/startup.jsonl" \
    >"$res/startup.txt"
fi
if [[ -x $guidance ]] && stale guidance.jsonl; then
  "$guidance" --sizes 256,1024,4096 --repeats 3 --records "$res/guidance.jsonl" >"$res/guidance.txt"
fi
train_bench() {  # train_bench NAME CONFIG STEPS (the config relative to the root: the rows' names)
  stale "train_$1.jsonl" || return 0
  (cd "$root" && "$bin" train --config "$2" --benchmark "$3" --records "$res/train_$1.jsonl" \
    >"$res/train_$1.txt")
}
train_bench cpu configs/cpu.yaml 10
train_bench paper configs/paper.yaml 3
train_bench default experiments/configs/full_b.yaml 10
if [[ -x $inference ]] && stale executors.jsonl; then
  rm -f "$res/executors.jsonl.part"
  for _ in 1 2 3 4 5; do
    for e in fixed profiling frozen; do
      "$inference" --model "$root/models/default/gen.pt" --first-pass "$e" \
        --records "$res/executors.jsonl.part" >/dev/null
    done
  done
  mv "$res/executors.jsonl.part" "$res/executors.jsonl"
fi
if [[ -x $inference ]] && stale inference.jsonl; then
  "$inference" --model "$root/models/paper_cpu/gen.pt" --reps 40 --records "$res/inference.jsonl" \
    >"$res/inference.txt"
fi
report() {
  "$python" "$root/scripts/report.py" --out "$root/docs/results" --doc "$root/docs/benchmarks.md" \
    "$@"
}
[[ -s $res/ompl_maps.jsonl ]] && report "$res/ompl_maps.jsonl" --name ompl_maps --by family
if [[ -s $res/exact_movingai.jsonl ]]; then
  report "$res/exact_movingai.jsonl" --name exact --by none
  # Each map's own table, linked from the page (docs/results/exact_maps.md).
  "$python" "$root/scripts/report.py" "$res/exact_movingai.jsonl" --out "$root/docs/results" \
    --name exact_maps --by map
fi
report --name datagen --by none "paper preset=$res/datagen_paper.jsonl" \
  "car, RRT runs=$res/datagen_car.jsonl" "car, lattice=$res/datagen_car_lattice.jsonl" \
  "car, both=$res/datagen_car_union.jsonl"
for name in startup guidance; do
  if [[ -s $res/$name.jsonl ]]; then report "$res/$name.jsonl" --name "$name" --by size; fi
done
report --name training --by none "$res"/train_{cpu,paper,default}.jsonl
if [[ -s $res/executors.jsonl ]]; then report "$res/executors.jsonl" --name executors --by none; fi
if [[ -s $res/inference.jsonl ]]; then
  report "$res/inference.jsonl" --name inference --by none --rows "1 thread" "2 threads"
  report "$res/inference.jsonl" --name inference_blocks --by none \
    --rows "1 thread, one block rewritten" "2 threads, one block rewritten"
fi
