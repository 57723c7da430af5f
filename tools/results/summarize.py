#!/usr/bin/env python3
"""Aggregates argus-sim runs (RUNS/<scenario>/seed-N/<system>/summary.json) into docs/results.md.

Standard library only. Usage: summarize.py RUNS SEEDS
"""
import csv
import json
import math
import re
import statistics
import sys
from pathlib import Path

SYSTEMS = [  # name, (x_dot m/s, alpha_dot rad/s), naish2001b Table 1 (v_c, v_n) where it has the row
    ("fast", "2.5, 2π", (0.88888, 1.00000)),
    ("medium", "0.2, π/2", (0.88837, 0.99943)),
    ("slow", "0.1, π/3", (0.65450, 0.72507)),
    ("rotate-only", "0, π/3", (0.55119, 0.62009)),
    ("static", "0, 0", (0.09358, 0.10528)),
    ("non-dispatching", "0, 0 (all 4 fused)", None),
    ("fast-agents", "2.5, 2π (bakhtari2008 agents)", None),
    ("slow-agents", "0.1, π/3 (bakhtari2008 agents)", None),
    ("fast-agents-iddfs", "2.5, 2π (bakhtari2008's own judge)", None),
    ("slow-agents-iddfs", "0.1, π/3 (bakhtari2008's own judge)", None),
]
CELLS = [("cell16-straight", "16 sensors, m = 3"), ("cell64-straight-m8", "64 sensors, m = 8"),
         ("cell64-loop", "64 sensors, m = 3, 100 instants 0.2 s apart")]
CELL_SYSTEMS = ["fast", "fast-agents", "fast-agents-iddfs", "slow", "slow-agents", "slow-agents-iddfs", "static"]
SCENARIOS = [("naish2001-straight", "Straight line"), ("naish2001-parabolic", "Parabola (configured for the straight line)")]


def load(runs: Path, scenario: str):
    table = {}
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        for name, _, _ in SYSTEMS:
            summary = json.loads((seed_dir / name / "summary.json").read_text())
            table.setdefault(name, []).append(summary)
    return table


def mean(values):
    # Errors over no fused instant are null in summary.json: they take no part in a mean.
    present = [v for v in values if v is not None]
    return statistics.fmean(present) if present else float("nan")


def row(name, speeds, paper, runs):
    mean_vn = mean(r["mean_v_n"] for r in runs)
    sd = statistics.pstdev([r["mean_v_n"] for r in runs])
    min_vn = mean(r["min_v_n"] for r in runs)
    v_c = mean(r["v_c"] for r in runs)
    true_vn = mean(r["mean_v_n_true"] for r in runs)
    replans = mean(r["replans"] for r in runs)
    paper_text = f"{paper[0]:.5f} / {paper[1]:.5f}" if paper else "–"
    return (f"| {name} | {speeds} | {mean_vn:.4f} ± {sd:.4f} | {min_vn:.4f} | {v_c:.4f} | {true_vn:.4f} | {replans:.2f} | "
            f"{paper_text} |"), mean_vn


def checks(means):
    order = ["fast", "medium", "slow", "rotate-only", "static"]
    lines = []
    faster_ok = all(means[a] >= means[b] for a, b in zip(order, order[1:]))
    lines.append(("a faster system never does worse than a slower one", faster_ok))
    lines.append(("every dynamic system beats the static one", all(means[s] > means["static"] for s in order[:4])))
    lines.append(("the fastest is close to the best achievable (mean v_n >= 0.95)", means["fast"] >= 0.95))
    lines.append(("dispatching dynamic systems beat the non-dispatching baseline",
                  all(means[s] > means["non-dispatching"] for s in order[:4])))
    return [f"- {'holds' if ok else 'DOES NOT HOLD'}: {text}" for text, ok in lines]


def main():
    runs, seeds = Path(sys.argv[1]), int(sys.argv[2])
    out = [
        "# Results beside the papers",
        "",
        "Regenerate with `tools/make-results.sh` (it builds argus-sim if needed and rewrites this file).",
        f"Every number below is the mean over seeds 1..{seeds} of the overhead-camera noise; every system of",
        "a scenario sees the same noisy observations for a given seed. v_n is the normalized visibility of the",
        "demand point the sensors were positioned for (docs/models.md, \"What visibility is measured at\");",
        "v_n(true) measures the same sensors against the object's true position.",
        "",
    ]
    for scenario, title in SCENARIOS:
        table = load(runs, scenario)
        out += [f"## {title} (`deploy/scenarios/{scenario}.yaml`)", "",
                "| system | ẋ [m/s], α̇ [rad/s] | mean v_n | min v_n | v_c (eq 10) | mean v_n(true) | replans per run | naish2001b Table 1 v_c / v_n |",
                "|---|---|---|---|---|---|---|---|"]
        means = {}
        for name, speeds, paper in SYSTEMS:
            text, means[name] = row(name, speeds, paper if scenario.endswith("straight") else None, table[name])
            out.append(text)
        out += ["", "The papers' orderings on these numbers (mean v_n):", ""] + checks(means) + [""]
    out += prior_section(runs, seeds)
    out += aim_section(runs, seeds)
    out += tracking_faults_section(runs, seeds)
    out += aim_other_cells_section(runs, seeds)
    out += agents_against_heuristic(runs)
    out += cells_section(runs, seeds)
    out += laser_section(runs, seeds)
    out += bakhtari(runs, seeds)
    out += fusion_section(runs, seeds)
    out += camera_section(runs, seeds)
    out += learning_section(runs, seeds)
    out += gap_section(runs)
    out += initial_configuration(runs)
    out += [DISCUSSION]
    print("\n".join(out))


def information_errors(runs: Path, scenario: str, system: str):
    """Mean and max information-fusion position error (m) over every fused instant of every seed."""
    errors = []
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            errors += [float(r["e_position_information"]) for r in csv.DictReader(f) if r["e_position_information"]]
    return (mean(errors), max(errors)) if errors else (float("nan"), float("nan"))


def prior_section(runs: Path, seeds: int):
    out = ["## Information fusion: the sensors' own range and bearing, and the tracker's prior (issue 16)", "",
           f"Position errors of the information-fusion estimate in mm, mean / max over every fused instant of seeds 1..{seeds}: "
           "naish2001a's eq 6a (Cartesian points and covariances, `fusion: {prior: none, measurements: cartesian}`), the same "
           "with the tracker's prediction as a prior (`{measurements: cartesian}`), and ours, each reading taken by its "
           "range and bearing with the prior (the default; docs/models.md \"Fusion\"); Optimal Region's beside them. "
           "The overhead camera alone has σ = 20 mm per axis.", "",
           "| scenario | system | eq 6a | eq 6a with the prior | range and bearing with the prior (ours) | Optimal Region |",
           "|---|---|---|---|---|---|"]
    for scenario, title in SCENARIOS:
        for name in ["fast", "medium", "slow", "rotate-only", "static", "fast-agents", "slow-agents"]:
            alone = information_errors(runs / "eq6a", scenario, name)
            with_prior = information_errors(runs / "cartesian-prior", scenario, name)
            prior = information_errors(runs, scenario, name)
            region = []
            for seed_dir in sorted((runs / scenario).glob("seed-*")):
                with open(seed_dir / name / "demands.csv") as f:
                    region += [float(r["e_position_optimal_region"]) for r in csv.DictReader(f) if r["e_position_optimal_region"]]
            region_text = f"{1000 * mean(region):.1f} / {1000 * max(region):.1f}" if region else "–"
            out.append(f"| {title.split(' (')[0]} | {name} | {1000 * alone[0]:.1f} / {1000 * alone[1]:.1f} | "
                       f"{1000 * with_prior[0]:.1f} / {1000 * with_prior[1]:.1f} | "
                       f"{1000 * prior[0]:.1f} / {1000 * prior[1]:.1f} | {region_text} |")
    return out + [""]


AIM_VARIANTS = [  # directory under the results (None: the shipped scenarios), column heading
    ("earlier-tracker", "earlier"), (None, "ours"), ("expected-objective", "expected objective"),
    ("every-prediction", "every prediction"), ("fused-feedback", "fix fed back"),
    ("every-prediction-feedback", "every prediction, fix fed back"),
    ("expected-every-prediction-feedback", "expected objective, every prediction, fix fed back"),
    ("continuous-feedback", "sensors that track"), ("every-prediction-continuous", "every prediction, sensors that track")]


AIM_SYSTEMS = ["fast", "medium", "slow", "rotate-only", "fast-agents", "slow-agents"]


def aim_miss(runs: Path, scenario: str, systems):
    """Mean distance (m) from the planned demand point to the object at the demand instants."""
    misses = []
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        for name in systems:
            with open(seed_dir / name / "demands.csv") as f:
                for r in csv.DictReader(f):
                    misses.append(math.dist([float(r[f"pred_{a}"]) for a in "xyz"],
                                            [float(r[f"true_{a}"]) for a in "xyz"]))
    return mean(misses)


def aim_section(runs: Path, seeds: int):
    out = ["## Aiming at the object: the tracker, replanning, the expected-information objective, the sensors' fix "
           "and sensors that track (issue 16)", "",
           f"Mean v_n / mean v_n(true) over seeds 1..{seeds}. *Earlier*: the tracker and replanning of the earlier "
           "scenarios (constant velocity, q = 0.02, naish2001a's replanning test), in this run. *Ours*: the shipped "
           "scenarios (a tracker consistent on its path, replanning when either prediction rules the other out; "
           "docs/models.md \"Tracker\"). *Expected*: ours with `dispatch.objective: expected` (docs/models.md "
           "\"Aiming at the object\": the information each sensor can expect over the prediction's distribution). "
           "*Every prediction*: ours with `tracker.replan_rule: every-prediction`, the "
           "sensors re-aimed at each newer forecast (docs/models.md \"Replanning\"). *Fix fed back*: ours with "
           "`tracker.feedback: fused`, each demand instant's measurements fused without the tracker's prior and "
           "taken into the track (docs/models.md \"Feeding the sensors' fix back\"), alone, with every-prediction "
           "replanning, and with both and the expected objective. *Sensors that track*: ours with `tracker.feedback: "
           "continuous`, that fix and, with every overhead frame, the reading of every sensor that sees the object "
           "taken into the track (docs/models.md \"Sensors that track\"), alone and with every-prediction "
           "replanning. The ratios are v_n(true) over the earlier one's, "
           "for each column after the earlier one, in order; the issue's target is 1.5.", "",
           "| scenario | system | " + " | ".join(label for _, label in AIM_VARIANTS) +
           " | ratios | replans per run (earlier / ours / every prediction) |",
           "|---|---|" + "---|" * (len(AIM_VARIANTS) + 2)]
    ratio_columns = list(range(1, len(AIM_VARIANTS)))
    ratio_labels = [AIM_VARIANTS[t][1] for t in ratio_columns]
    lowest = {}
    best_option = {}  # per scenario and system: the best ratio any option gives
    for scenario, title in SCENARIOS:
        tables = [load(runs / variant if variant else runs, scenario) for variant, _ in AIM_VARIANTS]
        for name in AIM_SYSTEMS:
            cells = [(mean(r["mean_v_n"] for r in table[name]), mean(r["mean_v_n_true"] for r in table[name]))
                     for table in tables]
            replans = " / ".join(f"{mean(r['replans'] for r in tables[t][name]):.2f}" for t in (0, 1, 3))
            ratios = [cells[t][1] / cells[0][1] if cells[0][1] > 0 else 0.0 for t in ratio_columns]  # 0: short
            pair = " | ".join(f"{v:.3f} / {t:.3f}" for v, t in cells)
            out.append(f"| {title.split(' (')[0]} | {name} | {pair} | {', '.join(f'{r:.2f}' for r in ratios)} | "
                       f"{replans} |")
            lowest = {label: min(lowest.get(label, math.inf), r) for label, r in zip(ratio_labels, ratios)}
            best = max(range(len(ratios)), key=lambda t: ratios[t])
            best_option[(title.split(' (')[0], name)] = (ratios[best], ratio_labels[best])
    out += [""] + [f"- {'holds' if r >= 1.5 else 'DOES NOT HOLD'}: v_n(true) at least 1.5 times the earlier one's for "
                   f"every dynamic system ({label}; lowest ratio {r:.2f})" for label, r in lowest.items()]
    short = {key: value for key, value in best_option.items() if value[0] < 1.5}
    out.append(f"- {'holds' if not short else 'DOES NOT HOLD'}: every dynamic system reaches 1.5 with some option"
               + ("" if not short else "; short: " + "; ".join(
                   f"{scenario} {name} (best {r:.2f}, {label})" for (scenario, name), (r, label) in short.items())))
    out += ["", "Mean distance in mm from the planned demand point (the forecast the sensors were last turned to) to "
            "the object at the demand instants, over the six systems above and every instant of every seed:", "",
            "| scenario | " + " | ".join(label for _, label in AIM_VARIANTS) + " |", "|---|" + "---|" * len(AIM_VARIANTS)]
    for scenario, title in SCENARIOS:
        misses = [aim_miss(runs / variant if variant else runs, scenario, AIM_SYSTEMS) for variant, _ in AIM_VARIANTS]
        out.append(f"| {title.split(' (')[0]} | " + " | ".join(f"{1000 * m:.1f}" for m in misses) + " |")
    return out + [""]


TRACKING_FAULTS = [("sound", None), ("S1 stuck from 2 s", "stuck"), ("S2 biased by (10, -10) mm", "bias"),
          ("S3 with 20 % outliers of 5 cm", "outliers")]


def tracking_faults_section(runs: Path, seeds: int):
    out = ["## Sensors that track, with a faulty sensor (issue 16)", "",
           f"The parabola with `tracker.feedback: continuous` and one fault appended (`faults:`), seeds 1..{seeds}: "
           "mean v_n(true) / mean distance in mm from the planned point to the object at the demand instants. "
           "Without the sensors' readings (ours) the distance is the Parabola row of the table before's *ours* column.", "",
           "| fault | " + " | ".join(AIM_SYSTEMS) + " |", "|---|" + "---|" * len(AIM_SYSTEMS)]
    for label, fault in TRACKING_FAULTS:
        base = runs / (f"continuous-{fault}" if fault else "continuous-feedback")
        table = load(base, "naish2001-parabolic")
        cells = [f"{mean(r['mean_v_n_true'] for r in table[n]):.3f} / "
                 f"{1000 * aim_miss(base, 'naish2001-parabolic', [n]):.1f}" for n in AIM_SYSTEMS]
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    return out + [""]


OTHER_CELLS = [("cell16-straight", "16 sensors, straight line"), ("cell64-straight-m8", "64 sensors, m = 8"),
               ("cell64-loop", "64 sensors, rectangle"), ("laser-straight", "laser range finders"),
               ("bakhtari2008-sim", "bakhtari2008's cameras (3-D)")]
OTHER_AIM_VARIANTS = [("earlier-tracker", "earlier"), (None, "ours"), ("every-prediction", "every prediction"),
                      ("fused-feedback", "fix fed back"), ("continuous-feedback", "sensors that track"),
                      ("every-prediction-continuous", "every prediction, sensors that track"),
                      ("noise-free-camera", "exact forecast")]


def load_every_system(runs: Path, scenario: str):
    """Each system's summaries over the seeds, for the systems the scenario has; None if not run."""
    if not (runs / scenario).is_dir():
        return None
    table = {}
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        for summary in sorted(seed_dir.glob("*/summary.json")):
            table.setdefault(summary.parent.name, []).append(json.loads(summary.read_text()))
    return table


def aim_other_cells_section(runs: Path, seeds: int):
    out = ["## Aiming at the object on the other shipped cells (issue 16)", "",
           f"Mean v_n / mean v_n(true) over seeds 1..{seeds}, columns as in the section before (the earlier "
           "tracker is constant velocity with q = 0.02 and naish2001a's replanning test, on every cell). Sensors "
           "that track are for planar cells: the 3-D scenario refuses `feedback: continuous` (–). *Exact "
           "forecast*: the shipped scenario with a noise-free overhead camera (`overhead.noise_free: true`): the "
           "tracker still assumes the camera's noise and its motion model, but its forecast is all but exact. It is "
           "a reference for what a better aim could give these dispatchers, not a bound: an option beats it by "
           "a little on some rows. *v_n(true) / v_n*: the earlier run's, how much of what the sensors were "
           "positioned for they see of the object. The dynamic systems of each cell; the ratios are v_n(true) over "
           "the earlier one's, for each option (not the exact forecast).", "",
           "| cell | system | " + " | ".join(label for _, label in OTHER_AIM_VARIANTS) +
           " | v_n(true) / v_n | ratios |",
           "|---|---|" + "---|" * (len(OTHER_AIM_VARIANTS) + 2)]
    short, seen_already = [], []
    for scenario, title in OTHER_CELLS:
        tables = [load_every_system(runs / variant if variant else runs, scenario) for variant, _ in OTHER_AIM_VARIANTS]
        for name in sorted(tables[0], key=list(tables[1]).index):
            if name.startswith("static") or name == "non-dispatching" or name.endswith("-iddfs"):
                continue  # not dynamic, or bakhtari2008's judge (its own section)
            cells = [(mean(r["mean_v_n"] for r in t[name]), mean(r["mean_v_n_true"] for r in t[name])) if t else None
                     for t in tables]
            ratios = [c[1] / cells[0][1] if c and cells[0][1] > 0 else None for c in cells[1:-1]]
            pair = " | ".join(f"{c[0]:.3f} / {c[1]:.3f}" if c else "–" for c in cells)
            seen = cells[0][1] / cells[0][0] if cells[0][0] > 0 else 0.0
            out.append(f"| {title} | {name} | {pair} | {seen:.2f} | "
                       f"{', '.join(f'{r:.2f}' if r is not None else '–' for r in ratios)} |")
            best = max((r for r in ratios if r is not None), default=0.0)
            if best >= 1.5:
                continue
            exact = cells[-1][1] / cells[0][1] if cells[-1] and cells[0][1] > 0 else float("nan")
            entry = (f"{title} {name} (best {best:.2f}, exact forecast {exact:.2f}, earlier v_n(true) / v_n "
                     f"{seen:.2f}{', 1.5 times would exceed 1' if 1.5 * cells[0][1] > 1 else ''})")
            (seen_already if seen >= 0.85 else short).append(entry)
    out += ["", f"- {'holds' if not short else 'DOES NOT HOLD'}: every dynamic system whose earlier v_n(true) was "
            "below 0.85 of its v_n at the planned point (the aim lost the object) reaches 1.5 with some option"
            + ("" if not short else "; short: " + "; ".join(short))]
    if seen_already:
        out.append("- DOES NOT HOLD: 1.5 for the systems that already saw the object as well as the planned point "
                   "(v_n(true) / v_n at least 0.85): " + "; ".join(seen_already))
    return out + [""]


def agents_against_heuristic(runs: Path):
    out = ["## Agent-based against heuristic dispatching on the naish2001a cell", "",
           "Same cell, speeds and seeds; the agents' referee enforces naish2001a's k as "
           "`at-most-k-per-instant` beside bakhtari2008's `at-least-one-per-instant`. *Agents* is our default "
           "(the branch-and-bound judge, which may accept a proposal in part and weighs the fused "
           "visibility of each instant, then the fusion subset positioned jointly); *bakhtari2008's judge* is the "
           "paper's IDDFS over whole proposals with each agent at its own best pose (`judge: iddfs, "
           "joint_positioning: false`), which is what this table showed before (mean v_n 0.68 for the fast "
           "agents on the straight line).", "",
           "| scenario | speeds | heuristic mean v_n | agents mean v_n | bakhtari2008's judge mean v_n | "
           "agents / heuristic | heuristic min v_n | agents min v_n | bakhtari2008's judge min v_n |",
           "|---|---|---|---|---|---|---|---|---|"]
    for scenario, title in SCENARIOS:
        table = load(runs, scenario)
        for heuristic, speeds in (("fast", "2.5, 2π"), ("slow", "0.1, π/3")):
            h, a, p = table[heuristic], table[heuristic + "-agents"], table[heuristic + "-agents-iddfs"]
            hm, am, pm = (mean(r["mean_v_n"] for r in x) for x in (h, a, p))
            out.append(f"| {scenario} | {speeds} | {hm:.4f} | {am:.4f} | {pm:.4f} | {am / hm:.3f} | "
                       f"{mean(r['min_v_n'] for r in h):.4f} | {mean(r['min_v_n'] for r in a):.4f} | "
                       f"{mean(r['min_v_n'] for r in p):.4f} |")
    out += ["", "bakhtari2008's agents each maximise their own visibility over the horizon, so they cluster where "
            "each sees best and lose what crossing lines of sight would give; the heuristic positions its "
            "fusion subset jointly for the fused visibility (docs/models.md). Ours let the judge weigh the "
            "fused visibility and the chosen subset position itself jointly, each agent still searching its "
            "own poses, and they reach the heuristic.", ""]
    return out


def rules_kept(runs: Path, scenario: str, system: str, k: int):
    """Demand rows, and those whose decision kept the rules (1..k sensors assigned, no fallback)."""
    rows = kept = 0
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            for r in csv.DictReader(f):
                rows += 1
                assigned = [x for x in r["assigned"].split(";") if x]
                kept += 1 <= len(assigned) <= k and not r["coordination"].startswith("fallback")
    return rows, kept


def cells_section(runs: Path, seeds: int):
    out = ["## Cells with many sensors", "",
           "The cells of `deploy/scenarios/` made by `tools/cells/make-cells.py`: naish2001a's workspace and "
           "proximity sensors, n sensors alternately on the bottom and top rails, evenly spaced, k = 3, the "
           f"shipped systems; seeds 1..{seeds}. 'Rules kept': demand instants whose decision assigned 1 to k "
           "sensors and was no fallback.", "",
           "| cell | system | mean v_n | min v_n | mean v_n(true) | rules kept |", "|---|---|---|---|---|---|"]
    for scenario, title in CELLS:
        for system in CELL_SYSTEMS:
            runs_of = [json.loads((d / system / "summary.json").read_text())
                       for d in sorted((runs / scenario).glob("seed-*"))]
            rows, kept = rules_kept(runs, scenario, system, 3)
            out.append(f"| {title} | {system} | {mean(r['mean_v_n'] for r in runs_of):.4f} | "
                       f"{mean(r['min_v_n'] for r in runs_of):.4f} | {mean(r['mean_v_n_true'] for r in runs_of):.4f} | "
                       f"{kept} of {rows} |")
    out += ["", "Before issue 13 the fast agents assigned all n sensors at every instant of these cells "
            "(a judge that ran out of time published the first-ranked proposals), for a mean v_n of 2.95 (16 "
            "sensors) and 11.8 (64). bakhtari2008's judge now hands over to ours when its search ends without a "
            "lawful combination, so it keeps the rules too; what it loses is the fused geometry and, at m = 8, "
            "the instants a whole proposal ties together.", ""]
    return out


LASER_SYSTEMS = ["fast", "medium", "slow", "rotate-only", "static", "non-dispatching", "fast-agents", "slow-agents",
                 "fast-agents-iddfs", "slow-agents-iddfs"]


def fused_errors(runs: Path, scenario: str, system: str, column: str):
    """Mean and max of a fused position-error column (m) over every fused instant of every seed."""
    errors = []
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            errors += [float(r[column]) for r in csv.DictReader(f) if r[column]]
    return (mean(errors), max(errors)) if errors else (float("nan"), float("nan"))


def laser_section(runs: Path, seeds: int):
    out = ["## Laser range finders (issue 19, `deploy/scenarios/laser-straight.yaml`)", "",
           "The third sensor model (docs/models.md, \"Laser range finder\"): naish2001a's cell and straight line with "
           "four planar laser range finders (Hokuyo URG-04LX: σ_r = 3.3 mm, beam step 0.35°, 240° scan) in place of "
           f"its proximity sensors, every system over seeds 1..{seeds}. Beside each, the same system on the proximity "
           "cell (`naish2001-straight.yaml`). Errors are the fused position errors in mm, mean / max over every "
           "fused instant (information fusion: range and bearing with the tracker's prior).", "",
           "| system | mean v_n | min v_n | v_c | mean v_n(true) | information fusion [mm] | Optimal Region [mm] | "
           "proximity cell: mean v_n | proximity cell: information fusion [mm] |",
           "|---|---|---|---|---|---|---|---|---|"]
    laser, proximity = {}, {}
    for seed_dir in sorted((runs / "laser-straight").glob("seed-*")):
        for name in LASER_SYSTEMS:
            laser.setdefault(name, []).append(json.loads((seed_dir / name / "summary.json").read_text()))
    for seed_dir in sorted((runs / "naish2001-straight").glob("seed-*")):
        for name in LASER_SYSTEMS:
            proximity.setdefault(name, []).append(json.loads((seed_dir / name / "summary.json").read_text()))
    for name in LASER_SYSTEMS:
        runs_l = laser[name]
        info = fused_errors(runs, "laser-straight", name, "e_position_information")
        region = fused_errors(runs, "laser-straight", name, "e_position_optimal_region")
        info_p = fused_errors(runs, "naish2001-straight", name, "e_position_information")
        out.append(f"| {name} | {mean(r['mean_v_n'] for r in runs_l):.4f} | {mean(r['min_v_n'] for r in runs_l):.4f} | "
                   f"{mean(r['v_c'] for r in runs_l):.4f} | {mean(r['mean_v_n_true'] for r in runs_l):.4f} | "
                   f"{1000 * info[0]:.2f} / {1000 * info[1]:.2f} | {1000 * region[0]:.2f} / {1000 * region[1]:.2f} | "
                   f"{mean(r['mean_v_n'] for r in proximity[name]):.4f} | {1000 * info_p[0]:.2f} / {1000 * info_p[1]:.2f} |")
    means = {name: mean(r["mean_v_n"] for r in laser[name]) for name in LASER_SYSTEMS}
    order = ["fast", "medium", "slow", "rotate-only", "static"]
    claims = [("a faster system never does worse than a slower one",
               all(means[a] >= means[b] for a, b in zip(order, order[1:]))),
              ("the fastest is close to the best achievable (mean v_n >= 0.95)", means["fast"] >= 0.95),
              ("panning alone gains nothing over static sensors (rotate-only and static within 0.001)",
               abs(means["rotate-only"] - means["static"]) <= 1e-3)]
    out += [""] + [f"- {'holds' if ok else 'DOES NOT HOLD'}: {text}" for text, ok in claims]
    out += ["", "What the table shows: a laser's reading is precise across its line of sight (about 1 mm at 0.5 m) "
            "and to a few millimetres along it, whatever it points at inside its 240°, so its fused errors are "
            "several times below the proximity cell's, panning is worth nothing (rotate-only is the static "
            "system), and what dispatching buys is where on the rails the sensors stand: close to the object, "
            "with crossing lines of sight. naish2001a's ranking by v_s alone cannot see that (a laser's v_s is its "
            "range variance, flat within a metre); the information tie-break does, and the fast system reaches "
            "the best achievable (docs/models.md). Slower systems fall further below it than on the proximity "
            "cell: the best achievable is the sensors nearest the object, and they cannot follow it along the "
            "rails in time. bakhtari2008's agents rank their 2^m combinations by the sum of v_s, which is flat "
            "here: the fast agents stay far below the fast heuristic, the slow agents, which plan each sensor's "
            "service over the whole horizon, end above the slow heuristic, and the paper's own IDDFS judge is "
            "far below both.", ""]
    return out


def per_demand(runs: Path, scenario: str, system: str, column: str):
    """Mean over seeds of `column` per demand instant (demands.csv); empty cells (nothing
    estimated) are left out."""
    values = {}
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            for row in csv.DictReader(f):
                if row[column]:
                    values.setdefault(int(row["demand"]), []).append(float(row[column]))
    return [mean(values[d]) for d in sorted(values)]


def sum_of_sensor_visibilities(runs: Path, scenario: str, system: str):
    """bakhtari2008 Fig. 7's fused measure: the sum of every sensor's v_s, per demand instant."""
    values = {}
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        sums = {}
        with open(seed_dir / system / "sensors.csv") as f:
            for row in csv.DictReader(f):
                sums[int(row["demand"])] = sums.get(int(row["demand"]), 0.0) + float(row["v_s"])
        for d, v in sums.items():
            values.setdefault(d, []).append(v)
    return [mean(values[d]) for d in sorted(values)]


def bakhtari(runs: Path, seeds: int):
    scenario = "bakhtari2008-sim"
    systems = ["static", "slow", "fast", "fast-heuristic"]
    out = [f"## bakhtari2008 simulated example (`deploy/scenarios/{scenario}.yaml`)", "",
           f"Fused visibility per demand instant, mean over seeds 1..{seeds}: bakhtari2008 Fig. 7 plots the sum of "
           "the sensors' visibilities (`Σ v_s`); we also show eq 6's fused visibility `v_f` of the fusion "
           "subset. Visibilities in 1/m².", "",
           "| instant | " + " | ".join(f"{s} Σ v_s" for s in systems[:3]) + " | " + " | ".join(f"{s} v_f" for s in systems) + " |",
           "|---|" + "---|" * 7]
    sums = {s: sum_of_sensor_visibilities(runs, scenario, s) for s in systems[:3]}
    fused = {s: per_demand(runs, scenario, s, "v_f") for s in systems}
    for i in range(len(fused["fast"])):
        cells = [f"{sums[s][i]:.3g}" for s in systems[:3]] + [f"{fused[s][i]:.3g}" for s in systems]
        out.append(f"| {i + 1} | " + " | ".join(cells) + " |")
    n = len(fused["fast"])
    for label, data in (("Σ v_s", sums), ("v_f", fused)):
        holds = [i + 1 for i in range(n) if data["fast"][i] >= data["slow"][i] >= data["static"][i]]
        fails = [i + 1 for i in range(n) if i + 1 not in holds]
        out.append("")
        out.append(f"- {label}: fast ≥ slow ≥ static at {len(holds)} of {n} instants"
                   + (f" (not at {', '.join(map(str, fails))})" if fails else "") + ".")
    table = load_systems(runs, scenario, systems)
    out += ["", "| system | mean v_n | min v_n | mean v_n(true) |", "|---|---|---|---|"]
    for s in systems:
        out.append(f"| {s} | {mean(r['mean_v_n'] for r in table[s]):.4f} | {mean(r['min_v_n'] for r in table[s]):.4f} | "
                   f"{mean(r['mean_v_n_true'] for r in table[s]):.4f} |")
    out += ["", "bakhtari2008 reports fused visibility higher for the dynamic systems than the static one at every "
            "instant but the sixth (where its slow system dips) and highest for the fast system throughout; "
            "the counts above say where ours agrees (our slow system does not dip at the sixth). Our geometry is our own (Fig. 3 is not to scale), so the magnitudes are not "
            "comparable; `fast-heuristic` runs naish2001a's heuristic on the same cameras for comparison.", ""]
    return out


FAULTS = [  # tag in make-results.sh, what is wrong
    ("none", "no fault"),
    ("bias-1", "1 of 4: C2 biased by (10, -10, 5) mm"),
    ("stuck-1", "1 of 4: C2 stuck from t = 1 s"),
    ("outliers-1", "1 of 4: C2 outliers (p = 0.5, σ = 20 mm)"),
    ("bias-2", "2 of 4: C2 and C3 biased apart"),
]


def fault_rows(runs: Path):
    rows = []
    for tag, what in FAULTS:
        demands = []
        for seed_dir in sorted((runs / "faults" / tag).glob("seed-*")):
            with open(seed_dir / "fast" / "demands.csv") as f:
                demands += [r for r in csv.DictReader(f) if r["e_position_information"]]
        four = [r for r in demands if r["measured"] == "4"]
        info = [float(r["e_position_information"]) * 1000 for r in demands]
        region = [float(r["e_position_optimal_region"]) * 1000 for r in demands]
        guaranteed = sum(r["or_guaranteed"] == "yes" for r in four)
        flagged = sum("C2" in r["inconsistent"].split(";") for r in four)
        rows.append(f"| {what} | {mean(info):.3f} / {max(info):.3f} | {mean(region):.3f} / {max(region):.3f} | "
                    f"{guaranteed} of {len(four)} | {flagged} of {len(four)} |")
    return rows


def fusion_section(runs: Path, seeds: int):
    scenario = "bakhtari2008-sim"
    systems = ["static", "slow", "fast"]
    out = ["## bakhtari2008 data fusion: estimation errors (Figs. 14-15) and faulty sensors", "",
           "Each camera of the fusion subset that sees the object reads its position and marker normal with noise "
           "drawn from its model's covariance; its agent turns the reading into world coordinates and the "
           "data-fusion agent fuses them by inverse-covariance fusion (naish2001a eq 6a) and by Optimal Region "
           "(bakhtari2008 eqs 16-19, intervals ±3σ, n_f the largest number below n/2). Errors are eqs 20-21, mean over "
           f"seeds 1..{seeds} per demand instant: position in mm, surface normal in degrees "
           "(OR = Optimal Region, IC = inverse covariance).", "",
           "![position errors](figures/fusion-position.png)", "", "![normal errors](figures/fusion-orientation.png)", "",
           "| instant | " + " | ".join(f"{s} e_pos OR / IC" for s in systems) + " | "
           + " | ".join(f"{s} e_orient OR / IC" for s in systems) + " |",
           "|---|" + "---|" * 6]
    cols = {}
    for s in systems:
        for q in ("position", "orientation"):
            for m in ("optimal_region", "information"):
                cols[(s, q, m)] = per_demand(runs, scenario, s, f"e_{q}_{m}")
    n = len(cols[("fast", "position", "optimal_region")])
    for i in range(n):
        cells = [f"{cols[(s, 'position', 'optimal_region')][i] * 1000:.3f} / {cols[(s, 'position', 'information')][i] * 1000:.3f}"
                 for s in systems]
        cells += [f"{math.degrees(cols[(s, 'orientation', 'optimal_region')][i]):.2f} / "
                  f"{math.degrees(cols[(s, 'orientation', 'information')][i]):.2f}" for s in systems]
        out.append(f"| {i + 1} | " + " | ".join(cells) + " |")
    table = load_systems(runs, scenario, systems)
    out += ["", "| system | mean e_pos OR [mm] | mean e_pos IC [mm] | mean e_orient OR [deg] | mean e_orient IC [deg] |",
            "|---|---|---|---|---|"]
    means = {}
    for s in systems:
        e = [r["errors"] for r in table[s]]
        means[s] = mean(x["optimal-region"]["mean_e_position"] for x in e)
        out.append(f"| {s} | {means[s] * 1000:.3f} | {mean(x['information']['mean_e_position'] for x in e) * 1000:.3f} | "
                   f"{math.degrees(mean(x['optimal-region']['mean_e_orientation'] for x in e)):.2f} | "
                   f"{math.degrees(mean(x['information']['mean_e_orientation'] for x in e)):.2f} |")
    order_holds = means["fast"] <= means["slow"] <= means["static"]
    out += ["", f"- {'holds' if order_holds else 'DOES NOT HOLD'}: the fast system has the lowest mean position "
            "error and the static one the highest (bakhtari2008: \"a considerably lower overall absolute error\" for the "
            "fast system).",
            "- bakhtari2008 measures errors of a few millimetres and degrees on real cameras; ours come from our "
            "parametric camera model (docs/models.md), so magnitudes are ours, the comparison between systems is "
            "what carries over. Where no fault is present, inverse-covariance fusion, which weighs each camera by "
            "its accuracy, is as good as Optimal Region or better; Optimal Region's worth shows under faults.", "",
            f"Faulty cameras, system `fast`, seeds 1..{seeds} (`tools/make-results.sh` appends the faults to a copy of "
            "the scenario). Errors in mm, mean / max over every fused instant; the last two columns count the "
            "instants where all four cameras were measured.", "",
            "| faults | IC e_pos mean / max | OR e_pos mean / max | OR guaranteed | C2 flagged |",
            "|---|---|---|---|---|"]
    out += fault_rows(runs)
    out += ["", "With one faulty camera of four, Optimal Region's region is where three intervals meet: the faulty "
            "camera's interval misses it, it is flagged, and the estimate stays with the sound cameras, while "
            "inverse-covariance fusion is pulled by the bias. With two of four faulty, n_f = 2 is not below n/2: "
            "no point lies in three intervals, so Optimal Region says the bound is no longer guaranteed (the "
            "\"OR guaranteed\" column) and falls back on where most intervals meet. A stuck camera is only "
            "wrong once the object has moved away from where it stuck.", ""]
    return out


def measured_per_instant(runs: Path, scenario: str, system: str):
    """Mean sensors measured per demand instant (read, less the cameras whose image held no whole
    marker), and the instants where none was, over every seed."""
    counts = []
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        with open(seed_dir / system / "demands.csv") as f:
            counts += [int(r["measured"]) - r["rejected"].count("no whole marker in its image") for r in csv.DictReader(f)]
    return mean(counts), sum(c == 0 for c in counts)


def survey_ratios(calibrate: str):
    """Per distance, the geometric mean over bearings and off-axis angles of pipeline sigma / model sigma
    (lateral, depth, normal), from argus-calibrate's survey table."""
    by_distance = {}
    for line in calibrate.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 7 or not re.fullmatch(r"[0-9.]+", cells[0]) or cells[3] == "not measured":
            continue
        pipeline = [float(v) for v in cells[3].split("/")]
        model = [float(v) for v in cells[4].split("/")]
        logs = [math.log(p / m) for p, m in zip(pipeline, model) if p > 0 and m > 0]
        if len(logs) == 3:
            by_distance.setdefault(float(cells[0]), []).append(logs)
    return {d: [math.exp(mean(col)) for col in zip(*rows)] for d, rows in sorted(by_distance.items())}


def camera_section(runs: Path, seeds: int):
    scenario = "bakhtari2008-sim"
    systems = ["static", "slow", "fast"]
    model = load_systems(runs, scenario, systems)
    images = load_systems(runs / "images", scenario, systems)
    out = ["## Cameras that see images (`measurement: image`)", "",
           "The bakhtari2008 example again, each camera's reading now measured from a rendered 640 x 480 image of the "
           "25 mm marker (blur 0.8 px, pixel noise 2 grey levels, the obstacles' shadows) by the detector and the "
           "circle's pose from its ellipse (docs/models.md, \"Cameras that see images\"), beside the same runs "
           f"reading the parametric camera model; seeds 1..{seeds}. The fusion still weighs each reading by the "
           "model's stated accuracy. Position errors in mm, normals in degrees.", "",
           "| system | e_pos OR model / images | e_pos IC model / images | e_orient OR model / images | "
           "cameras measured per instant model / images | instants with none (images) |",
           "|---|---|---|---|---|---|"]
    for s in systems:
        m = [r["errors"] for r in model[s]]
        i = [r["errors"] for r in images[s]]
        per_model, _ = measured_per_instant(runs, scenario, s)
        per_images, none = measured_per_instant(runs / "images", scenario, s)
        def pos(e, method):
            return mean(x[method]["mean_e_position"] for x in e) * 1000
        out.append(f"| {s} | {pos(m, 'optimal-region'):.3f} / {pos(i, 'optimal-region'):.3f} | "
                   f"{pos(m, 'information'):.3f} / {pos(i, 'information'):.3f} | "
                   f"{math.degrees(mean(x['optimal-region']['mean_e_orientation'] for x in m)):.2f} / "
                   f"{math.degrees(mean(x['optimal-region']['mean_e_orientation'] for x in i)):.2f} | "
                   f"{per_model:.2f} / {per_images:.2f} | {none} |")
    text = (runs / "calibrate.md").read_text()
    ratios = survey_ratios(text)
    out += ["", "Fewer cameras measure from images than from the model: a camera whose frame holds no whole marker "
            "answers that nothing was in view, where the marker is cut by the image border (the pinhole's 56 x 44 "
            "degree view is not the model's 60 degree cone) or in part behind an obstacle (the detector refuses a "
            "cut disc rather than fit it).", "",
            "### Calibration and the camera model against the pipeline", "",
            "`argus-calibrate --scenario deploy/scenarios/bakhtari2008-sim.yaml --runs 100` (below, verbatim): "
            "the scenario's first camera calibrated from 20 rendered checkerboard views, then the pipeline's "
            "root-mean-square errors over 100 noisy renders per view beside the scenario's camera model and the "
            "model refitted to the pipeline.", "",
            "Pipeline sigma over the scenario's model sigma, geometric mean over bearings and off-axis angles:", "",
            "| d [m] | lateral | depth | normal |", "|---|---|---|---|"]
    out += [f"| {d:.1f} | {r[0]:.3f} | {r[1]:.2f} | {r[2]:.2f} |" for d, r in ratios.items()]
    depth = [r[1] for r in ratios.values()]
    lateral = [r[0] for r in ratios.values()]
    normal = [r[2] for r in ratios.values()]
    grows = all(a < b for a, b in zip(depth, depth[1:]))
    out += ["", "Where the parametric model holds and where it does not (read in docs/models.md, \"Cameras that see "
            "images\"): along the line of sight the pipeline's error is "
            f"{min(depth):.1f}-{max(depth):.1f} times the model's"
            + (", and the factor grows with distance: the depth error rises faster than the model's (d/d0)^p"
               if grows else "") + "; across it the pipeline is "
            f"{1 / max(lateral):.0f}-{1 / min(lateral):.0f} times better than the model states, and in the surface "
            f"normal {1 / max(normal):.0f}-{1 / min(normal):.0f} times better on the whole (worst facing the camera, "
            "theta = 0, where the ellipse is nearly a circle). The fitted constants below follow the pipeline "
            "within the RMS log misfits they print: one variance shape f(d, theta, phi) for all three kinds is "
            "where the model falls short.", ""]
    out += [text.replace("## ", "#### "), ""]
    return out


RL_SYSTEMS = [("static", "0, 0"), ("rotate-only", "0, π/3"), ("slow", "0.1, π/3"), ("medium", "0.2, π/2")]


def rl_mean(runs: Path, scenario: str, system: str, key: str = "mean_v_n"):
    return mean(json.loads((d / system / "summary.json").read_text())[key]
                for d in sorted((runs / "rl" / scenario).glob("seed-*")))


def updates_to_effective(curve: Path, share: float = 0.95):
    """TD updates until the greedy policy first reaches `share` of the best it reaches."""
    rows = [r for r in csv.DictReader(open(curve)) if r["greedy_mean_v_n"]]
    best = max(float(r["greedy_mean_v_n"]) for r in rows)
    first = next(r for r in rows if float(r["greedy_mean_v_n"]) >= share * best)
    return int(first["episode"]), int(first["updates"]), best


def learning_section(runs: Path, seeds: int):
    out = ["## naish2004: the learned dispatcher (Figs. 3-4)", "",
           "For each system, `argus-train` learns one positioning policy shared by the four sensors (SARSA(λ), one "
           "23-10-1 network per action, η = 1, γ = 1, λ = 0.7, τ = 0.2, w1 = 0.9, w2 = 0.1, rewards of eqs 11a-11c) "
           "on 400 noisy copies (σ = 0.05 m) of the straight line, keeping the weights of its best greedy run on "
           "the expected line. As in naish2004, each system starts from the configuration naish2001b's method found "
           "for it (the noisy Table 1 chain below), and coordination is naish2001a's heuristic (k = 3). *Learned* is "
           "ours: after the learned actions the fusion subset of the first demand instant is positioned jointly "
           "from the goals they led to, each within its reach, as the heuristic positions its own "
           "(`joint_positioning`, docs/models.md \"Learned positioning\"); *naish2004's* is the paper's dispatcher, "
           "every sensor at its own action's goal, trained the same way with `--joint-positioning false`. Each "
           "policy then meets the straight line and the parabola, beside the heuristic and the agents with the same "
           f"dynamics and configuration, seeds 1..{seeds}: mean v_n per demand instant (solid: learned; dashed: "
           "heuristic; dotted: agents).", "",
           "![learned, straight line](figures/rl-straight.png)", "",
           "![learned, parabola](figures/rl-parabolic.png)", "",
           "| system | ẋ [m/s], α̇ [rad/s] | straight: learned / naish2004's / heuristic / agents "
           "| parabola: learned / naish2004's / heuristic / agents |",
           "|---|---|---|---|"]
    learned, own, heuristic = {}, {}, {}
    for system, speeds in RL_SYSTEMS:
        cells = []
        for scenario in ("naish2001-straight", "naish2001-parabolic"):
            v = [rl_mean(runs, scenario, system + suffix) for suffix in ("-rl", "-rl-own", "", "-agents")]
            learned[(system, scenario)], own[(system, scenario)], heuristic[(system, scenario)] = v[:3]
            cells.append(" / ".join(f"{x:.4f}" for x in v))
        out.append(f"| {system} | {speeds} | {cells[0]} | {cells[1]} |")
    claims = []
    for scenario, label in (("naish2001-straight", "straight line"), ("naish2001-parabolic", "parabola")):
        for name, table in (("learned", learned), ("naish2004's learned", own)):
            order = [table[(s, scenario)] for s, _ in RL_SYSTEMS]
            claims.append((f"{label}: every dynamic {name} system beats the static one",
                           all(v > order[0] for v in order[1:])))
            claims.append((f"{label}: the faster the sensors, the better ({name})", order[3] >= order[2] >= order[1]))
            ratios = [table[(s, scenario)] / heuristic[(s, scenario)] for s, _ in RL_SYSTEMS[1:]]
            claims.append((f"{label}: every dynamic {name} system reaches 0.95 of the heuristic's mean v_n at the "
                           f"same dynamics (lowest ratio {min(ratios):.3f})", min(ratios) >= 0.95))
    out += ["", "naish2004's findings on ours, and the issue's bar:", ""]
    out += [f"- {'holds' if ok else 'DOES NOT HOLD'}: {t}" for t, ok in claims]
    out += ["", "Learning effort (ours): TD updates (decisions of all four sensors) until the greedy policy first "
            "reaches 95 % of the best it reaches on the expected line; naish2004 reports 80 to 1600 updates before "
            "an effective strategy.", "", "| system | episodes | TD updates | best greedy mean v_n |",
            "|---|---|---|---|"]
    for system, _ in RL_SYSTEMS:
        episode, updates, best = updates_to_effective(runs / "rl" / f"{system}-curve.csv")
        out.append(f"| {system} | {episode} | {updates} | {best:.4f} |")
    out += ["", "Why naish2004's dispatcher falls short of the heuristic here: its sensors choose left, stop or right "
            "each on its own, and eq 15 sends a sensor in reach straight to the demand point's x, where the "
            "heuristic positions the fusion subset jointly (range variance lies along the line of sight, so sensors "
            "that look from different directions fuse better than each at its own best pose). Once the subset is "
            "positioned jointly after the actions, the learned part is what naish2004 meant it for: where the "
            "sensors wait for the demands ahead. The static learned systems equal the static heuristic one: "
            "sensors that cannot move have nothing to learn, only the coordination acts. naish2004's Fig. 3 shows "
            "near-perfect v_n for its fastest system; ours reaches the mean v_n above.", ""]
    return out


def load_systems(runs: Path, scenario: str, systems):
    table = {}
    for seed_dir in sorted((runs / scenario).glob("seed-*")):
        for name in systems:
            table.setdefault(name, []).append(json.loads((seed_dir / name / "summary.json").read_text()))
    return table


def initial_configuration(runs: Path):
    opt = runs / "optimized"
    out = ["## naish2001b: optimised initial configurations", "",
           "`argus-optimize` (Flexible Tolerance Method, 8 parameters: each sensor's rail position and pan angle, "
           "seed 1, at most 3000 simulations) maximises v_c (eq 10) of each system on the straight line; the "
           "configuration found is then run by argus-sim. naish2001b's Table 1 beside ours (its v_n column matched "
           "against our min v_n, see above).", "",
           "| system | ẋ, α̇ | v_c given config. | v_c optimised | min v_n | mean v_n | naish2001b v_c | naish2001b v_n | rail positions (m) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name, speeds, paper in SYSTEMS[:5]:
        line = (opt / f"{name}.txt").read_text()
        found, given = re.search(r"v_c ([0-9.]+) \(given configuration ([0-9.]+)\)", line).groups()
        summary = json.loads((opt / f"run-{name}" / name / "summary.json").read_text())
        positions = positions_of(opt / f"{name}.yaml", name)
        out.append(f"| {name} | {speeds} | {float(given):.4f} | {float(found):.4f} | {summary['min_v_n']:.4f} | "
                   f"{summary['mean_v_n']:.4f} | {paper[0]:.5f} | {paper[1]:.5f} | {positions} |")
    out += table1_like_for_like(opt)
    out += ["", "Configurations found, at the first demand instant (drawn by `argus-report --at 0`):", ""]
    out += [f"![{n}](figures/initial-{n}.png)" for n in ("medium", "slow", "rotate-only", "static")]
    out += ["", "Rail positions are S1, S2 (bottom rail) and S3, S4 (top rail). naish2001b sees slower sensors spread "
            "wider over the workspace; in ours the spread is not that clear-cut (each search runs FTM from the "
            "shipped configuration, its mirror image and the configurations found for the faster systems, and FTM "
            "finds local optima). Optimisation lifts every dynamic system well above "
            "the shared hand-made configuration; Table 1's ordering of the rows is checked above.", "",
            "### The optimizer on standard problems", "",
            "`argus-ftm-compare`: the Flexible Tolerance Method beside a penalty Nelder-Mead (f + weight T², "
            "twice FTM's iterations) on problems with known optima from Himmelblau (1972). FTM ends feasible to "
            "1e-7; the penalty method trades feasibility against f through its weight.", ""]
    out += (runs / "ftm.md").read_text().rstrip().splitlines()
    out += ["",
            "### Several trajectories (naish2001b eq 9, Figs. 4-5)", "",
            "The slow system (0.1 m/s, π/3 rad/s) optimised for the straight line and the parabola with "
            "probabilities (P1, P2), each configuration then run on both trajectories. One cell meets both "
            "paths, so the straight line's tracker (constant velocity) predicts the parabola too, in the search "
            "(argus-optimize --trajectory replaces the path only) and in these runs; the parabola's own scenario, "
            "with its constant-acceleration tracker, scores higher elsewhere in this file:", "",
            "| P1, P2 | objective Σ P_j (v_c)_j | straight: v_c, mean v_n | parabola: v_c, mean v_n |", "|---|---|---|---|"]
    runs_on = {}
    for p1, p2 in (("1.0", "0.0"), ("0.9", "0.1"), ("0.5", "0.5"), ("0.0", "1.0")):
        tag = f"p{p1}-{p2}"
        found = re.search(r"v_c ([0-9.]+)", (opt / f"{tag}.txt").read_text()).group(1)
        a = json.loads((opt / f"{tag}-straight" / "slow" / "summary.json").read_text())
        b = json.loads((opt / f"{tag}-parabolic" / "slow" / "summary.json").read_text())
        runs_on[tag] = (a["v_c"], b["v_c"])
        out.append(f"| {p1}, {p2} | {float(found):.4f} | {a['v_c']:.4f}, {a['mean_v_n']:.4f} | {b['v_c']:.4f}, {b['mean_v_n']:.4f} |")
    straight_only, mix, parabola_only = runs_on["p1.0-0.0"], runs_on["p0.9-0.1"], runs_on["p0.0-1.0"]
    claims = [
        ("the straight-line configuration does best on the straight line",
         straight_only[0] >= max(v[0] for v in runs_on.values()) - 1e-9),
        ("the parabola configuration does best on the parabola",
         parabola_only[1] >= max(v[1] for v in runs_on.values()) - 1e-9),
        ("P2 = 0.1 improves the parabola over P2 = 0", mix[1] > straight_only[1]),
        ("P2 = 0.1 costs the straight line little (within 10 % of P2 = 0)", mix[0] >= 0.9 * straight_only[0]),
    ]
    out += ["", "naish2001b finds that a configuration optimised for one trajectory does best on it and worst on the "
            "other, that equal probabilities serve both adequately, and that P2 = 0.1 already improves the parabola "
            "markedly at little cost on the straight line. On ours (v_c):", ""]
    out += [f"- {'holds' if ok else 'DOES NOT HOLD'}: {text}" for text, ok in claims]
    out += ["", "Every search starts from the given configuration, its mirror image and every configuration found "
            "before it, and then every search runs a second time from all four first results "
            "(`tools/make-results.sh`): FTM finds local optima, and a configuration found for one mix can beat "
            f"the one found for another on that other's objective. The gain from P2 = 0.1 on the parabola is "
            f"{mix[1] - straight_only[1]:+.4f} in v_c here, smaller than naish2001b's \"markedly\". Differences from "
            "Table 1: our simulations include the overhead camera's noise (naish2001b used the expected trajectory; "
            "the noise-free rows above show what that accounts for), and our geometry, sensor placement limits and "
            "visibility model details are our own (docs/models.md).", ""]
    return out


def optimized_v_c(text_file: Path):
    return float(re.search(r"v_c ([0-9.]+)", text_file.read_text()).group(1))


def chosen_configuration(opt: Path, name: str, free: float):
    """The noise-free search that also chose fixed carriages: (v_c, fixed carriages, run directory),
    or None when it did not run. Rotate-only and static have no carriage to fix, so their search with
    every carriage free is it. Either search's configuration is a valid choice (fixing none is one),
    so the better of the two counts."""
    if name in ("rotate-only", "static"):
        return free, "–", opt / f"noise-free-run-{name}"
    text_file = opt / f"noise-free-choose-{name}.txt"
    if not text_file.exists():
        return None
    text = text_file.read_text()
    found = re.search(r"v_c ([0-9.]+)", text)
    fixed = re.search(r"fixed carriages: (.+)", text)
    run = opt / f"noise-free-choose-run-{name}"
    if not (found and fixed and (run / name / "summary.json").exists()):
        return None
    if float(found.group(1)) < free:
        return free, "none (every carriage free did better)", opt / f"noise-free-run-{name}"
    return float(found.group(1)), fixed.group(1).strip(), run


PAPER_ORDER = ["fast", "medium", "slow", "rotate-only", "static"]


def ordering_holds(values):
    """naish2001b's ordering, strictly: a tie is no ordering."""
    return all(values[a] > values[b] for a, b in zip(PAPER_ORDER, PAPER_ORDER[1:]))


def ordering_line(label: str, values):
    ranked = sorted(PAPER_ORDER, key=lambda n: -values[n])
    return (f"- {'holds' if ordering_holds(values) else 'DOES NOT HOLD'} ({label}): naish2001b's ordering of the "
            f"five rows, fast > medium > slow > rotate-only > static (ours: {' > '.join(ranked)})")


def table1_like_for_like(opt: Path):
    """Table 1 on the expected (noise-free) trajectory beside the noisy one, and the paper's ordering."""
    passes_file = opt / "noise-free-passes.txt"
    count, _, how = (passes_file.read_text().strip() if passes_file.exists() else "? limit").partition(" ")
    passes = (f"{count} passes in all here, the last changing none" if how == "converged"
              else f"stopped at the limit of {count} passes, the last still changing a v_c")
    out = ["", "### Table 1 like for like: the expected trajectory", "",
           "naish2001b optimised and evaluated on the expected trajectory. The same chain of searches on a copy of the "
           "straight line with `overhead.noise_free: true` (the frames carry the true positions; each search also "
           "starts from the noisy chain's results), then passes in which every system searches again from every "
           f"system's latest result until a pass changes no v_c ({passes}), beside the noisy runs "
           "above. *Every carriage free* is naish2001b's search, over the poses alone; *fixed carriages chosen* also "
           "chooses which carriages stay where they start (`argus-optimize --choose-fixed-carriages`, "
           "docs/models.md, \"Fixed carriages\"), from every first-pass and final result, and counts the better of "
           "the two searches; min v_n and the last two columns are its:", "",
           "| system | v_c optimised, noisy | v_c noise-free, every carriage free | v_c noise-free, fixed carriages "
           "chosen | fixed carriages | min v_n, noise-free | naish2001b v_c | ours / naish2001b (noise-free) |",
           "|---|---|---|---|---|---|---|---|"]
    noisy, free, chosen, min_v_n = {}, {}, {}, {}
    for name, _, paper in SYSTEMS[:5]:
        noisy[name] = optimized_v_c(opt / f"{name}.txt")
        free[name] = optimized_v_c(opt / f"noise-free-{name}.txt")
        choice = chosen_configuration(opt, name, free[name])
        if choice is None:
            out.append(f"| {name} | {noisy[name]:.4f} | {free[name]:.4f} | not run | – | – | {paper[0]:.5f} | – |")
            continue
        chosen[name], fixed, run = choice
        min_v_n[name] = json.loads((run / name / "summary.json").read_text())["min_v_n"]
        out.append(f"| {name} | {noisy[name]:.4f} | {free[name]:.4f} | {chosen[name]:.4f} | {fixed} | "
                   f"{min_v_n[name]:.4f} | {paper[0]:.5f} | {chosen[name] / paper[0]:.2f} |")
    orderings = [("noisy", noisy), ("noise-free, every carriage free", free)]
    if len(chosen) == len(PAPER_ORDER):
        orderings.append(("noise-free, fixed carriages chosen", chosen))
    for label, values in orderings:
        out += ["", ordering_line(label, values)]
    out += ["", slow_against_rotate_only(opt, noisy, free, chosen)]
    if len(chosen) == len(PAPER_ORDER):
        out += ["", where_table1_differs(chosen, min_v_n)]
    return out


def demand_v_n(demands: Path):
    return [float(r["v_n"]) for r in csv.DictReader(open(demands))]


def slow_against_rotate_only(opt: Path, noisy, free, chosen):
    """Why the slow system scores below rotate-only from rotate-only's own configuration, and what
    choosing fixed carriages does about it."""
    slow = demand_v_n(opt / "noise-free-run-slow-on-rotate-only" / "slow" / "demands.csv")
    still = demand_v_n(opt / "noise-free-run-rotate-only" / "rotate-only" / "demands.csv")
    ahead = sum(a > b for a, b in zip(slow, still))
    worst = min(range(len(slow)), key=lambda j: slow[j])
    text = ("What greedy positioning does to a slow system: from rotate-only's configuration, every carriage free, "
            "the slow system's mean v_n is "
            f"{mean(slow):.3f} against rotate-only's {mean(still):.3f}, ahead at {ahead} of {len(slow)} demand "
            f"instants, but its min v_n is {slow[worst]:.3f} (demand instant {worst}) against rotate-only's "
            f"{min(still):.3f}, and v_c weighs the min (eq 10, w1 = 0.8). naish2001a's positioning sends each sensor "
            "to its best-achievable pose for the next demand instant only, so a slow sensor leaves an aim that would "
            "have served the instants after for a better pose now, and cannot come back in time; a rotate-only "
            "sensor cannot leave. A positioning that weighs the later instants of the 3-instant horizon did not "
            "help, because the loss comes from instants beyond the horizon (docs/models.md, \"Fixed carriages\"). "
            "A slow sensor can do whatever a rotate-only one can, and fixing every carriage of the slow system is "
            "the rotate-only system (the same pan speed), so the search that also chooses fixed carriages starts "
            "each start from the better of the two: from any configuration it ends at least at rotate-only's v_c "
            "there. Whether slow ranks above rotate-only in the table turns on the configurations the searches "
            "find.")
    if "slow" in chosen:
        verdict = "above" if chosen["slow"] > chosen["rotate-only"] else "not above"
        text += (f" Every carriage free, slow ends at {free['slow']:.4f}; with the choice, at {chosen['slow']:.4f}, "
                 f"{verdict} rotate-only's {chosen['rotate-only']:.4f}.")
    return (text + " With exact predictions aiming alone is worth most of the visibility, which is why rotate-only "
            f"gains most from the expected trajectory ({noisy['rotate-only']:.2f} to {free['rotate-only']:.2f} in "
            "v_c here).")


def where_table1_differs(chosen, min_v_n):
    """Where the rows' numbers differ from naish2001b's, and what we can say about why."""
    paper = {name: values for name, _, values in SYSTEMS[:5]}
    ratio = {name: chosen[name] / paper[name][0] for name in PAPER_ORDER}
    parts = [f"{name} {ratio[name]:.2f}" for name in PAPER_ORDER]
    text = f"Where the numbers differ from Table 1 (noise-free v_c, ours / naish2001b): {', '.join(parts)}."
    if min_v_n["medium"] < paper["medium"][1]:
        text += f" Medium's min v_n is {min_v_n['medium']:.4f} against naish2001b's {paper['medium'][1]:.5f}."
    above = [name for name in PAPER_ORDER if ratio[name] > 1.005]
    if above:
        text += (f" Above naish2001b's: {', '.join(above)}; why its searches ended lower we cannot tell without its "
                 "configurations.")
    if min_v_n["static"] < paper["static"][1]:
        w1, w2 = 0.8, 0.0888889  # the shipped scenarios' weights (docs/models.md)
        first = (chosen["static"] - w1 * min_v_n["static"]) / w2
        text += (f" Static's v_c is mostly its first instant's: w1 min v_n + w2 (v_n)_1 = 0.8 · {min_v_n['static']:.4f}"
                 f" + 0.0889 · {first:.3f}. With nothing moving, one set of lines of sight meets the whole path, and "
                 f"the configuration found sees its worst instant at {min_v_n['static']:.4f} against naish2001b's "
                 f"{paper['static'][1]:.5f}, in our rails, field of view and sensor model (docs/models.md, "
                 "\"Geometry of the shipped naish2001a/naish2001b scenarios\").")
    return (text + " naish2001b gives neither its rails' geometry nor its configurations, so the rows below fast "
            "compare in their order, not digit by digit.")


def positions_of(scenario: Path, system: str):
    text = scenario.read_text()
    block = text[text.index(f"- name: {system}\n"):]
    values = re.findall(r"position: ([-0-9.e]+)", block)[:4]
    return ", ".join(f"{float(v):.2f}" for v in values)


def gap_section(runs: Path):
    text = (runs / "gap.txt").read_text().rstrip()
    at_size = (runs / "gap-at-size.txt").read_text().rstrip()
    return ["## How close the agents come to the optimum", "",
            "`argus-oracle-gap exhaustive --instances 200 --seed 1`: bakhtari2008's own agents and judge (IDDFS) on "
            "random small instances (proximity sensors on random edges, random dynamics, start poses, static "
            "obstacles and straight-line horizons; rules at least one and at most n − 1 sensors per instant) "
            "against an exhaustive oracle over every service combination and discretised pose. The agents "
            "search with the oracle's discretisation (6 rail positions per feasible region, no refinement, "
            "no pruning); the judge runs without a time limit. Ratio: the judge's total visibility Σ_j v_j over "
            "the exhaustive optimum; 'rules met': instances where the judge's decision satisfies the rules.",
            "", "```", text, "```", "",
            "Where the judge falls short it is for two reasons the paper accepts: each agent positions greedily, "
            "instant after instant (the oracle may take a worse pose now for a much better one later), and the "
            "judge stops at the first depth that satisfies the rules rather than searching deeper ranks for a "
            "higher total.", "",
            "### The judge at size", "",
            "`argus-oracle-gap at-size --sizes 8,16,32,64 --instances 20 --budget-ms 20` (and `--instants 8` for "
            "the last rows): random cells of n sensors on random stretches of the four edges, m demand "
            "instants, rules at least one and at most 3 per instant, every sensor agent's proposals as the "
            "agents make them. The judge (branch and bound, fused objective) and bakhtari2008's IDDFS each get a "
            "20 ms wall-clock budget; the optimum is the same branch and bound run to its end (`exact "
            "proved`: it ended), which the unit tests check against brute force on small cases. Ratios are "
            "of the fused objective Σ a_i v_f(instant i).", "", at_size, "",
            "The IDDFS rows show why the paper's judge breaks at size: its depth-2 search alone has 2^n "
            "combinations, so it runs out of time and hands over to our choice under its own sum objective "
            "(which keeps the rules but not the geometry).", ""]


DISCUSSION = """## Beside the papers

What the papers state, and what we see:

- naish2001a Fig. 10 (straight line): dynamic systems outperform the static one; the fast systems
  (2.5 m/s, 2π rad/s and 0.2 m/s, π/2 rad/s) are "practically the same" and sit on the best-achievable
  curve; limited dynamics (0.1 m/s, π/3 rad/s) "may significantly improve" effectiveness. We see the
  same ordering. Our medium system (0.2 m/s) is further below the fastest than the paper's: its
  initial configuration is the same hand-chosen one for every system, where the paper optimized one
  per system (naish2001b's FTM, our issue 7), and it must reach a new fusion geometry every 0.6 s.
- naish2001a Fig. 12 (parabola, configured for the straight line): "the faster dynamic system performs
  almost perfectly, the slower fares somewhat worse, and all dynamic systems outperform the static
  system", with a drop at the first demand instant for slow systems that start in the wrong place.
  We see the same, and the drop shows in min v_n of the slow systems.
- naish2001a Fig. 13: dispatching systems with at least rotational capability beat the
  non-dispatching "all the sensors, all the time" baseline; for static sensors the advantage "is not
  apparent". Our static dispatching system and the non-dispatching one are within a few per cent
  of each other, the baseline slightly ahead, as in the paper.
- naish2001b Table 1 reports v_c and v_n for optimized initial configurations and a noise-free,
  known trajectory. The first tables here come from one hand-chosen configuration shared by all
  systems and a noisy overhead camera, so they are lower for the slow systems and not comparable
  digit by digit; "naish2001b: optimised initial configurations" compares like for like (each
  system optimised, on the noisy and on the expected trajectory). Table 1's ratio v_c / v_n = 0.8889 in four rows is where our default weights come from
  (w1 = 0.8, w2 = 0.0889; docs/models.md). Table 1's v_n column matches our *min* v_n reading
  (v_c = (w1 + w2) v_n when the first demand is the worst-seen one).
- v_n(true) is far below v_n for every system: with d = 50 a bearing error of 0.02 rad multiplies the
  bearing variance by 250, so an overhead camera with σ = 2 cm leaves the sensors pointing past the
  object. The papers report visibility of the predicted demand points only; we show both.
"""

if __name__ == "__main__":
    main()
