"""docs/RESULTS_cars.md from a small fixture of car benchmark records: the table's numbers, the
summary's ratios and the reach share come from the records alone."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["CGANRRT_SOURCE_DIR"], "scripts"))
import cars_doc  # noqa: E402


def record(planner, problem, trace, ips, reference=100.0):
    return {"vehicle": "reeds-shepp", "turning_radius": 12, "robot_radius": 2, "family": "maze",
            "problem": problem, "planner": planner, "seed": 1, "seconds": 3,
            "reference_cost": reference, "reference_source": "the best of every run",
            "lower_bound_2d": 90.0, "iterations_per_s": ips, "trace": trace}


FIXTURE = [
    record("cganrrt RRT*", 0, [[0.1, 130.0, 50], [0.4, 108.0, 400], [1.0, 104.0, 900]], 20000),
    record("cganrrt RRT*", 1, [[0.2, 112.0, 80], [0.6, 109.0, 500]], 18000),
    record("OMPL RRT*", 0, [[0.5, 140.0, 100], [2.0, 109.0, 1500]], 1000),
    record("OMPL RRT*", 1, [[1.5, 150.0, 900]], 1000),
]


def test_reach_is_the_first_solution_within_the_ratio():
    assert cars_doc.reach(FIXTURE[0], 1.10) == (0.4, 400)
    assert cars_doc.reach(FIXTURE[0], 1.05) == (1.0, 900)
    assert cars_doc.reach(FIXTURE[3], 1.10) == (math.inf, math.inf)


def test_the_table_and_summary_come_from_the_records(tmp_path):
    path = tmp_path / "records.json"
    path.write_text(json.dumps({"records": FIXTURE}))
    out = tmp_path / "cars.md"
    cars_doc.main(["cars_doc.py", str(out), str(path)])
    text = out.read_text()
    table = cars_doc.rows(FIXTURE)
    ours = table[("reeds-shepp", 12, "maze", "cganrrt RRT*")]
    assert ours["runs"] == 2 and ours["reached_10"] == 1.0
    assert ours["time_10"] == (0.4 + 0.6) / 2 and ours["iterations_per_s"] == 19000
    ompl = table[("reeds-shepp", 12, "maze", "OMPL RRT*")]
    assert ompl["reached_10"] == 0.5 and math.isinf(ompl["time_10"])
    assert "| reeds-shepp | 12 | maze | cganrrt RRT* | 2 | 100% | 0.500 | - | 450 | 1.210 | 19000 |" in text
    assert "19.0x its iterations/s" in text and "target 3x: met" in text
    assert "our RRT* on 2 of 2 runs, OMPL's RRT* on 1 of 2" in text
    # Problem 0 reached 5% (104 <= 105), problem 1 did not.
    assert "within 5% of the reference on 50% of the problems" in text
    assert "The least median time to 10% (guidance included), by vehicle x radius x family " \
        "group: cganrrt RRT* on 1 of 1." in text


def test_a_problem_nobody_solved_is_reported_not_hidden():
    unsolved = record("cganrrt RRT*", 2, [], 15000, reference=None)
    text = cars_doc.document(FIXTURE + [unsolved])
    assert "No planner found any path on 1 problem(s): reeds-shepp radius 12 maze 2" in text
    assert "within 5% of the reference on 33% of the problems" in text


def test_the_region_rows_of_bit_star_are_summed_up_against_plain_bit_star():
    bit = [record("OMPL BIT*", 0, [[1.0, 130.0, 0]], 0),
           record("OMPL BIT*", 1, [], 0)]
    corridor = [record("OMPL BIT* + 2-D corridor region", 0, [[0.2, 108.0, 0]], 0),
                record("OMPL BIT* + 2-D corridor region", 1, [[0.4, 109.0, 0]], 0)]
    cgan = [record("OMPL BIT* + CGAN region", 0, [[0.1, 105.0, 0]], 0),
            record("OMPL BIT* + CGAN region", 1, [[0.2, 150.0, 0]], 0)]
    text = cars_doc.document(FIXTURE + bit + corridor + cgan)
    assert ("within 10% of the reference in a run's budget on 2 of 2 runs with the 2-D "
            "corridor's region, 1 of 2 with the car model's, 0 of 2 unguided.") in text
    # Medians to 10%: the corridor's (0.2 + 0.4) / 2 = 0.3; the model's never (one run of two).
    assert "against BIT* with the 2-D corridor's" not in text
    cgan[1]["trace"] = [[0.2, 101.0, 0]]
    text = cars_doc.document(FIXTURE + bit + corridor + cgan)
    assert "the model's is faster on 1 of 1 (median ratio 0.50x)" in text
    # Without region rows the page says nothing of them.
    assert "cganrrt::ompl_adaptor (half" not in cars_doc.document(FIXTURE)


def test_records_from_before_the_turning_room_say_so():
    old = cars_doc.document(FIXTURE)
    assert "these records predate regions holding a car's turning room" in old
    now = cars_doc.document([dict(r, turning_room="on") for r in FIXTURE])
    assert "turning room" not in now
