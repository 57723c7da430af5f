#!/usr/bin/env bash
# dispatch.objective: expected over DDS: the coordinator's pose requests carry each point's
# spread and the sensor agents position for it; the lockstep multi-process run and argus-sim
# still write identical files (a copy of the straight line with the objective set).
# Usage: expected_objective_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR DOMAIN
set -euo pipefail
launch=$1 sim=$2 source=$3 domain=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scenarios"
ln -s "$source/deploy/policies" "$work/policies"  # the scenario's relative policy paths
sed 's/^dispatch:/dispatch:\n  objective: expected/' "$source/deploy/scenarios/naish2001-straight.yaml" \
  > "$work/scenarios/expected.yaml"
grep -q "objective: expected" "$work/scenarios/expected.yaml" || { echo "FAIL: the objective was not set"; exit 1; }
for system in medium slow-agents; do
  bash "$(dirname "$0")/launch_equivalence_test.sh" "$launch" "$sim" "$work/scenarios/expected.yaml" "$domain" "$system"
done
