#!/usr/bin/env python3
"""Run a few drives of every scenario and plot success rate per scenario and solve time against
state dimension from the returned summary (docs/python.md). Writes a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/batch.py --drives 2 --out batch.png
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import mpcbuilder as mb


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drives", type=int, default=2, help="drives per scenario (seeds 0 ...)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default="batch.png")
    args = parser.parse_args()

    results = mb.run(scenario="all", drives=args.drives, seed=0, jobs=args.jobs)
    scenarios = results.summary["scenarios"]
    for name, s in scenarios.items():
        print(f"{name}: {s['successes']}/{s['drives']} drives, solve mean {s['solve_ms']['mean']:.2f} ms")

    fig, ax = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    names = list(scenarios)
    ax[0].bar(names, [100.0 * scenarios[n]["success_rate"] for n in names])
    ax[0].set(ylabel="success [%]", ylim=(0, 105), title=f"{args.drives} drive(s) per scenario")
    for name in names:
        dims = scenarios[name]["by_state_dim"]
        nx = [d["nx"] for d in dims]
        (mean,) = ax[1].plot(nx, [d["solve_mean_ms"] for d in dims], "o-", label=f"{name} mean")
        ax[1].plot(nx, [d["solve_max_ms"] for d in dims], "x:", color=mean.get_color(), label=f"{name} max")
    ax[1].set(xlabel="state dimension nx", ylabel="solve time per cycle [ms]", title="C/GMRES per control cycle")
    ax[1].legend(fontsize="small", ncol=2)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=90)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
