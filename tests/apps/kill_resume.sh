#!/usr/bin/env bash
# kill_resume.sh datagen|train CGANRRT OUT DATA_DIR [KILLS]: runs a job once uninterrupted, then
# again while killing it with SIGKILL at random moments (KILLS times, default 5) and restarting
# it each time, and passes when the interrupted job ends with exactly the same result: the same
# dataset bytes (datagen) or the same loss history (train), with no temporary files left.
set -euo pipefail
mode=$1 bin=$2 out=$3 data=$4 kills=${5:-5}
rm -rf "$out"
mkdir -p "$out"
log=$out/log.txt
RANDOM=$$

case $mode in
  datagen)
    job() { "$bin" datagen --maps 40 --threads 2 --out "$1"; }
    restart() { job "$1"; }
    ;;
  train)
    "$bin" datagen --config "$data/datagen_64.yaml" --out "$out/ds" >>"$log" 2>&1
    job() { "$bin" train --config "$data/train_kill.yaml" --data "$out/ds" --out "$1"; }
    restart() {
      if [[ -f $1/checkpoint.pt ]]; then
        "$bin" train --config "$data/train_kill.yaml" --data "$out/ds" --out "$1" --resume
      else
        rm -rf "$1"
        job "$1"
      fi
    }
    ;;
  *) echo "kill_resume.sh: unknown mode $mode" >&2; exit 2 ;;
esac

start=$(date +%s.%N)
job "$out/ref" >>"$log" 2>&1
ref_seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
killed=0
for ((k = 0; k < kills; ++k)); do
  restart "$out/run" >>"$log" 2>&1 &
  pid=$!
  # A random moment within the uninterrupted run's duration.
  delay=$(awk -v t="$ref_seconds" -v r="$RANDOM" 'BEGIN { printf "%.3f", t * (r % 1000) / 1000 }')
  sleep "$delay"
  if kill -0 "$pid" 2>/dev/null; then
    # $pid is the background subshell; kill its child (the job) first, or the job would live on
    # as an orphan and race the next restart.
    pkill -KILL -P "$pid" 2>/dev/null || true
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    killed=$((killed + 1))
    echo "kill $k after ${delay}s" >>"$log"
  else
    wait "$pid" || { echo "kill_resume.sh: the run failed on its own (log: $log)" >&2; tail -5 "$log" >&2; exit 1; }
    echo "run $k finished before its kill at ${delay}s" >>"$log"
    break
  fi
done
restart "$out/run" >>"$log" 2>&1 || { echo "kill_resume.sh: the final restart failed" >&2; tail -5 "$log" >&2; exit 1; }

if find "$out/run" -name '*.tmp-*' | grep -q .; then
  echo "kill_resume.sh: temporary files left behind" >&2
  exit 1
fi
case $mode in
  datagen)
    diff -r "$out/ref" "$out/run" >/dev/null || { echo "kill_resume.sh: the dataset differs from an uninterrupted run" >&2; diff -rq "$out/ref" "$out/run" | head >&2; exit 1; }
    ;;
  train)
    # Losses, validation scores and learning rate per epoch; wall-clock columns differ.
    for r in ref run; do cut -d, -f1-7 "$out/$r/losses.csv" >"$out/$r.losses"; done
    cmp -s "$out/ref.losses" "$out/run.losses" || { echo "kill_resume.sh: the loss history differs from an uninterrupted run" >&2; diff "$out/ref.losses" "$out/run.losses" >&2; exit 1; }
    test -s "$out/run/gen.pt"
    ;;
esac
echo "kill-resume-ok: $mode, $killed SIGKILLs survived, result identical to an uninterrupted run (${ref_seconds}s)"
