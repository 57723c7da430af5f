#!/usr/bin/env bash
# tracker.feedback: fused over DDS: the data-fusion agent's estimate carries the sensors' fix, the
# world hands it to the tracker agent with the tick that serviced its instant, and the lockstep
# multi-process run and argus-sim write identical files (a copy of the parabola with the option
# set, heuristic and seed 002's agents). First, argus-sim shows that the fix changes the run, so
# that a cluster which dropped it could not pass.
# Usage: fused_feedback_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR
set -euo pipefail
launch=$1 sim=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
edit='s/^tracker:/tracker:\n  feedback: fused/'
mkdir -p "$work/plain"
ln -s "$source/deploy/policies" "$work/policies"  # the scenario's relative policy paths
sed "$edit" "$source/deploy/scenarios/naish2001-parabolic.yaml" > "$work/plain/feedback.yaml"
for system in medium slow-agents; do
  "$sim" --scenario "$source/deploy/scenarios/naish2001-parabolic.yaml" --system "$system" --out "$work/without" --seed 1 > /dev/null
  "$sim" --scenario "$work/plain/feedback.yaml" --system "$system" --out "$work/with" --seed 1 > /dev/null
  if cmp -s "$work/without/$system/demands.csv" "$work/with/$system/demands.csv"; then
    echo "FAIL: $system: the fix fed back changed nothing in argus-sim's demands.csv"
    exit 1
  fi
done
bash "$(dirname "$0")/edited_equivalence_test.sh" "$launch" "$sim" "$source" naish2001-parabolic \
  "$edit" "feedback: fused" "$work/scenarios" medium slow-agents
