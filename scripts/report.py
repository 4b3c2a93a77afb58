#!/usr/bin/env python3
"""Renders records (JSON Lines, docs/records.md) as tables and plots:

    scripts/report.py [LABEL=]RECORDS.jsonl... --out DIR [--name NAME] [--by KEYS|none]
                      [--within 0.05] [--doc PAGE.md] [--rows ROW...]

Planning runs (cganrrt.run/1: bench, bench-ompl, bench-exact) give, for each group of runs (--by:
family, motion, radius, map) and each planner, a table of the runs, those with a path and those within
--within of the reference, the first path's median time, nodes and cost over the reference, the
time to within --within (median and quartiles) and the nodes then, the final cost over the
reference, the median iterations (a search's expansions) and iterations/s (where the records
count iterations) and the median guidance time (the region's inference or searches, in every
time); and two plots: NAME_cost.png (cost over the reference against time, median and quartile
band, log time axis) and NAME_success.png (the share of runs within --within against time).

Connectivity tests (cganrrt.map/1: eval) give, for each group (--by: split, family, motion) and
each region source, the maps, the connectivity (plain and bridged), the reference path's mean
share inside the region, the maps with 90% of it inside, the region's and the truth's area and the
median guidance time; and NAME_connectivity.png (connectivity per group and source).

Dataset samples (cganrrt.sample/1: datagen --records) give, for each group (--by: split, family,
motion) and truth, the samples, each stage's mean thread time, their sum, the thread-minutes for
1,000 such samples and the mean RRT runs and map draws a sample; no plots.

Timings (cganrrt.timing/1: bench-guidance, bench_startup.py, train --benchmark, bench-inference)
give per group (--by: family, size) and row the runs and each stage's and count's median; no plots.

LABEL= names the rows of that file's records, ROW (LABEL) where it holds several (a row is the
planner, or the record's own label, or eval's --guidance, or a sample's truth); --by none puts
every record in one group; --rows keeps only the rows named (each must have records). Writes DIR/NAME.md and the plots; with --doc, the
plots and tables replace what stands between <!-- report:NAME --> and <!-- /report:NAME --> in
PAGE.md (the plots between <!-- report:NAME:plots --> and <!-- /report:NAME:plots --> where the
page has those). It writes figures only: no prose, no targets.
"""
import argparse
import json
import math
import os
import sys
from collections import OrderedDict

SCHEMA = "cganrrt.run/1"
MAP_SCHEMA = "cganrrt.map/1"
SAMPLE_SCHEMA = "cganrrt.sample/1"
TIMING_SCHEMA = "cganrrt.timing/1"
STAGES = ("map", "problem", "truth", "render", "encode")
# What the tables and plots read of each kind of record.
NEEDS = {SCHEMA: ("planner", "problem", "trace", "time_s", "reference"),
         MAP_SCHEMA: ("options", "connected", "connected_bridged", "optimal_path_share",
                      "region_area", "truth_area", "guidance_ms"),
         SAMPLE_SCHEMA: ("truth", "stage_s", "rrt_runs", "map_attempts"),
         TIMING_SCHEMA: ("row", "stage_ms", "counts")}


class RecordError(Exception):
    pass


def load(paths):
    """Every record of the files, in order, with its row label under "row"; all of one schema."""
    records = []
    for arg in paths:
        label, _, path = ("", "", arg) if os.path.exists(arg) else arg.partition("=")
        first = len(records)
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    r = json.loads(line)
                except json.JSONDecodeError as e:
                    raise RecordError(f"{path}:{n}: not JSON ({e.msg})")
                if not isinstance(r, dict) or r.get("schema") not in NEEDS:
                    raise RecordError(f"{path}:{n}: not a {', '.join(NEEDS)} record")
                missing = [k for k in NEEDS[r["schema"]] if k not in r]
                if missing:
                    raise RecordError(f"{path}:{n}: a {r['schema']} record without {missing[0]}")
                if records and r["schema"] != records[0]["schema"]:
                    raise RecordError(f"{path}:{n}: {r['schema']} beside {records[0]['schema']}")
                default = {SCHEMA: "planner", SAMPLE_SCHEMA: "truth", TIMING_SCHEMA: "row"}.get(
                    r["schema"])
                r["row"] = r[default] if default else r.get("label") or r["options"]["guidance"]
                records.append(r)
        several = len({r["row"] for r in records[first:]}) > 1  # a file's planners stay apart
        for r in records[first:] if label else ():
            r["row"] = f"{r['row']} ({label})" if several else label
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


mean = lambda values: sum(values) / len(values) if values else math.nan  # noqa: E731


def reference(record):
    ref = number(record["reference"]["cost"])
    return ref if math.isfinite(ref) and ref > 0 else math.nan


def ratio_at(record, t):
    """The best cost over the reference by time t (inf before the first path)."""
    best = min((number(c) for time_s, c, *_ in record["trace"] if number(time_s) <= t),
               default=math.inf)
    ref = reference(record)
    return math.inf if math.isnan(ref) else best / ref


def within_point(record, within):
    """(time, nodes) of the first trace point within `within` of the reference; (inf, inf) when
    never; nodes NaN where the planner counts none."""
    ref = reference(record)
    for t, c, nodes, *_ in record["trace"]:
        if number(c) <= ref * (1 + within):
            return number(t), number(nodes) or math.nan
    return math.inf, math.inf


def group_key(record, by):
    p = record.get("problem", record)  # a map record holds its problem's keys itself
    v = p.get("vehicle") or {}
    motion = v.get("motion", "holonomic")
    parts = []
    if "split" in by:
        parts.append(p.get("split", "-"))
    if "family" in by:
        parts.append(p.get("family", "-"))
    if "motion" in by:
        parts.append(motion)
    if "radius" in by and motion != "holonomic":
        parts.append(f"r{round(number(v.get('turning_radius')))}")
    if "map" in by:
        parts.append(os.path.basename(p.get("map", "-")))
    if "size" in by and "size" in p:
        parts.append(f"{p['size']} px")
    return " / ".join(parts) or "all"


def groups(records, by):
    """{group: {row: [records]}}, groups and rows in their first record's order."""
    out = OrderedDict()
    for r in records:
        out.setdefault(group_key(r, by), OrderedDict()).setdefault(r["row"], []).append(r)
    return out


def cell(v, digits, pct=False):
    if not math.isfinite(v):
        return "-"
    return f"{100 * v:.{digits}f}%" if pct else f"{v:.{digits}f}"


def ms(seconds):
    """A time in milliseconds, to about three significant digits."""
    v = 1e3 * seconds
    return "-" if not math.isfinite(v) else f"{v:.{0 if v >= 100 else 1 if v >= 10 else 2}f}"


def run_table(by_row, within):
    pct = f"{100 * within:g}%"
    lines = [f"| planner | runs | solved | within {pct} | first path (ms) | nodes at first "
             "| first / reference "
             f"| time to {pct} (ms) median [q1, q3] | nodes at {pct} | final / reference "
             "| iterations | iterations/s | guidance (ms) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row, runs in by_row.items():
        first = [number(r["trace"][0][0]) if r["trace"] else math.inf for r in runs]
        # A planner that does not count its nodes reports 0: unknown, not none.
        nodes = [(number(r["trace"][0][2]) or math.nan) if r["trace"] else math.inf
                 for r in runs]
        first_ratio = [number(r["trace"][0][1]) / reference(r) if r["trace"] else math.inf
                       for r in runs]
        reach, reach_nodes = zip(*[within_point(r, within) for r in runs]) if runs else ((), ())
        final = [ratio_at(r, math.inf) for r in runs]
        counted = [r for r in runs if r.get("iterations")]
        iterations = quantile([r["iterations"] for r in counted], 0.5)
        rate = [r["iterations"] / number(r["time_s"]) for r in counted if number(r["time_s"]) > 0]
        guidance = quantile([number(r.get("guidance_s")) for r in runs], 0.5)
        q = [ms(quantile(reach, k)) for k in (0.5, 0.25, 0.75)]
        lines.append(
            f"| {row} | {len(runs)} | {sum(math.isfinite(t) for t in first)} | "
            f"{sum(math.isfinite(t) for t in reach)} | "
            f"{ms(quantile(first, 0.5))} | {cell(quantile(nodes, 0.5), 0)} | "
            f"{cell(quantile(first_ratio, 0.5), 3)} | {q[0]} [{q[1]}, {q[2]}] | "
            f"{cell(quantile(reach_nodes, 0.5), 0)} | {cell(quantile(final, 0.5), 3)} | "
            f"{cell(iterations, 0)} | {cell(quantile(rate, 0.5), 0)} | "
            f"{ms(guidance) if guidance > 0 else '-'} |")
    return "\n".join(lines)


def map_table(by_row):
    lines = ["| source | maps | connectivity | bridged | reference inside (mean) "
             "| maps with >= 90% inside | region / free space | truth / free space "
             "| guidance ms (median) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for row, maps in by_row.items():
        share = [m["optimal_path_share"] for m in maps]
        lines.append(
            f"| {row} | {len(maps)} | {cell(mean([m['connected'] for m in maps]), 1, True)} | "
            f"{cell(mean([m['connected_bridged'] for m in maps]), 1, True)} | "
            f"{cell(mean(share), 1, True)} | {cell(mean([s >= 0.9 for s in share]), 1, True)} | "
            f"{cell(mean([m['region_area'] for m in maps]), 1, True)} | "
            f"{cell(mean([m['truth_area'] for m in maps]), 1, True)} | "
            f"{cell(quantile([m['guidance_ms'] for m in maps], 0.5), 1)} |")
    return "\n".join(lines)


def time_grid(records):
    """160 times, log-spaced from the earliest trace point to the longest run."""
    times = [number(p[0]) for r in records for p in r["trace"] if number(p[0]) > 0]
    ends = [number(r["time_s"]) for r in records if math.isfinite(number(r["time_s"]))]
    lo = min(times, default=1e-3)
    hi = max(ends + times + [lo * 10])
    return [lo * (hi / lo) ** (k / 159) for k in range(160)]


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def colours(plt, by_group):
    """One colour per row across every panel, in the order rows first appear."""
    rows = list(OrderedDict.fromkeys(p for by in by_group.values() for p in by))
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {p: palette[i % len(palette)] for i, p in enumerate(rows)}


def run_plots(by_group, within, cost_png, success_png):
    plt = pyplot()
    colour = colours(plt, by_group)
    cols = min(max(1, len(by_group)), 3)
    rows = (max(1, len(by_group)) + cols - 1) // cols
    figures = {}
    for kind in ("cost", "success"):
        figures[kind] = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
        for ax in figures[kind][1].flat[len(by_group):]:
            ax.set_visible(False)
    finite = lambda xs: [x if math.isfinite(x) else math.nan for x in xs]  # noqa: E731
    for i, (group, by_row) in enumerate(by_group.items()):
        cost, success = figures["cost"][1].flat[i], figures["success"][1].flat[i]
        times = time_grid([r for runs in by_row.values() for r in runs])
        shown = []
        for row, runs in by_row.items():
            ratios = [[ratio_at(r, t) for r in runs] for t in times]
            band = [finite([quantile(v, q) for v in ratios]) for q in (0.5, 0.25, 0.75)]
            shown += [x for x in band[0] if not math.isnan(x)]
            cost.plot(times, band[0], label=row, color=colour[row])
            cost.fill_between(times, band[1], band[2], color=colour[row], alpha=0.2)
            success.plot(times, [sum(x <= 1 + within for x in v) / len(v) for v in ratios],
                         label=row, color=colour[row])
        if shown and max(shown) > 1.6:  # the approach to the reference, not the first paths
            cost.set_ylim(min(shown) - 0.02, 1.6)
        for ax, label in ((cost, "cost / reference"), (success, f"share within {within:.0%}")):
            ax.set(xscale="log", xlabel="time (s)", ylabel=label)
            ax.set_title(group, fontsize=9)
            ax.legend(fontsize=7)
    for kind, png in (("cost", cost_png), ("success", success_png)):
        figures[kind][0].tight_layout()
        figures[kind][0].savefig(png, dpi=110)
        plt.close(figures[kind][0])


def map_plot(by_group, png):
    plt = pyplot()
    colour = colours(plt, by_group)
    rows = list(colour)
    fig, ax = plt.subplots(figsize=(max(4.5, 1.2 * len(by_group) * max(1, len(rows)) / 2), 3.4))
    width = 0.8 / max(1, len(rows))
    for k, row in enumerate(rows):
        xs = [i + (k - (len(rows) - 1) / 2) * width for i in range(len(by_group))]
        ys = [100 * mean([m["connected"] for m in g.get(row, [])]) for g in by_group.values()]
        ax.bar(xs, ys, width, label=row, color=colour[row])
    ax.set_xticks(range(len(by_group)), list(by_group), fontsize=8, rotation=20)
    ax.set(ylabel="connectivity (%)", ylim=(0, 100))
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def sample_table(by_row):
    lines = ["| truth | samples | map (ms) | start/goal + oracle (ms) | truth (ms) | drawing (ms) "
             "| PNG (ms) | all (ms) | 1,000 samples (thread-min) | RRT runs | map draws |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for row, samples in by_row.items():
        stage = [mean([number(x["stage_s"][k]) for x in samples]) for k in STAGES]  # seconds
        cells = " | ".join(ms(v) for v in stage + [sum(stage)])
        lines.append(f"| {row} | {len(samples)} | {cells} | {cell(1e3 * sum(stage) / 60, 1)} | "
                     f"{cell(mean([x['rrt_runs'] for x in samples]), 1)} | "
                     f"{cell(mean([x['map_attempts'] for x in samples]), 2)} |")
    return "\n".join(lines)


def timing_table(by_row):
    rs_all = [r for rs in by_row.values() for r in rs]
    stages, counts = ([*OrderedDict.fromkeys(k for r in rs_all for k in r[f])]
                      for f in ("stage_ms", "counts"))
    lines = ["| row | runs | " + " | ".join([f"{k} (ms)" for k in stages] + counts) + " |",
             "|---|---|" + "---|" * (len(stages) + len(counts))]
    for row, rs in by_row.items():
        def med(field, k):
            return quantile([number(r[field][k]) for r in rs if k in r[field]], 0.5)
        cells = [ms(med("stage_ms", k) / 1e3) for k in stages]
        cells += [cell(med("counts", k), 0) for k in counts]
        lines.append(f"| {row} | {len(rs)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def render(records, out, name, by, within):
    """Writes the tables and plots of `records`; returns the markdown (plots, then tables)."""
    os.makedirs(out, exist_ok=True)
    by_group = groups(records, by)
    kind = records[0]["schema"] if records else SCHEMA
    table = {MAP_SCHEMA: map_table, SAMPLE_SCHEMA: sample_table, TIMING_SCHEMA: timing_table}.get(
        kind, lambda rows: run_table(rows, within))
    tables = [f"**{g}**\n\n{table(rows)}" for g, rows in by_group.items()]
    path = lambda suffix: os.path.join(out, f"{name}_{suffix}.png")  # noqa: E731
    if kind in (SAMPLE_SCHEMA, TIMING_SCHEMA):
        plots = []
    elif kind == MAP_SCHEMA:
        map_plot(by_group, path("connectivity"))
        plots = [("connectivity", f"{name}_connectivity.png")]
    else:
        run_plots(by_group, within, path("cost"), path("success"))
        plots = [("cost over time", f"{name}_cost.png"),
                 ("success over time", f"{name}_success.png")]
    text = "\n\n".join(tables)
    with open(os.path.join(out, f"{name}.md"), "w") as f:
        f.write(text + "\n")
    return plots, text


def fill(page, name, text):
    """`page` with what stands between its markers for `name` replaced by `text`."""
    begin, end = f"<!-- report:{name} -->", f"<!-- /report:{name} -->"
    i, j = page.find(begin), page.find(end)
    if i < 0 or j < i:
        raise RecordError(f"no {begin} ... {end} in the page")
    return page[:i + len(begin)] + "\n" + text + "\n" + page[j:]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="report")
    ap.add_argument("--by", default="family,motion")
    ap.add_argument("--within", type=float, default=0.05)
    ap.add_argument("--doc")
    ap.add_argument("--rows", nargs="+", help="only these rows (planners or labels)")
    a = ap.parse_args(argv)
    by = set(a.by.split(",")) - {"none"}  # none: one group of every record
    if not by <= {"split", "family", "motion", "radius", "map", "size"}:
        ap.error(f"--by takes split, family, motion, radius, map, size or none, got {a.by}")
    try:
        records = load(a.records)
        if a.rows:
            missing = sorted(set(a.rows) - {r["row"] for r in records})
            if missing:
                raise RecordError(f"--rows: no record of {missing[0]!r}")
            records = [r for r in records if r["row"] in a.rows]
        plots, text = render(records, a.out, a.name, by, a.within)
        if a.doc:
            images = os.path.relpath(a.out, os.path.dirname(os.path.abspath(a.doc)))
            figures = "".join(f"![{alt}]({images}/{png})\n" for alt, png in plots)
            with open(a.doc) as f:
                page = f.read()
            # The plots go between their own markers where the page has them, else above the tables.
            if f"<!-- report:{a.name}:plots -->" in page:
                page = fill(fill(page, f"{a.name}:plots", figures.rstrip()), a.name, text)
            else:
                page = fill(page, a.name, figures + "\n" + text)
            with open(a.doc + ".tmp", "w") as f:
                f.write(page)
            os.replace(a.doc + ".tmp", a.doc)
    except (OSError, RecordError) as e:
        print(f"report: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
