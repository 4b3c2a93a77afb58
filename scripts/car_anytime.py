"""The anytime table of car planners from `cganrrt-bench-ompl --vehicle ...` records.

Usage: car_anytime.py RECORDS.json [RECORDS.json ...] [--planners TEXT,TEXT]

Per vehicle, turning radius and planner, over its runs: the share solved, the median time to the
first path, the median length over the reference at fixed times, the median time to within 5%,
2% and 1% of the reference, and the median expansions of a search. A run that has no path by a
time counts as infinite there, so a median is infinite ("-") once half the runs have none.
"""
import json
import math
import sys
from collections import defaultdict

TIMES = (0.01, 0.03, 0.1, 0.3, 1.0)
RATIOS = (1.05, 1.02, 1.01)


def median(values):
    """The median; inf for no values, and inf where the middle reaches an infinite value."""
    values = sorted(values)
    if not values:
        return math.inf
    mid = len(values) // 2
    if len(values) % 2:
        return values[mid]
    lo, hi = values[mid - 1], values[mid]
    return (lo + hi) / 2 if math.isfinite(lo) and math.isfinite(hi) else math.inf


def reference(record):
    ref = record.get("reference_cost")
    return math.inf if ref is None else ref


def length_at(record, t):
    """The best length found by time t, inf without one."""
    best = math.inf
    for time, length, _ in record["trace"]:
        if time <= t:
            best = min(best, length)
    return best


def time_to(record, ratio):
    """The first time the path is within `ratio` of the reference, inf if never or unreferenced."""
    target = reference(record) * ratio
    if not math.isfinite(target):
        return math.inf
    for time, length, _ in record["trace"]:
        if length <= target:
            return time
    return math.inf


def groups(records, planners=None):
    out = defaultdict(list)
    for r in records:
        if planners and not any(p in r["planner"] for p in planners):
            continue
        out[(r["vehicle"], r["turning_radius"], r["planner"])].append(r)
    return out


def row(runs):
    """The table's numbers for one group of runs."""
    first = [r["trace"][0][0] if r["trace"] else math.inf for r in runs]
    ref = [reference(r) for r in runs]
    out = {
        "runs": len(runs),
        "solved": sum(math.isfinite(t) for t in first) / len(runs) if runs else 0.0,
        "first_s": median(first),
        "first_ratio": median([r["trace"][0][1] / q if r["trace"] and math.isfinite(q) else math.inf
                               for r, q in zip(runs, ref)]),
        "expansions": median([r["expansions"] for r in runs if r.get("expansions", 0) > 0]),
    }
    for t in TIMES:
        out[f"ratio_at_{t:g}"] = median([length_at(r, t) / q if math.isfinite(q) else math.inf
                                         for r, q in zip(runs, ref)])
    for ratio in RATIOS:
        out[f"time_to_{ratio:g}"] = median([time_to(r, ratio) for r in runs])
    return out


def fmt(v, spec):
    return format(v, spec) if math.isfinite(v) else "-"


def table(records, planners=None):
    """The rows as a markdown table, in order of vehicle, radius and planner."""
    head = (["vehicle", "radius", "planner", "runs", "solved", "first path (s)", "first / ref"] +
            [f"length / ref at {t:g} s" for t in TIMES] +
            [f"time to {round((r - 1) * 100)}% (s)" for r in RATIOS] + ["expansions"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (vehicle, radius, planner), runs in sorted(groups(records, planners).items()):
        x = row(runs)
        cells = [vehicle, fmt(radius, ".0f"), planner, str(x["runs"]),
                 fmt(100 * x["solved"], ".0f") + "%", fmt(x["first_s"], ".4f"),
                 fmt(x["first_ratio"], ".3f")]
        cells += [fmt(x[f"ratio_at_{t:g}"], ".3f") for t in TIMES]
        cells += [fmt(x[f"time_to_{r:g}"], ".3f") for r in RATIOS]
        cells.append(fmt(x["expansions"], ".0f"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def load(paths):
    records = []
    for p in paths:
        with open(p) as f:
            records.extend(json.load(f)["records"])
    return records


def main(argv):
    planners = None
    if "--planners" in argv:
        i = argv.index("--planners")
        planners = argv[i + 1].split(",")
        argv = argv[:i] + argv[i + 2:]
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    sys.stdout.write(table(load(argv), planners))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
