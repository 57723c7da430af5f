#!/usr/bin/env bash
# A lockstep multi-process run (argus-launch: world, tracker and coordinator as separate
# processes over DDS on loopback) and a single-process run (argus-sim) of the same scenario
# and seed write identical result files, for every system of the scenario.
# Usage: launch_equivalence_test.sh ARGUS_LAUNCH ARGUS_SIM SCENARIO DOMAIN
set -euo pipefail
launch=$1 sim=$2 scenario=$3 domain=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timeout 600 "$launch" --scenario "$scenario" --out "$work/multi" --seed 5 --domain "$domain" --timeout 30 --log-level warn > /dev/null
"$sim" --scenario "$scenario" --out "$work/single" --seed 5 --log-level warn > /dev/null
systems=0
for dir in "$work/single"/*/; do
  system=$(basename "$dir")
  for file in demands.csv sensors.csv summary.json; do
    cmp "$work/single/$system/$file" "$work/multi/$system/$file" || { echo "FAIL: $system/$file differs"; exit 1; }
  done
  systems=$((systems + 1))
done
[ "$systems" -gt 0 ] || { echo "FAIL: no system ran"; exit 1; }
echo "$(basename "$scenario"): $systems systems identical in lockstep multi-process and single-process runs"
