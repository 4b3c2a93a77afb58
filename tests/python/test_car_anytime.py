"""scripts/car_anytime.py on small synthetic records: empty, unsolved, infinite reference and
single-run groups, and the figures of a solved pair against a hand computation."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["CGANRRT_SOURCE_DIR"], "scripts"))
import car_anytime  # noqa: E402


def record(planner, trace, reference=100.0, expansions=0):
    return {"vehicle": "reeds-shepp", "turning_radius": 12, "planner": planner,
            "reference_cost": reference, "trace": trace, "expansions": expansions}


SEARCH = [record("search", [[0.008, 104.0, 3000]], expansions=3000),
          record("search", [[0.012, 101.5, 5000]], expansions=5000)]
ANYTIME = [record("anytime", [[0.008, 104.0, 0], [0.05, 101.0, 0], [0.5, 100.5, 0]]),
           record("anytime", [[0.012, 101.5, 0], [0.2, 100.8, 0]])]


def test_median_of_nothing_and_of_infinities_is_infinite():
    assert car_anytime.median([]) == math.inf
    assert car_anytime.median([1.0, math.inf]) == math.inf
    assert car_anytime.median([1.0, 3.0, math.inf]) == 3.0
    assert car_anytime.median([2.0, 4.0]) == 3.0


def test_a_search_row_against_hand_figures():
    x = car_anytime.row(SEARCH)
    assert x["runs"] == 2 and x["solved"] == 1.0
    assert x["first_s"] == (0.008 + 0.012) / 2
    assert x["first_ratio"] == (1.04 + 1.015) / 2
    assert x["expansions"] == 4000
    # At 0.01 s one run has a path and one has none: the median is infinite.
    assert x["ratio_at_0.01"] == math.inf
    assert x["ratio_at_0.03"] == (1.04 + 1.015) / 2
    assert x["time_to_1.05"] == (0.008 + 0.012) / 2
    assert x["time_to_1.02"] == math.inf  # one run never gets within 2%
    assert x["solved_solvable"] == 1.0 and x["first_within_10"] == 1.0


def test_an_anytime_row_improves_over_time():
    x = car_anytime.row(ANYTIME)
    assert x["ratio_at_0.1"] == (1.01 + 1.015) / 2
    assert x["ratio_at_1"] == (1.005 + 1.008) / 2
    assert x["time_to_1.02"] == (0.05 + 0.012) / 2
    assert x["time_to_1.01"] == (0.05 + 0.2) / 2
    assert x["expansions"] == math.inf  # no search counts: none given


def test_unsolved_single_and_unreferenced_runs():
    unsolved = car_anytime.row([record("rrt", [])])
    assert unsolved["solved"] == 0.0 and unsolved["first_s"] == math.inf
    assert unsolved["time_to_1.05"] == math.inf
    assert unsolved["solved_solvable"] == 0.0 and unsolved["first_within_10"] == 0.0
    late = car_anytime.row([record("rrt", [[0.1, 120.0, 0]]), record("rrt", [[0.1, 105.0, 0]]),
                            record("rrt", [], reference=None)])
    assert late["solved"] == 2 / 3 and late["solved_solvable"] == 1.0
    assert late["first_within_10"] == 0.5
    unreferenced = car_anytime.row([record("rrt", [[0.1, 120.0, 0]], reference=None)])
    assert unreferenced["solved_solvable"] == math.inf
    assert unreferenced["solved"] == 1.0
    assert unreferenced["first_ratio"] == math.inf
    assert unreferenced["time_to_1.05"] == math.inf


def test_the_table_has_a_row_per_group_and_dashes_for_infinities():
    text = car_anytime.table(SEARCH + ANYTIME + [record("rrt", [])])
    lines = text.strip().split("\n")
    assert len(lines) == 2 + 3
    assert lines[0].count("|") == lines[2].count("|")
    assert "| reeds-shepp | 12 | rrt | 1 | 0% | 0% | - |" in text
    assert car_anytime.table([]).count("\n") == 2
    only = car_anytime.table(SEARCH + ANYTIME, planners=["search"])
    assert "anytime" not in only and "| search |" in only


def test_the_plot_is_drawn_for_solved_unsolved_and_single_runs(tmp_path):
    out = tmp_path / "anytime.png"
    car_anytime.plot(SEARCH + ANYTIME + [record("rrt", [])], out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    single = tmp_path / "single.png"
    car_anytime.plot([record("rrt", [[0.1, 120.0, 0]], reference=None)], single)
    assert single.stat().st_size > 0


def test_fill_replaces_only_what_lies_between_the_markers():
    doc = f"# Page\nprose\n{car_anytime.BEGIN}\nold table\n{car_anytime.END}\nmore prose\n"
    new = car_anytime.fill(doc, "| new |\n")
    assert new == f"# Page\nprose\n{car_anytime.BEGIN}\n| new |\n{car_anytime.END}\nmore prose\n"
    assert car_anytime.fill(new, "| new |\n") == new
    try:
        car_anytime.fill("no markers", "x")
        assert False, "no error"
    except ValueError as e:
        assert "markers" in str(e)
