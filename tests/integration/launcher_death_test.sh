#!/usr/bin/env bash
# The agents die with their launcher, and a run that ends early keeps what it recorded.
#   1. argus-launch killed with SIGKILL mid-run (it can do nothing itself): the kernel sends
#      each agent SIGTERM (PR_SET_PDEATHSIG), every agent is gone within 10 s, and the world,
#      told to stop, has written the demand instants it served, marked incomplete.
#   2. argus-launch asked to stop (SIGINT) mid-run: exit status 130, the same partial results,
#      and agents.json beside them.
# Waits on conditions, with timeouts.
# Usage: launcher_death_test.sh ARGUS_LAUNCH SOURCE_DIR
set -euo pipefail
launch=$1 src=$2
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
claim_domain
work=$(mktemp -d)
cleanup() { stop_groups; rm -rf "$work"; }
trap cleanup EXIT

long_scenario naish2001-launcher-death "$src" "$work/long.yaml"

# Starts a real-time run of `fast` writing to OUT, its stderr in LOG; waits until it is under
# way (the world has seen every agent ready) and two demand instants in (the run follows the
# wall clock: the first comes 0.6 s after the start, then one every 0.6 s).
start_run() {
  local out=$1 log=$2
  spawn "$launch" --scenario "$work/long.yaml" --out "$out" --system fast --clock realtime --domain "$domain" \
    --timeout 20 --log-level info --profile "$src/deploy/dds/udp-only.xml" > /dev/null 2> "$log"
  launcher=$spawned
  wait_for_line "$log" "every agent ready" 30
  sleep 1.5
}

# Whether no agent of the launcher's process group is left, waiting up to 10 s (the agents
# stay in their launcher's group: argus-launch forks them without a group of their own).
agents_gone() { group_empty "$launcher" 10; }

# The partial results in OUT: fewer than the 20 instants, at least one, marked incomplete.
check_partial() {
  local out=$1/fast
  [ -s "$out/summary.json" ] || fail "no summary.json in $out"
  /usr/bin/python3 - "$out/summary.json" <<'EOF' || fail "summary.json: $(cat "$out/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["complete"] is False, "not marked incomplete"
assert "stopped" in s["ended_early"], s["ended_early"]
assert 1 <= s["demands"] < 20, s["demands"]
assert s["served"] + s["served_short"] + s["no_sensor"] + s["missed"] == s["demands"]
EOF
  [ "$(($(wc -l < "$out/demands.csv") - 1))" -eq "$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["demands"])' "$out/summary.json")" ] ||
    fail "demands.csv and summary.json disagree"
}

start_run "$work/killed" "$work/killed.err"
kill -KILL "$launcher"
wait "$launcher" 2> /dev/null || true
agents_gone || fail "agents outlived their launcher: $(group_pids "$launcher" | xargs -r ps -o args= -p | cut -c1-120)"
check_partial "$work/killed"

start_run "$work/stopped" "$work/stopped.err"
kill -INT "$launcher"
set +e
wait "$launcher"
code=$?
set -e
[ $code -eq 130 ] || fail "argus-launch asked to stop exited with $code, not 130"
agents_gone || fail "agents outlived the stop"
check_partial "$work/stopped"
[ -s "$work/stopped/fast/agents.json" ] || fail "no agents.json after the stop"
echo "agents die with their launcher; a run that is stopped keeps the instants it served"
