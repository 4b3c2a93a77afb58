#!/usr/bin/env bash
# Measures what planning costs in memory on large maps (peak resident set size of `cganrrt plan`)
# and prints the per-pixel and per-node figures quoted in docs/reliability.md, plus the wall time
# of time-limited runs on large maps and of a map whose exact optimum exceeds its budget.
#   scripts/limits.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build}/apps/cganrrt/cganrrt
work=$(mktemp -d /tmp/cganrrt-limits.XXXXXX)
trap 'rm -rf "$work"' EXIT

# peak KiB and wall seconds of one command, as "KIB SECONDS"
measure() {
  python3 - "$@" <<'PY'
import resource, subprocess, sys, time
t = time.monotonic()
r = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
if r.returncode not in (0, 3):
    sys.exit("limits.sh: command failed: " + " ".join(sys.argv[1:]))
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, round(time.monotonic() - t, 2))
PY
}

echo "map pixels (rrt, 10 iterations): peak RSS"
declare -A px_rss
for s in 1024 2048 4096; do
  "$bin" makemap --family rectangles --size $s --seed 2 --out "$work/r$s.png" >/dev/null 2>&1
  read -r kib secs < <(measure "$bin" plan --map "$work/r$s.png" --start 1,1 --goal 3,3 --planner rrt --iterations 10)
  px_rss[$s]=$kib
  printf '  %5dx%-5d %8d KiB\n' $s $s "$kib"
done
awk -v a="${px_rss[1024]}" -v b="${px_rss[4096]}" 'BEGIN {
  printf "  => %.1f bytes per map pixel (1024^2 -> 4096^2)\n", (b - a) * 1024 / (4096 * 4096 - 1024 * 1024) }'

echo "tree nodes (rrtstar on maps/example.png, 256x256): peak RSS"
declare -A node_rss
for n in 100000 800000; do
  read -r kib secs < <(measure "$bin" plan --map "$root/maps/example.png" --start 12,12 --goal 244,244 --iterations $n --time-limit 600 --json "$work/n$n.json")
  node_rss[$n]=$kib
  nodes=$(python3 -c "import json; print(json.load(open('$work/n$n.json'))['nodes'])")
  printf '  %7d iterations, %7d nodes %8d KiB\n' $n "$nodes" "$kib"
  eval "nodes_$n=$nodes"
done
awk -v a="${node_rss[100000]}" -v b="${node_rss[800000]}" -v na="$nodes_100000" -v nb="$nodes_800000" 'BEGIN {
  printf "  => %.0f bytes per tree node\n", (b - a) * 1024 / (nb - na) }'

echo "time limits on large maps (rrtstar --time-limit 2, default 200000 iterations lifted)"
for s in 2048 4096; do
  read -r kib secs < <(measure "$bin" plan --map "$work/r$s.png" --start 1,1 --goal $((s - 2)),$((s - 2)) --iterations 100000000 --time-limit 2)
  printf '  %5dx%-5d wall %5.2f s (map load, optimum, 2 s planning), peak %d KiB\n' $s $s "$secs" "$kib"
done

echo "an exact optimum over budget (1024x1024 of 5% pixel noise, --optimum-time-limit 3)"
python3 - "$work/noise.pgm" <<'PY'
import random, sys
random.seed(1)
w = 1024
px = bytearray(255 if (x < 40 and y < 40) or (x > w - 40 and y > w - 40) or random.random() >= 0.05 else 0
               for y in range(w) for x in range(w))
open(sys.argv[1], "wb").write(b"P5\n%d %d\n255\n" % (w, w) + bytes(px))
PY
read -r kib secs < <(measure "$bin" plan --map "$work/noise.pgm" --start 10,10 --goal 1010,1010 --time-limit 2 --optimum-time-limit 3 --json "$work/noise.json")
python3 -c "import json; j=json.load(open('$work/noise.json')); print('  optimal_length', j['optimal_length'], '| over budget', j['optimum_over_budget'], '| optimum', round(j['optimum_time_s'], 2), 's | wall $secs s | peak $kib KiB')"

echo "guided planning per map pixel (10 iterations; the region's whole pipeline runs): peak RSS"
python3 - "$work/r8192.pgm" <<'PY'
import random, sys
random.seed(3)
w = 8192
img = bytearray(b"\xff" * (w * w))
for _ in range(60):  # rectangles away from the corners, like the makemap maps
    x0, y0 = random.randrange(64, w - 1024), random.randrange(64, w - 1024)
    x1, y1 = x0 + random.randrange(64, 900), y0 + random.randrange(64, 900)
    for y in range(y0, y1):
        img[y * w + x0:y * w + x1] = b"\x00" * (x1 - x0)
open(sys.argv[1], "wb").write(b"P5\n%d %d\n255\n" % (w, w) + bytes(img))
PY
declare -A guided_rss
for planner in cgan-rrtstar corridor-rrtstar; do
  for s in 2048 4096 8192; do
    map=$work/r$s.png
    [[ $s == 8192 ]] && map=$work/r8192.pgm
    read -r kib secs < <(measure "$bin" plan --map "$map" --start 1,1 --goal $((s - 2)),$((s - 2)) --planner $planner --iterations 10 --optimum-time-limit 1)
    guided_rss[$planner$s]=$kib
    printf '  %-16s %5dx%-5d %8d KiB, wall %6.2f s\n' $planner $s $s "$kib" "$secs"
  done
  awk -v a="${guided_rss[${planner}2048]}" -v b="${guided_rss[${planner}8192]}" -v p=$planner 'BEGIN {
    printf "  => %s: %.1f bytes per map pixel (2048^2 -> 8192^2); the plan estimate allows 64\n", p, (b - a) * 1024 / (8192 * 8192 - 2048 * 2048) }'
done
