#!/usr/bin/python3
"""Charts of an Argus report, drawn with Debian's matplotlib (run by argus-report).

Usage: charts.py DATA.json OUT_DIR. DATA holds, per run directory and system, the per-demand
series argus-report read from demands.csv and sensors.csv. Writes one PNG per chart and prints
their file names, one per line.
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def line_chart(path, title, ylabel, series, log=False):
    fig, ax = plt.subplots(figsize=(7.5, 4.0), dpi=100)
    for label, xs, ys in series:
        ax.plot(xs, ys, marker="o", markersize=3, linewidth=1.4, label=label)
    ax.set_title(title)
    ax.set_xlabel("demand instant")
    ax.set_ylabel(ylabel)
    if log:
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main():
    data = json.loads(Path(sys.argv[1]).read_text())
    out = Path(sys.argv[2])
    written = []
    for run in data["runs"]:
        tag = run["tag"]
        systems = run["systems"]
        charts = [
            (f"{tag}-v_n.png", f"{run['title']}: normalized visibility v_n", "v_n", "v_n", False),
            (f"{tag}-v_f.png", f"{run['title']}: fused visibility v_f", "v_f [1/m²]", "v_f", True),
            (f"{tag}-v_n_true.png", f"{run['title']}: v_n against the true position", "v_n (true)", "v_n_true", False),
        ]
        for name, title, ylabel, key, log in charts:
            line_chart(out / name, title, ylabel, [(s["name"], s["demand"], s[key]) for s in systems], log)
            written.append(name)
        for s in systems:
            name = f"{tag}-{s['name']}-sensors.png"
            series = [(sensor, s["demand"], values) for sensor, values in s["sensor_v_s"].items()]
            line_chart(out / name, f"{run['title']} / {s['name']}: per-sensor visibility v_s", "v_s [1/m²]", series, True)
            written.append(name)
    print("\n".join(written))


if __name__ == "__main__":
    main()
