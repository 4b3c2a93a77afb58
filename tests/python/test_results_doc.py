"""docs/RESULTS.md from the records alone: scripts/results_doc.py on a small run of `cganrrt eval`,
`cganrrt bench` and (when it is built) `cganrrt-bench-ompl --json`, with every markdown file the
programs wrote removed first."""
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

SOURCE = Path(os.environ["CGANRRT_SOURCE_DIR"])
CLI = os.environ["CGANRRT_CLI"]
OMPL = os.environ.get("CGANRRT_BENCH_OMPL", "")
sys.path.insert(0, str(SOURCE / "scripts"))
import results_records  # noqa: E402


def run(*args):
    subprocess.run([str(a) for a in args], check=True, capture_output=True)


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """A small run of the programs results.sh runs: every family once, 2 seeds, short limits."""
    root = tmp_path_factory.mktemp("results_doc")
    data, out = root / "data", root / "results"
    run(CLI, "datagen", "--maps", "72", "--out", data)
    run(CLI, "eval", "--data", data, "--grid", "0", "--out", out / "eval")
    run(CLI, "bench", "--data", data, "--problems", "1", "--seeds", "2", "--time-limit", "0.2",
        "--out", out / "bench")
    if OMPL:
        (out / "ompl").mkdir()
        printed = subprocess.run(
            [OMPL, "--data", str(data), "--problems", "1", "--seeds", "2", "--seconds", "0.1",
             "--planners", "cganrrt,r-disc)", "--json", str(out / "ompl/ompl.json")],
            check=True, capture_output=True, text=True).stdout
        (root / "ompl_stdout.md").write_text(printed)
    for md in out.glob("**/*.md"):
        md.unlink()
    return root


def test_the_page_comes_from_the_records_alone(results):
    docs = results / "docs"
    (docs / "images").mkdir(parents=True)
    subprocess.run([sys.executable, str(SOURCE / "scripts/results_doc.py"),
                    str(results / "results"), str(docs)], check=True)
    page = (docs / "RESULTS.md").read_text()
    assert "| test_seen | 3 |" in page  # the eval table, from eval.json's own copy
    assert "| maze | rrtstar | 2 |" in page  # Table I, from bench.json's
    assert (docs / "images/convergence.png").stat().st_size > 0
    assert str(SOURCE) + "/" not in page  # paths as the repository names them
    if OMPL:
        assert "## OMPL on the same problems" in page
        assert "### maze: 1 problems of" in page
        assert "OMPL on the first 1 problems per family" in page


@pytest.mark.skipif(not OMPL, reason="cganrrt-bench-ompl is not built")
def test_ompl_times_to_1pct_from_the_traces_are_the_printed_ones(results):
    _, problems, t1 = results_records.ompl_records(results / "results/ompl/ompl.json")
    assert problems == 1
    printed = {}
    family = None
    for line in (results / "ompl_stdout.md").read_text().splitlines():
        if line.startswith("## "):
            family = line[3:].split(":")[0]
        elif line.startswith("| ") and not line.startswith(("| planner", "|---")):
            cells = [c.strip() for c in line.strip("|").split("|")]
            printed.setdefault(family, {})[cells[0]] = (
                float(cells[5].split()[0]) / 1e3 if cells[5].endswith("ms") else math.inf)
    assert printed.keys() == t1.keys() and len(t1) == 5
    for family, by_planner in printed.items():
        assert by_planner.keys() == t1[family].keys()
        for planner, seconds in by_planner.items():
            if math.isinf(seconds):
                assert math.isinf(t1[family][planner]), (family, planner)
            else:
                assert t1[family][planner] == pytest.approx(seconds, abs=0.06e-3), (family, planner)


def test_a_target_never_reached_is_not_a_crash(results, tmp_path):
    # The programs write an infinite time or count (a target never reached) as null.
    copy = tmp_path / "results"
    shutil.copytree(results / "results", copy)
    bench = json.loads((copy / "bench/bench.json").read_text())
    for row in bench["families"].values():
        row["cgan-rrtstar"]["time_1pct_s"] = [None, None, None]
        row["rrtstar"]["nodes_1pct"] = [None, None, None]
    (copy / "bench/bench.json").write_text(json.dumps(bench))
    assert results_records.load(copy / "bench/bench.json")["families"]["maze"]["rrtstar"][
        "nodes_1pct"] == [math.inf] * 3
    docs = tmp_path / "docs"
    (docs / "images").mkdir(parents=True)
    subprocess.run([sys.executable, str(SOURCE / "scripts/results_doc.py"), str(copy), str(docs)],
                   check=True)
    assert "at most half the nodes of RRT* to\n  within 1% on 0 of 5 families" in (
        docs / "RESULTS.md").read_text()
