#!/usr/bin/env bash
# tracker.replan_rule: every-prediction over DDS: the coordinator (heuristic and learned) and seed
# 002's judge re-aim the sensors at every newer forecast, pose requests at every frame; the lockstep
# multi-process run and argus-sim still write identical files (a copy of the parabola with the
# rule set).
# Usage: every_prediction_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR
set -euo pipefail
launch=$1 sim=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bash "$(dirname "$0")/edited_equivalence_test.sh" "$launch" "$sim" "$source" naish2001-parabolic \
  's/^tracker:/tracker:\n  replan_rule: every-prediction/' "replan_rule: every-prediction" "$work/scenarios" medium medium-rl slow-agents
