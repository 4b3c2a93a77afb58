"""Checks a `cganrrt calibrate` run against its own sweep and the gen.pt it wrote.

Usage: check_calibrate.py CALIBRATE_JSON GEN_PT EVAL_JSON
EVAL_JSON is `cganrrt eval` of GEN_PT (no --region-threshold) on the swept split: it must
reproduce the chosen row, so the threshold written is the one that was scored.
"""
import json
import os
import sys
import zipfile

cal = json.load(open(sys.argv[1]))
rows = sorted(cal["candidates"], key=lambda r: r["threshold"])
assert len(rows) >= 2, rows
# Superlevel sets of one probability map nest: a higher threshold never gives a larger region.
for lo, hi in zip(rows, rows[1:]):
    assert hi["region_area"] <= lo["region_area"] + 1e-12, (lo, hi)
# The sweep's subject happened: the thresholds changed the region.
assert rows[-1]["region_area"] < rows[0]["region_area"], "the threshold had no effect"
cap = cal["max_area_ratio"]
within = [r for r in rows if r["area_ratio"] <= cap]
assert within, "no candidate within the cap, but calibrate chose one"
best = max(within, key=lambda r: (r["connectivity"], r["iou"]))
assert abs(cal["chosen"] - best["threshold"]) < 1e-12, (cal["chosen"], best)

with zipfile.ZipFile(sys.argv[2]) as z:
    name = next(n for n in z.namelist() if n.endswith("extra/cganrrt.json"))
    meta = json.loads(z.read(name))
assert abs(meta["model"]["threshold"] - best["threshold"]) < 1e-12, meta["model"]
c = meta["calibration"]
assert c["split"] == cal["split"] and c["maps"] == best["maps"], c
assert abs(c["connectivity"] - best["connectivity"]) < 1e-12, c
assert "calibrate" in c["rule"], c

ev = json.load(open(sys.argv[3]))["splits"][cal["split"]]
for key in ("connectivity", "iou", "region_area", "optimal_path_share"):
    assert abs(ev[key] - best[key]) < 1e-12, (key, ev[key], best[key])
# maps.jsonl beside it: every threshold's maps as records, each threshold's connectivity its row's.
records = [json.loads(line) for line in open(os.path.join(os.path.dirname(sys.argv[1]), "maps.jsonl"))]
assert {r["schema"] for r in records} == {"cganrrt.map/1"}
assert len(records) == sum(r["maps"] for r in rows), len(records)
for row in rows:
    mine = [r for r in records if r["options"]["region_threshold"] == row["threshold"]]
    assert {r["label"] for r in mine} == {f"threshold {row['threshold']:.2f}"}, mine[:1]
    assert abs(sum(r["connected"] for r in mine) / len(mine) - row["connectivity"]) < 1e-12, row
print("calibrate-ok")
