#!/usr/bin/env bash
# The car model, end to end and resumable (rerun it after any interruption; finished steps are
# skipped):
#   nohup experiments/car_model.sh > runs/car_model.log 2>&1 &
# 1. the training and validation splits of the car dataset the model learns from
#    (configs/datagen_car_lattice.yaml, data/car_lattice), and the validation and test splits of
#    the one it is measured on (configs/datagen_car.yaml, data/car; datagen keeps what an earlier
#    run wrote), at nice 19 on 2 threads;
# 2. configs/car.yaml as 2 ranks x 1 thread at nice 19 into runs/car
#    (experiments/train_local.sh continues its checkpoint); the bundled model is this run
#    trained 12 epochs longer (models/car/README.md);
# 3. its threshold calibrated on the validation split (runs/car/calibrated.pt,
#    results/car_learned/calibrate);
# 4. a car's headings in the region, compared on the validation split: the connectivity test and
#    the planning benchmark (6 problems a family, 2 seeds, 3 s) with each --region-headings of
#    CAR_HEADINGS (flow and uniform unless set; own for a heading model)
#    (results/car_learned/val_headings_{flow,uniform}_*); the steps after it use the default, own
#    (a model without a heading output: flow);
# 5. the test splits scored for cars (cganrrt eval) with the calibrated model, the 2-D corridor,
#    the heading-aware corridor, the training dataset's own truth (the model's target) and the
#    whole free space (any region's ceiling)
#    (results/car_learned/eval_{cgan,corridor,corridor_se2,truth,free}), on
#    the first CAR_EVAL_LIMIT maps of each split (all unless set; the heading-aware corridor's
#    searches take seconds a map, so it scores the first CAR_SE2_LIMIT, 50 unless set);
# 6. Table I for cars on the test splits (cganrrt bench, 2 seeds, 3 s, no overlapped inference):
#    each map's own car (results/car_learned/bench; CAR_PROBLEMS problems per family, 8 unless
#    set), and every car at turning radius 25 px (results/car_learned/bench_r25; CAR_PROBLEMS_R25,
#    6 unless set);
# 6b. the search on the test splits (cganrrt bench, 2 seeds, 3 s): unguided and preferring each
#    region's poses (hybrid-astar, cgan-hybrid-astar, corridor-hybrid-astar at the default
#    --region-weight, chosen on validation by experiments/search_region_weight_sweep.sh), each
#    map's own car (results/car_learned/search; CAR_SEARCH_PROBLEMS problems per family, 40 unless
#    set) and at 25 px (results/car_learned/search_r25; CAR_SEARCH_PROBLEMS_R25, 10 unless set);
# 7. the pictures of docs/RESULTS_cars.md's learned section: the car model's plan on a generated
#    map of a seen and of an unseen family (results/car_learned/plan_{walls,bugtraps}.png).
# CAR_DATAGEN and CAR_DATA train on another car dataset (a config and its directory;
# configs/datagen_car_lattice.yaml and data/car_lattice unless set; with data/car itself, the RRT
# runs' truth, all its splits are made); calibration and measurement stay on data/car's.
# CAR_CONFIG trains another model config (configs/car.yaml unless set). CAR_MAPS=N makes the
# training dataset with N training maps (datagen --maps; its other splits keep their ratio): a
# smaller pilot of a comparison, in a directory of its own (CAR_DATA).
# CAR_RUN and CAR_RESULTS name another run and results directory (runs/car and
# results/car_learned unless set; the paths above are the defaults); CAR_UNTIL=calibrate stops
# after step 3, a candidate's validation figures (experiments/car_truth.sh), and makes only
# data/car's validation split; CAR_UNTIL=validation stops after step 4.
# CAR_MODEL=PATH measures that model instead of training one (steps 4-7 only, on data/car's
# validation and test splits, which it makes if missing); CAR_DATAGEN and CAR_DATA then name the
# dataset it was trained on, whose truth step 5 scores (the defaults are the bundled model's).
# Steps 4, 6 and 6b time planners: keep the machine otherwise idle while they run.
# Pause it while timing anything: pkill -STOP -f 'cganrrt-bin' (-CONT goes on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source experiments/freeze_cganrrt.sh  # sets bin
train_config=${CAR_DATAGEN:-configs/datagen_car_lattice.yaml}
train_data=${CAR_DATA:-data/car_lattice}
maps=()
[[ -n ${CAR_MAPS:-} ]] && maps=(--maps "$CAR_MAPS")
run=${CAR_RUN:-runs/car}
out=${CAR_RESULTS:-results/car_learned}
mkdir -p runs "$out"
step() {  # step NAME COMMAND...: runs COMMAND at nice 19 unless NAME is done
  local name=$1
  shift
  [[ -f $out/$name.done ]] && return 0
  nice -n 19 "$@"
  touch "$out/$name.done"
}
datagen() {  # datagen DONE_FILE CONFIG DIR [OPTION...]: skipped once DONE_FILE is (datagen keeps
  # the samples an earlier run wrote, so a split already made costs it a check)
  [[ -f $1 ]] && return 0
  nice -n 19 "$bin" datagen --config "$2" --out "$3" --threads 2 "${@:4}"
  touch "$1"
}
eval_splits() {  # data/car's validation and test splits (validation alone before calibrate)
  if [[ ${CAR_UNTIL:-} == calibrate ]]; then
    datagen data/car/val.done configs/datagen_car.yaml data/car --splits val
  else
    datagen data/car/eval_splits.done configs/datagen_car.yaml data/car \
      --splits val,test_seen,test_unseen
  fi
}
if [[ -n ${CAR_MODEL:-} ]]; then
  # A model already trained and calibrated (the bundled one: CAR_MODEL=models/car/gen.pt) is
  # measured on the validation and test splits alone; steps 2 and 3 are skipped.
  model=$CAR_MODEL
  eval_splits
else
  model=$run/calibrated.pt
  if [[ $train_data == data/car ]]; then
    datagen data/car/done configs/datagen_car.yaml data/car
  else
    datagen "$train_data/train_val.done" "$train_config" "$train_data" --splits train,val \
      "${maps[@]}"
    eval_splits
  fi
  [[ -f $run/done ]] || {
    CGANRRT=$bin PORT=${PORT:-29620} experiments/train_local.sh \
      "${CAR_CONFIG:-configs/car.yaml}" "$run" --data "$train_data"
    touch "$run/done"
  }
  step calibrate "$bin" calibrate --model "$run/gen.pt" --data data/car --split val \
    --out "$model" --report "$out/calibrate"
  if [[ ${CAR_UNTIL:-} == calibrate ]]; then
    echo "car_model: calibrated; $out/calibrate/calibrate.md"
    exit 0
  fi
fi
for headings in ${CAR_HEADINGS:-flow uniform}; do
  step "val_headings_${headings}_eval" "$bin" eval --data data/car --splits val --model "$model" \
    --region-headings "$headings" --grid 0 --out "$out/val_headings_${headings}_eval"
  step "val_headings_${headings}_bench" "$bin" bench --data data/car --splits val \
    --model "$model" --no-overlap --region-headings "$headings" --problems 6 --seeds 2 \
    --time-limit 3 --out "$out/val_headings_${headings}_bench"
done
if [[ ${CAR_UNTIL:-} == validation ]]; then
  echo "car_model: validation done; $out/val_headings_*"
  exit 0
fi
limit=${CAR_EVAL_LIMIT:-0}
step eval_cgan "$bin" eval --data data/car --model "$model" --limit "$limit" \
  --out "$out/eval_cgan"
step eval_corridor "$bin" eval --data data/car --guidance corridor --grid 0 --limit "$limit" \
  --out "$out/eval_corridor"
# The whole free space: how many test maps the connectivity test's RRT solves at all.
step eval_free "$bin" eval --data data/car --guidance free --grid 0 --limit "$limit" \
  --out "$out/eval_free"
# The model's own target: the training dataset's truth, on that dataset's test splits (made where
# missing; the same families, seed and cars as data/car's).
[[ -f $out/eval_truth.done ]] || datagen "$train_data/test_splits.done" "$train_config" \
  "$train_data" --splits test_seen,test_unseen "${maps[@]}"
step eval_truth "$bin" eval --data "$train_data" --guidance truth --grid 0 --limit "$limit" \
  --out "$out/eval_truth"
step bench "$bin" bench --data data/car --model "$model" --no-overlap \
  --problems "${CAR_PROBLEMS:-8}" --seeds 2 --time-limit 3 --out "$out/bench"
step bench_r25 "$bin" bench --data data/car --model "$model" --no-overlap \
  --turning-radius 25 --problems "${CAR_PROBLEMS_R25:-6}" --seeds 2 --time-limit 3 \
  --out "$out/bench_r25"
search=(--planners hybrid-astar,cgan-hybrid-astar,corridor-hybrid-astar --no-overlap --seeds 2
  --time-limit 3)
step search "$bin" bench --data data/car --model "$model" "${search[@]}" \
  --problems "${CAR_SEARCH_PROBLEMS:-40}" --out "$out/search"
step search_r25 "$bin" bench --data data/car --model "$model" "${search[@]}" \
  --turning-radius 25 --problems "${CAR_SEARCH_PROBLEMS_R25:-10}" --out "$out/search_r25"
# The cgan planner with the car model on maps of the generator's families (makemap's defaults are
# the dataset's): a Reeds-Shepp car through the walls, a Dubins car past the bug traps.
picture() {  # picture FAMILY MOTION START GOAL
  nice -n 19 "$bin" makemap --family "$1" --seed 11 --out "$out/map_$1.png"
  nice -n 19 "$bin" plan --map "$out/map_$1.png" --start "$3" --goal "$4" --vehicle "$2" \
    --turning-radius 16 --robot-radius 2 --planner cgan-rrtstar --model "$model" \
    --iterations 20000 --image "$out/plan_$1.png" --json "$out/plan_$1.json"
}
[[ -f $out/pictures.done ]] || {
  picture walls reeds-shepp 30,30,0 226,226,90
  picture bugtraps dubins 30,128,0 226,128,0
  touch "$out/pictures.done"
}
step eval_corridor_se2 "$bin" eval --data data/car --guidance corridor-se2 --grid 0 \
  --limit "${CAR_SE2_LIMIT:-50}" --out "$out/eval_corridor_se2"
echo "car_model: done; results in $out"
