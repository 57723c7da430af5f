#!/usr/bin/env python3
"""Seed 003 Figs. 3-4 analogues: normalized visibility per demand instant, mean over seeds, of
the learned dispatcher for systems from static to 0.2 m/s, pi/2 rad/s, beside seed 000's
heuristic and seed 002's agents with the same dynamics.

Usage: rl_figures.py RL_RUNS OUT_DIR   (RL_RUNS/<scenario>/seed-N/<system>/demands.csv)
Writes OUT_DIR/rl-straight.png and OUT_DIR/rl-parabolic.png.
"""
import csv
import statistics
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SYSTEMS = [("static", "tab:gray"), ("rotate-only", "tab:green"), ("slow", "tab:blue"), ("medium", "tab:red")]
KINDS = [("-rl", "learned", "-"), ("", "heuristic", "--"), ("-agents", "agents", ":")]


def per_demand(runs: Path, system: str):
    values = {}
    for seed_dir in sorted(runs.glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            for row in csv.DictReader(f):
                values.setdefault(int(row["demand"]), []).append(float(row["v_n"]))
    return sorted(values), [statistics.fmean(values[d]) for d in sorted(values)]


def figure(runs: Path, title: str, out: Path):
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for system, colour in SYSTEMS:
        for suffix, label, style in KINDS:
            demands, means = per_demand(runs, system + suffix)
            ax.plot([d + 1 for d in demands], means, style, color=colour, marker="o" if suffix == "-rl" else None,
                    label=f"{system}, {label}")
    ax.set_xlabel("demand instant")
    ax.set_ylabel("normalized visibility v_n")
    ax.set_ylim(0.0, 1.05)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, ncol=3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    runs, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    figure(runs / "naish2001-straight", "straight line (trained on it)", out / "rl-straight.png")
    figure(runs / "naish2001-parabolic", "parabola (trained on the straight line)", out / "rl-parabolic.png")


if __name__ == "__main__":
    main()
