#!/usr/bin/env python3
"""Renders benchmark run records (JSON Lines, docs/records.md) as tables and plots:

    scripts/report.py RECORDS.jsonl... --out DIR [--by family,motion] [--within 0.05]
                      [--doc PAGE.md --name NAME]

For each group of runs (by family, the car's motion and its turning radius, as --by says) and
each planner: the runs, how many found a path, the median time to the first one, the time to
within --within of the reference (median and quartiles) and the final cost over the reference.
Writes DIR/NAME.md (the tables), DIR/NAME_cost.png (cost over the reference against time, median
and quartile band, log time axis) and DIR/NAME_success.png (share of runs within --within of the
reference against time). With --doc, the tables and plots replace what stands between
<!-- report:NAME --> and <!-- /report:NAME --> in PAGE.md. It writes figures only: no prose,
no targets.
"""
import argparse
import json
import math
import os
import sys
from collections import OrderedDict

SCHEMA = "cganrrt.run/1"


class RecordError(Exception):
    pass


def load(paths):
    """Every record of the files, in order; a null number (infinite or missing) reads as inf."""
    records = []
    for path in paths:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    r = json.loads(line)
                except json.JSONDecodeError as e:
                    raise RecordError(f"{path}:{n}: not JSON ({e.msg})")
                if not isinstance(r, dict) or r.get("schema") != SCHEMA:
                    raise RecordError(f"{path}:{n}: not a {SCHEMA} record")
                records.append(r)
    return records


def number(v):
    return math.inf if v is None else float(v)


def quantile(values, q):
    """Type 7, as core/stats.hpp: NaN dropped, inf sorted last, NaN for no values."""
    v = sorted(x for x in values if not math.isnan(x))
    if not v:
        return math.nan
    h = (len(v) - 1) * q
    lo = math.floor(h)
    hi = min(lo + 1, len(v) - 1)
    if v[hi] == math.inf:
        return math.inf if h > lo or v[lo] == math.inf else v[lo]
    return v[lo] + (h - lo) * (v[hi] - v[lo])


def ratio_at(record, t):
    """The best cost over the reference by time t (inf before the first path)."""
    ref = number(record["reference"]["cost"])
    best = math.inf
    for time_s, length, *_ in record["trace"]:
        if number(time_s) <= t:
            best = min(best, number(length))
    if not math.isfinite(ref) or ref <= 0:
        return math.inf
    return best / ref


def time_within(record, within):
    """The time of the first trace point within `within` of the reference (inf when never)."""
    ref = number(record["reference"]["cost"])
    for time_s, length, *_ in record["trace"]:
        if math.isfinite(ref) and number(length) <= ref * (1 + within):
            return number(time_s)
    return math.inf


def group_key(record, by):
    p = record["problem"]
    v = p.get("vehicle") or {}
    parts = []
    if "family" in by:
        parts.append(p.get("family", "-"))
    if "motion" in by:
        parts.append(v.get("motion", "holonomic"))
    if "radius" in by and v.get("motion", "holonomic") != "holonomic":
        parts.append(f"r{round(number(v.get('turning_radius')))}")
    return " / ".join(parts) or "all"


def groups(records, by):
    """{group: {planner: [records]}}, groups and planners in their first record's order."""
    out = OrderedDict()
    for r in records:
        out.setdefault(group_key(r, by), OrderedDict()).setdefault(r["planner"], []).append(r)
    return out


def cell(v, digits):
    return "-" if not math.isfinite(v) else f"{v:.{digits}f}"


def table(by_planner, within):
    pct = f"{100 * within:g}%"
    lines = [f"| planner | runs | solved | first path (s) | time to {pct} (s) median [q1, q3] "
             "| final / reference |", "|---|---|---|---|---|---|"]
    for planner, runs in by_planner.items():
        first = [number(r["trace"][0][0]) if r["trace"] else math.inf for r in runs]
        reach = [time_within(r, within) for r in runs]
        final = [ratio_at(r, math.inf) for r in runs]
        solved = sum(math.isfinite(t) for t in first)
        lines.append(
            f"| {planner} | {len(runs)} | {solved} | {cell(quantile(first, 0.5), 3)} | "
            f"{cell(quantile(reach, 0.5), 3)} [{cell(quantile(reach, 0.25), 3)}, "
            f"{cell(quantile(reach, 0.75), 3)}] | {cell(quantile(final, 0.5), 3)} |")
    return "\n".join(lines)


def time_grid(records):
    """160 times, log-spaced from the earliest trace point to the longest run."""
    times = [number(p[0]) for r in records for p in r["trace"] if number(p[0]) > 0]
    ends = [number(r["time_s"]) for r in records if math.isfinite(number(r["time_s"]))]
    lo = min(times, default=1e-3)
    hi = max(ends + times + [lo * 10])
    return [lo * (hi / lo) ** (k / 159) for k in range(160)]


def plots(by_group, within, cost_png, success_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = max(1, len(by_group))
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    # One colour per planner across every panel, in the order planners first appear.
    planners = list(OrderedDict.fromkeys(p for by in by_group.values() for p in by))
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    colour = {p: palette[i % len(palette)] for i, p in enumerate(planners)}
    figures = {}
    for kind in ("cost", "success"):
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
        figures[kind] = (fig, axes)
        for ax in axes.flat[len(by_group):]:
            ax.set_visible(False)
    for ax_index, (group, by_planner) in enumerate(by_group.items()):
        records = [r for runs in by_planner.values() for r in runs]
        times = time_grid(records)
        for kind in ("cost", "success"):
            ax = figures[kind][1].flat[ax_index]
            ax.set_xscale("log")
            ax.set_title(group, fontsize=9)
            ax.set_xlabel("time (s)")
            ax.set_ylabel("cost / reference" if kind == "cost" else f"share within {within:.0%}")
        for planner, runs in by_planner.items():
            ratios = [[ratio_at(r, t) for r in runs] for t in times]
            med = [quantile(v, 0.5) for v in ratios]
            q1 = [quantile(v, 0.25) for v in ratios]
            q3 = [quantile(v, 0.75) for v in ratios]
            finite = lambda xs: [x if math.isfinite(x) else math.nan for x in xs]  # noqa: E731
            ax = figures["cost"][1].flat[ax_index]
            ax.plot(times, finite(med), label=planner, color=colour[planner])
            ax.fill_between(times, finite(q1), finite(q3), color=colour[planner], alpha=0.2)
            share = [sum(x <= 1 + within for x in v) / len(v) for v in ratios]
            figures["success"][1].flat[ax_index].plot(times, share, label=planner,
                                                      color=colour[planner])
        for kind in ("cost", "success"):
            ax = figures[kind][1].flat[ax_index]
            if by_planner:
                ax.legend(fontsize=7)
    for kind, png in (("cost", cost_png), ("success", success_png)):
        fig = figures[kind][0]
        fig.tight_layout()
        fig.savefig(png, dpi=110)
        plt.close(fig)


def fill(page, name, text):
    """`page` with what stands between its markers for `name` replaced by `text`."""
    begin, end = f"<!-- report:{name} -->", f"<!-- /report:{name} -->"
    i, j = page.find(begin), page.find(end)
    if i < 0 or j < i:
        raise RecordError(f"no {begin} ... {end} in the page")
    return page[:i + len(begin)] + "\n" + text + "\n" + page[j:]


def render(records, out, name, by, within):
    """Writes the tables and the plots of `records`; returns the tables' markdown."""
    by_group = groups(records, by)
    parts = []
    for group, by_planner in by_group.items():
        parts.append(f"**{group}**\n\n{table(by_planner, within)}")
    os.makedirs(out, exist_ok=True)
    plots(by_group, within, os.path.join(out, f"{name}_cost.png"),
          os.path.join(out, f"{name}_success.png"))
    text = "\n\n".join(parts)
    with open(os.path.join(out, f"{name}.md"), "w") as f:
        f.write(text + "\n")
    return text


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="report")
    ap.add_argument("--by", default="family,motion")
    ap.add_argument("--within", type=float, default=0.05)
    ap.add_argument("--doc")
    a = ap.parse_args(argv)
    by = set(a.by.split(","))
    if not by <= {"family", "motion", "radius"}:
        print(f"report: error: --by takes family, motion and radius, got {a.by}", file=sys.stderr)
        return 2
    try:
        records = load(a.records)
        text = render(records, a.out, a.name, by, a.within)
        if a.doc:
            images = os.path.relpath(a.out, os.path.dirname(os.path.abspath(a.doc)))
            block = (f"![cost over time]({images}/{a.name}_cost.png)\n"
                     f"![success over time]({images}/{a.name}_success.png)\n\n{text}")
            with open(a.doc) as f:
                page = fill(f.read(), a.name, block)
            tmp = a.doc + ".tmp"
            with open(tmp, "w") as f:
                f.write(page)
            os.replace(tmp, a.doc)
    except (OSError, RecordError) as e:
        print(f"report: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
