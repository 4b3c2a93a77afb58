"""Checks the car fields of a `cganrrt plan --vehicle ... --json` record: the vehicle, poses as
[x, y, yaw], a dense path at most 0.5 px apart that starts and ends at the requested poses and is as
long as the reported length, and the point robot's optimum as a lower bound only."""
import json
import math
import sys

j = json.load(open(sys.argv[1]))
motion = sys.argv[2]
assert j["status"] == "solved", j["status"]
v = j["vehicle"]
assert v["motion"] == motion and v["turning_radius"] > 0 and v["robot_radius"] >= 0, v
assert all(len(p) == 3 for p in j["path"]), "path points are [x, y, yaw]"
dense = j["path_dense"]
assert all(len(p) == 4 and p[3] in (1, -1) for p in dense), "dense points are [x, y, yaw, gear]"
assert dense[0][:3] == j["start"] and j["path"][0] == j["start"], (dense[0], j["start"])
assert max(abs(a - b) for a, b in zip(dense[-1][:3], j["goal"])) < 1e-9, (dense[-1], j["goal"])
steps = [math.dist(a[:2], b[:2]) for a, b in zip(dense, dense[1:])]
assert max(steps) <= 0.5 + 1e-9, max(steps)
# Chords are never longer than the arcs; at 0.5 px they are within a hair of them.
assert sum(steps) <= j["length"] + 1e-9 and sum(steps) >= j["length"] * 0.999, (sum(steps), j["length"])
if motion == "dubins":
    assert all(p[3] == 1 for p in dense), "a Dubins car never reverses"
assert j["optimal_length"] is None and j["lower_bound_2d"] <= j["length"] + 1e-9
print("car-ok")
