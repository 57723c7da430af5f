#!/usr/bin/env bash
# A tracker that dies mid-run and is started again catches up through the durable observation
# topic: in real time, the agents are started by hand (argus-launch --print-commands) so that
# none is supervised; the tracker is killed and restarted; it rebuilds its track from the run's
# observations, the coordinator skips the rounds whose forecast never came, and the run ends
# with its last demand instants served. Waits on conditions, with timeouts.
# Usage: tracker_rejoin_test.sh ARGUS_LAUNCH SOURCE_DIR DOMAIN
set -euo pipefail
launch=$1 src=$2 domain=$3
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; pkill -f -- "--domain $domain " 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

sed -e 's/^name: naish2001-straight/name: naish2001-tracker-rejoin/' -e 's/^  first_demand: 0.6 /  first_demand: 0.6\n  demands: 20\n /' \
  "$src/deploy/scenarios/naish2001-straight.yaml" > "$work/long.yaml"
"$launch" --print-commands --scenario "$work/long.yaml" --out "$work/out" --system fast --clock realtime \
  --domain "$domain" --timeout 20 --log-level info > "$work/commands"
tracker=$(awk '$1 == "tracker" { $1 = ""; print }' "$work/commands")
[ -n "$tracker" ] || fail "no tracker command"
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
pkill -KILL -f -- "argus-tracker .*--domain $domain " || fail "no tracker to kill"
# shellcheck disable=SC2086
$tracker 2> "$work/tracker-again.err" &
pids+=($!)
set +e
timeout 120 tail --pid="$world_pid" -f /dev/null
wait "$world_pid"
code=$?
set -e
[ $code -eq 0 ] || fail "the world failed ($code): $(cat "$work"/world.*.err | tail -3)"
demands=$work/out/fast/demands.csv
[ "$(($(wc -l < "$demands") - 1))" -eq 20 ] || fail "expected 20 demand instants"
! tail -n 5 "$demands" | grep -q ",missed," || fail "the run did not recover: $(tail -n 5 "$demands" | cut -d, -f1,17)"
grep -q "no forecast before the next tick" "$work"/coordinator.*.err || fail "the coordinator never missed the tracker"
grep -q "done" "$work/tracker-again.err" || fail "the restarted tracker did not finish: $(tail -3 "$work/tracker-again.err")"
echo "a restarted tracker caught up and the run went on"
