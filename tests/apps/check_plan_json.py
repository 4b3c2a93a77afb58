"""Checks the keys and invariants of a `cganrrt plan --json` record."""
import json
import math
import sys

j = json.load(open(sys.argv[1]))
required = ["status", "path", "length", "iterations", "nodes", "time_s", "first_solution",
            "improvements", "optimal_length", "optimum_time_s", "seed", "planner"]
missing = [k for k in required if k not in j]
assert not missing, f"missing keys {missing}"
assert j["status"] == "solved", j["status"]
path = j["path"]
assert path[0] == [8, 32] and path[-1] == [56, 32], (path[0], path[-1])
length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
assert abs(length - j["length"]) < 1e-6, (length, j["length"])
assert j["length"] >= j["optimal_length"] - 1e-9
fs = j["first_solution"]
assert set(fs) == {"time_s", "iteration", "nodes", "length"}, fs
lengths = [fs["length"]] + [m["length"] for m in j["improvements"]]
assert all(a > b for a, b in zip(lengths, lengths[1:])), "improvements must decrease"
assert j["seed"] == 4 and j["planner"] == "rrtstar"
print("ok")
