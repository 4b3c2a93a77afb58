"""The "Learned guidance for cars" section of docs/RESULTS_cars.md, from records only.

    section(LEARNED, MODEL, IMAGES) -> markdown

LEARNED is the folder experiments/car_model.sh fills:
eval_{cgan,corridor,corridor_se2,truth,free}/eval.json (cganrrt eval on the car dataset's test
splits, with its rows by motion; truth: the dataset's own truth as the region; free: the whole
free space), bench/bench.json (Table I for each map's own car), bench_r25/bench.json (every car
at turning radius 25 px) and the plan pictures plan_*.json/png.
MODEL is the shipped car model's folder (config.yaml, losses.csv, calibrate.json, and the
stage*_ files of the runs it started from). The pictures are copied into IMAGES. Every figure
comes from those files.
"""
import json
import math
import shutil
from pathlib import Path

from results_records import load, training_runs

# The targets on the held-out test splits, stated once.
TARGET = {"seen": 0.90, "unseen": 0.85, "reference_inside": 0.90, "vs_rrtstar": 0.5,
          "vs_corridor": 0.8, "vs_corridor_families": 3, "inference_ms": 30, "train_hours": 3,
          "reference_reached": 0.90, "reference_seconds": 10}
SOURCES = [("eval_cgan", "CGAN (car model)"), ("eval_corridor", "corridor (2-D)"),
           ("eval_corridor_se2", "corridor-se2 (heading-aware)"),
           ("eval_truth", "truth (the model's target)"),
           ("eval_free", "whole free space (any region's ceiling)")]
PLANNERS = ["rrtstar", "cgan-rrtstar", "corridor-rrtstar", "corridor-se2-rrtstar", "lattice"]
SAMPLING = {"rrtstar", "cgan-rrtstar", "cgan-rrtstar-overlap", "corridor-rrtstar",
            "corridor-se2-rrtstar"}


def pct(x):
    return f"{100 * x:.1f}%" if math.isfinite(x) else "-"


def secs(x):
    return f"{x:.3f}" if math.isfinite(x) else "-"


def took(x):
    return f"{x:.3f} s" if math.isfinite(x) else "never"


def met(ok):
    return "met" if ok else "**not met**"


def ratio_text(a, b):
    """CGAN's time a over a baseline's b, or which of them never got within 5%."""
    if math.isfinite(a) and math.isfinite(b) and b > 0:
        return f"{a / b:.2f}"
    if math.isfinite(b):
        return "CGAN never"
    return "baseline never" if math.isfinite(a) else "-"


def time_5(bench, family, planner):
    """The median time to within 5% of the reference (inf where the median run never got there)."""
    row = bench["families"][family].get(planner)
    return row["time_5pct_s"][1] if row else math.nan  # [q1, median, q3]


def model_history(model):
    """Epochs, training hours and the shipped epoch of the car model over all its runs
    (results_records.training_runs): the weights shipped are its last run's best by validation
    IoU, numbered among all the epochs."""
    runs = training_runs(model)
    _, config, own = runs[-1]
    epochs = [e for _, _, run in runs for e in run]
    best = max(range(len(own)), key=lambda i: float(own[i]["val_iou"]))  # the first of equals
    return {"epochs": len(epochs), "runs": len(runs),
            "hours": sum(float(e["seconds"]) for e in epochs) / 3600,
            "best_epoch": len(epochs) - len(own) + best + 1,
            "best_iou": float(own[best]["val_iou"]), "data": config["train"]["data"],
            "route_fields": config.get("model", {}).get("input_route_fields") == "true"}


def quality_cells(row):
    """maps | connectivity | reference path inside | maps with >= 90% inside, of one eval row."""
    return (f"{row['maps']} | {pct(row['connectivity'])} | {pct(row['optimal_path_share'])} | "
            f"{pct(row['maps_with_90pct_of_optimum_inside'])}")


def region_table(evals):
    lines = ["| set | guidance | maps | connectivity | reference path inside (mean) | "
             "maps with >= 90% inside | region / free space |",
             "|---|---|---|---|---|---|---|"]
    for split in ("test_seen", "test_unseen"):
        for name, label in SOURCES:
            if name not in evals:
                continue
            s = evals[name]["splits"][split]
            lines.append(f"| {split} | {label}{without_room(evals[name])} | {quality_cells(s)} | "
                         f"{pct(s['region_area'])} |")
    return lines


def family_table(evals):
    """Per family, over both test splits: each source's connectivity, reference share and region
    size against the truth's; the rows say where the region breaks."""
    lines = ["| family | guidance | maps | connectivity | reference path inside (mean) | "
             "maps with >= 90% inside | region / truth |", "|---|---|---|---|---|---|---|"]
    cgan = evals["eval_cgan"].get("families", {})
    for family in sorted(cgan, key=lambda f: cgan[f]["connectivity"]):
        for name, label in SOURCES:
            row = evals.get(name, {}).get("families", {}).get(family)
            if not row:
                continue
            area = row["region_area"] / row["truth_area"] if row.get("truth_area") else math.nan
            lines.append(f"| {family} | {label} | {quality_cells(row)} | "
                         + (f"{area:.2f}x |" if math.isfinite(area) else "- |"))
    return lines


def without_room(record):
    """" (before the turning room)" for a record that predates regions holding a car's turning
    circles (it has no turning_room setting), else ""."""
    return "" if record.get("turning_room") == "on" else " (before the turning room)"


def motion_table(evals):
    """Each source's scores by the car's motion over both test splits (eval.json's motions):
    forward-only cars are where regions break. No lines without such records."""
    rows = [(motion, label, r) for name, label in SOURCES if name in evals
            for motion, r in evals[name].get("motions", {}).items()]
    if not rows:
        return []
    lines = ["| motion | guidance | maps | connectivity | reference path inside (mean) | "
             "region / free space |", "|---|---|---|---|---|---|"]
    for motion, label, r in sorted(rows, key=lambda row: row[0]):
        lines.append(f"| {motion} | {label} | {r['maps']} | {pct(r['connectivity'])} | "
                     f"{pct(r['optimal_path_share'])} | {pct(r['region_area'])} |")
    return lines


def motion_verdict(evals):
    """The model's connectivity by motion, its failures that are forward-only cars', and the
    whole free space's own Dubins failures where it has any."""
    motions = evals["eval_cgan"].get("motions", {})
    failed = {m: r["maps"] * (1 - r["connectivity"]) for m, r in motions.items()}
    line = ("- " + ", ".join(f"{m} cars {pct(r['connectivity'])}"
                             for m, r in sorted(motions.items()))
            + " connected in the model's region")
    if "dubins" in failed and sum(failed.values()) > 0:
        line += (f"; {failed['dubins']:.0f} of its {sum(failed.values()):.0f} failures are "
                 "forward-only cars', which cannot turn round where a region is narrow")
    free = evals.get("eval_free", {}).get("motions", {}).get("dubins")
    if free and free["connectivity"] < 1:
        line += (f". Even the whole free space connects only {pct(free['connectivity'])} of the "
                 "Dubins problems in the test's budget")
    return [line + "."]


def corridor_verdict(seen, unseen, corridor):
    """Whether the 2-D corridor's region connects more often than the model's, split by split,
    said plainly; no lines without the corridor's record."""
    if not corridor:
        return []
    splits = {"seen": (seen, corridor["splits"]["test_seen"]),
              "unseen": (unseen, corridor["splits"]["test_unseen"])}
    beaten = [name for name, (m, c) in splits.items() if c["connectivity"] > m["connectivity"]]
    if not beaten:
        return ["- The model's region connects at least as often as the 2-D corridor's on both "
                "test splits."]
    return [f"- **The 2-D corridor's region connects more often than the model's** on the "
            f"{' and '.join(beaten)} test split{'s' if len(beaten) > 1 else ''}: "
            + "; ".join(f"{pct(c['connectivity'])} against {pct(m['connectivity'])}, at "
                        f"{pct(c['region_area'])} of the free space against "
                        f"{pct(m['region_area'])}, holding {pct(c['optimal_path_share'])} of the "
                        f"reference path against {pct(m['optimal_path_share'])}"
                        for name, (m, c) in splits.items() if name in beaten) + "."]


def truth_ceiling(truth, seen, unseen):
    """What a model that predicted its training target exactly would score against the targets,
    and the model's distance from it; no lines without the truth's record."""
    if not truth:
        return []
    t_seen, t_unseen = truth["splits"]["test_seen"], truth["splits"]["test_unseen"]
    connects = (t_seen["connectivity"] >= TARGET["seen"]
                and t_unseen["connectivity"] >= TARGET["unseen"])
    holds = min(t_seen["optimal_path_share"], t_unseen["optimal_path_share"]) \
        >= TARGET["reference_inside"]
    return [
        f"- The model's own target, the truth it is trained on, scored as its "
        f"region (grown as the model's is): connectivity {pct(t_seen['connectivity'])} and "
        f"{pct(t_unseen['connectivity'])}, the reference path "
        f"{pct(t_seen['optimal_path_share'])} and {pct(t_unseen['optimal_path_share'])} inside, "
        f"at {pct(t_seen['region_area'])} and {pct(t_unseen['region_area'])} of the free space. "
        f"A model that predicted it exactly {'meets' if connects else 'misses'} the connectivity "
        f"target and {'meets' if holds else 'misses'} the reference-path target; the model's "
        f"region ({pct(seen['connectivity'])} and {pct(unseen['connectivity'])} connected, "
        f"{pct(seen['region_area'])} and {pct(unseen['region_area'])} of the free space) is "
        f"that far from what it was trained to draw.",
    ]


def planning_table(bench):
    lines = ["| family | " + " | ".join(f"{p} time to 5% (s)" for p in PLANNERS)
             + " | CGAN / RRT* | CGAN / corridor | CGAN / corridor-se2 |",
             "|---" * (len(PLANNERS) + 4) + "|"]
    for family in sorted(bench["families"]):
        t = {p: time_5(bench, family, p) for p in PLANNERS}
        r = [ratio_text(t["cgan-rrtstar"], t[p])
             for p in ("rrtstar", "corridor-rrtstar", "corridor-se2-rrtstar")]
        lines.append(f"| {family} | " + " | ".join(secs(t[p]) for p in PLANNERS) + " | "
                     + " | ".join(r) + " |")
    return lines


def guidance_ms(bench, planner):
    """A planner's guidance time per run in the planning benchmark (ms): the median over
    families, and the range. Timings come from the benchmark, not from eval, which does not time
    on an idle machine."""
    values = sorted(1e3 * rows[planner]["guidance_s"] for rows in bench["families"].values()
                    if planner in rows)
    if not values:
        return None
    return values[len(values) // 2], values[0], values[-1]


def reference_verdict(reached_ok, seconds):
    """The independent-reference target's verdict from runs of `seconds`: reaching it sooner
    meets it, missing it later misses it, and the other two cases say what was not run."""
    target = TARGET["reference_seconds"]
    if reached_ok:
        return "met" if seconds <= target else \
            f"not shown (the runs had {seconds:g} s, more than the target's {target} s)"
    if seconds >= target:
        return "**not met**"
    return f"**not met** in {seconds:g} s (the target's {target} s was not run)"


def wins(bench, baseline, bound):
    """Families where CGAN-RRT*'s median time to 5% is at most `bound` x the baseline's; a
    baseline that never got there is beaten by any CGAN-RRT* that did."""
    out = []
    for family in sorted(bench["families"]):
        c, b = time_5(bench, family, "cgan-rrtstar"), time_5(bench, family, baseline)
        if math.isfinite(c) and (not math.isfinite(b) or c <= bound * b):
            out.append(family)
    return out


def independent_reference(bench):
    """Per problem: the lattice's estimate raised to the point robot's optimum (a true lower
    bound), and whether some sampling run came within 5% of it in its budget. Returns (problems,
    reached, [best run / reference])."""
    problems = {}
    for planner, runs in bench["runs"].items():
        for r in runs:
            key = (r["family"], r["problem"])
            p = problems.setdefault(key, {"lattice": math.inf, "best": math.inf,
                                          "lower": r.get("lower_bound_2d", 0.0)})
            cost = min((c for _, c, _ in r["trace"]), default=math.inf)
            if planner == "lattice":
                p["lattice"] = cost
            elif planner in SAMPLING:
                p["best"] = min(p["best"], cost)
    ratios = []
    for p in problems.values():
        if math.isfinite(p["lattice"]):
            ratios.append(p["best"] / max(p["lattice"], p["lower"]))
    reached = sum(x <= 1.05 for x in ratios)
    return len(problems), reached, sorted(ratios)


def picture(learned, images, name):
    """Copies LEARNED/NAME.png into IMAGES as car_learned_NAME.png; returns its link name."""
    target = images / f"car_learned_{name.replace('/', '_')}.png"
    shutil.copyfile(learned / f"{name}.png", target)
    return f"images/{target.name}"


HEADINGS = ["flow", "uniform"]  # --region-headings, the default first


def headings_choice(learned):
    """The validation comparison of a car's headings in a region without its own, from
    LEARNED/val_headings_{flow,uniform}_{eval,bench}; no lines while any record is missing."""
    paths = {h: (learned / f"val_headings_{h}_eval/eval.json",
                 learned / f"val_headings_{h}_bench/bench.json") for h in HEADINGS}
    if not all(e.exists() and b.exists() for e, b in paths.values()):
        return []
    records = {h: load(e) for h, (e, _) in paths.items()}
    evals = {h: r["splits"]["val"] for h, r in records.items()}
    benches = {h: load(b) for h, (_, b) in paths.items()}
    lines = ["### Headings, chosen on validation", "",
             "A car in a region without a heading histogram of its own (the model's, the 2-D",
             "corridor's) takes the guidance share of its headings down the region's way to the",
             "goal (`--region-headings flow`, the default) or every heading uniformly (`uniform`).",
             "Both on the validation split: the connectivity test (the car's RRT in the region",
             "alone) and the planning benchmark below, on its first problems of each family"
             + ("" if all(r.get("turning_room") == "on" for r in records.values()) else
                ", measured before regions held a car's turning room (their threshold was "
                "calibrated without it)") + ".", "",
             "- Connectivity for cars: " + ", ".join(
                 f"{h} {pct(evals[h]['connectivity'])} ({evals[h]['maps']} maps)"
                 for h in HEADINGS) + ".", "",
             "| family | planner | headings | reached 5% | time to 5% (s) | time to 10% (s) | "
             "initial length / reference |", "|---|---|---|---|---|---|---|"]
    sooner = pairs = 0
    for family in sorted(benches[HEADINGS[0]]["families"]):
        for planner in ("cgan-rrtstar", "corridor-rrtstar"):
            rows = {h: benches[h]["families"][family].get(planner) for h in HEADINGS}
            if not all(rows.values()):
                continue
            for h in HEADINGS:
                r = rows[h]
                lines.append(f"| {family} | {planner} | {h} | {pct(r['reached_5pct'])} | "
                             f"{secs(r['time_5pct_s'][1])} | {secs(r['time_10pct_s'][1])} | "
                             f"{r['initial_over_optimum'][1]:.3f} |")
            pairs += 1  # medians: inf where the median run never got there
            sooner += rows["flow"]["time_10pct_s"][1] < rows["uniform"]["time_10pct_s"][1]
    lines += ["", f"- With flow the median run gets within 10% sooner on {sooner} of {pairs} "
              "family x planner pairs. Uniform RRT* and the heading-aware corridor (its own "
              "histogram) do not depend on the choice.", ""]
    return lines


def section(learned, model, images):
    learned, model, images = Path(learned), Path(model), Path(images)
    evals = {name: load(learned / name / "eval.json") for name, _ in SOURCES
             if (learned / name / "eval.json").exists()}
    bench = load(learned / "bench/bench.json")
    r25 = load(learned / "bench_r25/bench.json") if (learned / "bench_r25/bench.json").exists() \
        else None
    history = model_history(model)
    calibrate = load(model / "calibrate.json")
    if evals.get("eval_truth", {}).get("data", history["data"]) != history["data"]:
        del evals["eval_truth"]  # another dataset's truth is not this model's target
    truth = evals.get("eval_truth")
    cgan = evals["eval_cgan"]
    seen, unseen = cgan["splits"]["test_seen"], cgan["splits"]["test_unseen"]
    inside_ok = min(seen["optimal_path_share"], unseen["optimal_path_share"])
    connected = seen["connectivity"] >= TARGET["seen"] and unseen["connectivity"] >= TARGET["unseen"]
    corridor = evals.get("eval_corridor")
    se2 = evals.get("eval_corridor_se2")
    families = sorted(bench["families"])
    n = len(families)
    vs_rrt = wins(bench, "rrtstar", TARGET["vs_rrtstar"])
    vs_se2 = wins(bench, "corridor-se2-rrtstar", 1.0)
    vs_cor = wins(r25, "corridor-rrtstar", TARGET["vs_corridor"]) if r25 else []
    vs_rrt_25 = wins(r25, "rrtstar", TARGET["vs_rrtstar"]) if r25 else []
    problems, reached, ratios = independent_reference(bench)
    inference_ms, inference_lo, inference_hi = guidance_ms(bench, "cgan-rrtstar")
    lines = [
        "## Learned guidance for cars",
        "",
        "The paper's recipe carried to cars (docs/gan.md, \"The car model\"): one U-Net for",
        "Dubins and Reeds-Shepp cars of turning radius 8-32 px, the car given as two constant input",
        "planes and the poses as heading strokes"
        + (", the start and goal route fields (grid distances on the map grown by the footprint)"
           " as two more planes" if history["route_fields"] else "")
        + f", trained on `{history['data']}`"
        + (f" (truth: {truth['truth']})" if truth and "truth" in truth else "") + ".",
        f"It was calibrated on the validation split of `{calibrate['data']}` and is measured on its",
        "test splits: the car dataset of `configs/datagen_car.yaml`, whose truth is 20 runs of the",
        "car's own RRT, the paper's recipe. The records below are written by",
        "`experiments/car_model.sh`; the model is `models/car`.",
        "",
        f"- Training: {history['epochs']} epochs"
        + (f" ({history['runs']} runs)" if history["runs"] > 1 else "")
        + f" in {history['hours']:.2f} h on 2 cores (target "
        f"<= {TARGET['train_hours']} h: {met(history['hours'] <= TARGET['train_hours'])}); the "
        f"shipped weights are epoch {history['best_epoch']}'s (validation IoU "
        f"{history['best_iou']:.3f}), thresholded at {calibrate['chosen']:g} (chosen on the "
        f"validation split by {calibrate['rule']}).",
        f"- Inference: {inference_ms:.1f} ms per map (one sample, in the planning benchmark below: "
        f"the median over families of their mean, range {inference_lo:.1f}-{inference_hi:.1f}; "
        f"target <= {TARGET['inference_ms']} ms: {met(inference_ms <= TARGET['inference_ms'])}).",
        "",
    ] + headings_choice(learned) + [
        "### The region",
        "",
        "Connectivity for cars: the map's own car (its motion and radius) runs RRT inside the",
        "region grown by its footprint, its headings "
        + ("the region's (`--region-headings " + cgan["region_headings"] + "`; the "
           "heading-aware corridor's from its own histogram)" if "region_headings" in cgan
           else "uniform") + ". The reference path is the car",
        "lattice's best path (72 headings); \"inside\" is the share of its cells in the region.",
        "",
    ] + region_table(evals) + [
        "",
        f"- Connectivity >= {pct(TARGET['seen'])} seen and >= {pct(TARGET['unseen'])} unseen: "
        f"{pct(seen['connectivity'])} and {pct(unseen['connectivity'])}, "
        f"{met(connected)}"
        + "".join(f"; {label}: {pct(evals[name]['splits']['test_seen']['connectivity'])} and "
                  f"{pct(evals[name]['splits']['test_unseen']['connectivity'])}"
                  for name, label in SOURCES[1:] if name in evals) + ".",
        f"- The region holds >= {pct(TARGET['reference_inside'])} of the reference path: "
        f"{pct(seen['optimal_path_share'])} seen, {pct(unseen['optimal_path_share'])} unseen, "
        f"{met(inside_ok >= TARGET['reference_inside'])}"
        + (f"; the 2-D corridor holds {pct(corridor['splits']['test_seen']['optimal_path_share'])}"
           f" and {pct(corridor['splits']['test_unseen']['optimal_path_share'])}."
           if corridor else "."),
    ] + corridor_verdict(seen, unseen, corridor) + truth_ceiling(evals.get("eval_truth"), seen,
                                                                  unseen)
    if cgan.get("families"):
        fam = cgan["families"]
        worst = min(fam, key=lambda f: fam[f]["connectivity"])
        se2_ms = guidance_ms(bench, "corridor-se2-rrtstar")
        lines += [
            "",
            "Where the region breaks, by family (both test splits; the heading-aware corridor "
            "on its first maps of each split):",
            "",
        ] + family_table(evals) + [
            "",
            "- " + ("" if connected else "Where the region falls short of the target: it breaks. ")
            + f"The car's RRT inside it reaches the goal "
            f"on {pct(seen['connectivity'])} and {pct(unseen['connectivity'])} of the maps, "
            f"worst on {worst} ({pct(fam[worst]['connectivity'])}), and only "
            f"{pct(min(b['maps_with_90pct_of_optimum_inside'] for b in (seen, unseen)))}-"
            f"{pct(max(b['maps_with_90pct_of_optimum_inside'] for b in (seen, unseen)))} of the maps "
            f"have >= 90% of the reference path inside it."
            + ("" if connected else " Where it breaks, the guided share of the samples lands "
               "off the car's way and only the uniform rest can find it. A better target "
               "alone does not close the gap: trained on a truth that connects the car on nearly "
               "every validation map, the same recipe connects no more often (docs/gan.md, \"The "
               "car model\").")
            + (" The heading-aware corridor reaches the goal on "
               f"{pct(se2['splits']['test_seen']['connectivity'])} and "
               f"{pct(se2['splits']['test_unseen']['connectivity'])} of its maps, but its two "
               f"lattice searches take {se2_ms[0] / 1e3:.1f} s a map in the planning benchmark "
               f"against the model's {inference_ms:.0f} ms." if se2 and se2_ms else ""),
        ]
    motions = motion_table(evals)
    if motions:
        lines += ["", "By the car's motion (both test splits):", ""] + motions + [""] \
            + motion_verdict(evals)
    lines += [
        "",
        f"![input | truth | prediction]({picture(learned, images, 'eval_cgan/grid')})",
        "",
        "Input (the map, start and goal discs with heading strokes) | the test dataset's truth",
        "(the car RRT runs) | the model's prediction, for test maps of every family.",
        "",
        "### Planning",
        "",
        f"`cganrrt bench` on the first problems of each family's test split, seeds: "
        f"{bench['seeds']}, {bench['time_limit_s']:g} s a run, inference and the corridors'",
        "searches included. The reference is the best cost any run reached on the problem; the",
        "lattice row is its search's own time and cost. A time is the median run's (\"-\": the",
        "median run never got within 5%).",
        "",
        f"Each map's own car (radius 8-32 px, either motion){without_room(bench)}:",
        "",
    ] + planning_table(bench)
    if r25:
        lines += ["", f"Every car at turning radius 25 px (`--turning-radius 25`)"
                  f"{without_room(r25)}:", ""]
        lines += planning_table(r25)
    lines += [
        "",
        f"- CGAN-RRT* within 5% in <= {TARGET['vs_rrtstar']}x uniform RRT*'s time on every "
        f"family: on {len(vs_rrt)} of {n} ({', '.join(vs_rrt) or 'none'})"
        + (f"; at 25 px on {len(vs_rrt_25)} of {n}" if r25 else "")
        + f", {met(len(vs_rrt) == n and (not r25 or len(vs_rrt_25) == n))}.",
    ]
    if r25:
        lines.append(f"- <= {TARGET['vs_corridor']}x corridor-RRT* (2-D) at 25 px on >= "
                     f"{TARGET['vs_corridor_families']} of {n} families: on {len(vs_cor)} "
                     f"({', '.join(vs_cor) or 'none'}), "
                     f"{met(len(vs_cor) >= TARGET['vs_corridor_families'])}.")
    lines += [
        f"- Less time than corridor-se2-RRT* (its lattice searches included) on every family: on "
        f"{len(vs_se2)} of {n} ({', '.join(vs_se2) or 'none'}), {met(len(vs_se2) == n)}.",
    ]
    losses = [f for f in families if f not in vs_se2 or f not in vs_rrt]
    if losses:
        lines.append("- Where it loses: " + "; ".join(
            f"{f} (CGAN {took(time_5(bench, f, 'cgan-rrtstar'))}, RRT* "
            f"{took(time_5(bench, f, 'rrtstar'))}, corridor "
            f"{took(time_5(bench, f, 'corridor-rrtstar'))}, corridor-se2 "
            f"{took(time_5(bench, f, 'corridor-se2-rrtstar'))})" for f in losses) + ".")
    if ratios:
        lines.append(
            f"- An independent reference: the lattice's estimate, raised to the point robot's "
            f"optimum where it falls below that lower bound. Some sampling run came within 5% "
            f"of it on {reached} of {len(ratios)} problems the lattice solved "
            f"({pct(reached / len(ratios))}; {problems} problems) in {bench['time_limit_s']:g} s; "
            f"best run / reference median {ratios[len(ratios) // 2]:.3f}, range "
            f"{ratios[0]:.3f}-{ratios[-1]:.3f}. Target: within 5% on >= "
            f"{pct(TARGET['reference_reached'])} of problems in {TARGET['reference_seconds']} s: "
            + reference_verdict(reached >= TARGET["reference_reached"] * len(ratios),
                                bench["time_limit_s"]) + ".")
    plans = sorted(learned.glob("plan_*.json"))
    if plans:
        lines += ["", "### The car model's plans", ""]
        for p in plans:
            j = json.loads(p.read_text())
            v = j["vehicle"]
            name = p.stem
            lines += [f"A {v['motion']} car (turning radius {v['turning_radius']:g} px, footprint "
                      f"{v['robot_radius']:g} px) on a generated {name[len('plan_'):]} map: "
                      f"{j['status']}, length {j['length']:.1f} px; the region in green, the "
                      f"footprint along the path, the tree in grey.", "",
                      f"![{name}]({picture(learned, images, name)})", ""]
    return "\n".join(lines) + "\n"
