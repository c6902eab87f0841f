"""Accuracy against density: reads the runs of a `--robots` sweep of one scenario and draws
how the share of robots that know their cell grows as the swarm gets denser (more robots
in the same cells, so more collisions to learn from), against the prediction alone and
chance.

    for n in 10 20 45 90; do
        swarm run --robots $n --ticks 1000 --in-process --quiet --out runs/sweep-$n
    done
    python examples/python/analysis.py runs/sweep-* --out accuracy-vs-density.png

Prints one line per run (robots, density, exact and within-one accuracy over the second
half of the ticks, the run's prediction-only baseline) and writes the figure.
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402

from swarm_robot import read_run  # noqa: E402


def summarize(run_dir: str) -> dict:
    """One run's point: its density and its accuracy once the filters have settled."""
    run = read_run(run_dir)
    model = run.report["model"]
    settled = run.per_tick[run.per_tick.index > run.report.ticks // 2]
    return {
        "robots": run.report.robots,
        "density": run.report.robots / sum(model["areas"]),
        "cells": len(model["areas"]),
        "exact": float(settled["exact"].mean()),
        "within_one": float(settled["within_one"].mean()),
        "prediction_only": float(run.report["baselines"]["prediction_only_exact"]),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="run directories (swarm run --out)")
    parser.add_argument("--out", default="accuracy-vs-density.png", help="the figure (PNG or SVG)")
    args = parser.parse_args()
    points = sorted((summarize(d) for d in args.runs), key=lambda p: p["density"])
    print("robots density exact within_one prediction_only")
    for p in points:
        print(f"{p['robots']} {p['density']:.3f} {p['exact']:.4f} {p['within_one']:.4f} {p['prediction_only']:.4f}")
    density = [p["density"] for p in points]
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    ax.plot(density, [p["exact"] for p in points], "o-", color="#d03030", label="exact (second half)")
    ax.plot(density, [p["within_one"] for p in points], "o-", color="#2060c0", label="within one cell")
    ax.plot(density, [p["prediction_only"] for p in points], "s--", color="#999999", label="prediction alone")
    ax.axhline(1 / points[0]["cells"], color="#444444", linestyle=":", label=f"chance (1/{points[0]['cells']})")
    ax.set_xlabel("density (robots per m² of cells)")
    ax.set_ylabel("share of robots")
    ax.set_ylim(0, 1)
    ax.set_title("Localization from collisions against swarm density")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"figure: {args.out}")


if __name__ == "__main__":
    main()
