"""The OMPL benchmark's records (cganrrt-bench-ompl --json) as a report's pieces: its printed
table as page text and each family's median time to within 1% per planner, computed from the
runs' cost traces. Used by scripts/results_doc.py."""
import json
import math


def load(path):
    """A JSON record with its nulls as inf: the C++ programs write an infinite time or count (a
    target never reached) as null."""
    def walk(v):
        if v is None:
            return math.inf
        if isinstance(v, list):
            return [walk(x) for x in v]
        if isinstance(v, dict):
            return {k: walk(x) for k, x in v.items()}
        return v
    return walk(json.loads(path.read_text()))


def median(values):
    """The median as cganrrt-bench-ompl takes it: inf when the middle value is."""
    v = sorted(values)
    if not v:
        return math.inf
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def ompl_records(path):
    """An ompl.json: its printed report as page text (the program's headings one level down, its
    ratio lines a list), the problems per family, and each family's median time to 1% per
    planner, computed from the runs' cost traces."""
    j = load(path)
    lines = []
    for line in j["table"].strip().splitlines():
        if line.startswith("# "):
            line = line[2:]
        elif line.startswith("## "):
            line = "### " + line[3:]
        elif " / OMPL" in line:
            line = "- " + line
        lines.append(line)
    times, maps = {}, {}
    for r in j["runs"]:
        family = r["group"].split(":")[0]
        target = r["optimum"] * 1.01
        t = next((p[0] for p in r["trace"] if p[1] <= target), math.inf)
        times.setdefault(family, {}).setdefault(r["planner"], []).append(t)
        maps.setdefault(family, {}).setdefault(r["planner"], 0)
        maps[family][r["planner"]] += 1
    t1 = {f: {p: median(v) for p, v in by.items()} for f, by in times.items()}
    problems = max((n for by in maps.values() for n in by.values()), default=0) // j["seeds"]
    return "\n".join(lines), problems, t1
