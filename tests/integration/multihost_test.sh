#!/usr/bin/env bash
# The cluster across three network namespaces over UDP gives the same result files as the
# single-process run. Skips (status 77) where namespaces cannot be made (not root, no ip).
# Usage: multihost_test.sh SOURCE_DIR AGENTS_DIR ARGUS_SIM
set -euo pipefail
src=$1 agents=$(cd "$2" && pwd) sim=$3
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip > /dev/null || ! ip netns add "argus-probe-$$" 2> /dev/null; then
  echo "SKIP: network namespaces cannot be made here (needs root and iproute2)"
  exit 77
fi
ip netns del "argus-probe-$$"
claim_domain
work=$(mktemp -d)
cleanup() { stop_groups; rm -rf "$work"; }
trap cleanup EXIT
scenario=$src/deploy/scenarios/naish2001-straight.yaml
for system in slow fast-agents; do
  in_group timeout 300 "$src/deploy/multihost/netns-cluster.sh" "$scenario" "$system" "$work/multi" 4 "$domain" "$agents"
done
"$sim" --scenario "$scenario" --out "$work/single" --seed 4 --system slow --system fast-agents --log-level warn > /dev/null
for system in slow fast-agents; do
  for file in demands.csv sensors.csv summary.json; do
    cmp "$work/single/$system/$file" "$work/multi/$system/$file" || { echo "FAIL: $system/$file differs"; exit 1; }
  done
done
# With the links cut the agents never find each other: the run above went over the links.
if in_group env ARGUS_NETNS_CUT=1 ARGUS_NETNS_TIMEOUT=3 timeout 120 "$src/deploy/multihost/netns-cluster.sh" "$scenario" slow \
    "$work/cut" 4 "$domain" "$agents" 2> "$work/cut.err"; then
  echo "FAIL: the agents met with their links cut"; exit 1
fi
grep -q "timed out" "$work/cut.err" || { echo "FAIL: cut run did not time out: $(cat "$work/cut.err")"; exit 1; }
echo "multi-host over UDP: identical to the single-process run; cutting the links stops it"
