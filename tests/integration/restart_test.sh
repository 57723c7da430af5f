#!/usr/bin/env bash
# Agents that die mid-run and are started again rejoin a real-time run. The agents are started
# by hand (argus-launch --print-commands) so that none is supervised; the named roles are
# killed together and started again with the same commands. What each catches up with:
# - tracker: its track, from the durable observation topic; the dispatchers meanwhile skip the
#   rounds whose forecast never came;
# - judge: the plan to replan, from the durable decision in force;
# - referee, coordinator, fusion: nothing (the referee and the data-fusion agent keep no state
#   between rounds and demand instants; a coordinator without a plan plans anew at its first
#   round).
# The run must end with its last demand instants served and every restarted agent finished.
# Over UDP only: Fast DDS 2.9's shared-memory transport may deliver nothing to a participant
# that took over the port of one killed with SIGKILL (docs/protocol.md, "Late joining").
# Waits on conditions, with timeouts.
# Usage: restart_test.sh ARGUS_LAUNCH SOURCE_DIR DOMAIN SYSTEM ROLE...
set -euo pipefail
launch=$1 src=$2 domain=$3 system=$4
shift 4
roles=("$@")
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; pkill -f -- "--domain $domain " 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

sed -e 's/^name: naish2001-straight/name: naish2001-restart/' -e 's/^  first_demand: 0.6 /  first_demand: 0.6\n  demands: 20\n /' \
  "$src/deploy/scenarios/naish2001-straight.yaml" > "$work/long.yaml"
"$launch" --print-commands --scenario "$work/long.yaml" --out "$work/out" --system "$system" --clock realtime \
  --domain "$domain" --timeout 20 --log-level info --profile "$src/deploy/dds/udp-only.xml" > "$work/commands"
world_pid=
while read -r role command; do
  # shellcheck disable=SC2086  # the launcher's arguments contain no spaces
  $command 2> "$work/$role.$((${#pids[@]})).err" &
  pids+=($!)
  [ "$role" = world ] && world_pid=$!
done < "$work/commands"
peers=$(($(wc -l < "$work/commands") - 1))
# The run is under way once the world has seen every peer ready (at most 30 s).
for _ in $(seq 1 300); do
  [ "$(cat "$work"/world.*.err | grep -c "is ready")" -ge "$peers" ] && break
  sleep 0.1
done
[ "$(cat "$work"/world.*.err | grep -c "is ready")" -ge "$peers" ] || fail "the run never started"
sleep 1.5  # into the run (it lasts 12 s)
for role in "${roles[@]}"; do
  pkill -KILL -f -- "argus-$role .*--domain $domain " || fail "no $role to kill"
done
for role in "${roles[@]}"; do
  command=$(awk -v r="$role" '$1 == r { $1 = ""; print }' "$work/commands")
  [ -n "$command" ] || fail "no $role command"
  # shellcheck disable=SC2086
  $command 2> "$work/$role-again.err" &
  pids+=($!)
done
set +e
timeout 120 tail --pid="$world_pid" -f /dev/null
wait "$world_pid"
code=$?
set -e
[ $code -eq 0 ] || fail "the world failed ($code): $(cat "$work"/world.*.err | tail -3)"
demands=$work/out/$system/demands.csv
[ "$(($(wc -l < "$demands") - 1))" -eq 20 ] || fail "expected 20 demand instants"
! tail -n 5 "$demands" | grep -q ",missed," || fail "the run did not recover: $(tail -n 5 "$demands" | cut -d, -f1,17)"
for role in "${roles[@]}"; do
  for _ in $(seq 1 100); do grep -q "done" "$work/$role-again.err" && break; sleep 0.1; done
  grep -q "done" "$work/$role-again.err" || fail "the restarted $role did not finish: $(tail -3 "$work/$role-again.err")"
  case $role in
    # A dispatcher waiting for the round's forecast gives it up when the next tick comes; one
    # that has fallen behind (a loaded host) skips the rounds a newer tick overtook.
    tracker) grep -Eq "no forecast before the next tick|overtaken by round" "$work"/*.err ||
               fail "no dispatcher ever missed the tracker" ;;
    fusion) awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "e_position_information") c = i; next }
                     { last = $c } END { exit !(c && last != "") }' "$demands" ||
              fail "the last demand instant got no fused estimate after the data-fusion agent came back" ;;
    judge) grep -q "took up the decision of round" "$work/judge-again.err" ||
             fail "the restarted judge did not take up the decision in force: $(grep -m3 round "$work/judge-again.err")" ;;
  esac
done
echo "restarted ${roles[*]} rejoined the run and it went on"
