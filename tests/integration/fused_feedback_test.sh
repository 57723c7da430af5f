#!/usr/bin/env bash
# tracker.feedback over DDS. `fused`: the data-fusion agent's estimate carries the sensors' fix,
# the world hands it to the tracker agent with the tick that serviced its instant. `continuous`:
# that, and every tick with a frame carries the sightings of the sensors that see the object. The
# lockstep multi-process run and argus-sim write identical files (a copy of the parabola with the
# option set, heuristic and seed 002's agents). First, argus-sim shows that the option changes
# the run against the one before it (none, or fused for continuous), so that a cluster which
# dropped what the option adds could not pass.
# Usage: fused_feedback_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR [fused|continuous]
set -euo pipefail
launch=$1 sim=$2 source=$3 mode=${4:-fused}
case "$mode" in
  fused) before='' ;;
  continuous) before='s/^tracker:/tracker:\n  feedback: fused/' ;;
  *) echo "usage: $0 ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR [fused|continuous]" >&2; exit 2 ;;
esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
edit="s/^tracker:/tracker:\n  feedback: $mode/"
mkdir -p "$work/plain"
ln -s "$source/deploy/policies" "$work/policies"  # the scenario's relative policy paths
sed "$before" "$source/deploy/scenarios/naish2001-parabolic.yaml" > "$work/plain/before.yaml"
sed "$edit" "$source/deploy/scenarios/naish2001-parabolic.yaml" > "$work/plain/feedback.yaml"
for system in medium slow-agents; do
  "$sim" --scenario "$work/plain/before.yaml" --system "$system" --out "$work/without" --seed 1 > /dev/null
  "$sim" --scenario "$work/plain/feedback.yaml" --system "$system" --out "$work/with" --seed 1 > /dev/null
  if cmp -s "$work/without/$system/demands.csv" "$work/with/$system/demands.csv"; then
    echo "FAIL: $system: feedback: $mode changed nothing in argus-sim's demands.csv"
    exit 1
  fi
done
bash "$(dirname "$0")/edited_equivalence_test.sh" "$launch" "$sim" "$source" naish2001-parabolic \
  "$edit" "feedback: $mode" "$work/scenarios" medium slow-agents
