"""The matplotlib charts of docs/RESULTS.md from records shaped as bench.json and eval.json."""
import math
import os
import sys

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.environ["CGANRRT_SOURCE_DIR"], "scripts"))
import results_charts  # noqa: E402


def test_best_ratio_steps_at_each_improvement():
    trace = [[0.01, 120.0], [0.1, 105.0], [1.0, 101.0]]
    r = results_charts.best_ratio(trace, 100.0, [0.001, 0.01, 0.05, 0.1, 2.0])
    assert math.isinf(r[0])
    np.testing.assert_allclose(r[1:], [1.2, 1.2, 1.05, 1.01])


def test_charts_are_drawn(tmp_path):
    rng = np.random.default_rng(1)
    runs = {}
    for name, speed in (("rrtstar", 1.0), ("cgan-rrtstar", 0.5)):
        runs[name] = [{"family": f, "problem": p, "optimum": 100.0, "guidance_s": 0.0,
                       "trace": [[speed * t * (1 + rng.random()), 100.0 * (1 + 0.5 / (1 + 30 * t))]
                                 for t in (0.01, 0.03, 0.1, 0.3, 1.0)]}
                      for f in ("maze", "walls") for p in range(4)]
    conv = tmp_path / "convergence.png"
    results_charts.convergence_chart({"runs": runs, "time_limit_s": 3.0}, conv)
    conn = tmp_path / "connectivity.png"
    evals = {"model": {"families": {"maze": {"connectivity": 0.4}, "walls": {"connectivity": 0.8}}},
             "corridor": {"families": {"maze": {"connectivity": 1.0}, "walls": {"connectivity": 1.0}}}}
    results_charts.connectivity_chart(evals, conn, targets={"maze": 0.85})
    for f in (conv, conn):
        image = np.asarray(Image.open(f).convert("L"))
        assert image.shape[0] > 200 and image.shape[1] > 300
        assert image.std() > 10  # something is drawn on the white
