"""A notebook-style session with the cganrrt Python module: load a map, predict the generator's
region, plan with RRT* and CGAN-RRT* on the same seed, and plot map, region and paths.

    PYTHONPATH=build/python python3 examples/python/notebook_session.py out/python_session.png
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import cganrrt

out = sys.argv[1] if len(sys.argv) > 1 else "python_session.png"
grid = cganrrt.load_map("maps/example.png")          # (256, 256) bool, True = obstacle
start, goal = (12, 12), (244, 244)

length, optimal = cganrrt.optimum(grid, start, goal)  # exact shortest path
region = cganrrt.predict(grid, start, goal, seed=1)   # float32 (256, 256) sampling weight
plain = cganrrt.plan(grid, start, goal, planner="rrtstar", seed=1, stop_within=1)
guided = cganrrt.plan(grid, start, goal, planner="cgan-rrtstar", seed=1, stop_within=1)

print(f"optimum {length:.2f} px; region {int((region > 0).sum())} px")
for name, r in (("rrtstar", plain), ("cgan-rrtstar", guided)):
    print(f"{name:13s} {r.status}: length {r.length:.2f} ({100 * (r.length / length - 1):.2f}% "
          f"above), {r.iterations} iterations, {r.nodes} nodes, {1e3 * r.time_s:.1f} ms "
          f"(region {1e3 * r.guidance_s:.1f} ms)")

fig, axes = plt.subplots(1, 2, figsize=(10, 5), constrained_layout=True)
for ax, (title, r) in zip(axes, (("RRT*", plain), ("CGAN-RRT*", guided))):
    ax.imshow(~grid, cmap="gray", vmin=0, vmax=1)
    if r.region is not None:
        ax.imshow(np.ma.masked_where(r.region <= 0, r.region), cmap="Greens", alpha=0.6,
                  vmin=0, vmax=1)
    # Pixel (x, y) is the square [x, x+1] x [y, y+1]; imshow centres pixel i at i.
    ax.plot(optimal[:, 0] - 0.5, optimal[:, 1] - 0.5, color="orange", lw=1, label="optimum")
    ax.plot(r.path[:, 0] - 0.5, r.path[:, 1] - 0.5, color="red", lw=1.5, label=title)
    ax.plot(*(np.array(start) - 0.5), "o", color="red")
    ax.plot(*(np.array(goal) - 0.5), "o", color="blue")
    ax.set_title(f"{title}: {r.nodes} nodes, {1e3 * r.time_s:.0f} ms to 1%")
    ax.set_xlabel("x (px)")
    ax.set_ylabel("y (px)")
    ax.legend(loc="lower left")
fig.savefig(out, dpi=100)
print("wrote", out)
