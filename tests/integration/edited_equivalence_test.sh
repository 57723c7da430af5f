#!/usr/bin/env bash
# A shipped scenario with one sed edit (a key the shipped file does not set), run in lockstep
# multi-process and by argus-sim for each SYSTEM: identical files (launch_equivalence_test.sh).
# The edited copy is written to WORK/edited.yaml; the edit must leave CHECK (a fixed string) in it.
# Usage: edited_equivalence_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR SCENARIO SED_EDIT CHECK WORK SYSTEM...
set -euo pipefail
launch=$1 sim=$2 source=$3 scenario=$4 edit=$5 check=$6 work=$7
shift 7
mkdir -p "$work"
[ -e "$work/../policies" ] || ln -s "$source/deploy/policies" "$work/../policies"  # relative policy paths
sed "$edit" "$source/deploy/scenarios/$scenario.yaml" > "$work/edited.yaml"
grep -qF "$check" "$work/edited.yaml" || { echo "FAIL: the edit did not set '$check'"; exit 1; }
for system in "$@"; do
  bash "$(dirname "$0")/launch_equivalence_test.sh" "$launch" "$sim" "$work/edited.yaml" "$system"
done
