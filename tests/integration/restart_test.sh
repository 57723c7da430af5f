#!/usr/bin/env bash
# argus-launch restarts an agent that crashes in a real-time run, and the agent rejoins it.
# The named roles are killed together (SIGKILL) a moment into the run; the launcher (--restart,
# on by default in real time) starts each again with the same command. What each catches up
# with:
# - tracker: its track, from the durable observation topic, and the tick in flight, which the
#   world resends to a new reader; the dispatchers skip any round whose forecast never came;
# - judge: the plan to replan, from the durable decision in force;
# - referee, coordinator, fusion, a sensor agent: nothing (they keep no state between rounds
#   and demand instants; a coordinator without a plan plans anew at its first round).
# The run must end with exit status 0, its last demand instants served, every agent finished,
# and agents.json recording one restart for each killed agent and none for the others.
# Over UDP only: Fast DDS 2.9's shared-memory transport may deliver nothing to a participant
# that took over the port of one killed with SIGKILL (docs/protocol.md, "Late joining").
# Waits on conditions, with timeouts.
# Usage: restart_test.sh ARGUS_LAUNCH SOURCE_DIR SYSTEM ROLE...   (ROLE: tracker,
#        coordinator, judge, referee, fusion, or sensor, which kills S2)
set -euo pipefail
launch=$1 src=$2 system=$3
shift 3
roles=("$@")
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
claim_domain
work=$(mktemp -d)
cleanup() { stop_groups; rm -rf "$work"; }
trap cleanup EXIT

# The agent's name in agents.json and its process's pattern (pgrep -f) in the launcher's group.
agent_of() { if [ "$1" = sensor ]; then echo "argus-sensor --id S2"; else echo "argus-$1"; fi; }
pattern_of() { if [ "$1" = sensor ]; then echo "argus-sensor .*--id S2"; else echo "argus-$1 "; fi; }

long_scenario naish2001-restart "$src" "$work/long.yaml"
log=$work/launch.err
spawn timeout 180 "$launch" --scenario "$work/long.yaml" --out "$work/out" --system "$system" --clock realtime \
  --domain "$domain" --timeout 20 --log-level info --profile "$src/deploy/dds/udp-only.xml" --restart 1 \
  > "$work/launch.out" 2> "$log"
launcher=$spawned
# The run is under way once the world has seen every peer ready and matched (at most 30 s).
wait_for_line "$log" "every agent ready" 30
sleep 1.5  # into the run: it follows the wall clock and lasts 12 s
for role in "${roles[@]}"; do
  kill_in_group "$launcher" KILL "$(pattern_of "$role")"
done
set +e
wait "$launcher"
code=$?
set -e
[ $code -eq 0 ] || fail "argus-launch exited with $code: $(grep -E 'error|warn' "$log" | tail -5)"
for role in "${roles[@]}"; do
  grep -q "$(agent_of "$role") was killed by signal 9; started again" "$log" || fail "the launcher did not restart the $role"
done
out=$work/out/$system
demands=$out/demands.csv
[ "$(($(wc -l < "$demands") - 1))" -eq 20 ] || fail "expected 20 demand instants"
! tail -n 5 "$demands" | grep -q ",missed," || fail "the run did not recover: $(tail -n 5 "$demands" | cut -d, -f1,17)"
# agents.json: every agent finished (status 0), the killed ones after exactly one restart.
killed=$(for role in "${roles[@]}"; do agent_of "$role"; done | paste -sd '|')
/usr/bin/python3 - "$out/agents.json" "$killed" <<'EOF' || fail "agents.json: $(cat "$out/agents.json")"
import json, sys
agents, killed = json.load(open(sys.argv[1])), set(sys.argv[2].split("|"))
for a in agents:
    want = 1 if a["agent"] in killed else 0
    assert a["exit"] == 0, f"{a['agent']} exited with {a['exit']}"
    assert len(a["restarts"]) == want, f"{a['agent']}: {len(a['restarts'])} restarts, expected {want}"
    assert all("killed by signal 9" in r["after"] for r in a["restarts"]), a
assert killed <= {a["agent"] for a in agents}, "a killed agent is missing from agents.json"
EOF
grep -q '"complete": true' "$out/summary.json" || fail "summary.json does not say the run was complete"
for role in "${roles[@]}"; do
  case $role in
    # The restarted tracker answers the tick in flight (the world resends its recent ticks to
    # a new reader) from the track it rebuilt from the durable observations; a dispatcher may
    # or may not have let a round pass meanwhile, so only the run's going on is asserted.
    fusion) awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "e_position_information") c = i; next }
                     { last = $c } END { exit !(c && last != "") }' "$demands" ||
              fail "the last demand instant got no fused estimate after the data-fusion agent came back" ;;
    judge) grep -q "took up the decision of round" "$log" ||
             fail "the restarted judge did not take up the decision in force: $(grep -m3 'argus-judge' "$log")" ;;
  esac
done
echo "argus-launch restarted ${roles[*]}; each rejoined the run and it went on"
