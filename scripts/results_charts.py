"""The charts of docs/RESULTS.md, drawn with matplotlib from the JSON records of `cganrrt bench`
(bench.json "runs") and `cganrrt eval` (eval.json "families")."""
import math

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def best_ratio(trace, optimum, times):
    """Best length / optimum at each time (inf before the first solution)."""
    out = np.full(len(times), math.inf)
    best = math.inf
    k = 0
    for i, t in enumerate(times):
        while k < len(trace) and trace[k][0] <= t:
            best = min(best, trace[k][1])
            k += 1
        out[i] = best / optimum
    return out


def convergence_chart(bench, out, t_max=None):
    """Path length / exact optimum against time (inference included), median and quartile band
    over the runs, one panel per family."""
    runs = bench["runs"]
    families = sorted({r["family"] for rs in runs.values() for r in rs})
    t_max = t_max or bench.get("time_limit_s", 3.0)
    times = np.geomspace(1e-3, t_max, 160)
    cols = min(3, len(families))
    rows = math.ceil(len(families) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.6 * rows), squeeze=False,
                             constrained_layout=True)
    for ax, family in zip(axes.flat, families):
        for name, rs in sorted(runs.items()):
            curves = np.array([best_ratio(r["trace"], r["optimum"], times)
                               for r in rs if r["family"] == family])
            if len(curves) == 0:
                continue
            # Quartiles (nearest rank) over all runs, unsolved ones counting as infinitely long.
            ranked = np.sort(curves, axis=0)
            q1, med, q3 = (ranked[int(round(q * (len(ranked) - 1)))] for q in (0.25, 0.5, 0.75))
            line, = ax.plot(times, np.where(np.isfinite(med), med, np.nan), lw=1.8, label=name)
            ax.fill_between(times, np.where(np.isfinite(q1), q1, np.nan),
                            np.where(np.isfinite(q3), q3, np.nan), color=line.get_color(),
                            alpha=0.2, lw=0)
        ax.set_xscale("log")
        ax.set_ylim(0.99, 1.6)
        ax.axhline(1.01, color="gray", lw=0.8, ls="--")
        ax.set_title(f"{family} ({len([r for r in next(iter(runs.values())) if r['family'] == family])} runs)")
        ax.set_xlabel("time incl. inference (s)")
        ax.set_ylabel("path length / exact optimum")
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(families):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=8, loc="upper right")
    fig.suptitle("Convergence: median and quartiles over runs (dashed: 1% of the optimum)")
    fig.savefig(out, dpi=90)
    plt.close(fig)


def connectivity_chart(evals, out, targets=None):
    """Connectivity per family for each eval record: {label: eval.json}; `targets`: {family or
    'seen'/'unseen': share} drawn as markers."""
    families = sorted({f for e in evals.values() for f in e["families"]})
    width = 0.8 / max(1, len(evals))
    fig, ax = plt.subplots(figsize=(1.4 * len(families) + 3, 3.8), constrained_layout=True)
    x = np.arange(len(families))
    for i, (label, e) in enumerate(evals.items()):
        values = [100 * e["families"].get(f, {}).get("connectivity", math.nan) for f in families]
        bars = ax.bar(x + (i - (len(evals) - 1) / 2) * width, values, width, label=label)
        ax.bar_label(bars, fmt="%.0f", fontsize=7)
    for f, share in (targets or {}).items():
        if f in families:
            ax.plot(families.index(f), 100 * share, "k_", ms=28, mew=2)
    ax.set_xticks(x, families)
    ax.set_ylim(0, 105)
    ax.set_ylabel("connectivity (% of maps)")
    ax.set_title("Connectivity per family (the region alone joins start and goal)")
    ax.legend(fontsize=8, loc="lower left")
    fig.savefig(out, dpi=90)
    plt.close(fig)
