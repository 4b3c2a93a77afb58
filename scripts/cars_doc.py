"""Writes docs/RESULTS_cars.md from the JSON records of `cganrrt-bench-ompl --vehicle ...` only.

Usage: cars_doc.py OUT.md RECORDS.json [RECORDS.json ...] [--learned DIR --model DIR]

With --learned, the page ends with the "Learned guidance for cars" section of
scripts/cars_learned_doc.py, from experiments/car_model.sh's records in DIR and the shipped car
model's folder (its pictures are copied beside OUT.md, in images/).

Each records file holds {"records": [...]}, one record per run: vehicle, turning_radius, family,
problem, planner, seed, seconds, reference_cost, reference_source, lower_bound_2d,
iterations_per_s and trace ([[seconds, cost, nodes or iterations], ...], every new best).
"""
import json
import math
import statistics
import sys
from collections import defaultdict
from pathlib import Path

OURS = "cganrrt RRT*"
OMPL_RRT = "OMPL RRT*"
BIT = "OMPL BIT*"
BIT_CORRIDOR = "OMPL BIT* + 2-D corridor region"
BIT_CGAN = "OMPL BIT* + CGAN region"


def reference(record):
    """The problem's reference cost; inf (null in JSON) where no run found any path."""
    ref = record["reference_cost"]
    return math.inf if ref is None else ref


def reach(record, ratio):
    """(seconds, nodes) of the first solution within `ratio` of the reference, or (inf, inf)."""
    target = reference(record) * ratio
    for t, cost, nodes in record["trace"]:
        if cost <= target:
            return t, nodes
    return math.inf, math.inf


def median(values):
    values = sorted(values)
    if not values:
        return math.inf
    mid = len(values) // 2
    if len(values) % 2:
        return values[mid]
    lo, hi = values[mid - 1], values[mid]
    return (lo + hi) / 2 if math.isfinite(lo) and math.isfinite(hi) else math.inf


def fmt(v, spec):
    return format(v, spec) if math.isfinite(v) else "-"


def load(paths):
    records = []
    for p in paths:
        with open(p) as f:
            records.extend(json.load(f)["records"])
    return records


def rows(records):
    """Per (vehicle, radius, family, planner): the table's numbers."""
    groups = defaultdict(list)
    for r in records:
        groups[(r["vehicle"], r["turning_radius"], r["family"], r["planner"])].append(r)
    out = {}
    for key, rs in groups.items():
        t10 = [reach(r, 1.10)[0] for r in rs]
        out[key] = {
            "runs": len(rs),
            "reached_10": sum(math.isfinite(t) for t in t10) / len(rs),
            "time_10": median(t10),
            "time_5": median([reach(r, 1.05)[0] for r in rs]),
            "nodes_10": median([reach(r, 1.10)[1] for r in rs]),
            "initial": median([r["trace"][0][1] / reference(r) if r["trace"] else math.inf
                               for r in rs]),
            "iterations_per_s": median([r["iterations_per_s"] for r in rs
                                        if r["iterations_per_s"] > 0]),
        }
    return out


def reached_share(records, ratio):
    """The share of problems on which some run came within `ratio` of the reference."""
    best = defaultdict(lambda: math.inf)
    for r in records:
        key = (r["vehicle"], r["turning_radius"], r["family"], r["problem"])
        best[key] = min(best[key], reach(r, ratio)[0])
    return sum(math.isfinite(t) for t in best.values()) / max(1, len(best))


def ratio_ours_to_ompl(table):
    """Median over (vehicle, radius, family) of ours / OMPL RRT*: iterations/s, and OMPL's time to
    10% over ours where both got there."""
    speed, time = [], []
    for (vehicle, radius, family, planner), row in table.items():
        if planner != OURS:
            continue
        other = table.get((vehicle, radius, family, OMPL_RRT))
        if other is None:
            continue
        if math.isfinite(row["iterations_per_s"]) and other["iterations_per_s"] > 0:
            speed.append(row["iterations_per_s"] / other["iterations_per_s"])
        if math.isfinite(row["time_10"]) and math.isfinite(other["time_10"]):
            time.append(other["time_10"] / row["time_10"])
    return speed, time


def guided_bit_star(records, table):
    """Summary lines for OMPL's BIT* guided by a region, against itself unguided; [] without
    region rows."""
    runs = {p: [r for r in records if r["planner"] == p] for p in (BIT, BIT_CORRIDOR, BIT_CGAN)}
    if not runs[BIT_CORRIDOR] and not runs[BIT_CGAN]:
        return []

    def reached(p):
        return f"{sum(math.isfinite(reach(r, 1.10)[0]) for r in runs[p])} of {len(runs[p])}"

    lines = ["- OMPL's BIT* guided through cganrrt::ompl_adaptor (half its samples from the "
             "region, their headings the region's way to the goal, the region's time included): "
             f"within 10% of the reference in a run's budget on {reached(BIT_CORRIDOR)} runs with "
             f"the 2-D corridor's region, {reached(BIT_CGAN)} with the car model's, "
             f"{reached(BIT)} unguided."]
    ratios = []
    for (vehicle, radius, family, planner), row in table.items():
        other = table.get((vehicle, radius, family, BIT_CORRIDOR))
        if planner == BIT_CGAN and other is not None and math.isfinite(row["time_10"]) \
                and math.isfinite(other["time_10"]):
            ratios.append(row["time_10"] / other["time_10"])
    if ratios:
        faster = sum(x < 1 for x in ratios)
        lines.append(f"- BIT* with the car model's region against BIT* with the 2-D corridor's, "
                     f"median time to 10% by vehicle x radius x family group where both got "
                     f"there: the model's is faster on {faster} of {len(ratios)} (median ratio "
                     f"{median(ratios):.2f}x).")
    return lines


def document(records, learned=False):
    table = rows(records)
    speed, time = ratio_ours_to_ompl(table)
    vehicles = sorted({r["vehicle"] for r in records})
    seconds = sorted({r["seconds"] for r in records})
    source = sorted({r["reference_source"] for r in records})
    lines = [
        "# Results for cars",
        "",
        "The search planners (`hybrid-astar`, `hybrid-astar-rrtstar`), the car planners to pick, "
        "have their own page: [RESULTS_cars_search.md](RESULTS_cars_search.md).",
        "",
        "Generated by `scripts/cars_doc.py` from the JSON records of",
        "`cganrrt-bench-ompl --vehicle V --turning-radii 12,25 --json ...` (`scripts/cars_results.sh`",
        "runs both vehicles and this script). Maps of the paper preset's five families, generated at",
        "256 px with random start and goal poses; each run "
        + " / ".join(f"{s:g} s" for s in seconds) + ". There is no exact optimum for a car: each",
        "problem's reference cost is " + "; ".join(source) + ".",
        "Times include the corridors' searches for the corridor rows. A car in the 2-D corridor",
        "takes the guidance share of its headings down the corridor's way to the goal (`cganrrt",
        "plan --region-headings flow`, the default), the heading-aware corridor's from its own",
        "histogram. The BIT* region rows draw half of OMPL's samples from a region through",
        "cganrrt::ompl_adaptor (the 2-D corridor's, or the bundled car model's; shaped as our",
        "planners shape it, the headings its way to the goal), the region's time included"
        + ("." if all(r.get("turning_room") == "on" for r in records) else
           "; these records predate regions holding a car's turning room at start and goal, so "
           "the region rows are those of regions without it."),
        "OMPL's RRT* uses its defaults",
        "(k-nearest rewiring) with range 6 and goal bias 0.05 as ours; every row checks the same disc",
        "footprint with our clearance field, along OMPL's own curves for its Reeds-Shepp rows. Its",
        "Dubins rows use our Dubins curves (the same lengths as OMPL's, tested): OMPL 1.5.2's",
        "DubinsStateSpace aborts on an internal assertion for some pose pairs. Timings come from a",
        "2-core machine that is not always idle: compare rows of one run, not absolute times.",
        "",
        "A Reeds-Shepp car (turning radius 12 px, footprint radius 2 px) on the example map, 20,000",
        "iterations of RRT* (`cganrrt plan --map maps/example.png --start 12,12,0 --goal 244,244,90",
        "--vehicle reeds-shepp --turning-radius 12 --robot-radius 2 --iterations 20000 --image ...`):",
        "forward in teal, reverse in ochre, a black mark at each change of gear, the footprint along",
        "the path and the tree in light grey (the legend names each).",
        "",
        "![A car's plan](images/car_plan.png)",
        "",
        "## Summary",
        "",
        f"- Vehicles: {', '.join(vehicles)}; {len({(r['vehicle'], r['turning_radius'], r['family'], r['problem']) for r in records})} problems, {len(records)} runs.",
    ]
    if speed:
        lines.append(f"- Our SE(2) RRT* against OMPL's RRT* on the same state space: "
                     f"{median(speed):.1f}x its iterations/s (median over vehicle x radius x "
                     f"family, range {min(speed):.1f}-{max(speed):.1f}x; target 3x: "
                     f"{'met' if median(speed) >= 3 else 'not met'}).")
    ours_runs = [r for r in records if r["planner"] == OURS]
    ompl_runs = [r for r in records if r["planner"] == OMPL_RRT]
    ours_10 = sum(math.isfinite(reach(r, 1.10)[0]) for r in ours_runs)
    ompl_10 = sum(math.isfinite(reach(r, 1.10)[0]) for r in ompl_runs)
    if time:
        lines.append(f"- Time to within 10% of the reference, OMPL RRT* over ours where both got "
                     f"there: median {median(time):.1f}x on {len(time)} groups.")
    lines.append(f"- Within 10% of the reference in a run's budget: our RRT* on {ours_10} of "
                 f"{len(ours_runs)} runs, OMPL's RRT* on {ompl_10} of {len(ompl_runs)}.")
    fastest, leanest = defaultdict(int), defaultdict(int)
    groups = sorted({(v, rad, f) for v, rad, f, _ in table})
    for g in groups:
        here = {p: row for (v, rad, f, p), row in table.items() if (v, rad, f) == g}
        finite = {p: row for p, row in here.items() if math.isfinite(row["time_10"])}
        if finite:
            fastest[min(sorted(finite), key=lambda p: finite[p]["time_10"])] += 1
        counted = {p: row for p, row in finite.items()
                   if p.startswith("cganrrt") and math.isfinite(row["nodes_10"])}
        if counted:
            leanest[min(sorted(counted), key=lambda p: counted[p]["nodes_10"])] += 1
    if fastest:
        lines.append("- The least median time to 10% (guidance included), by vehicle x radius x "
                     "family group: " + "; ".join(f"{p} on {n}" for p, n in
                                                  sorted(fastest.items(), key=lambda x: (-x[1], x[0])))
                     + f" of {len(groups)}.")
    lines += guided_bit_star(records, table)
    if leanest:
        lines.append("- The fewest nodes to 10% among ours: " + "; ".join(
            f"{p} on {n}" for p, n in sorted(leanest.items(), key=lambda x: (-x[1], x[0]))) + ".")
    unsolved = {(r["vehicle"], r["turning_radius"], r["family"], r["problem"]) for r in records
                if not math.isfinite(reference(r))}
    if unsolved:
        lines.append(f"- No planner found any path on {len(unsolved)} problem(s): "
                     + ", ".join(f"{v} radius {rad:g} {f} {p}" for v, rad, f, p in sorted(unsolved))
                     + " (a turning circle too wide for the passages, or a budget too short).")
    lines.append(f"- Some run came within 5% of the reference on "
                 f"{100 * reached_share(records, 1.05):.0f}% of the problems. The reference is the "
                 f"best of all runs, so this says how close the runs come to each other, not to "
                 f"an optimum; "
                 + ("against an independent reference (the car lattice's estimate), see "
                    "\"Learned guidance for cars\" below." if learned else
                    "an independent reference (the car lattice's estimate) is measured by "
                    "experiments/car_model.sh's benchmark (cars_doc.py --learned)."))
    lines += ["", "## Table I for cars", "",
              "| vehicle | radius | family | planner | runs | reached 10% | time to 10% (s) | "
              "time to 5% (s) | nodes at 10% | initial / ref | iterations/s |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(table):
        vehicle, radius, family, planner = key
        row = table[key]
        nodes = fmt(row["nodes_10"], ".0f") if planner.startswith("cganrrt") else "n/a"
        lines.append(f"| {vehicle} | {radius:g} | {family} | {planner} | {row['runs']} | "
                     f"{100 * row['reached_10']:.0f}% | {fmt(row['time_10'], '.3f')} | "
                     f"{fmt(row['time_5'], '.3f')} | {nodes} | {fmt(row['initial'], '.3f')} | "
                     f"{fmt(row['iterations_per_s'], '.0f')} |")
    return "\n".join(lines) + "\n"


def main(argv):
    args, options = [], {}
    it = iter(argv[1:])
    for a in it:
        if a in ("--learned", "--model"):
            options[a] = next(it, None)
        else:
            args.append(a)
    if len(args) < 2 or None in options.values() or ("--learned" in options) != (
            "--model" in options):
        sys.exit(__doc__)
    records = load(args[1:])
    if not records:
        sys.exit("cars_doc.py: no records in " + ", ".join(args[1:]))
    text = document(records, learned="--learned" in options)
    if "--learned" in options:
        import cars_learned_doc
        images = Path(args[0]).resolve().parent / "images"
        images.mkdir(exist_ok=True)
        text += "\n" + cars_learned_doc.section(options["--learned"], options["--model"], images)
    Path(args[0]).write_text(text)


if __name__ == "__main__":
    main(sys.argv)
