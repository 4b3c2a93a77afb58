"""Checks eval.json of a car dataset: every map's car drove the connectivity test, the reference
is the car lattice's, and the scores are shares; the truth scored as a region is the truth
(IoU 1, grown to at least its area), the whole free space is all of it, and the record says what
the truth draws (the test dataset's: 4 RRT runs). maps.jsonl beside it holds each map's scores,
one line a map, and its lines sum to eval.json's figures, by split and by motion."""
import json
import os
import sys

j = json.load(open(sys.argv[1]))
assert "car" in j["robot"], j["robot"]
assert "lattice" in j["reference_path"], j["reference_path"]
assert j["guidance"] == sys.argv[2], j["guidance"]
assert set(j["splits"]) == {"test_seen", "test_unseen"}, j["splits"].keys()
if sys.argv[2] == "truth":
    assert j["truth"] == "4 RRT runs each", j.get("truth")
else:
    assert "truth" not in j, j["truth"]
maps = 0
for name, t in j["splits"].items():
    maps += t["maps"]
    for key in ("connectivity", "optimal_path_share", "region_area", "iou"):
        assert 0 <= t[key] <= 1, (name, key, t[key])
    if sys.argv[2] == "free":  # the region is all of the free space, and no less connected
        assert abs(t["region_area"] - 1) < 1e-9, (name, t["region_area"])
    if sys.argv[2] == "truth":
        assert t["iou"] == 1, (name, t["iou"])
        assert t["region_area"] >= t["truth_area"] > 0, (name, t["region_area"], t["truth_area"])
assert maps == 5, maps
maps_file = os.path.join(os.path.dirname(sys.argv[1]), "maps.jsonl")
rows = [json.loads(line) for line in open(maps_file)]
assert len(rows) == maps, len(rows)
assert len({r["index"] for r in rows}) == maps, [r["index"] for r in rows]
for name, t in j["splits"].items():
    mine = [r for r in rows if r["split"] == name]
    assert len(mine) == t["maps"], (name, len(mine))
    for key in ("connectivity", "region_area", "optimal_path_share", "iou"):
        field = "connected" if key == "connectivity" else key
        mean = sum(float(r[field]) for r in mine) / len(mine)
        assert abs(mean - t[key]) < 1e-9, (name, key, mean, t[key])
for r in rows:
    assert r["vehicle"]["motion"] in ("dubins", "reeds-shepp"), r
    assert r["family"] in j["families"], r
# The by-motion rows are the maps of each motion.
assert sum(t["maps"] for t in j["motions"].values()) == maps, j["motions"]
for motion, t in j["motions"].items():
    mine = [r for r in rows if r["vehicle"]["motion"] == motion]
    assert len(mine) == t["maps"], (motion, len(mine))
    assert abs(sum(r["connected"] for r in mine) / len(mine) - t["connectivity"]) < 1e-9, motion
print("car-eval-ok")
