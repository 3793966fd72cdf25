"""Solve a scenario from Python and plot the plan with matplotlib: the map, every robot's trajectory
coloured by time, and its footprint at a few instants (docs/python.md, docs/examples.md).
    PYTHONPATH=build/python python3 examples/python/solve_and_plot.py [SCENARIO [FES [OUT.png]]]"""

import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon, Rectangle
from matplotlib.transforms import Affine2D

import junction


def main():
    name = sys.argv[1] if len(sys.argv) > 1 else "paper-3"
    fes = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    out = sys.argv[3] if len(sys.argv) > 3 else "plan.png"
    r = junction.solve(name, optimizer="rades", fes=fes, seed=1)
    if not r.feasible:
        sys.exit(f"no feasible plan for {name} within {fes} evaluations")
    s = r.scenario
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.add_patch(Rectangle((0, 0), s.size[0], s.size[1], facecolor="#f4f4f4", edgecolor="#333"))
    for o in s.obstacles:
        ax.add_patch(Polygon(o, facecolor="#b5b5b5", edgecolor="#888"))
    scenario = s.to_json()
    makespan = r.makespan
    lo, hi = np.array([np.inf, np.inf]), np.array([-np.inf, -np.inf])
    for i, (rid, w) in enumerate(r.trajectories.items()):
        points = ax.scatter(w[:, 1], w[:, 2], c=w[:, 0], cmap="viridis", vmin=0, vmax=makespan, s=6, zorder=3)
        ax.plot(w[:, 1], w[:, 2], color=f"C{i % 10}", lw=1.2, zorder=2)
        robot = next(x for x in scenario["robots"] if x["id"] == rid)
        for t in np.linspace(0, makespan, 4):
            x, y, theta = r.pose_at(rid, t)
            box = Rectangle((-robot["length"] / 2, -robot["width"] / 2), robot["length"], robot["width"],
                            facecolor=f"C{i % 10}", alpha=0.35 + 0.15 * t / max(makespan, 1e-9), edgecolor="k", lw=0.5)
            box.set_transform(Affine2D().rotate(theta).translate(x, y) + ax.transData)
            ax.add_patch(box)
        ax.annotate(rid, w[0, 1:3], color=f"C{i % 10}", fontsize=9, fontweight="bold",
                    xytext=(0, 8), textcoords="offset points", ha="center")
        lo, hi = np.minimum(lo, w[:, 1:3].min(axis=0)), np.maximum(hi, w[:, 1:3].max(axis=0))
    margin = 4.0
    ax.set_xlim(max(0, lo[0] - margin), min(s.size[0], hi[0] + margin))
    ax.set_ylim(max(0, lo[1] - margin), min(s.size[1], hi[1] + margin))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{name}: sum of lengths {r.cost:.2f} m, makespan {makespan:.2f} s")
    fig.colorbar(points, ax=ax, shrink=0.7, label="time (s)")
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(f"{name}: cost {r.cost:.3f}, makespan {makespan:.3f}, min clearance {r.min_clearance:.3f}; written {out}")


if __name__ == "__main__":
    main()
