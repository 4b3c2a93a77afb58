"""The "Learned guidance for cars" section from a small fixture of records: the targets' verdicts,
the families where the learned region loses and the independent reference come from the records
alone."""
import json
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.join(os.environ["CGANRRT_SOURCE_DIR"], "scripts"))
import cars_doc  # noqa: E402
import cars_learned_doc  # noqa: E402

PNG = bytes.fromhex("89504e470d0a1a0a")  # copied, never decoded


def split(connectivity, share, ms):
    return {"maps": 10, "connectivity": connectivity, "optimal_path_share": share,
            "maps_with_90pct_of_optimum_inside": share, "region_area": 0.1, "guidance_ms": ms}


GUIDANCE = {"cgan-rrtstar": 0.014, "corridor-rrtstar": 0.01, "corridor-se2-rrtstar": 1.2}


def bench(times):
    """times: {family: {planner: median time to 5%, None for never}}; one run per planner with
    a lattice estimate of 100 and sampling runs ending at 104 (maze) or 120 (walls)."""
    families, runs = {}, {}
    for family, by_planner in times.items():
        # [q1, median, q3], as cganrrt bench writes them: only the median is a row's time.
        families[family] = {p: {"time_5pct_s": [t and t / 2, t, None],
                                "guidance_s": GUIDANCE.get(p, 0.0)}
                            for p, t in by_planner.items()}
        for p in by_planner:
            end = 100.0 if p == "lattice" else (104.0 if family == "maze" else 120.0)
            runs.setdefault(p, []).append({"family": family, "problem": 0, "lower_bound_2d": 90.0,
                                           "trace": [[0.1, 150.0, 10], [1.0, end, 99]]})
    return {"families": families, "runs": runs, "seeds": 2, "time_limit_s": 3,
            "turning_room": "on"}


def write(path, value):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(value))


def fixture(root):
    learned, model = root / "learned", root / "model"
    for name, (seen, unseen) in {"eval_cgan": ((0.95, 0.93), (0.88, 0.91)),
                                 "eval_corridor": ((0.97, 0.6), (0.96, 0.55)),
                                 "eval_corridor_se2": ((1.0, 0.99), (1.0, 0.98)),
                                 "eval_truth": ((0.99, 0.8), (0.97, 0.85))}.items():
        families = {"maze": dict(split(seen[0] - 0.2, seen[1], 14.0), truth_area=0.05),
                    "walls": dict(split(seen[0], seen[1], 14.0), truth_area=0.04)}
        write(learned / name / "eval.json",
              {"splits": {"test_seen": split(*seen, 14.0), "test_unseen": split(*unseen, 15.0)},
               "families": families, "data": "data/car_x" if name == "eval_truth" else "data/car",
               "turning_room": "on"})
    null = None
    # maze: CGAN beats everything; walls: RRT* is faster, the 2-D corridor never gets there.
    write(learned / "bench/bench.json", bench({
        "maze": {"rrtstar": 2.0, "cgan-rrtstar": 0.5, "corridor-rrtstar": 1.0,
                 "corridor-se2-rrtstar": 1.5, "lattice": 1.2},
        "walls": {"rrtstar": 0.4, "cgan-rrtstar": 0.6, "corridor-rrtstar": null,
                  "corridor-se2-rrtstar": 2.0, "lattice": 1.9}}))
    (learned / "eval_cgan/grid.png").write_bytes(PNG)
    truth = json.loads((learned / "eval_truth/eval.json").read_text())
    write(learned / "eval_truth/eval.json", dict(truth, truth="the lattice corridor at slack 0.05"))
    write(model / "calibrate.json", {"chosen": 0.45, "rule": "connectivity", "data": "data/car"})
    (model / "losses.csv").write_text("epoch,val_iou,seconds\n1,0.30,1800\n2,0.35,1800\n"
                                      "3,0.34,1800\n")
    (model / "config.yaml").write_text("model:\n  ngf: 16\ntrain:\n  data: \"data/car_x\"\n")
    return learned, model


def render(learned, model, tmp_path):
    """The section from the fixture's records, and the folder its pictures were copied into."""
    images = tmp_path / "images"
    images.mkdir(exist_ok=True)
    return cars_learned_doc.section(learned, model, images), images


def trained_before(model):
    """A first run (stage1_*) before the model's own: 2 epochs, the second better than any of the
    last run's."""
    (model / "stage1_losses.csv").write_text("epoch,val_iou,seconds\n1,0.20,900\n2,0.40,900\n")
    (model / "stage1_config.yaml").write_text("train:\n  data: \"data/car_x\"\n")


def test_the_verdicts_come_from_the_records(tmp_path):
    learned, model = fixture(tmp_path)
    text, images = render(learned, model, tmp_path)
    assert "3 epochs in 1.50 h on 2 cores (target <= 3 h: met)" in text
    assert "epoch 2's (validation IoU 0.350), thresholded at 0.45" in text
    assert "trained on `data/car_x` (truth: the lattice corridor at slack 0.05)." in text
    assert "calibrated on the validation split of `data/car`" in text
    assert "Inference: 14.0 ms per map" in text
    # Connectivity 95% seen (>= 90%) and 88% unseen (>= 85%); reference shares 93% and 91%.
    assert "95.0% and 88.0%, met; corridor (2-D): 97.0% and 96.0%; corridor-se2 (heading-aware): " \
           "100.0% and 100.0%; truth (the model's target): 99.0% and 97.0%." in text
    assert "93.0% seen, 91.0% unseen, met; the 2-D corridor holds 60.0% and 55.0%." in text
    # The corridor connects more often on both splits (97% and 96% against 95% and 88%).
    assert "**The 2-D corridor's region connects more often than the model's** on the seen and " \
           "unseen test splits: 97.0% against 95.0%, at 10.0% of the free space against 10.0%, " \
           "holding 60.0% of the reference path against 93.0%; 96.0% against 88.0%" in text
    # The truth connects (99% and 97%) but holds 80% and 85% of the reference path.
    assert "scored as its region (grown as the model's is): connectivity 99.0% and 97.0%, the reference path 80.0% and " \
           "85.0% inside, at 10.0% and 10.0% of the free space. A model that predicted it " \
           "exactly meets the connectivity target and misses the reference-path target" in text
    assert "| test_seen | CGAN (car model) | 10 | 95.0% | 93.0% | 93.0% | 10.0% |" in text
    assert "| maze | 2.000 | 0.500 | 1.000 | 1.500 | 1.200 | 0.25 | 0.50 | 0.33 |" in text
    assert "| walls | 0.400 | 0.600 | - | 2.000 | 1.900 | 1.50 | baseline never | 0.30 |" in text
    assert "uniform RRT*'s time on every family: on 1 of 2 (maze), **not met**" in text
    assert "corridor-se2-RRT* (its lattice searches included) on every family: on 2 of 2" in text
    assert "Where it loses: walls (CGAN 0.600 s, RRT* 0.400 s" in text
    # Lattice 100 against a 2-D bound of 90: the maze runs reach 104 (within 5%), walls 120.
    assert "within 5% of it on 1 of 2 problems the lattice solved (50.0%; 2 problems)" in text
    assert "in 10 s: **not met** in 3 s (the target's 10 s was not run)." in text
    # The families by the model's connectivity, weakest first, each source beside it.
    assert "| maze | CGAN (car model) | 10 | 75.0% | 93.0% | 93.0% | 2.00x |" in text
    assert "| maze | corridor-se2 (heading-aware) | 10 | 80.0% | 99.0% | 99.0% | 2.00x |" in text
    assert text.index("| maze | CGAN") < text.index("| walls | CGAN")
    assert "worst on maze (75.0%)" in text and "it breaks" not in text  # connectivity met
    assert "reaches the goal on 100.0% and 100.0% of its maps, but its two lattice searches " \
           "take 1.2 s a map in the planning benchmark against the model's 14 ms." in text
    assert (images / "car_learned_eval_cgan_grid.png").read_bytes() == PNG
    assert "bench_r25" not in text and "25 px" not in text  # no such records, no such claims


def test_a_model_trained_in_two_runs_counts_both(tmp_path):
    learned, model = fixture(tmp_path)
    trained_before(model)
    text, images = render(learned, model, tmp_path)
    # 5 epochs in 2 h; the weights are the last run's best (its 2nd, the 4th in all), not the
    # first run's better IoU, which that run's weights had.
    assert "5 epochs (2 runs) in 2.00 h on 2 cores (target <= 3 h: met)" in text
    assert "epoch 4's (validation IoU 0.350)" in text


def test_another_datasets_truth_is_not_the_models_target(tmp_path):
    learned, model = fixture(tmp_path)
    (model / "config.yaml").write_text("train:\n  data: \"data/car_y\"\n")
    text, images = render(learned, model, tmp_path)
    assert "model's target" not in text and "(truth:" not in text


def test_without_the_truths_record_no_ceiling_is_claimed(tmp_path):
    learned, model = fixture(tmp_path)
    (learned / "eval_truth/eval.json").unlink()
    text, images = render(learned, model, tmp_path)
    assert "model's target" not in text and "model's own target" not in text


def test_the_car_page_ends_with_the_section(tmp_path):
    learned, model = fixture(tmp_path)
    records = tmp_path / "records.json"
    records.write_text(json.dumps({"records": [{
        "vehicle": "dubins", "turning_radius": 12, "robot_radius": 2, "family": "maze",
        "problem": 0, "planner": "cganrrt RRT*", "seed": 1, "seconds": 3, "reference_cost": 100.0,
        "reference_source": "the best of every run", "lower_bound_2d": 90.0,
        "iterations_per_s": 1000, "trace": [[0.5, 101.0, 40]]}]}))
    out = tmp_path / "docs" / "cars.md"
    out.parent.mkdir()
    cars_doc.main(["cars_doc.py", str(out), str(records), "--learned", str(learned), "--model",
                   str(model)])
    text = out.read_text()
    assert text.index("## Table I for cars") < text.index("## Learned guidance for cars")
    assert "see \"Learned guidance for cars\" below" in text
    assert (out.parent / "images/car_learned_eval_cgan_grid.png").exists()


def test_a_region_that_breaks_is_said_to_lose(tmp_path):
    learned, model = fixture(tmp_path)
    path = learned / "eval_cgan/eval.json"
    records = json.loads(path.read_text())
    records["splits"]["test_seen"]["connectivity"] = 0.6
    path.write_text(json.dumps(records))
    text, images = render(learned, model, tmp_path)
    assert "60.0% and 88.0%, **not met**" in text
    assert "Where the region falls short of the target: it breaks. The car's RRT inside it reaches the goal on " \
           "60.0% and 88.0% of the maps, worst on maze (75.0%)" in text
    records["splits"]["test_seen"]["connectivity"] = 0.98
    records["splits"]["test_unseen"]["connectivity"] = 0.97
    path.write_text(json.dumps(records))
    text = cars_learned_doc.section(learned, model, images)
    assert "connects at least as often as the 2-D corridor's on both test splits" in text


def add_motions(learned, name, motions):
    """eval.json's rows by motion: {motion: (maps, connectivity, inside, area)}."""
    path = learned / name / "eval.json"
    record = json.loads(path.read_text())
    record["motions"] = {m: {"maps": n, "connectivity": c, "optimal_path_share": i,
                             "region_area": a} for m, (n, c, i, a) in motions.items()}
    path.write_text(json.dumps(record))


def test_the_motion_table_gives_each_sources_rows_by_motion(tmp_path):
    learned, model = fixture(tmp_path)
    add_motions(learned, "eval_cgan", {"dubins": (2, 0.5, 0.7, 0.3),
                                       "reeds-shepp": (1, 1.0, 1.0, 0.1)})
    add_motions(learned, "eval_corridor", {"dubins": (1, 0.0, 0.5, 0.1)})
    text, images = render(learned, model, tmp_path)
    assert "| dubins | CGAN (car model) | 2 | 50.0% | 70.0% | 30.0% |" in text
    assert "| dubins | corridor (2-D) | 1 | 0.0% | 50.0% | 10.0% |" in text
    assert "| reeds-shepp | CGAN (car model) | 1 | 100.0% | 100.0% | 10.0% |" in text
    assert "dubins cars 50.0%, reeds-shepp cars 100.0% connected" in text
    assert text.index("| dubins | corridor") < text.index("| reeds-shepp | CGAN")
    assert "; 1 of its 1 failures are forward-only cars'" in text
    assert "Even the whole free space" not in text  # no record of it
    write(learned / "eval_free/eval.json", {"splits": {"test_seen": split(0.9, 1.0, 0.0),
                                                       "test_unseen": split(0.9, 1.0, 0.0)},
                                            "turning_room": "on"})
    add_motions(learned, "eval_free", {"dubins": (2, 0.75, 1.0, 1.0)})
    text = render(learned, model, tmp_path)[0]
    assert "Even the whole free space connects only 75.0% of the Dubins problems" in text
    # Without any rows by motion there is no such table.
    for name in ("eval_cgan", "eval_corridor", "eval_free"):
        path = learned / name / "eval.json"
        path.write_text(json.dumps({k: v for k, v in json.loads(path.read_text()).items()
                                    if k != "motions"}))
    assert "By the car's motion" not in cars_learned_doc.section(learned, model, images)


def test_records_from_before_the_turning_room_are_marked(tmp_path):
    learned, model = fixture(tmp_path)
    assert "before the turning room" not in render(learned, model, tmp_path)[0]
    for name in ("eval_corridor/eval.json", "bench/bench.json"):
        record = json.loads((learned / name).read_text())
        del record["turning_room"]
        (learned / name).write_text(json.dumps(record))
    text = render(learned, model, tmp_path)[0]
    assert "| test_seen | corridor (2-D) (before the turning room) | 10 |" in text
    assert "| test_seen | CGAN (car model) | 10 |" in text
    assert "Each map's own car (radius 8-32 px, either motion) (before the turning room):" in text


def test_the_reference_verdict_says_what_the_budget_shows():
    verdict = cars_learned_doc.reference_verdict
    assert verdict(True, 3) == "met"  # reached sooner than the target's 10 s
    assert verdict(True, 20).startswith("not shown (the runs had 20 s")
    assert verdict(False, 20) == "**not met**"  # missed with more time than the target's
    assert verdict(False, 3) == "**not met** in 3 s (the target's 10 s was not run)"


def headings_records(learned, flow_10, uniform_10):
    """The validation comparison's records: maze's median times to 10% for cgan-rrtstar under
    flow and uniform headings (None for never); corridor-rrtstar the same under both."""
    for h, (connectivity, t) in {"flow": (0.625, flow_10), "uniform": (0.615, uniform_10)}.items():
        write(learned / f"val_headings_{h}_eval/eval.json",
              {"splits": {"val": split(connectivity, 0.8, 14.0)}, "region_headings": h})
        row = {"reached_5pct": 0.5, "time_5pct_s": [0.2, None, None],
               "initial_over_optimum": [1.2, 1.3, 1.4]}
        write(learned / f"val_headings_{h}_bench/bench.json",
              {"families": {"maze": {"cgan-rrtstar": dict(row, time_10pct_s=[0.1, t, None]),
                                     "corridor-rrtstar": dict(row, time_10pct_s=[0.1, 0.3, 0.5]),
                                     "rrtstar": dict(row, time_10pct_s=[1.0, 2.0, None])}}})


def test_the_headings_are_compared_on_validation(tmp_path):
    learned, model = fixture(tmp_path)
    # Without the validation records there is no comparison, and old records say uniform.
    text = render(learned, model, tmp_path)[0]
    assert "Headings, chosen on validation" not in text
    assert "its headings uniform." in text
    headings_records(learned, 0.5, None)  # flow gets within 10%, uniform's median run never
    lines = cars_learned_doc.headings_choice(learned)
    assert "- Connectivity for cars: flow 62.5% (10 maps), uniform 61.5% (10 maps)." in lines
    assert "| maze | cgan-rrtstar | flow | 50.0% | - | 0.500 | 1.300 |" in lines
    assert "| maze | cgan-rrtstar | uniform | 50.0% | - | - | 1.300 |" in lines
    # cgan-rrtstar sooner with flow; corridor-rrtstar tied, so not sooner; rrtstar not compared.
    assert any("sooner on 1 of 2 family x planner pairs" in line for line in lines)
    # Records without the turning room's setting predate it, and say so.
    assert any("measured before regions held a car's turning room" in line for line in lines)
    for h in ("flow", "uniform"):
        path = learned / f"val_headings_{h}_eval/eval.json"
        path.write_text(json.dumps(dict(json.loads(path.read_text()), turning_room="on")))
    assert not any("turning room" in line for line in cars_learned_doc.headings_choice(learned))
    headings_records(learned, 0.5, 0.4)
    assert any("sooner on 0 of 2" in line for line in cars_learned_doc.headings_choice(learned))
    (learned / "val_headings_uniform_bench/bench.json").unlink()
    assert cars_learned_doc.headings_choice(learned) == []


def test_a_model_with_route_fields_says_so(tmp_path):
    learned, model = fixture(tmp_path)
    text, _ = render(learned, model, tmp_path)
    assert "route fields" not in text
    (model / "config.yaml").write_text(
        "model:\n  ngf: 16\n  input_route_fields: true\ntrain:\n  data: \"data/car_x\"\n")
    text, _ = render(learned, model, tmp_path)
    assert ("heading strokes, the start and goal route fields (grid distances on the map grown by "
            "the footprint) as two more planes, trained on `data/car_x`") in text
