#!/usr/bin/env python3
"""Writes docs/RESULTS.md from the records of scripts/results.sh.

    scripts/results_doc.py [RESULTS [DOCS]]   (defaults: results/ and docs/)

Reads only JSON records: RESULTS/eval*/eval.json, RESULTS/bench*/bench.json and, when the OMPL
benchmark was built, RESULTS/ompl*/ompl.json (every run with its cost trace, and the table the
program printed), plus the shipped models' loss histories. Every figure in the document comes from
those files; nothing is typed in by hand except the paper's and pathgan's published numbers. The
charts (DOCS/images/convergence.png, connectivity.png) are drawn with matplotlib
(scripts/results_charts.py) from the same records.
"""
import json
import math
import sys
from pathlib import Path

import results_charts
from results_records import load, ompl_records, training_runs

root = Path(__file__).resolve().parent.parent
results = Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else root / "results"
docs = Path(sys.argv[2]).resolve() if len(sys.argv) > 2 else root / "docs"
ev = load(results / "eval/eval.json")
eval_md = ev["table"].strip()
bench = load(results / "bench/bench.json")
bench_md = bench["table"].strip()
ompl_file = results / "ompl/ompl.json"
commit_file = results / "commit.txt"
commit = commit_file.read_text().strip() if commit_file.exists() else "unknown"
ompl_commit_file = results / "ompl/commit.txt"
ompl_commit = ompl_commit_file.read_text().strip() if ompl_commit_file.exists() else commit


# The targets on the test splits, stated once: connectivity of the model's own region
# (seen families, the maze family, unseen families), the share of the optimal path inside it,
# the region's area over the ground truth's, inference ms and training hours on 2 cores.
TARGET = {"seen": 0.95, "maze": 0.85, "unseen": 0.92, "optimal_inside": 0.9, "area_ratio": 1.5,
          "inference_ms": 30, "train_hours": 3}
PAPER_TRAIN_MAPS = 12_000  # the paper preset's training split (configs/datagen.yaml)


def model_history(directory):
    """A shipped model's config and loss history: what it is, how long it trained, which epoch."""
    trained = training_runs(directory)
    _, config, epochs = trained[-1]
    m, t = config["model"], config["train"]
    earlier = [e for _, _, run in trained[:-1] for e in run]  # their epochs count as training
    earlier_total = sum(int(c["train"]["epochs"]) + int(c["train"].get("epochs_decay", 0))
                        for _, c, _ in trained[:-1])
    # (epochs trained, extra training directories) of each run, in order
    runs = [(len(run), c["train"].get("extra_train", "[]").strip("[]")) for _, c, run in trained]
    select_by = t.get("select_by", "iou")
    score = [float(e["val_connectivity"] if select_by == "connectivity" else e["val_iou"])
             for e in earlier + epochs]
    own = range(len(earlier), len(score))  # the epochs this run could keep
    head = m.get("head", "image")
    if head == "probability":
        loss = ("a one-channel path probability trained with weighted BCE + Dice" +
                (", without the GAN loss (no discriminator)" if float(t.get("lambda_gan", 1)) == 0
                 else f" + {t.get('lambda_gan')} x the GAN loss"))
    else:
        loss = "the paper's pix2pix CGAN with a PatchGAN discriminator, BCE + 100 x L1"
    # A threshold chosen again on the validation split by cganrrt calibrate (its sweep beside gen.pt).
    calibration = directory / "calibrate.json"
    threshold_note = ""
    if calibration.exists():
        c = json.loads(calibration.read_text())
        threshold_note = (f"; its region threshold, {c['chosen']:g}, was then chosen on the {c['split']} "
                          f"split by `cganrrt calibrate`: the best {c['rule']} with the region within "
                          f"{c['max_area_ratio']:g}x the truth's area (`{directory.relative_to(root)}/calibrate.md`)")
    maps = int(t.get("max_train_samples", 0)) or PAPER_TRAIN_MAPS
    subset = f"the first {maps:,} of the" if maps < PAPER_TRAIN_MAPS else "all the"
    extra = runs[-1][1]
    extra_note = f" (its last run also on the training maps of {extra})" if extra else ""
    # Epochs per training data: "19 epochs" or "16 epochs on them, then 3 with data/x's too".
    spans = []
    for n, more in runs:
        if spans and spans[-1][1] == more:
            spans[-1][0] += n
        else:
            spans.append([n, more])
    schedule = ", then ".join(
        f"{n} epochs" + (f" with {more}'s too" if more else (" on them" if len(spans) > 1 else ""))
        for n, more in spans)
    return {
        "describe": (f"{m['image_size']} px U-Net ngf {m['ngf']}, {m['levels']} levels, {loss}, "
                     f"trained on {subset} paper preset's {PAPER_TRAIN_MAPS:,} training maps"
                     f"{extra_note}"),
        "epochs_done": len(earlier) + len(epochs),
        "total_epochs": earlier_total + int(t["epochs"]) + int(t.get("epochs_decay", 0)),
        "select_by": "validation connectivity" if select_by == "connectivity" else "validation IoU",
        "scores": score,
        "best_epoch": 1 + max(own, key=lambda i: score[i]),  # first of equal bests
        "train_hours": sum(float(e["seconds"]) for e in earlier + epochs) / 3600,
        "maps": f"{maps:,}",
        "schedule": schedule,
        "threshold_note": threshold_note,
        "head": head,
        "history_files": " then ".join(f"`{directory.relative_to(root)}/{name}`" for name in
                                       [losses.name for losses, _, _ in trained]),
        # A threshold calibrated for connectivity widens the region, which costs planner nodes.
        "threshold_cost_note": ("\n  The calibrated threshold's region is wider than the trainer's; docs/gan.md (\"Region "
                                "threshold\") measures what that costs in nodes and time against the trainer's, on "
                                "the validation split." if calibration.exists() else ""),
    }


model = model_history(root / "models/default")
paper_model = model_history(root / "models/paper_cpu")
epochs_done, total_epochs, best_epoch = model["epochs_done"], model["total_epochs"], model["best_epoch"]


def pct(x):
    return f"{100 * x:.1f}%"


def aim(x):
    """A target share as a whole percentage: 0.95 -> '95%'."""
    return f"{100 * x:.0f}%"


def finite(v):
    return isinstance(v, (int, float)) and math.isfinite(v)


def fmt(v, spec):
    return spec % v if finite(v) else "-"


def met(ok):
    return "met" if ok else "not met"


seen, unseen = ev["splits"]["test_seen"], ev["splits"]["test_unseen"]


def eval_record(directory):
    """The eval.json of a `cganrrt eval` run under results/, or None if it did not run."""
    f = results / directory / "eval.json"
    return load(f) if f.exists() else None


def variant_eval(directory):
    """The splits of another `cganrrt eval` run, and its growth (None if absent)."""
    j = eval_record(directory)
    return (j["splits"], j.get("region_grow", 0)) if j else (None, 0)


def variant_row(directory, label, source="cganrrt, default model, "):
    """A connectivity-table row for another `cganrrt eval` run, if it ran."""
    m, g = variant_eval(directory)
    if m is None:
        return ""
    s, u = m["test_seen"], m["test_unseen"]
    grown = f"grown {g} px" if g else "not grown"
    if not source:
        grown = "no learning"
    return (f"| {source}{label}, {grown}: optimal path inside "
            f"{pct(s['optimal_path_share'])} / {pct(u['optimal_path_share'])}, region "
            f"{pct(s['region_area'])} / {pct(u['region_area'])} of free space, "
            f"{s.get('guidance_ms', s.get('inference_ms', 0.0)):.0f} ms | {pct(s['connectivity'])} | {pct(u['connectivity'])} |\n")


grow = ev.get("region_grow", 0)
variant_rows = (variant_row("eval_grow0", "the paper's region (`eval --region-grow 0`)") +
                variant_row("eval_samples4", "4 dropout samples merged (`eval --samples 4`)") +
                variant_row("eval_mirrored8", "8 mirrored samples merged "
                            "(`eval --samples 8 --mirrored-samples`)") +
                variant_row("eval_corridor", "the classical corridor (`eval --guidance corridor`, "
                            "two Dijkstra searches, slack 0.02)", source=""))
# The paper-faithful model (configs/cpu.yaml, the CGAN of the paper), kept beside the default.
paper_source = "cganrrt, paper-faithful model (`models/paper_cpu`), "
paper_rows = (variant_row("eval_paper", "the default settings", source=paper_source) +
              variant_row("eval_paper_grow0", "the paper's region", source=paper_source))
paper_ev = eval_record("eval_paper")
paper_model_note = ""
if paper_ev:
    ps, pu = paper_ev["splits"]["test_seen"], paper_ev["splits"]["test_unseen"]
    paper_model_note = f"""
- The paper-faithful model (`models/paper_cpu`: {paper_model['describe']}), with the same
  settings: connectivity {pct(ps['connectivity'])} seen / {pct(pu['connectivity'])} unseen
  (maze {pct(paper_ev['families']['maze']['connectivity'])}), optimal path inside
  {pct(ps['optimal_path_share'])} / {pct(pu['optimal_path_share'])}."""
mirrored, _ = variant_eval("eval_mirrored8")
merge_rule = ("the mean of their path probabilities cut at the model's threshold"
              if model["head"] == "probability" else "the union of their regions")
mirrored_note = ""
if mirrored:
    ms_, mu_ = mirrored["test_seen"], mirrored["test_unseen"]
    mirrored_note = f"""
- With 8 samples through the 8 symmetries of the square merged (`--samples 8 --mirrored-samples`,
  {merge_rule}, {ms_.get('guidance_ms', ms_.get('inference_ms', 0.0)):.0f} ms per prediction): connectivity {pct(ms_['connectivity'])} seen
  (target: {met(ms_['connectivity'] >= TARGET['seen'])}), {pct(mu_['connectivity'])} unseen (target:
  {met(mu_['connectivity'] >= TARGET['unseen'])}); optimal path inside {pct(ms_['optimal_path_share'])} /
  {pct(mu_['optimal_path_share'])} (target: {met(min(ms_['optimal_path_share'], mu_['optimal_path_share']) >= TARGET['optimal_inside'])});
  the region is then {pct(ms_['region_area'])} / {pct(mu_['region_area'])} of the free space
  (the ground truth's {pct(ms_['truth_area'])} / {pct(mu_['truth_area'])})."""
paper_region, _ = variant_eval("eval_grow0")
paper_region_note = (
    f" With the paper's region, not grown: {pct(paper_region['test_seen']['connectivity'])} /"
    f" {pct(paper_region['test_unseen']['connectivity'])}, optimal path inside"
    f" {pct(paper_region['test_seen']['optimal_path_share'])} /"
    f" {pct(paper_region['test_unseen']['optimal_path_share'])}." if paper_region else "")
families = bench["families"]
runs_per_family = {f: d["rrtstar"]["runs"] for f, d in families.items()}
seeds = bench["seeds"]
problems = max(runs_per_family.values()) // seeds



def assess(fams):
    """Table I's targets per family: the table rows and the families meeting each target."""
    rows, nodes_met, time_met, init_met, never_worse, overlap_met = [], [], [], [], [], []
    for fam, d in fams.items():
        r, c = d["rrtstar"], d["cgan-rrtstar"]
        t_o = d.get("cgan-rrtstar-overlap", {}).get("time_1pct_s", [math.inf] * 3)[1]
        overlap_ok = finite(t_o) and (not finite(r["time_1pct_s"][1]) or t_o < r["time_1pct_s"][1])
        if overlap_ok:
            overlap_met.append(fam)
        n_r, n_c = r["nodes_1pct"][1], c["nodes_1pct"][1]
        t_r, t_c = r["time_1pct_s"][1], c["time_1pct_s"][1]
        i_r, i_c = r["initial_over_optimum"][1], c["initial_over_optimum"][1]
        nodes_ok = finite(n_r) and finite(n_c) and n_c <= 0.5 * n_r
        init_ok = i_c < i_r
        time_ok = finite(t_c) and (not finite(t_r) or t_c < t_r)
        worse = not (finite(t_c) and finite(n_c)) or t_c > t_r or n_c > n_r or i_c > i_r
        for ok, names in ((nodes_ok, nodes_met), (init_ok, init_met), (time_ok, time_met),
                          (not worse, never_worse)):
            if ok:
                names.append(fam)
        ratio = f" ({n_c / n_r:.2f}x)" if finite(n_r) and finite(n_c) else ""
        overlap = f" | {fmt(t_o, '%.3f')} ({met(overlap_ok)})" if "cgan-rrtstar-overlap" in d else ""
        rows.append(
            f"| {fam} | {fmt(n_r, '%.0f')} / {fmt(n_c, '%.0f')}{ratio} ({met(nodes_ok)}) | "
            f"{fmt(i_r, '%.3f')} / {fmt(i_c, '%.3f')} ({met(init_ok)}) | "
            f"{fmt(t_r, '%.3f')} / {fmt(t_c, '%.3f')} ({met(time_ok)}) | "
            f"{'yes' if worse else 'no'}{overlap} |")
    return rows, nodes_met, time_met, init_met, never_worse, overlap_met


rows, nodes_met, time_met, init_met, never_worse, overlap_met = assess(families)
n_fam = len(families)
t5_ratios = sorted(d["cgan-rrtstar-overlap"]["time_5pct_s"][1] / d["rrtstar"]["time_5pct_s"][1]
                   for d in families.values() if "cgan-rrtstar-overlap" in d)
t5_overlap = (f"{t5_ratios[0]:.2f}-{t5_ratios[-1]:.2f}x" if t5_ratios else "n/a")
# The generator's time per prediction in the benchmark (median over its runs, per family).
inference_ms = 1e3 * sorted(d["cgan-rrtstar"].get("guidance_s", d["cgan-rrtstar"].get("inference_s", 0.0))
                            for d in families.values())[len(families) // 2]
fam_conn = {f: v["connectivity"] for f, v in ev["families"].items()}
worst_fam = min(fam_conn, key=fam_conn.get)
rrt_t1 = sorted(d["rrtstar"]["time_1pct_s"][1] for d in families.values())

summary = f"""- Connectivity: {pct(seen['connectivity'])} on seen families (paper 91.8%, target {aim(TARGET['seen'])}:
  {met(seen['connectivity'] >= TARGET['seen'])}; weakest family {worst_fam} at {pct(fam_conn[worst_fam])}),
  {pct(unseen['connectivity'])} on unseen families (paper 77.8%, target {aim(TARGET['unseen'])}:
  {met(unseen['connectivity'] >= TARGET['unseen'])}). Share of the exact optimal path inside the predicted
  region (grown {grow} px, the default): {pct(seen['optimal_path_share'])} seen, {pct(unseen['optimal_path_share'])} unseen
  (target {aim(TARGET['optimal_inside'])}: {met(min(seen['optimal_path_share'], unseen['optimal_path_share']) >= TARGET['optimal_inside'])}).{paper_region_note}{mirrored_note}{paper_model_note}
- The model had {epochs_done} of its {total_epochs} epochs ({model['train_hours']:.2f} h of training); {model['select_by']} per epoch:
  {', '.join(f'{v:.3f}' for v in model['scores'])} ({model['history_files']}); `gen.pt` is epoch
  {best_epoch}, the best on validation.
- Table I ({problems} problems per family x {seeds} seeds): at most half the nodes of RRT* to
  within 1% on {len(nodes_met)} of {n_fam} families ({', '.join(nodes_met) or 'none'}); a shorter
  initial path on {len(init_met)} of {n_fam}; less wall time including inference on
  {len(time_met)} of {n_fam} ({', '.join(time_met) or 'none'}); no median worse than RRT* on
  {len(never_worse)} of {n_fam}. Our RRT* reaches 1% of the optimum in
  {rrt_t1[0] * 1e3:.0f}-{rrt_t1[-1] * 1e3:.0f} ms on these 256 px maps, so the generator's
  ~{inference_ms:.0f} ms of inference on 2 CPU cores is a large part of CGAN-RRT*'s time; the
  paper's RRT* took minutes, where inference is negligible.{model['threshold_cost_note']}
- With the prediction overlapped with planning (`--inference overlap`: the generator runs on the
  second core while RRT* starts with uniform samples, guided ones from when it is ready),
  CGAN-RRT* takes less wall time than RRT* to within 1% on {len(overlap_met)} of {n_fam} families
  ({', '.join(overlap_met) or 'none'}). Its nodes and initial path are RRT*'s until the prediction
  arrives, so this variant is for wall time; the node and initial-path targets above are those of
  the paper's order (predict, then plan). Before the prediction is ready it is RRT* sharing the
  machine with the generator: its median time to within 5% (reached before the prediction on
  these maps) is {t5_overlap} that of RRT*."""

targets = "\n".join(rows)

mirrored_bench_section = ""
mirrored_bench_file = results / "bench_mirrored4/bench.json"
if mirrored_bench_file.exists():
    mb = load(mirrored_bench_file)
    m_rows, m_nodes, m_time, m_init, m_never, _ = assess(mb["families"])
    m_inf = 1e3 * sorted(d["cgan-rrtstar"].get("guidance_s", d["cgan-rrtstar"].get("inference_s", 0.0))
                         for d in mb["families"].values())[len(mb["families"]) // 2]
    summary += f"""
- CGAN-RRT* with 4 mirrored samples merged per prediction (`bench --samples 4
  --mirrored-samples`, ~{m_inf:.0f} ms of inference): at most half the nodes on {len(m_nodes)} of
  {len(mb['families'])} families ({', '.join(m_nodes) or 'none'}); a shorter initial path on
  {len(m_init)}; less wall time on {len(m_time)} (the inference costs more than RRT* needs)."""
    mirrored_bench_section = f"""
The same with 4 mirrored samples merged per prediction (`cganrrt bench --samples 4
--mirrored-samples --no-overlap`, `results/bench_mirrored4`; RRT* rerun with the same seeds):
better regions, ~{m_inf:.0f} ms of inference.

| family | nodes to 1% | initial length / optimum | time to 1% (s) | a median worse with guidance |
|---|---|---|---|---|
{chr(10).join(m_rows)}
"""


ompl_section = ""
if ompl_file.exists():
    # The benchmark's report, and its times to 1% per family (from the runs' traces), compared
    # with CGAN-RRT*'s in the summary.
    ompl_md, ompl_problems, t1 = ompl_records(ompl_file)
    bit_faster = [f for f in families if t1.get(f, {}).get("OMPL BIT*", math.inf)
                  < families[f]["cgan-rrtstar"]["time_1pct_s"][1]]
    ours_vs_rdisc = [
        (f"{f} {t1[f]['OMPL RRT* (r-disc)'] / t1[f]['cganrrt RRT*']:.1f}x"
         if finite(t1[f].get("OMPL RRT* (r-disc)")) else f"{f} (OMPL's not within 1% in 1 s)")
        for f in t1 if finite(t1[f].get("cganrrt RRT*"))]
    summary += f"""
- OMPL on the first {ompl_problems} problems per family: our RRT* reaches 1% of the
  optimum faster than OMPL's RRT* (r-disc) by {', '.join(ours_vs_rdisc)}; OMPL's BIT* reaches it
  before CGAN-RRT* on {len(bit_faster)} of {n_fam} families ({', '.join(bit_faster) or 'none'})."""
    ompl_when = "" if ompl_commit == commit else f" Measured at commit `{ompl_commit}`."
    ompl_section = f"""
## OMPL on the same problems

`cganrrt-bench-ompl --data` runs our RRT* and OMPL's RRT* (k-nearest default, r-disc), Informed
RRT* and BIT* on the same test problems (the first of each family, as `cganrrt bench` takes them),
with the same range, goal radius, exact collision check and goal bias (0.05, OMPL's default, on
both sides, until the first solution as OMPL does; Table I's planners have none, as in the paper),
pooled per family; costs are measured to the exact goal point. Compare its times
with CGAN-RRT*'s in Table I above (that table's time includes inference).{ompl_when}

{ompl_md}
"""

# Table I at 1024x1024 (bench --scale 4) and OMPL on the same maps, when they ran.
scale_section = ""
scale_file = results / "bench1024/bench.json"
if scale_file.exists():
    sb = load(scale_file)
    sb_md = sb["table"].strip()
    s_rows = []
    s_both = []
    for fam, d in sb["families"].items():
        r, c = d["rrtstar"], d["cgan-rrtstar"]
        t_r, t_c = r["time_1pct_s"][1], c["time_1pct_s"][1]
        n_r, n_c = r["nodes_1pct"][1], c["nodes_1pct"][1]
        t_ok = finite(t_c) and (not finite(t_r) or t_c <= 0.5 * t_r)
        n_ok = finite(n_c) and (not finite(n_r) or n_c <= 0.5 * n_r)
        if t_ok and n_ok:
            s_both.append(fam)
        tr = f"{t_c / t_r:.3f}x" if finite(t_r) and finite(t_c) else "n/a"
        nr = f"{n_c / n_r:.3f}x" if finite(n_r) and finite(n_c) else "n/a"
        s_rows.append(f"| {fam} | {fmt(t_r, '%.3f')} / {fmt(t_c, '%.3f')} ({tr}, {met(t_ok)}) | "
                      f"{fmt(n_r, '%.0f')} / {fmt(n_c, '%.0f')} ({nr}, {met(n_ok)}) |")
    s_runs = max(v["rrtstar"]["runs"] for v in sb["families"].values())
    ompl1024 = results / "ompl1024/ompl.json"
    ompl1024_md = ""
    if ompl1024.exists():
        text = ompl_records(ompl1024)[0].replace("\n### ", "\n#### ")
        ompl1024_md = "\n### OMPL on the same 1024 px maps (`cganrrt-bench-ompl --scale 4`)\n\n" + text
    summary += f"""
- At 1024x1024 (the test maps scaled x4, {s_runs // sb['seeds']} problems per family x {sb['seeds']} seeds): CGAN-RRT*
  (predict first, inference included) reaches 1% of the optimum in at most half RRT*'s median time
  with at most half its nodes on {len(s_both)} of {len(sb['families'])} families ({', '.join(s_both) or 'none'})."""
    scale_section = f"""
## Table I at 1024x1024

`cganrrt bench --scale 4` replicates each test map's pixels 4 times (1024x1024, start and goal
scaled, the exact optimum recomputed), the regime where planning is expensive and one forward
pass of the generator is not. Same planners and columns as above, {sb['time_limit_s']:g} s limit.

{sb_md}

**Targets per family (RRT* / CGAN-RRT*, median to within 1%): at most 0.5x the time (inference
included) and at most 0.5x the nodes:**

| family | time to 1% (s) | nodes to 1% |
|---|---|---|
{chr(10).join(s_rows)}
{ompl1024_md}
"""

# The classical corridor against the learned region, where both ran: the summary line and the
# side-by-side table of guidance cost, time to 1% (guidance included) and nodes, per map size.
corridor_m, _ = variant_eval("eval_corridor")
corridor_section = ""


def corridor_rows(fams, size):
    """Rows of CGAN-RRT* against corridor-RRT* for one bench run; the families the corridor wins."""
    rows, wins, cost, time = [], [], [], []
    for fam, d in fams.items():
        c, k = d["cgan-rrtstar"], d["corridor-rrtstar"]
        t_c, t_k = c["time_1pct_s"][1], k["time_1pct_s"][1]
        if finite(t_k) and (not finite(t_c) or t_k < t_c):
            wins.append(fam)
        if c.get("guidance_s", 0.0) > 0:
            cost.append(k.get("guidance_s", 0.0) / c["guidance_s"])
        if finite(t_c) and finite(t_k):
            time.append(t_c / t_k)
        rows.append(f"| {size} | {fam} | {1e3 * c.get('guidance_s', 0.0):.1f} / "
                    f"{1e3 * k.get('guidance_s', 0.0):.1f} | {fmt(t_c, '%.3f')} / {fmt(t_k, '%.3f')} | "
                    f"{fmt(c['nodes_1pct'][1], '%.0f')} / {fmt(k['nodes_1pct'][1], '%.0f')} |")
    return rows, wins, sorted(cost), sorted(time)


def span(ratios):
    """'a-bx' over a sorted list of ratios."""
    return f"{ratios[0]:.1f}-{ratios[-1]:.1f}x" if ratios else "n/a"


large_guidance = None  # (corridor / learned guidance cost, learned / corridor time to 1%) at 1024 px
if corridor_m and all("corridor-rrtstar" in d for d in families.values()):
    c_rows, c_wins, _, _ = corridor_rows(families, "256 px")
    sizes = [f"{len(c_wins)} of {n_fam} families at 256 px"]
    if scale_file.exists():
        sfam = load(scale_file)["families"]
        s_rows, s_wins, s_cost, s_time = corridor_rows(sfam, "1024 px")
        c_rows += s_rows
        large_guidance = (s_cost, s_time)
        k_ms = sorted(1e3 * d["corridor-rrtstar"].get("guidance_s", 0.0) for d in sfam.values())
        sizes.append(f"{len(s_wins)} of {len(sfam)} at 1024 px, where its searches take "
                     f"{k_ms[0]:.0f}-{k_ms[-1]:.0f} ms, {span(s_cost)} the generator's inference, "
                     f"and CGAN-RRT* needs {span(s_time)} corridor-RRT*'s time")
    verdict = ("The classical corridor beats the learned region." if len(c_wins) > n_fam / 2 else
               "The learned region against the classical corridor.")
    summary += f"""
- **{verdict}** The corridor's region (two exact Dijkstra searches,
  no learning, ~{corridor_m['test_seen'].get('guidance_ms', 0):.0f} ms at 256 px) connects start and goal on
  {pct(corridor_m['test_seen']['connectivity'])} / {pct(corridor_m['test_unseen']['connectivity'])} of the
  seen / unseen maps and holds the optimal path {pct(corridor_m['test_seen']['optimal_path_share'])} /
  {pct(corridor_m['test_unseen']['optimal_path_share'])}; corridor-RRT* reaches 1% of the optimum before
  CGAN-RRT* on {'; on '.join(sizes)}."""
    corridor_section = f"""
## The learned region against the classical corridor

CGAN-RRT* and corridor-RRT* from the same Table I runs (`results/bench`, and `results/bench1024`
for 1024 px), medians per family: guidance cost (the generator's inference, or the corridor's two
Dijkstra searches), time to within 1% of the optimum including that cost, and nodes to 1%.

| size | family | guidance ms (learned / corridor) | time to 1% s (learned / corridor) | nodes to 1% (learned / corridor) |
|---|---|---|---|---|
{chr(10).join(c_rows)}
"""

# The targets, each with its figure.
area_ratio = [seen["region_area"] / seen["truth_area"], unseen["region_area"] / unseen["truth_area"]]
guidance_ms = [seen.get("guidance_ms", 0.0), unseen.get("guidance_ms", 0.0)]
target_rows = [
    ("connectivity, seen families", f">= {aim(TARGET['seen'])}", pct(seen["connectivity"]),
     seen["connectivity"] >= TARGET["seen"]),
    ("connectivity, maze", f">= {aim(TARGET['maze'])}", pct(fam_conn["maze"]),
     fam_conn["maze"] >= TARGET["maze"]),
    ("connectivity, unseen families", f">= {aim(TARGET['unseen'])}",
     pct(unseen["connectivity"]), unseen["connectivity"] >= TARGET["unseen"]),
    ("optimal path inside the region", f">= {aim(TARGET['optimal_inside'])} on both",
     f"{pct(seen['optimal_path_share'])} / {pct(unseen['optimal_path_share'])}",
     min(seen["optimal_path_share"], unseen["optimal_path_share"]) >= TARGET["optimal_inside"]),
    ("region area / ground truth's", f"<= {TARGET['area_ratio']}x",
     f"{area_ratio[0]:.2f}x / {area_ratio[1]:.2f}x", max(area_ratio) <= TARGET["area_ratio"]),
    ("inference on 2 cores", f"<= {TARGET['inference_ms']} ms",
     f"{guidance_ms[0]:.1f} / {guidance_ms[1]:.1f} ms", max(guidance_ms) <= TARGET["inference_ms"]),
    ("the shipped model's training run on 2 cores", f"<= {TARGET['train_hours']} h",
     f"{model['train_hours']:.2f} h ({model['maps']} maps, {model['schedule']})",
     model["train_hours"] <= TARGET["train_hours"]),
]
if large_guidance:
    cost, time = large_guidance
    target_rows.append(
        ("at 1024 px, the learned region as good as the corridor for planning at a fraction of its "
         "cost", "time to 1% <= the corridor's", f"guidance {span(cost)} cheaper; time to 1% "
         f"{span(time)} the corridor's", bool(time) and time[-1] <= 1.0))
targets_section = """
## The targets

The default model's own region (grown as by default, no bridging) on the test splits (seen / unseen
where two figures are given); the comparison with the corridor is the section above.

| target | aim | measured | |
|---|---|---|---|
""" + "\n".join(f"| {name} | {aim} | {value} | {met(ok)} |" for name, aim, value, ok in target_rows) + "\n"

settings_file = results / "settings.txt"
settings = settings_file.read_text().strip() + " " if settings_file.exists() else ""

doc = f"""# Results

Measured on the project's 2-core Debian 12 machine (no GPU), code at commit `{commit}`, with the bundled model
`models/default/gen.pt`: {model['describe']} (`models/default/config.yaml`; the
paper-preset dataset, `configs/datagen.yaml`, seed 1: rectangles, walls and mazes), for
**{epochs_done} of its {total_epochs} epochs**, keeping epoch {best_epoch}, the one with the best
{model['select_by']} (its loss history is {model['history_files']}, how it was made
`models/default/README.md`){model['threshold_note']}. The paper-faithful model, `models/paper_cpu/gen.pt` ({paper_model['describe']},
{paper_model['epochs_done']} epochs), keeps its rows in the connectivity test below; Table I runs
the default model only (`cganrrt bench --data data/paper --model models/paper_cpu/gen.pt
--problems {problems} --seeds {seeds} --time-limit {bench['time_limit_s']:g}` gives the paper-faithful model's). This whole page is generated by

```sh
{settings}scripts/results.sh   # cganrrt eval, cganrrt bench, cganrrt-bench-ompl --data, then this page
```

which writes the records `results/eval/eval.json`, `results/bench/bench.json` and
`results/ompl/ompl.json` (each run's record and the table its program printed), copies the
pictures here and runs `scripts/results_doc.py`, which reads only those records. The test maps
are the dataset's `test_seen` (500 maps of the training families) and `test_unseen` (500 maps of
bug traps and blobs, never trained on).

## Summary

{summary}

## Connectivity test (the paper's Fig. 5 test)

The predicted region (green pixels of the generator's output, on real free space, grown by
{grow} px through free space (`--region-grow`, chosen on the validation maps; 0 is the paper's
region, shown as its own row), plus the start and goal discs) is taken as the only free space, and
our RRT (step 6) runs in it with a budget of
{ev['rrt_iterations']:,} iterations; success when it connects start and goal. Stricter than the
paper in one way: predicted pixels on real obstacles do not count as free. Dropout and batch
statistics stay active as in the paper (seeded, so a rerun gives the same table).

| | seen families | unseen families |
|---|---|---|
| paper (CGAN, 500 + 500 maps) | 91.8% | 77.8% |
| pathgan, SAGAN model (64 px maps) | 65.8% | 54.5% |
| pathgan, pix2pix model (64 px maps) | 65.4% | 67.4% |
| **cganrrt, default model, region grown {grow} px (the default)** | **{pct(seen['connectivity'])}** | **{pct(unseen['connectivity'])}** |
{variant_rows}{paper_rows}| target | >= {aim(TARGET['seen'])} | >= {aim(TARGET['unseen'])} |

Region scores against the ground truth (the union of 50 RRT paths; IoU and Dice score the
generator's output itself, before growth), the share of the exact optimal path inside the predicted
region, and the region's and the ground truth's share of the free space:

{eval_md}

Connectivity per family (the region alone, no bridge):

![](images/connectivity.png)

Input | ground truth | prediction, three maps per family (`results/eval/grid.png`):

![](images/eval_grid.png)

## Table I, done properly

CGAN-RRT* (RRT* drawing each sample from the predicted region, grown
{bench.get('region_grow', 0)} px, with probability 0.5, uniformly otherwise; time includes the
generator's inference) against RRT* (the same code, same seeds);
`cgan-rrtstar-overlap` is the same planner with the prediction running on the second core while
planning starts with uniform samples (`cganrrt plan --inference overlap`). On
{problems} problems per family x {seeds} seeds, each run stopping within 1% of the exact optimum or
after {bench['time_limit_s']:g} s. "Converged" = within 1% of the exact optimum (5% also shown);
medians and quartiles over runs that got there ("-" when fewer than half did).

{bench_md}

The paper's Table I for comparison (its own maps; time to the optimal path in seconds, nodes,
initial path length, optimal length): map 1 CGAN-RRT* 136 s / 7272 / 552 vs RRT* 708 s / 17924 /
589 (optimum 527); map 2 192 / 9312 / 504 vs 419 / 13680 / 815 (435); map 3 206 / 8876 / 573 vs
1229 / 23006 / 608 (535); map 4 75 / 5170 / 444 vs 710 / 18164 / 513 (420).

**Targets per family (RRT* / CGAN-RRT*): at most half the nodes to within 1%, a shorter initial
path, less wall time including inference, and never a worse median:**

| family | nodes to 1% | initial length / optimum | time to 1% (s) | a median worse with guidance | time to 1%, inference overlapped (s) |
|---|---|---|---|---|---|
{targets}
{mirrored_bench_section}
Convergence (path length / exact optimum against time, median and quartiles over all runs):

![](images/convergence.png)
{ompl_section}{scale_section}{corridor_section}{targets_section}
## Cars

Car-like robots (Dubins and Reeds-Shepp, SE(2)) have their own page, generated from the car
benchmark's JSON records by `scripts/cars_results.sh`: [RESULTS_cars.md](RESULTS_cars.md). It
ends with the learned guidance for cars, the bundled car model against both corridors
(`experiments/car_model.sh`'s records).
"""
# The charts, from the runs' records.
images = docs / "images"
results_charts.convergence_chart(bench, images / "convergence.png")
connectivity_evals = {"default model": ev}
if paper_ev:
    connectivity_evals["paper-faithful model"] = paper_ev
corridor_ev = eval_record("eval_corridor")
if corridor_ev:
    connectivity_evals["corridor (classical)"] = corridor_ev
results_charts.connectivity_chart(connectivity_evals, images / "connectivity.png")
# Paths as the repository names them (the runs are given absolute ones).
doc = doc.replace(str(root) + "/", "")
(docs / "RESULTS.md").write_text(doc)
print(f"results_doc: wrote docs/RESULTS.md ({epochs_done} epochs, {problems} problems x {seeds} seeds)")
sys.exit(0)
