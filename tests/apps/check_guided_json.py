"""Checks that a guided `cganrrt plan --json` record was really guided.

Usage: check_guided_json.py FILE [key=value ...]; each key=value is a further check:
  scale=S     model_view.scale is S        bridged=1  region_bridge_px > 0
  size=N      model_view.size is N         guidance=TEXT  the guidance names TEXT
"""
import json
import math
import sys

j = json.load(open(sys.argv[1]))
checks = dict(arg.split("=", 1) for arg in sys.argv[2:])
assert j["status"] == "solved", j["status"]
assert j["region_px"] > 0, "the region is empty: the run was not guided"
assert j["guided_from_iteration"] >= 1, j["guided_from_iteration"]
assert j["guidance_s"] > 0, j["guidance_s"]
path = j["path"]
assert path[0] == j["start"] and path[-1] == j["goal"], (path[0], path[-1])
length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
assert abs(length - j["length"]) < 1e-6, (length, j["length"])
assert j["length"] >= j["optimal_length"] - 1e-9
if "scale" in checks:
    assert abs(j["model_view"]["scale"] - float(checks["scale"])) < 1e-9, j["model_view"]
if "size" in checks:
    assert j["model_view"]["size"] == int(checks["size"]), j["model_view"]
if "bridged" in checks:
    assert (j["region_bridge_px"] > 0) == (checks["bridged"] == "1"), j["region_bridge_px"]
if "guidance" in checks:
    assert checks["guidance"] in j["guidance"], j["guidance"]
print("guided-ok")
