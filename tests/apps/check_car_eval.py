"""Checks eval.json of a car dataset: every map's car drove the connectivity test, the reference
is the car lattice's, and the scores are shares; the truth scored as a region is the truth
(IoU 1, grown to at least its area), and the record says what that truth draws (the test
dataset's: 4 RRT runs)."""
import json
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
    if sys.argv[2] == "truth":
        assert t["iou"] == 1, (name, t["iou"])
        assert t["region_area"] >= t["truth_area"] > 0, (name, t["region_area"], t["truth_area"])
assert maps == 5, maps
print("car-eval-ok")
