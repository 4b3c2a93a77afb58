"""Checks a JSON Lines file of run records against docs/records.md's schema: every key of a
cganrrt.run/1 record with its type, the trace's points in time order, costs never rising; or of a
cganrrt.timing/1 record: its row, its stages' times and its counts as numbers; and the number of
records. Usage: check_records.py RECORDS.jsonl COUNT"""
import json
import sys

NUMBER = (int, float, type(None))  # null: infinite or unknown


def check_timing(r):
    assert isinstance(r["command"], str) and isinstance(r["row"], str) and r["row"], r
    for key in ("stage_ms", "counts"):
        assert isinstance(r[key], dict), (key, r[key])
        assert all(isinstance(v, (int, float)) for v in r[key].values()), (key, r[key])
    assert r["stage_ms"], "a timing without stages"
    assert isinstance(r["machine"]["cores"], int) and isinstance(r["machine"]["load"], NUMBER)


def check(r):
    if r["schema"] == "cganrrt.timing/1":
        return check_timing(r)
    assert r["schema"] == "cganrrt.run/1", r["schema"]
    for key, kind in (("command", str), ("planner", str), ("options", dict), ("seed", int),
                      ("status", str), ("iterations", int), ("nodes", int), ("trace", list)):
        assert isinstance(r[key], kind), (key, r[key])
    for key in ("length", "time_s", "guidance_s"):
        assert isinstance(r[key], NUMBER), (key, r[key])
    p = r["problem"]
    assert isinstance(p["map"], str) and p["map"]
    car = p["vehicle"]["motion"] != "holonomic"
    for end in ("start", "goal"):
        assert len(p[end]) == (3 if car else 2), (end, p[end])
    assert isinstance(r["machine"]["cores"], int) and isinstance(r["machine"]["load"], NUMBER)
    assert isinstance(r["reference"]["cost"], NUMBER) and r["reference"]["source"]
    times = [t for t, *_ in r["trace"]]
    costs = [c for _, c, *_ in r["trace"]]
    assert times == sorted(times), times
    assert all(b <= a for a, b in zip(costs, costs[1:])), costs
    assert all(len(point) == 4 for point in r["trace"]), r["trace"]
    assert r["status"] != "solved" or r["trace"], "a solved run without a trace"


def main(path, count):
    with open(path) as f:
        records = [json.loads(line) for line in f if line.strip()]
    for r in records:
        check(r)
    assert len(records) == int(count), (len(records), count)
    print("records-ok")


if __name__ == "__main__":
    main(*sys.argv[1:])
