"""The Python module against the command line on the same runs: same seeds, same results, and the
planning time each reports (time_s) side by side, with the ratio.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vs_cli.py [SEEDS] [PLANNER...]
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import cganrrt

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
cli = os.path.join(root, "build/apps/cganrrt/cganrrt")
example = os.path.join(root, "maps/example.png")
seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 10
planners = sys.argv[2:] or ["rrtstar", "cgan-rrtstar"]

print(f"# cganrrt plan (CLI) vs cganrrt.plan (Python): maps/example.png, 12,12 -> 244,244, "
      f"--stop-within 1, seeds 1..{seeds}")
print("| planner | same result (seeds) | CLI time_s median | Python time_s median | Python / CLI "
      "| Python call wall median |")
print("|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "run.json")
    for planner in planners:
        same, t_cli, t_py, wall = 0, [], [], []
        for seed in range(1, seeds + 1):
            subprocess.run([cli, "plan", "--map", example, "--start", "12,12", "--goal", "244,244",
                            "--planner", planner, "--seed", str(seed), "--stop-within", "1",
                            "--json", out], check=True, capture_output=True)
            c = json.load(open(out))
            t0 = time.perf_counter()
            p = cganrrt.plan(example, (12, 12), (244, 244), planner=planner, seed=seed,
                             stop_within=1)
            wall.append(time.perf_counter() - t0)
            same += int(p.iterations == c["iterations"] and p.nodes == c["nodes"]
                        and np.allclose(p.path, np.array(c["path"]), rtol=0, atol=1e-9))
            t_cli.append(c["time_s"])
            t_py.append(p.time_s)
        mc, mp = np.median(t_cli), np.median(t_py)
        print(f"| {planner} | {same}/{seeds} | {1e3 * mc:.1f} ms | {1e3 * mp:.1f} ms | "
              f"{mp / mc:.2f} | {1e3 * np.median(wall):.1f} ms |")
