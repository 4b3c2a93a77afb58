#!/usr/bin/env bash
# distributed_test.sh replicas|equivalence|kill CGANRRT OUT DATA_DIR PORT: data-parallel training
# with 2 ranks on 127.0.0.1, launched as torchrun would (RANK, WORLD_SIZE, MASTER_ADDR,
# MASTER_PORT).
#   replicas     the ranks end with bit-identical weights (the hash each rank logs), gen.pt
#                records world_size 2, and the run's timing record holds its 2 ranks and rank
#                0's collectives
#   equivalence  2 ranks x batch 1 train the same weights as 1 process x batch 1 x accumulate 2
#                (dropout off; BatchNorm normalises per micro-batch in both), to float tolerance
#   kill         SIGKILL of rank 1 makes rank 0 exit non-zero within 120 s with a one-line
#                error; both restarted with --resume finish with the weights of an uninterrupted
#                run; a resume with another world size is refused
set -euo pipefail
mode=$1 bin=$2 out=$3 data=$4 port=$5
rm -rf "$out"
mkdir -p "$out"
"$bin" datagen --config "$data/datagen_64.yaml" --out "$out/ds" >"$out/datagen.log" 2>&1

fail() { echo "distributed_test: $*" >&2; exit 1; }

# ranks CONFIG RUN_DIR [train args...]: 2 ranks in the background; their pids in $pids.
ranks() {
  local config=$1 dir=$2
  shift 2
  pids=()
  for r in 0 1; do
    RANK=$r WORLD_SIZE=2 LOCAL_RANK=$r MASTER_ADDR=127.0.0.1 MASTER_PORT=$port \
      "$bin" train --config "$config" --data "$out/ds" --out "$dir" "$@" >"$dir.rank$r.log" 2>&1 &
    pids+=($!)
  done
}
hash_of() { sed -n 's/.*weights fnv1a \([0-9a-f]*\).*/\1/p' "$1" | tail -1; }

case $mode in
  replicas)
    ranks "$data/train_kill.yaml" "$out/run" --records "$out/run.jsonl"
    wait "${pids[0]}" || fail "rank 0 failed: $(tail -2 "$out/run.rank0.log")"
    wait "${pids[1]}" || fail "rank 1 failed: $(tail -2 "$out/run.rank1.log")"
    h0=$(hash_of "$out/run.rank0.log")
    h1=$(hash_of "$out/run.rank1.log")
    [[ -n $h0 && $h0 == "$h1" ]] || fail "replicas differ: rank 0 $h0, rank 1 $h1"
    [[ $(wc -l <"$out/run/losses.csv") -eq 6 ]] || fail "expected 5 epochs in losses.csv"
    /usr/bin/python3 - "$out/run/gen.pt" <<'EOF' || fail "gen.pt does not record world_size 2"
import json, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
meta = json.loads(z.read(next(n for n in z.namelist() if n.endswith("extra/cganrrt.json"))))
sys.exit(0 if meta["training"]["world_size"] == 2 else 1)
EOF
    /usr/bin/python3 - "$out/run.jsonl" <<'EOF' || fail "the run's timing record (above)"
import json, sys
(r,) = [json.loads(line) for line in open(sys.argv[1])]
assert r["schema"] == "cganrrt.timing/1" and r["command"] == "train", r
assert r["counts"]["ranks"] == 2 and r["counts"]["gradient kB a step"] > 0, r["counts"]
s = r["stage_ms"]
assert 0 < s["collectives"] <= s["training steps"] and s["a sample"] > 0, s
assert abs(s["waiting for the slowest rank"] + s["transfer"] - s["collectives"]) < 1e-6, s
EOF
    echo "replicas equal: $h0"
    ;;
  equivalence)
    base=$(sed -e 's/batch_size: 2/batch_size: 1/' "$data/train_kill.yaml")
    printf '%s\n' "$base" | sed -e 's/^model:/model:\n  dropout: 0/' >"$out/ranks.yaml"
    printf '%s\n  accumulate: 2\n' "$(cat "$out/ranks.yaml")" >"$out/single.yaml"
    ranks "$out/ranks.yaml" "$out/two"
    wait "${pids[0]}" && wait "${pids[1]}" || fail "the 2-rank run failed: $(tail -2 "$out/two.rank0.log")"
    "$bin" train --config "$out/single.yaml" --data "$out/ds" --out "$out/one" >"$out/one.log" 2>&1 ||
      fail "the 1-process run failed: $(tail -2 "$out/one.log")"
    /usr/bin/python3 - "$out/two/checkpoint.pt" "$out/one/checkpoint.pt" "$out/two/losses.csv" \
        "$out/one/losses.csv" <<'EOF' || fail "the two runs differ (above)"
import csv, sys
# The losses of every epoch (means over all samples) and the exported generators' weights.
two, one = (list(csv.DictReader(open(f))) for f in sys.argv[3:5])
worst = 0.0
for a, b in zip(two, one):
    for k in ("loss_d", "loss_g_gan", "loss_g_l1"):
        worst = max(worst, abs(float(a[k]) - float(b[k])) / max(1e-12, abs(float(b[k]))))
print(f"largest relative loss difference over {len(one)} epochs: {worst:.2e}")
sys.exit(0 if len(two) == len(one) == 5 and worst < 1e-4 else 1)
EOF
    /usr/bin/python3 - "$out/two/gen.pt" "$out/one/gen.pt" <<'EOF' || fail "the generators differ"
import sys, torch
a, b = (dict(torch.jit.load(f).named_parameters()) for f in sys.argv[1:3])
assert a.keys() == b.keys()
worst = max(((a[k] - b[k]).abs().max() / (b[k].abs().max() + 1e-12)).item() for k in a)
print(f"largest relative weight difference over {len(a)} tensors: {worst:.2e}")
sys.exit(0 if worst < 1e-3 else 1)
EOF
    ;;
  kill)
    # Long enough (30 epochs, a few seconds) to be killed in the middle.
    sed -e 's/epochs: 3/epochs: 28/' "$data/train_kill.yaml" >"$out/long.yaml"
    ranks "$out/long.yaml" "$out/ref"
    wait "${pids[0]}" && wait "${pids[1]}" || fail "the uninterrupted run failed"
    ref=$(hash_of "$out/ref.rank0.log")
    ranks "$out/long.yaml" "$out/run"
    # Kill rank 1 once the first epoch's checkpoint exists and the second epoch is under way.
    for _ in $(seq 600); do [[ -f $out/run/checkpoint.pt ]] && break; sleep 0.05; done
    [[ -f $out/run/checkpoint.pt ]] || fail "no checkpoint within 30 s"
    sleep 0.5
    kill -0 "${pids[1]}" 2>/dev/null || fail "rank 1 ended before it could be killed (the run is too short)"
    kill -KILL "${pids[1]}"
    wait "${pids[1]}" 2>/dev/null || true
    start=$(date +%s)
    rc=0
    wait "${pids[0]}" || rc=$?
    took=$(( $(date +%s) - start ))
    [[ $rc -ne 0 ]] || fail "rank 0 exited 0 after rank 1 was killed"
    (( took <= 120 )) || fail "rank 0 took ${took}s to notice (limit 120 s)"
    grep -q "^\[error\].*rank 0 of 2" "$out/run.rank0.log" ||
      fail "rank 0's error line does not name the failed rank: $(tail -1 "$out/run.rank0.log")"
    echo "rank 0 exited $rc after ${took}s: $(grep '^\[error\]' "$out/run.rank0.log" | head -1)"
    ranks "$out/long.yaml" "$out/run" --resume
    wait "${pids[0]}" && wait "${pids[1]}" || fail "the resumed run failed: $(tail -2 "$out/run.rank0.log")"
    got=$(hash_of "$out/run.rank0.log")
    [[ $got == "$ref" ]] || fail "resumed weights $got differ from the uninterrupted run's $ref"
    set +e
    msg=$("$bin" train --config "$out/long.yaml" --data "$out/ds" --out "$out/run" --resume 2>&1)
    set -e
    grep -q "written by a run of 2 rank(s); resume it with WORLD_SIZE=2" <<<"$msg" ||
      fail "a 1-process resume of a 2-rank checkpoint was not refused: $msg"
    echo "resumed exactly: $got"
    ;;
  *) fail "unknown mode $mode" ;;
esac
echo distributed-ok
