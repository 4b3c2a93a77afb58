"""scripts/report.py on small synthetic run records: the table's figures come from the records
alone, and empty, unsolved, infinite and single-run input render without error."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["CGANRRT_SOURCE_DIR"], "scripts"))
import report  # noqa: E402


def run(planner, trace, reference=100.0, family="maze", motion="reeds-shepp", radius=12.0,
        time_s=3.0):
    return {"schema": report.SCHEMA, "command": "bench", "planner": planner, "seed": 1,
            "problem": {"map": "m.png", "family": family, "start": [0, 0, 0], "goal": [9, 9, 0],
                        "vehicle": {"motion": motion, "turning_radius": radius,
                                    "robot_radius": 2}},
            "options": {}, "machine": {"cores": 2, "load": 0.5}, "status": "solved",
            "length": trace[-1][1] if trace else None, "time_s": time_s, "iterations": 10,
            "nodes": 10, "trace": trace, "guidance_s": 0.0,
            "reference": {"cost": reference, "source": "best of the runs"}}


def write(tmp_path, records, name="r.jsonl"):
    path = tmp_path / name
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return str(path)


def rows(text):
    """The table rows of a rendered group, by planner."""
    out = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if line.startswith("| ") and cells[0] not in ("planner",) and not cells[0].startswith("-"):
            out[cells[0]] = cells[1:]
    return out


def test_figures_come_from_the_traces(tmp_path):
    records = [run("a", [[0.1, 130, 5, 5], [0.4, 104, 40, 40], [1.0, 101, 90, 90]]),
               run("a", [[0.2, 112, 8, 8], [0.6, 103, 50, 50]]),
               run("a", [[0.3, 150, 9, 9]]),
               run("b", [[0.5, 140, 10, 10], [2.0, 109, 150, 150]])]
    text = report.render(report.load([write(tmp_path, records)]), str(tmp_path / "out"), "t",
                         {"family", "motion"}, 0.05)
    r = rows(text)
    # a: first paths 0.1, 0.2, 0.3; within 5% at 0.4, 0.6 and never; finals 1.01, 1.03, 1.5.
    assert r["a"] == ["3", "3", "0.200", "0.600 [0.500, inf]".replace("inf", "-"), "1.030"]
    assert r["b"] == ["1", "1", "0.500", "- [-, -]", "1.090"]
    assert "**maze / reeds-shepp**" in text
    for png in ("t_cost.png", "t_success.png"):
        assert (tmp_path / "out" / png).stat().st_size > 0
    assert (tmp_path / "out" / "t.md").read_text().strip() == text


def test_quantile_matches_core_stats():
    assert report.quantile([3, 1, 2], 0.5) == 2
    assert report.quantile([1, 2, 3, 4], 0.25) == 1.75
    assert report.quantile([1, math.inf, math.inf], 0.5) == math.inf
    assert report.quantile([1, 2, math.inf], 0.5) == 2
    assert math.isnan(report.quantile([], 0.5))
    assert report.quantile([math.nan, 5], 0.5) == 5


def test_empty_unsolved_infinite_and_single_runs_render(tmp_path):
    out = str(tmp_path / "out")
    assert report.render([], out, "empty", {"family"}, 0.05) == ""
    unsolved = run("a", [], time_s=1.0)
    no_reference = run("b", [[0.1, 120, 5, 5]], reference=None)
    single = run("c", [[0.2, 100, 5, 5]], family="walls", motion="holonomic")
    records = report.load([write(tmp_path, [unsolved, no_reference, single])])
    text = report.render(records, out, "edge", {"family", "motion", "radius"}, 0.05)
    r = rows(text)
    assert r["a"] == ["1", "0", "-", "- [-, -]", "-"]
    assert r["b"] == ["1", "1", "0.100", "- [-, -]", "-"]
    assert r["c"] == ["1", "1", "0.200", "0.200 [0.200, 0.200]", "1.000"]
    assert "**maze / reeds-shepp / r12**" in text and "**walls / holonomic**" in text


def test_bad_records_are_one_error_line(tmp_path, capsys):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"schema": "other"}\n')
    assert report.main([str(bad), "--out", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.jsonl:1: not a cganrrt.run/1 record" in err
    bad.write_text("{not json\n")
    assert report.main([str(bad), "--out", str(tmp_path / "o")]) == 1
    assert "bad.jsonl:1: not JSON" in capsys.readouterr().err


def test_doc_markers_are_filled_and_the_rest_kept(tmp_path):
    records = write(tmp_path, [run("a", [[0.1, 101, 5, 5]])])
    page = tmp_path / "page.md"
    page.write_text("intro\n<!-- report:cars -->\nold\n<!-- /report:cars -->\noutro\n")
    assert report.main([records, "--out", str(tmp_path / "img"), "--name", "cars",
                        "--doc", str(page)]) == 0
    text = page.read_text()
    assert text.startswith("intro\n<!-- report:cars -->\n![cost over time](img/cars_cost.png)")
    assert "old" not in text and text.endswith("<!-- /report:cars -->\noutro\n")
    assert "| a | 1 | 1 | 0.100 |" in text
    page.write_text("no markers\n")
    assert report.main([records, "--out", str(tmp_path / "img"), "--name", "cars",
                        "--doc", str(page)]) == 1
    assert page.read_text() == "no markers\n"
