#!/usr/bin/env bash
# A lockstep multi-process run (argus-launch: world, tracker and coordinator as separate
# processes over DDS on loopback) and a single-process run (argus-sim) of the same scenario
# and seed write identical result files, for every system of the scenario, or for SYSTEM only.
# With EXPECTED, the agents' debug log must also match that extended regex (to show that a
# path of the protocol was taken).
# Usage: launch_equivalence_test.sh ARGUS_LAUNCH ARGUS_SIM SCENARIO [SYSTEM [EXPECTED]]
set -euo pipefail
launch=$1 sim=$2 scenario=$3 system=${4:-} expected=${5:-}
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
claim_domain
work=$(mktemp -d)
cleanup() { stop_groups; rm -rf "$work"; }
trap cleanup EXIT
only=()
[ -n "$system" ] && only=(--system "$system")
level=warn
[ -n "$expected" ] && level=debug
in_group timeout 600 "$launch" --scenario "$scenario" --out "$work/multi" --seed 5 --domain "$domain" --timeout 30 --log-level "$level" \
  "${only[@]}" > /dev/null 2> "$work/launch.err" || { tail -5 "$work/launch.err"; exit 1; }
if [ -n "$expected" ]; then
  grep -Eq "$expected" "$work/launch.err" || { echo "FAIL: no log line matches '$expected'"; exit 1; }
fi
"$sim" --scenario "$scenario" --out "$work/single" --seed 5 --log-level warn "${only[@]}" > /dev/null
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
