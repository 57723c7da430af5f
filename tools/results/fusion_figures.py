#!/usr/bin/env python3
"""Seed 002 Figs. 14-15 analogues: absolute position and surface-normal errors per demand
instant (eqs 20-21), mean over seeds, static / slow / fast systems, both fusion methods.

Usage: fusion_figures.py RUNS_OF_BAKHTARI OUT_DIR   (RUNS/seed-N/<system>/demands.csv)
Writes OUT_DIR/fusion-position.png and OUT_DIR/fusion-orientation.png.
"""
import csv
import math
import statistics
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SYSTEMS = [("static", "tab:gray"), ("slow", "tab:blue"), ("fast", "tab:red")]
METHODS = [("optimal_region", "Optimal Region", "-"), ("information", "inverse covariance", "--")]


def per_demand(runs: Path, system: str, column: str):
    values = {}
    for seed_dir in sorted(runs.glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            for row in csv.DictReader(f):
                if row[column]:
                    values.setdefault(int(row["demand"]), []).append(float(row[column]))
    return sorted(values), [statistics.fmean(values[d]) for d in sorted(values)]


def figure(runs: Path, quantity: str, scale: float, unit: str, title: str, out: Path):
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for system, colour in SYSTEMS:
        for key, label, style in METHODS:
            demands, means = per_demand(runs, system, f"e_{quantity}_{key}")
            ax.plot([d + 1 for d in demands], [m * scale for m in means], style, color=colour, marker="o",
                    label=f"{system}, {label}")
    ax.set_xlabel("demand instant")
    ax.set_ylabel(f"{title} ({unit})")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    runs, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    figure(runs, "position", 1000.0, "mm", "absolute position error", out / "fusion-position.png")
    figure(runs, "orientation", 180.0 / math.pi, "deg", "surface-normal error", out / "fusion-orientation.png")


if __name__ == "__main__":
    main()
