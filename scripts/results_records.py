"""The OMPL benchmark's records (cganrrt-bench-ompl --json) as a report's pieces: its printed
table as page text and each family's median time to within 1% per planner, computed from the
runs' cost traces; a shipped model's training runs. Used by scripts/results_doc.py and
scripts/cars_learned_doc.py."""
import csv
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


def read_config(path):
    """A resolved config.yaml of cganrrt train (two levels of `key: value`) as {section: {key: str}}."""
    sections, current = {}, None
    for line in path.read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        key, _, value = line.strip().partition(":")
        if not line.startswith(" "):
            current = sections.setdefault(key, {})
        else:
            current[key] = value.strip().strip('"')
    return sections


def training_runs(directory):
    """A shipped model's training runs in the order they ran, as [(losses file, config, epochs)]:
    a run started from other runs' weights (cganrrt train --init) ships their histories too, as
    stage1_losses.csv and stage1_config.yaml, stage2_..., before its own losses.csv and
    config.yaml."""
    stages = sorted(directory.glob("stage*_losses.csv"),
                    key=lambda p: int(p.name[len("stage"):-len("_losses.csv")]))
    runs = []
    for losses in stages + [directory / "losses.csv"]:
        config = directory / losses.name.replace("losses.csv", "config.yaml")
        with open(losses) as f:
            runs.append((losses, read_config(config), list(csv.DictReader(f))))
    return runs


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
