"""scripts/report.py on small synthetic records, planning runs, connectivity maps and dataset
samples: the table's figures come from the records alone, and empty, unsolved, infinite and single-run input render
without error."""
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
               dict(run("b", [[0.5, 140, 10, 10], [2.0, 109, 150, 150]]), guidance_s=0.012)]
    plots, text = report.render(report.load([write(tmp_path, records)]), str(tmp_path / "out"),
                                "t", {"family", "motion"}, 0.05)
    r = rows(text)
    # a: first paths 0.1, 0.2, 0.3 with 5, 8, 9 nodes and costs 1.3, 1.12, 1.5; within 5% at
    # 0.4, 0.6 and never; finals 1.01, 1.03, 1.5.
    # 10 iterations, in 3 s
    assert r["a"] == ["3", "3", "2", "200", "8", "1.300", "600 [500, -]", "50", "1.030", "10",
                      "3", "-"]
    assert r["b"] == ["1", "1", "0", "500", "10", "1.400", "- [-, -]", "-", "1.090", "10", "3",
                      "12.0"]
    assert [png for _, png in plots] == ["t_cost.png", "t_success.png"]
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
    assert report.render([], out, "empty", {"family"}, 0.05)[1] == ""
    unsolved = run("a", [], time_s=1.0)
    no_reference = run("b", [[0.1, 120, 5, 5]], reference=None)
    single = run("c", [[0.2, 100, 5, 5]], family="walls", motion="holonomic")
    uncounted = run("d", [[0.0042, 100, 0, 7]], family="walls", motion="holonomic")
    uncounted["iterations"] = 0
    records = report.load([write(tmp_path, [unsolved, no_reference, single, uncounted])])
    text = report.render(records, out, "edge", {"family", "motion", "radius"}, 0.05)[1]
    r = rows(text)
    assert r["a"] == ["1", "0", "0", "-", "-", "-", "- [-, -]", "-", "-", "10", "10", "-"]
    assert r["b"] == ["1", "1", "0", "100", "5", "-", "- [-, -]", "-", "-", "10", "3", "-"]
    assert r["c"] == ["1", "1", "1", "200", "5", "1.000", "200 [200, 200]", "5", "1.000", "10",
                      "3", "-"]
    # milliseconds; 0 nodes or iterations: a planner that counts none
    assert r["d"][3:5] == ["4.20", "-"] and r["d"][-3:-1] == ["-", "-"]
    assert "**maze / reeds-shepp / r12**" in text and "**walls / holonomic**" in text


def test_bad_records_are_one_error_line(tmp_path, capsys):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"schema": "other"}\n')
    assert report.main([str(bad), "--out", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert "bad.jsonl:1: not a cganrrt.run/1, cganrrt.map/1, cganrrt.sample/1, cganrrt.timing/1 record" in err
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
    assert "| a | 1 | 1 | 1 | 100 | 5 |" in text
    page.write_text("no markers\n")
    assert report.main([records, "--out", str(tmp_path / "img"), "--name", "cars",
                        "--doc", str(page)]) == 1
    assert page.read_text() == "no markers\n"


def mapped(guidance, connected, share, split="test_seen", family="maze", bridged=None):
    return {"schema": report.MAP_SCHEMA, "command": "eval", "split": split, "family": family,
            "index": 0, "map": "m.png", "vehicle": {"motion": "holonomic"},
            "options": {"guidance": guidance}, "connected": connected,
            "connected_bridged": connected if bridged is None else bridged,
            "optimal_path_share": share, "region_area": 0.2, "truth_area": 0.1,
            "guidance_ms": 10.0}


def test_connectivity_tables_by_split_and_labels(tmp_path):
    cgan = write(tmp_path, [mapped("cgan", True, 1.0), mapped("cgan", False, 0.5, bridged=True),
                            mapped("cgan", True, 0.95, split="test_unseen", family="blobs")],
                 "cgan.jsonl")
    corridor = write(tmp_path, [mapped("corridor", True, 0.8)], "corridor.jsonl")
    records = report.load([cgan, f"classical corridor={corridor}"])
    plots, text = report.render(records, str(tmp_path / "out"), "conn", {"split"}, 0.05)
    seen, unseen = text.split("**test_unseen**")
    assert rows(seen)["cgan"] == ["2", "50.0%", "100.0%", "75.0%", "50.0%", "20.0%", "10.0%",
                                  "10.0"]
    assert rows(seen)["classical corridor"][:3] == ["1", "100.0%", "100.0%"]
    assert rows(unseen)["cgan"][:2] == ["1", "100.0%"] and "classical" not in unseen
    assert plots == [("connectivity", "conn_connectivity.png")]
    assert (tmp_path / "out" / "conn_connectivity.png").stat().st_size > 0


def sample(truth, stage_ms, rrt_runs=20, map_attempts=1, motion="dubins"):
    return {"schema": report.SAMPLE_SCHEMA, "command": "datagen", "split": "train",
            "family": "maze", "index": 0, "vehicle": {"motion": motion}, "truth": truth,
            "rrt_runs": rrt_runs, "paths": rrt_runs, "map_attempts": map_attempts,
            "stage_s": dict(zip(report.STAGES, [v / 1e3 for v in stage_ms]))}


def test_sample_tables_are_the_stages_mean_thread_times(tmp_path):
    records = [sample("20 RRT runs each", [1, 10, 1000, 2, 3]),
               sample("20 RRT runs each", [3, 20, 2000, 4, 5], rrt_runs=40, map_attempts=2),
               sample("20 RRT runs each", [1, 1, 1, 1, 1], motion="reeds-shepp")]
    plots, text = report.render(report.load([write(tmp_path, records)]), str(tmp_path / "out"),
                                "dg", {"motion"}, 0.05)
    dubins, reeds_shepp = text.split("**reeds-shepp**")
    # means 2, 15, 1500, 3, 4 ms: 1524 ms a sample, 25.4 thread-min for 1,000
    assert rows(dubins)["20 RRT runs each"] == ["2", "2.00", "15.0", "1500", "3.00", "4.00",
                                                "1524", "25.4", "30.0", "1.50"]
    assert rows(reeds_shepp)["20 RRT runs each"][:2] == ["1", "1.00"]
    assert plots == []


def test_one_kind_of_record_and_the_keys_it_needs(tmp_path, capsys):
    runs = write(tmp_path, [run("a", [[0.1, 101, 5, 5]])], "runs.jsonl")
    maps = write(tmp_path, [mapped("cgan", True, 1.0)], "maps.jsonl")
    assert report.main([runs, maps, "--out", str(tmp_path / "o")]) == 1
    assert "maps.jsonl:1: cganrrt.map/1 beside cganrrt.run/1" in capsys.readouterr().err
    partial = mapped("cgan", True, 1.0)
    del partial["connected"]
    short = write(tmp_path, [partial], "short.jsonl")
    assert report.main([short, "--out", str(tmp_path / "o")]) == 1
    assert "short.jsonl:1: a cganrrt.map/1 record without connected" in capsys.readouterr().err


def test_rows_keeps_the_named_rows_and_refuses_a_missing_one(tmp_path, capsys):
    runs = write(tmp_path, [run("a", [[0.1, 101, 5, 5]]), run("b", [[0.2, 102, 5, 5]])])
    out = tmp_path / "o"
    assert report.main([runs, "--out", str(out), "--rows", "b"]) == 0
    assert set(rows((out / "report.md").read_text())) == {"b"}
    assert report.main([runs, "--out", str(out), "--rows", "b", "c"]) == 1
    assert "--rows: no record of 'c'" in capsys.readouterr().err


def test_a_label_keeps_a_files_planners_apart_and_maps_group(tmp_path):
    one = write(tmp_path, [run("a", [[0.1, 101, 5, 5]])], "one.jsonl")
    both = write(tmp_path, [run("a", [[0.1, 101, 5, 5]]),
                            dict(run("b", [[0.2, 102, 5, 5]]), problem=dict(
                                run("b", [])["problem"], map="maps/n.png"))], "both.jsonl")
    records = report.load([f"x={one}", f"grow 2={both}"])
    assert [r["row"] for r in records] == ["x", "a (grow 2)", "b (grow 2)"]
    _, text = report.render(records, str(tmp_path / "out"), "m", {"map"}, 0.05)
    m, n = text.split("**n.png**")
    assert set(rows(m)) == {"x", "a (grow 2)"} and set(rows(n)) == {"b (grow 2)"}


def test_plots_between_their_own_markers(tmp_path):
    records = write(tmp_path, [run("a", [[0.1, 101, 5, 5]])])
    page = tmp_path / "page.md"
    page.write_text("a\n<!-- report:x:plots -->\n<!-- /report:x:plots -->\nmethod\n"
                    "<!-- report:x -->\n<!-- /report:x -->\n")
    assert report.main([records, "--out", str(tmp_path / "img"), "--name", "x",
                        "--doc", str(page)]) == 0
    plots, method, tables = page.read_text().partition("method")
    assert "![cost over time](img/x_cost.png)" in plots and "| a | 1 |" not in plots
    assert "| a | 1 | 1 | 1 | 100 |" in tables and ".png" not in tables


def timing(row, size, stage_ms, counts=None):
    return {"schema": report.TIMING_SCHEMA, "command": "bench-guidance", "row": row,
            "family": "maze", "size": size, "stage_ms": stage_ms, "counts": counts or {},
            "machine": {"cores": 2, "load": 0.1}}


def test_timing_tables_are_each_stages_median_by_size(tmp_path):
    records = [timing("maze", 256, {"model": 10, "corridor": 4}, {"px": 100}),
               timing("maze", 256, {"model": 30, "corridor": 6}, {"px": 300}),
               timing("maze", 256, {"model": 20, "corridor": 500}, {"px": 200}),
               timing("startup", 256, {"load": 0.5}),
               timing("startup", 1024, {"load": 0.25})]
    plots, text = report.render(report.load([write(tmp_path, records)]), str(tmp_path / "out"),
                                "t", {"size"}, 0.05)
    small, large = text.split("**1024 px**")
    assert "| row | runs | model (ms) | corridor (ms) | load (ms) | px |" in small
    assert rows(small)["maze"] == ["3", "20.0", "6.00", "-", "200"]
    # a stage or a count a row did not measure is "-"
    assert rows(small)["startup"] == ["1", "-", "-", "0.50", "-"]
    assert rows(large)["startup"] == ["1", "0.25"]
    assert plots == []
