#!/usr/bin/env python3
"""Compose a problem, solve it with C/GMRES and plot the plan (docs/python.md).

The ego drives at 8 m/s one metre left of its lane centre, a slower vehicle ahead in the lane to
the left; KBM ⊕ LK ⊕ CS ⊕ PV(0) brings it back to the centre at 10 m/s. Writes a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan.py --out plan.png
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import mpcbuilder as mb


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="plan.png")
    parser.add_argument("--updates", type=int, default=20, help="continuation updates after the cold start")
    args = parser.parse_args()

    problem = mb.compose(mb.kbm + mb.lk(y_ref=0.0) + mb.cs(v_ref=10.0) + mb.pv(0))
    print(problem)
    print("blocks:", [f"{b.name}{b.variables}" for b in problem.blocks])
    print("g:", len(problem.inequality_labels), "rows, e.g.", problem.inequality_labels[:3])
    x0 = problem.state({"ego.v": 8.0, "ego.y": 1.0, "pv/0.x": 20.0, "pv/0.y": 3.5, "pv/0.vx": 6.0})

    solver = mb.Solver(problem)
    report = solver.initialize(0.0, x0)
    print(f"initialize: ||F|| = {report.residual:.2e} after {report.newton_iterations} Newton iterations")
    for k in range(1, args.updates + 1):
        update = solver.update(k * solver.settings.sampling_period, x0)
    print(f"after {args.updates} updates: ||F|| = {update.residual:.2e}, u0 = {solver.input}")

    t = np.arange(problem.steps + 1) * problem.dt
    x = solver.states  # (N+1, nx) view of the plan
    col = problem.index_of
    fig, ax = plt.subplots(3, 1, figsize=(7, 8), constrained_layout=True)
    ax[0].plot(x[:, col("ego.x")], x[:, col("ego.y")], label="ego (plan)")
    ax[0].plot(x[:, col("pv/0.x")], x[:, col("pv/0.y")], "--", label="PV(0) (prediction)")
    ax[0].axhline(0.0, color="grey", lw=0.5)
    ax[0].set(xlabel="s [m]", ylabel="d [m]", title=problem.describe())
    ax[0].legend()
    ax[1].plot(t, x[:, col("ego.v")])
    ax[1].set(xlabel="t [s]", ylabel="v [m/s]")
    ax[2].step(t[:-1], solver.U[:, 0], where="post", label="ddelta [rad/s]")
    ax[2].step(t[:-1], solver.U[:, 1], where="post", label="da [m/s³]")
    ax[2].set(xlabel="t [s]", ylabel="U")
    ax[2].legend()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=90)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
