"""How long cganrrt takes to answer: whole-process times and the first prediction against warm ones.

Usage: bench_startup.py [--build DIR] [--runs N] [--sizes 256,512,1024] [--records FILE]

Prints the median over N runs (default 10) of:
- the wall time of whole processes: `cganrrt --help`, and an exact plan on maps/example.png
  written to JSON;
- for a cgan plan (the bundled model) on a generated rooms map of each size, each in a new
  process: the time to open LibTorch, to load the model (libtorch_load_s, model_load_s), and the
  first prediction (inference_s);
- the same in Python, which keeps the loaded model: the first prediction of a new process, and
  three more there (warm), in N processes; the first over the warm one.
With --records, every run is also a cganrrt.timing/1 record in FILE (docs/records.md; rendered
by scripts/report.py --by size), written whole at the end.
Run it on an idle machine; pause background jobs first (kill -STOP).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

WARM = """
import json, sys
sys.path.insert(0, sys.argv[1])
import cganrrt
size, seed0 = int(sys.argv[2]), int(sys.argv[3])
goal = (size - 12, size - 12)
times = []
for seed in range(seed0, seed0 + 4):
    r = cganrrt.plan(sys.argv[4], (10, 10), goal, planner="cgan-rrtstar", iterations=1, seed=seed)
    times.append(json.loads(r.json)["inference_s"])
print(json.dumps(times))
"""


def wall(command, runs):
    """The wall times of `runs` whole processes, in seconds."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return times


def record(row, size, stage_s):
    """A cganrrt.timing/1 record of one run (of a map `size` px wide, None for none): each stage's
    time (seconds in, ms out)."""
    r = {"schema": "cganrrt.timing/1", "command": "bench_startup.py", "row": row,
         "stage_ms": {k: 1000 * v for k, v in stage_s.items()}, "counts": {},
         "machine": {"cores": os.cpu_count(), "load": os.getloadavg()[0]}}
    return r if size is None else {**r, "size": size}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--sizes", default="256,512,1024")
    parser.add_argument("--records", help="also write every run as a record to this file")
    args = parser.parse_args()
    records = []
    cli = os.path.join(args.build, "apps", "cganrrt", "cganrrt")
    n = args.runs
    with tempfile.TemporaryDirectory() as scratch:
        out = os.path.join(scratch, "out.json")
        exact = [cli, "plan", "--map", os.path.join(ROOT, "maps", "example.png"), "--start",
                 "12,12", "--goal", "244,244", "--planner", "exact", "--json", out]
        print(f"{'whole process (median of ' + str(n) + ')':44} {'ms':>8}")
        for row, command in (("cganrrt --help", [cli, "--help"]),
                             ("cganrrt plan --planner exact --json", exact)):
            times = wall(command, n)
            records += [record(row, None, {"whole process": t}) for t in times]
            print(f"{row:44} {1000 * statistics.median(times):8.1f}")
        print()
        print(f"{'':6} {'cganrrt plan, new processes':^37} {'Python, first in a process':^30}")
        print(f"{'map px':>6} {'libtorch s':>10} {'load s':>7} {'first ms':>9} {'':8} "
              f"{'first ms':>9} {'warm ms':>8} {'first/warm':>10}")
        for size in (int(s) for s in args.sizes.split(",")):
            map_png = os.path.join(scratch, f"rooms{size}.png")
            subprocess.run([cli, "makemap", "--family", "rooms", "--size", str(size), "--seed", "3",
                            "--out", map_png], check=True, stderr=subprocess.DEVNULL)
            first = {"libtorch_load_s": [], "model_load_s": [], "inference_s": []}
            for seed in range(n):
                # One iteration: the plan ends unsolved (exit 3) once its region is predicted.
                done = subprocess.run([cli, "plan", "--map", map_png, "--start", "10,10", "--goal",
                                       f"{size - 12},{size - 12}", "--planner", "cgan-rrtstar",
                                       "--iterations", "1", "--seed", str(seed), "--json", out],
                                      stderr=subprocess.DEVNULL)
                if done.returncode not in (0, 3):
                    sys.exit(f"cganrrt plan failed with exit code {done.returncode}")
                with open(out) as f:
                    report = json.load(f)
                for key, values in first.items():
                    values.append(report[key])
                records.append(record("cganrrt plan, new process", size, {
                    "LibTorch": report["libtorch_load_s"], "model load": report["model_load_s"],
                    "first prediction": report["inference_s"]}))
            firsts, warm = [], []
            for seed in range(n):
                times = json.loads(subprocess.run(
                    [sys.executable, "-c", WARM, os.path.join(args.build, "python"), str(size),
                     str(seed), map_png], check=True, capture_output=True, text=True).stdout)
                firsts.append(times[0])
                warm += times[1:]
                records.append(record("Python, first in a process", size, {
                    "first prediction": times[0],
                    "warm prediction": statistics.median(times[1:])}))
            p_ms = 1000 * statistics.median(firsts)
            w_ms = 1000 * statistics.median(warm)
            print(f"{size:6} {statistics.median(first['libtorch_load_s']):10.3f} "
                  f"{statistics.median(first['model_load_s']):7.3f} "
                  f"{1000 * statistics.median(first['inference_s']):9.1f} {'':8} {p_ms:9.1f} "
                  f"{w_ms:8.1f} {p_ms / w_ms:10.2f}")
    if args.records:
        with open(args.records + ".tmp", "w") as f:
            f.writelines(json.dumps(r) + "\n" for r in records)
        os.replace(args.records + ".tmp", args.records)


if __name__ == "__main__":
    main()
