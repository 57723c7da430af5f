#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, runs the default scenario
# (every system of deploy/scenarios/naish2001-straight.yaml) and prints each system's
# visibility. Usage: tools/main.sh [OUT_DIR]   (default: runs/main)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/runs/main}
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
scenario=$root/deploy/scenarios/naish2001-straight.yaml
echo
echo "Running $scenario"
"$root/build/tools/argus-sim" --scenario "$scenario" --out "$out" --log-level warn
echo
echo "Results: $out/<system>/{demands.csv,sensors.csv,summary.json}"
