"""The Python module against the command line: same seed, same result; same heatmap; bad input
raises ValueError with the command line's message. Needs CGANRRT_CLI (the cganrrt binary) and
CGANRRT_SOURCE_DIR, which CTest sets."""
import json
import math
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from PIL import Image

import cganrrt

SOURCE = os.environ["CGANRRT_SOURCE_DIR"]
CLI = os.environ["CGANRRT_CLI"]
EXAMPLE = os.path.join(SOURCE, "maps", "example.png")
START, GOAL = (12, 12), (244, 244)


def run_cli(tmp_path, *args):
    out = tmp_path / "run.json"
    done = subprocess.run([CLI, "plan", "--map", EXAMPLE, "--start", "12,12", "--goal",
                           "244,244", "--json", str(out), *args], capture_output=True, text=True)
    assert done.returncode in (0, 3), done.stderr  # 3: not solved within the budget
    return json.loads(out.read_text())


def wall_map():
    """64 x 64, a wall across the middle with one door: the region must pass the door."""
    m = np.zeros((64, 64), dtype=bool)
    m[30:34, :] = True
    m[30:34, 40:46] = False
    return m


def test_libtorch_opens_only_with_a_model():
    """Importing the module and planning without a model leave LibTorch unopened (a new process,
    since this one has used models); a cgan plan opens it."""
    code = """
import sys
import cganrrt
def opened():
    return any("libtorch" in line for line in open("/proc/self/maps"))
cganrrt.plan(sys.argv[1], (12, 12), (244, 244), planner="rrtstar", iterations=200)
before = opened()
cganrrt.plan(sys.argv[1], (12, 12), (244, 244), planner="cgan-rrtstar", iterations=200)
print(before, opened())
"""
    done = subprocess.run([sys.executable, "-c", code, EXAMPLE], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["False", "True"]


def test_ctrl_c_raises_keyboard_interrupt_while_planning():
    """The planner polls Python's signal handlers while it runs with the GIL released (every
    50 ms; the bound here is loose, for loaded machines: the plan alone would take minutes)."""
    sent = []

    def fire():
        time.sleep(0.5)
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=fire, daemon=True).start()
    with pytest.raises(KeyboardInterrupt):
        cganrrt.plan(EXAMPLE, START, GOAL, iterations=10_000_000)
    assert time.perf_counter() - sent[0] < 2.0


FLOAT_FIELDS = ["time_limit", "stop_within", "guidance_share", "goal_bias", "optimum_time_limit",
                "threshold", "turning_radius", "robot_radius", "goal_radius",
                "goal_yaw_tolerance", "reverse_penalty", "gear_change_penalty",
                "heuristic_weight"]
INT_FIELDS = ["iterations", "samples", "region_grow", "heading_bins", "max_expansions"]


@pytest.mark.parametrize("vehicle", ["holonomic", "reeds-shepp"])
def test_every_bad_number_is_an_input_error(vehicle):
    """Non-finite, negative and huge values of every numeric keyword: an InputError or a plan,
    never another exception."""
    start, goal = ((12, 12), (244, 244)) if vehicle == "holonomic" else ((12, 12, 0), (244, 244, 0))
    cases = [(f, v) for f in FLOAT_FIELDS for v in (math.nan, math.inf, -math.inf, -1.0, 1e300)]
    cases += [(f, v) for f in INT_FIELDS for v in (-1, 0, 2**31 - 1)]
    planned = set()
    for field, value in cases:
        kwargs = {"iterations": 200, "time_limit": 1.0, "vehicle": vehicle, field: value}
        if field in ("threshold", "samples"):
            kwargs["planner"] = "cgan-rrtstar"
        try:
            cganrrt.plan(EXAMPLE, start, goal, **kwargs)
            planned.add((field, value))
        except cganrrt.InputError:
            pass
    # What is valid plans: huge budgets and radii, no growth; a point robot has no car radii.
    valid = {("time_limit", 1e300), ("stop_within", 1e300), ("optimum_time_limit", 1e300),
             ("goal_radius", 1e300), ("region_grow", 0), ("max_expansions", 2**31 - 1)}
    if vehicle == "holonomic":
        valid |= {("turning_radius", 1e300), ("robot_radius", 1e300)}
    assert planned <= valid, planned - valid


def test_load_map_is_bool_obstacles():
    m = cganrrt.load_map(EXAMPLE)
    assert m.shape == (256, 256) and m.dtype == np.bool_
    assert 0 < m.sum() < m.size
    assert not m[12, 12] and not m[244, 244]


def test_plan_matches_the_cli(tmp_path):
    cli = run_cli(tmp_path, "--planner", "rrtstar", "--seed", "7", "--iterations", "3000")
    py = cganrrt.plan(EXAMPLE, START, GOAL, planner="rrtstar", seed=7, iterations=3000)
    assert py.status == cli["status"] == "solved"
    assert py.iterations == cli["iterations"] and py.nodes == cli["nodes"]
    assert py.length == pytest.approx(cli["length"], rel=1e-12)
    np.testing.assert_allclose(py.path, np.array(cli["path"]), rtol=0, atol=1e-9)
    assert py.optimal_length == pytest.approx(cli["optimal_length"], rel=1e-12)
    assert py.region is None


def test_plan_result_shape_and_path_on_the_map():
    m = cganrrt.load_map(EXAMPLE)
    r = cganrrt.plan(m, START, GOAL, planner="informed-rrtstar", seed=2, stop_within=5)
    assert r.status == "solved"
    assert r.path.dtype == np.float64 and r.path.shape[1] == 2
    np.testing.assert_allclose(r.path[0], START)
    np.testing.assert_allclose(r.path[-1], GOAL)
    assert r.optimal_length <= r.length <= 1.05 * r.optimal_length + 1e-9
    assert r.first_solution is not None and r.first_solution.length >= r.length
    length, path = cganrrt.optimum(m, START, GOAL)
    assert length == pytest.approx(r.optimal_length, rel=1e-12)
    assert np.allclose(np.linalg.norm(np.diff(path, axis=0), axis=1).sum(), length)


def test_cgan_plan_has_a_region():
    r = cganrrt.plan(EXAMPLE, START, GOAL, planner="cgan-rrtstar", seed=3, iterations=2000)
    assert r.status == "solved"
    assert r.region is not None and r.region.shape == (256, 256) and r.region.dtype == np.float32
    assert (r.region > 0).sum() > 100
    assert r.guidance_s > 0


def test_predict_matches_the_cli_heatmap(tmp_path):
    heat = tmp_path / "heat.png"
    run_cli(tmp_path, "--planner", "cgan-rrtstar", "--seed", "5", "--iterations", "10",
            "--heatmap", str(heat))
    cli = np.array(Image.open(heat))
    w = cganrrt.predict(EXAMPLE, START, GOAL, seed=5)
    assert w.shape == (256, 256) and w.dtype == np.float32
    assert (w > 0).sum() > 100
    mine = (np.float32(255) * np.minimum(w, np.float32(1))).astype(np.uint8)
    np.testing.assert_array_equal(mine, cli)


def test_region_threshold_nests_and_matches_the_cli(tmp_path):
    # The bundled model has the probability head: a lower threshold's region holds a higher one's.
    lo, hi = (cganrrt.predict(EXAMPLE, START, GOAL, seed=5, deterministic=True, threshold=t,
                              region_grow=0, region_connect=False) for t in (0.3, 0.8))
    assert (hi > 0).sum() > 100
    assert not ((hi > 0) & ~(lo > 0)).any()
    assert (lo > 0).sum() > (hi > 0).sum()
    heat = tmp_path / "heat.png"
    run_cli(tmp_path, "--planner", "cgan-rrtstar", "--seed", "5", "--iterations", "10",
            "--region-threshold", "0.3", "--heatmap", str(heat))
    cli = np.array(Image.open(heat))
    w = cganrrt.predict(EXAMPLE, START, GOAL, seed=5, threshold=0.3)
    mine = (np.float32(255) * np.minimum(w, np.float32(1))).astype(np.uint8)
    np.testing.assert_array_equal(mine, cli)
    with pytest.raises(ValueError, match=r"^threshold: expected a number in \[0.01, 0.99\]"):
        cganrrt.predict(EXAMPLE, START, GOAL, threshold=1.5)


def test_bring_your_own_guidance_is_sampled():
    m = wall_map()
    weight = np.zeros(m.shape, dtype=np.float32)
    weight[28:36, 38:48] = 1.0  # around the door
    r = cganrrt.plan(m, (5, 5), (58, 58), planner="rrtstar", seed=1, iterations=500,
                     guidance=weight, guidance_share=0.9)
    assert r.status == "solved"
    inside = (weight > 0) & ~m
    np.testing.assert_array_equal(r.region[inside], weight[inside])
    assert not r.region[m].any()
    # Outside the given weight only the bridge to start and goal (a few 5 px wide strips).
    assert 0 < ((r.region > 0) & ~inside).sum() < 0.25 * m.size


@pytest.mark.parametrize("kwargs, message", [
    (dict(planner="rrt-star"), "expected one of"),
    (dict(start=(300, 5)), "outside the 64x64 map"),
    (dict(start=(20, 31)), "inside an obstacle"),
    (dict(start="5,5"), "start: expected x,y"),
    (dict(start=(5, float("nan"))), "start: expected x,y, two finite numbers"),
    (dict(iterations=0), "iterations: expected a number >= 1, got 0"),
    (dict(guidance=np.ones((10, 10), dtype=np.float32)), "the map's shape"),
    (dict(guidance=-np.ones((64, 64), dtype=np.float32)), "finite and >= 0"),
    (dict(planner="cgan-rrtstar", guidance=np.ones((64, 64), dtype=np.float32)),
     "two guidance sources"),
    (dict(guidance_share=1.5), "guidance_share"),
    (dict(region_headings="sideways"),
     "region_headings: expected one of own, flow, uniform, got 'sideways'"),
    (dict(map=np.zeros((3, 4, 5), dtype=bool)), "2-D array"),
    (dict(map="/nonexistent/map.png"), "/nonexistent/map.png"),
])
def test_bad_input_raises_value_error(kwargs, message):
    args = dict(map=wall_map(), start=(5, 5), goal=(58, 58), iterations=100)
    args.update(kwargs)
    with pytest.raises(ValueError) as e:
        cganrrt.plan(args.pop("map"), args.pop("start"), args.pop("goal"), **args)
    assert message in str(e.value)
    assert isinstance(e.value, cganrrt.InputError)


def test_unreachable_goal():
    m = np.zeros((32, 32), dtype=bool)
    m[:, 15:17] = True
    assert cganrrt.optimum(m, (3, 3), (28, 28))[0] == float("inf")
    with pytest.raises(ValueError, match="cannot be reached"):
        cganrrt.plan(m, (3, 3), (28, 28))


def test_the_gil_is_released_while_planning():
    # A 2 s plan runs in a thread while this one keeps stamping the clock. With the GIL held the
    # stamps would stop for the whole plan (a gap of ~2 s); released, they go on.
    done = threading.Event()

    def work():
        cganrrt.plan(EXAMPLE, START, GOAL, planner="rrtstar", iterations=10**7, time_limit=2.0)
        done.set()

    t = threading.Thread(target=work)
    stamps = [time.monotonic()]
    t.start()
    while not done.is_set():
        stamps.append(time.monotonic())
        time.sleep(0.001)
    t.join()
    assert stamps[-1] - stamps[0] >= 1.5
    assert max(np.diff(stamps)) < 1.0


def assert_same_words(cli_message, python_message, option, keyword):
    """The same words, each naming the field as its user typed it (an option, a keyword)."""
    assert option in cli_message and keyword not in cli_message.replace(option, ""), cli_message
    assert python_message == cli_message.replace(option, keyword)


@pytest.mark.parametrize("args, kwargs", [
    (["--iterations", "0"], dict(iterations=0)),
    (["--time-limit", "-1"], dict(time_limit=-1)),
    (["--goal-bias", "1"], dict(goal_bias=1.0)),
    (["--guidance-share", "2"], dict(guidance_share=2.0)),
    (["--stop-within", "-3"], dict(stop_within=-3.0)),
    (["--region-grow", "-2", "--planner", "cgan-rrtstar"], dict(region_grow=-2,
                                                                planner="cgan-rrtstar")),
])
def test_the_cli_and_python_say_the_same(tmp_path, args, kwargs):
    """The same check, the same words; each names the field as its user typed it."""
    done = subprocess.run([CLI, "plan", "--map", EXAMPLE, "--start", "12,12", "--goal", "244,244",
                           *args], capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    cli_message = done.stderr.strip().splitlines()[-1].removeprefix("[error] ")
    with pytest.raises(ValueError) as e:
        cganrrt.plan(EXAMPLE, START, GOAL, **kwargs)
    assert_same_words(cli_message, str(e.value), args[0], next(iter(kwargs)))


def test_the_exact_planner_is_the_optimum(tmp_path):
    m = cganrrt.load_map(EXAMPLE)
    r = cganrrt.plan(m, START, GOAL, planner="exact")
    length, path = cganrrt.optimum(m, START, GOAL)
    assert r.status == "solved"
    assert r.length == pytest.approx(length, rel=1e-12)
    np.testing.assert_allclose(r.path, path)
    cli = run_cli(tmp_path, "--planner", "exact")
    assert cli["status"] == "solved" and cli["length"] == pytest.approx(length, rel=1e-12)
    assert json.loads(r.json)["length"] == pytest.approx(length, rel=1e-12)


@pytest.mark.parametrize("tolerance", [0.0, 10.0])
def test_a_car_plans_as_on_the_command_line(tmp_path, tolerance):
    args = ["--vehicle", "reeds-shepp", "--turning-radius", "12", "--robot-radius", "2",
            "--seed", "3", "--iterations", "4000", "--goal-yaw-tolerance", str(tolerance)]
    out = tmp_path / "car.json"
    done = subprocess.run([CLI, "plan", "--map", EXAMPLE, "--start", "12,12,0", "--goal",
                           "244,244,90", "--json", str(out), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    cli = json.loads(out.read_text())
    r = cganrrt.plan(EXAMPLE, (12, 12, 0), (244, 244, 90), vehicle="reeds-shepp",
                     turning_radius=12, robot_radius=2, seed=3, iterations=4000,
                     goal_yaw_tolerance=tolerance)
    assert r.status == cli["status"] == "solved"
    end = r.path[-1]
    assert math.hypot(end[0] - 244, end[1] - 244) <= (3 + 1e-9 if tolerance else 1e-9)
    assert abs((end[2] - 90 + 180) % 360 - 180) <= tolerance + 1e-9
    assert r.length == pytest.approx(cli["length"], rel=1e-12)
    np.testing.assert_allclose(r.path, np.array(cli["path"]), rtol=0, atol=1e-9)
    assert r.path.shape[1] == 3 and r.path_dense.shape[1] == 4
    np.testing.assert_allclose(r.path_dense, np.array(cli["path_dense"]), rtol=0, atol=1e-9)
    assert set(np.unique(r.path_dense[:, 3])) <= {-1.0, 1.0}
    assert r.optimal_length is None  # a car has no exact optimum
    assert json.loads(r.json)["lower_bound_2d"] <= r.length


def test_a_car_searches_as_on_the_command_line(tmp_path):
    out = tmp_path / "search.json"
    done = subprocess.run([CLI, "plan", "--map", EXAMPLE, "--start", "12,12,0", "--goal",
                           "244,244,90", "--vehicle", "reeds-shepp", "--planner", "hybrid-astar",
                           "--heuristic-weight", "1.5", "--json", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    cli = json.loads(out.read_text())
    r = cganrrt.plan(EXAMPLE, (12, 12, 0), (244, 244, 90), planner="hybrid-astar",
                     vehicle="reeds-shepp", heuristic_weight=1.5)
    assert r.status == cli["status"] == "solved"
    assert r.length == cli["length"]  # the search is deterministic
    np.testing.assert_allclose(r.path, np.array(cli["path"]), rtol=0, atol=1e-9)
    search = json.loads(r.json)["search"]
    assert search["expansions"] == cli["search"]["expansions"] == r.iterations > 0
    end = r.path_dense[-1]
    assert math.hypot(end[0] - 244, end[1] - 244) <= 1e-9 and abs(end[2] - 90) <= 1e-9


@pytest.mark.parametrize("args, kwargs", [
    (["--heading-bins", "4"], dict(heading_bins=4)),
    (["--reverse-penalty", "0.5"], dict(reverse_penalty=0.5)),
    (["--gear-change-penalty", "-1"], dict(gear_change_penalty=-1.0)),
    (["--heuristic-weight", "-1"], dict(heuristic_weight=-1.0)),
    (["--max-expansions", "0"], dict(max_expansions=0)),
    (["--turning-radius", "0"], dict(turning_radius=0.0)),
    (["--turning-radius", "900"], dict(turning_radius=900.0)),
    (["--robot-radius", "-1"], dict(robot_radius=-1.0)),
    (["--robot-radius", "30"], dict(robot_radius=30.0)),
    (["--goal-yaw-tolerance", "200"], dict(goal_yaw_tolerance=200.0)),
    (["--goal-radius", "-2"], dict(goal_radius=-2.0)),
])
def test_a_car_hears_the_same_words(args, kwargs):
    done = subprocess.run([CLI, "plan", "--map", EXAMPLE, "--start", "12,12,0", "--goal",
                           "244,244,90", "--vehicle", "dubins", *args],
                          capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    cli_message = done.stderr.strip().splitlines()[-1].removeprefix("[error] ")
    with pytest.raises(ValueError) as e:
        cganrrt.plan(EXAMPLE, (12, 12, 0), (244, 244, 90), vehicle="dubins", **kwargs)
    assert_same_words(cli_message, str(e.value), args[0], next(iter(kwargs)))


def test_calibrate_is_the_cli_calibrate(tmp_path):
    data = tmp_path / "ds"
    subprocess.run([CLI, "datagen", "--maps", "12", "--out", str(data)], check=True,
                   capture_output=True)
    model = os.path.join(SOURCE, "models", "default", "gen.pt")
    report = tmp_path / "cal"
    subprocess.run([CLI, "calibrate", "--model", model, "--data", str(data), "--thresholds",
                    "0.5,0.7", "--max-area-ratio", "3", "--out", str(tmp_path / "cli.pt"),
                    "--report", str(report)], check=True, capture_output=True)
    cli = json.loads((report / "calibrate.json").read_text())
    out = tmp_path / "py.pt"
    py = cganrrt.calibrate(model, str(data), thresholds=[0.5, 0.7], max_area_ratio=3,
                           out=str(out))
    assert py["chosen"] == cli["chosen"]
    assert [c["threshold"] for c in py["candidates"]] == [0.5, 0.7]
    for p, c in zip(py["candidates"], cli["candidates"]):
        assert p["maps"] == c["maps"] > 0
        assert p["connectivity"] == c["connectivity"]
        assert p["iou"] == pytest.approx(c["iou"], rel=1e-12)
    assert out.stat().st_size > 0
    # The written model loads and predicts.
    region = cganrrt.predict(wall_map(), (32, 8), (32, 56), model=str(out), deterministic=True)
    assert region.shape == (64, 64)
    with pytest.raises(ValueError, match="rule: expected one of connectivity, iou, got 'area'"):
        cganrrt.calibrate(model, str(data), rule="area")
    with pytest.raises(ValueError,
                       match=r"thresholds: expected every item to be a number in \[0.01, 0.99\]"):
        cganrrt.calibrate(model, str(data), thresholds=[1.5])
    with pytest.raises(ValueError, match="no threshold keeps the region within"):
        cganrrt.calibrate(model, str(data), thresholds=[0.5], max_area_ratio=0.001,
                          out=str(tmp_path / "none.pt"))
    assert not (tmp_path / "none.pt").exists()


def test_evaluate_is_the_cli_eval(tmp_path):
    data = tmp_path / "ds"
    subprocess.run([CLI, "datagen", "--maps", "3", "--out", str(data)], check=True,
                   capture_output=True)
    out = tmp_path / "eval"
    subprocess.run([CLI, "eval", "--data", str(data), "--guidance", "corridor", "--grid", "0",
                    "--out", str(out)], check=True, capture_output=True)
    cli = json.loads((out / "eval.json").read_text())
    py = cganrrt.evaluate(str(data), guidance="corridor")
    assert py["splits"].keys() == cli["splits"].keys()
    for split, scores in cli["splits"].items():
        assert py["splits"][split]["maps"] == scores["maps"] > 0
        assert py["splits"][split]["connectivity"] == scores["connectivity"]
        assert py["splits"][split]["iou"] == pytest.approx(scores["iou"], rel=1e-12)
    rows = [json.loads(line) for line in (out / "maps.jsonl").read_text().splitlines()]
    assert len(rows) == sum(s["maps"] for s in cli["splits"].values())
    assert [(r["index"], r["connected"]) for r in py["maps"]] == [
        (r["index"], r["connected"]) for r in rows]
    truth = cganrrt.evaluate(str(data), guidance="truth")  # the truth as the region is itself
    assert truth["guidance"] == "truth"
    assert all(t["iou"] == 1 and t["maps"] > 0 for t in truth["splits"].values())
    with pytest.raises(ValueError, match="guidance: expected one of cgan, corridor, corridor-se2, truth, free, got .oracle."):
        cganrrt.evaluate(str(data), guidance="oracle")
    with pytest.raises(ValueError, match="manifest.jsonl"):
        cganrrt.evaluate(str(tmp_path / "nothing"))
    with pytest.raises(ValueError, match=r"limit: expected a number >= 0, got -1"):
        cganrrt.evaluate(str(data), guidance="corridor", limit=-1)


def test_a_car_model_plans_and_predicts_for_cars(tmp_path):
    data, run = tmp_path / "car64", tmp_path / "run"
    subprocess.run([CLI, "datagen", "--config",
                    os.path.join(SOURCE, "tests", "data", "datagen_car_64.yaml"), "--out",
                    str(data)], check=True, capture_output=True)
    subprocess.run([CLI, "train", "--config",
                    os.path.join(SOURCE, "tests", "data", "train_car_64.yaml"), "--data",
                    str(data), "--out", str(run)], check=True, capture_output=True)
    model = str(run / "gen.pt")
    car = dict(vehicle="reeds-shepp", turning_radius=4, robot_radius=1)
    region = cganrrt.predict(wall_map(), (8, 16, 0), (56, 16, 90), model=model,
                             deterministic=True, **car)
    assert region.shape == (64, 64) and region.dtype == np.float32
    # The turning room adds a car's turning circles to its region and takes nothing away: a
    # region of your own along the top, with and without it.
    own = np.zeros((64, 64), dtype=np.float32)
    own[12:20, 4:60] = 1
    rooms = [cganrrt.plan(wall_map(), (8, 16, 0), (56, 16, 0), planner="rrt", guidance=own,
                          iterations=200, turning_room=t, **car).region for t in (False, True)]
    assert np.all(rooms[1][rooms[0] > 0] > 0)
    assert (rooms[1] > 0).sum() > (rooms[0] > 0).sum() == (own > 0).sum()
    assert rooms[1][16 - 8, 8] > 0 == rooms[0][16 - 8, 8]  # on the start's left circle
    out = cganrrt.plan(wall_map(), (8, 16, 0), (56, 16, 90), planner="cgan-rrtstar",
                       model=model, iterations=3000, **car)
    assert out.status == "solved" and out.path.shape[1] == 3
    assert json.loads(out.json)["model"] == model
    # The car model guides only cars, and only those in its range, in the CLI's words.
    with pytest.raises(ValueError, match="a car model .turning radius 3-6 model px. guides only"):
        cganrrt.predict(wall_map(), (8, 16), (56, 16), model=model)
    with pytest.raises(ValueError, match="not a dubins car of turning radius 10 px"):
        cganrrt.plan(wall_map(), (8, 16, 0), (56, 16, 90), planner="cgan-rrtstar", model=model,
                     vehicle="dubins", turning_radius=10, robot_radius=1)
