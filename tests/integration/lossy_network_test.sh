#!/usr/bin/env bash
# Lockstep across three network namespaces survives a network that loses peers: the result
# files equal the single-process run's after
#   1. an 8 s outage of the sensors' host mid-run, longer than udp-only.xml's 5 s lease: the
#      peers on both sides drop each other, find each other again, and the round topics'
#      writers resend what was in flight (Durability::kRecentHistory); the logs must show a
#      peer lost and found again;
#   2. the same outage in real time, in a run of 40 demand instants (24 s): the run goes on
#      without the sensors (those instants count as decided with no sensor, or missed), every
#      agent finishes, and the instants after the sensors are found again are served;
#   3. 50 % of the frames between hosts dropped for the whole run (nftables on the bridge),
#      with deploy/dds/lossy-udp.xml (a 30 s lease announced twice a second: with udp-only.xml's
#      5 s lease the peers are dropped faster than they match and the run never starts). Start-up
#      at 50 % loss took 53 s alone and once more than 120 s with the whole suite beside it: the
#      agents wait up to 300 s for a peer here.
# Skips (status 77) where namespaces or nftables are not available (needs root, iproute2, nft).
# Usage: lossy_network_test.sh SOURCE_DIR AGENTS_DIR ARGUS_SIM ARGUS_LAUNCH
set -euo pipefail
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
src=$1 agents=$(cd "$2" && pwd) sim=$3 launch=$4
if [ "$(id -u)" -ne 0 ] || ! command -v ip > /dev/null || ! command -v nft > /dev/null ||
   ! ip netns add "argus-probe-$$" 2> /dev/null; then
  echo "SKIP: network namespaces or nftables are not available here (needs root, iproute2 and nftables)"
  exit 77
fi
ip netns del "argus-probe-$$"
claim_domain
work=$(mktemp -d)
cleanup() { stop_groups; rm -rf "$work"; }
trap cleanup EXIT
scenario=$src/deploy/scenarios/naish2001-straight.yaml
system=slow-agents seed=4
"$sim" --scenario "$scenario" --out "$work/single" --seed "$seed" --system "$system" --log-level warn > /dev/null

# Runs SCENARIO's cluster across the namespaces with the environment given (netns-cluster.sh's
# ARGUS_NETNS_* settings); its agents' logs in DIR/logs; its files must equal argus-sim's in
# SINGLE. Fails naming the agents' errors.
run_case() {
  local dir=$1 scenario=$2 single=$3
  shift 3
  in_group env "$@" ARGUS_NETNS_LOGS="$dir/logs" ARGUS_NETNS_LOG_LEVEL=info ARGUS_LAUNCH="$launch" \
    timeout 500 "$src/deploy/multihost/netns-cluster.sh" "$scenario" "$system" "$dir/multi" "$seed" "$domain" "$agents" \
    > "$dir.out" 2>&1 || fail "$dir: $(tail -3 "$dir.out"; grep -h error "$dir"/logs/*.log | head -5)"
  for file in demands.csv sensors.csv summary.json; do
    cmp "$single/$system/$file" "$dir/multi/$system/$file" || fail "$dir: $system/$file differs from argus-sim's"
  done
}

began=$(date +%s)
# 40 demand instants: a warm lockstep run of the straight line's 9 once ended before the cut
# (the cutter starts once every agent is ready), and no lease could expire.
long_scenario naish2001-lockstep-outage "$src" "$work/outage.yaml" 40
"$sim" --scenario "$work/outage.yaml" --out "$work/outage-single" --seed "$seed" --system "$system" --log-level warn > /dev/null
run_case "$work/outage" "$work/outage.yaml" "$work/outage-single" ARGUS_NETNS_OUTAGE=8 ARGUS_NETNS_TIMEOUT=30
grep -q "is cut off for 8 s" "$work/outage.out" || fail "the outage did not happen: $(cat "$work/outage.out")"
grep -qh "lost argus-.*: its lease expired" "$work/outage/logs/"*.log || fail "no agent lost a peer during the 8 s outage"
grep -qh "found argus-.* again" "$work/outage/logs/"*.log || fail "no agent found a lost peer again"
outage_done=$(date +%s)

# Real time: no file to compare with, but outcomes to account for.
long_scenario naish2001-outage "$src" "$work/outage-rt.yaml" 40
in_group env ARGUS_NETNS_OUTAGE=8 ARGUS_NETNS_TIMEOUT=30 ARGUS_NETNS_CLOCK=realtime ARGUS_NETNS_LOGS="$work/realtime/logs" \
  ARGUS_NETNS_LOG_LEVEL=info ARGUS_LAUNCH="$launch" \
  timeout 300 "$src/deploy/multihost/netns-cluster.sh" "$work/outage-rt.yaml" "$system" "$work/realtime/multi" "$seed" \
  "$domain" "$agents" > "$work/realtime.out" 2>&1 ||
  fail "real time: $(tail -3 "$work/realtime.out"; grep -h error "$work/realtime/logs/"*.log | head -5)"
grep -q "is cut off for 8 s" "$work/realtime.out" || fail "real time: the outage did not happen: $(cat "$work/realtime.out")"
grep -qh "found argus-.* again" "$work/realtime/logs/"*.log || fail "real time: no agent found a lost peer again"
/usr/bin/python3 - "$work/realtime/multi/$system" <<'EOF' || fail "real time: the outage is not accounted for, or the run did not recover"
import csv, json, sys
summary = json.load(open(sys.argv[1] + "/summary.json"))
outcomes = [row["outcome"] for row in csv.DictReader(open(sys.argv[1] + "/demands.csv"))]
print("real time, 8 s outage of the sensors' host:", {k: summary[k] for k in ("served", "served_short", "no_sensor", "missed")})
assert summary["complete"], "the run ended early"
assert len(outcomes) == 40, f"{len(outcomes)} demand instants recorded, not 40"
assert summary["no_sensor"] + summary["missed"] + summary["served_short"] >= 5, "an 8 s outage left no mark"
assert outcomes[-5:] == ["served"] * 5, f"the last five instants, after the sensors came back: {outcomes[-5:]}"
EOF
realtime_done=$(date +%s)
run_case "$work/loss" "$scenario" "$work/single" ARGUS_NETNS_LOSS=50 ARGUS_NETNS_TIMEOUT=300 ARGUS_NETNS_PROFILE="$src/deploy/dds/lossy-udp.xml"
echo "lockstep over three namespaces: an 8 s outage ($((outage_done - began)) s) and 50 % loss" \
     "($(($(date +%s) - realtime_done)) s) both end with argus-sim's files; in real time the same outage is" \
     "accounted for and the run recovers ($((realtime_done - outage_done)) s)"
