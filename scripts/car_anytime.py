"""The anytime table of car planners from `cganrrt-bench-ompl --vehicle ...` records.

Usage: car_anytime.py RECORDS.json [RECORDS.json ...] [--planners TEXT,TEXT] [--plot OUT.png]
                      [--fill PAGE.md]

Per vehicle, turning radius and planner, over its runs: the share solved (of all runs, and of
the runs on problems that some run solved), the share whose first path is within 10% of the
reference, the median time to the first path, the median length over the reference at fixed times, the median time to within 5%,
2% and 1% of the reference, and the median expansions of a search. A run that has no path by a
time counts as infinite there, so a median is infinite ("-") once half the runs have none.
--plot also draws the length over the reference against time, per vehicle and radius. --fill
writes the table into PAGE.md between its markers instead of printing it.
"""
import json
import math
import sys
from collections import defaultdict

from cars_doc import fmt, load, median, reference

TIMES = (0.01, 0.03, 0.1, 0.3, 1.0)
RATIOS = (1.05, 1.02, 1.01)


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
    solvable = [r for r, q in zip(runs, ref) if math.isfinite(q)]
    out = {
        "runs": len(runs),
        "solved": sum(math.isfinite(t) for t in first) / len(runs) if runs else 0.0,
        # Of the runs whose problem some run solved: how many solved it, and how many had their
        # first path within 10% of the reference.
        "solved_solvable": (sum(bool(r["trace"]) for r in solvable) / len(solvable)
                            if solvable else math.inf),
        "first_within_10": (sum(bool(r["trace"]) and r["trace"][0][1] <= 1.1 * reference(r)
                                for r in solvable) / len(solvable) if solvable else math.inf),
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


def table(records, planners=None):
    """The rows as a markdown table, in order of vehicle, radius and planner."""
    head = (["vehicle", "radius", "planner", "runs", "solved", "solved of solvable",
             "first path (s)", "first / ref", "first within 10%"] +
            [f"length / ref at {t:g} s" for t in TIMES] +
            [f"time to {round((r - 1) * 100)}% (s)" for r in RATIOS] + ["expansions"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (vehicle, radius, planner), runs in sorted(groups(records, planners).items()):
        x = row(runs)
        cells = [vehicle, fmt(radius, ".0f"), planner, str(x["runs"]),
                 fmt(100 * x["solved"], ".0f") + "%", fmt(100 * x["solved_solvable"], ".0f") + "%",
                 fmt(x["first_s"], ".4f"), fmt(x["first_ratio"], ".3f"),
                 fmt(100 * x["first_within_10"], ".0f") + "%"]
        cells += [fmt(x[f"ratio_at_{t:g}"], ".3f") for t in TIMES]
        cells += [fmt(x[f"time_to_{r:g}"], ".3f") for r in RATIOS]
        cells.append(fmt(x["expansions"], ".0f"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(records, out, planners=None, t_max=1.0):
    """Length over the reference against time, median and quartiles over the runs (a run without
    a path yet counts as infinitely long), one panel per vehicle and radius, log time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from results_charts import best_ratio

    by_panel = defaultdict(lambda: defaultdict(list))
    for (vehicle, radius, planner), runs in groups(records, planners).items():
        by_panel[(vehicle, radius)][planner] = runs
    panels = sorted(by_panel)
    names = sorted({p for runs in by_panel.values() for p in runs})
    color = {p: plt.cm.tab10(i % 10) for i, p in enumerate(names)}
    times = np.geomspace(1e-3, t_max, 160)
    fig, axes = plt.subplots(1, max(1, len(panels)), figsize=(4.8 * max(1, len(panels)), 3.8),
                             squeeze=False, constrained_layout=True)
    for ax, key in zip(axes.flat, panels):
        for planner, runs in sorted(by_panel[key].items()):
            curves = np.array([best_ratio(r["trace"], reference(r), times) for r in runs])
            ranked = np.sort(curves, axis=0)
            q1, med, q3 = (ranked[int(round(q * (len(ranked) - 1)))] for q in (0.25, 0.5, 0.75))
            ax.plot(times, np.where(np.isfinite(med), med, np.nan), lw=1.8, label=planner,
                    color=color[planner])
            ax.fill_between(times, np.where(np.isfinite(q1), q1, np.nan),
                            np.where(np.isfinite(q3), q3, np.nan), color=color[planner],
                            alpha=0.15, lw=0)
        ax.set_xscale("log")
        ax.set_ylim(0.995, 1.3)
        ax.axhline(1.05, color="gray", lw=0.8, ls="--")
        ax.axhline(1.01, color="gray", lw=0.8, ls=":")
        ax.set_title(f"{key[0]}, turning radius {key[1]:g} px")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("path length / reference")
        ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], color=color[p], lw=1.8) for p in names]
    axes.flat[0].legend(handles, names, fontsize=7, loc="upper right")
    fig.savefig(out, dpi=90)
    plt.close(fig)


BEGIN = "<!-- BEGIN car_anytime table -->"
END = "<!-- END car_anytime table -->"


def fill(doc, text):
    """`doc` with the lines between its BEGIN and END markers replaced by `text`."""
    start, end = doc.find(BEGIN), doc.find(END)
    if start < 0 or end < start:
        raise ValueError(f"the page has no {BEGIN} ... {END} markers")
    return doc[:start + len(BEGIN)] + "\n" + text + doc[end:]


def option(argv, name):
    """The value after `name` in argv, and argv without both."""
    if name not in argv:
        return None, argv
    i = argv.index(name)
    return argv[i + 1], argv[:i] + argv[i + 2:]


def main(argv):
    planners, argv = option(argv, "--planners")
    planners = planners.split(",") if planners else None
    image, argv = option(argv, "--plot")
    page, argv = option(argv, "--fill")
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    records = load(argv)
    text = table(records, planners)
    if page:
        with open(page) as f:
            doc = fill(f.read(), text)
        with open(page, "w") as f:
            f.write(doc)
    else:
        sys.stdout.write(text)
    if image:
        plot(records, image, planners)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
