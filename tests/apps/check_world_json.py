"""Checks a `cganrrt plan --frame world` record on tests/data/ros/map.yaml (64 x 64 px, resolution
0.05 m, origin [0, 0, 0]): the pixel path maps to path_world by map_server's rule, the world path
starts and ends at the given metres, and length_world is the pixel length times the resolution."""
import json
import math
import sys

r = json.load(open(sys.argv[1]))
res, (ox, oy, yaw), h = r["resolution"], r["origin"], 64
assert r["frame"] == "world" and r["status"] == "solved", r["status"]
assert (res, ox, oy, yaw) == (0.05, 0.0, 0.0, 0.0), r["origin"]
assert len(r["path"]) == len(r["path_world"]) >= 2
for (px, py), (wx, wy) in zip(r["path"], r["path_world"]):
    assert math.isclose(wx, ox + px * res, abs_tol=1e-9) and math.isclose(wy, oy + (h - py) * res, abs_tol=1e-9), (px, py, wx, wy)
assert math.isclose(r["path_world"][0][0], 0.425, abs_tol=1e-9) and math.isclose(r["path_world"][0][1], 1.575, abs_tol=1e-9)
assert math.isclose(r["path_world"][-1][0], 2.825, abs_tol=1e-9) and math.isclose(r["path_world"][-1][1], 1.575, abs_tol=1e-9)
assert r["path"][0] == [8.5, 32.5], r["path"][0]
assert math.isclose(r["length_world"], r["length"] * res, rel_tol=1e-12)
walked = sum(math.dist(a, b) for a, b in zip(r["path_world"], r["path_world"][1:]))
assert math.isclose(walked, r["length_world"], rel_tol=1e-9), (walked, r["length_world"])
assert math.isclose(r["optimal_length_world"], r["optimal_length"] * res, rel_tol=1e-12)
print("world-ok")
