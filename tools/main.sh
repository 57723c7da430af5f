#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, runs the default scenario
# (every system of deploy/scenarios/naish2001-straight.yaml) as the multi-process cluster on
# loopback (argus-launch: argus-world, argus-tracker and argus-coordinator per system, over
# DDS), writes its report (argus-report: charts, workspace snapshots, animations in
# OUT_DIR/report.html) and ends with where the report is and each system's mean and min v_n.
# Usage: tools/main.sh [OUT_DIR] (default: runs/main). ARGUS_DOMAIN picks the DDS domain (7).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/runs/main}
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
scenario=$root/deploy/scenarios/naish2001-straight.yaml
echo
echo "Running $scenario as a local DDS cluster"
"$root/build/tools/argus-launch" --scenario "$scenario" --out "$out" --domain "${ARGUS_DOMAIN:-7}" \
  --profile "$root/deploy/dds/loopback.xml" --log-level warn
echo
echo "Results: $out/<system>/{demands.csv,sensors.csv,summary.json}"
echo
"$root/build/tools/argus-report" "$out" --log-level warn
