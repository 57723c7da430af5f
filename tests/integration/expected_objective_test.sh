#!/usr/bin/env bash
# dispatch.objective: expected over DDS: the coordinator's pose requests carry each point's
# spread and the sensor agents position for it; the lockstep multi-process run and argus-sim
# still write identical files (a copy of the straight line with the objective set).
# Usage: expected_objective_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR
set -euo pipefail
launch=$1 sim=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bash "$(dirname "$0")/edited_equivalence_test.sh" "$launch" "$sim" "$source" naish2001-straight \
  's/^dispatch:/dispatch:\n  objective: expected/' "objective: expected" "$work/scenarios" medium slow-agents
