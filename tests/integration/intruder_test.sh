#!/usr/bin/env bash
# Hostile participants on a run's partition, without DDS-Security: argus-test-intruder keeps
# publishing what no genuine agent would while a lockstep run goes on. Every attack must be
# refused and logged with the intruder named, the run must end with status 0 and files equal to
# argus-sim's, and a flood must not grow the agents it floods:
#   decision-unknown-sensor, decision-future-round, decision-over-k   (the world refuses them)
#   verdict-satisfied   (seed 002's judge, `judge: iddfs`, which acts on "satisfied", checks it)
#   proposal-flood      (proposals of an unknown sensor for far-future rounds, as fast as the
#                        intruder can write: the judge and the referee refuse them as they come)
# What is not refused here, a well-formed decision for the round in progress, takes
# DDS-Security (docs/security.md; tests/dds/security_test.cpp). Waits on conditions.
# Usage: intruder_test.sh ARGUS_LAUNCH ARGUS_SIM INTRUDER SOURCE_DIR DOMAIN
set -euo pipefail
launch=$1 sim=$2 intruder=$3 src=$4 domain=$5
seed=5 system=fast-agents
max_rss_mb=60  # every agent stays under this however long the flood (about 20-25 MB without one)
work=$(mktemp -d)
cleanup() { pkill -f -- "--domain $domain " 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# $work/NAME.yaml: the straight-line scenario named NAME, seed 002's judge if JUDGE is iddfs.
scenario_copy() {
  local name=$1 judge=$2 out=$work/$1.yaml
  sed -e "s/^name: naish2001-straight$/name: $name/" "$src/deploy/scenarios/naish2001-straight.yaml" > "$out"
  if [ "$judge" = iddfs ]; then
    sed -i 's/agents: {rules: \[at-least-one-per-instant, at-most-k-per-instant\]}/agents: {rules: [at-least-one-per-instant, at-most-k-per-instant], judge: iddfs}/' "$out"
    grep -q "judge: iddfs" "$out" || fail "could not make $out"
  fi
}

# One attack: the intruder starts first and runs until the run is over.
attack() {
  local kind=$1 judge=$2 expect=$3 dir=$work/$1
  mkdir -p "$dir"
  scenario_copy "intruded-$kind" "$judge"
  local scenario=$work/intruded-$kind.yaml
  "$intruder" "$kind" --domain "$domain" --partition "argus/intruded-$kind/$system/$seed" --sensors S1,S2,S3,S4 \
    2> "$dir/intruder.log" &
  local attacker=$!
  local code=0
  timeout 120 "$launch" --scenario "$scenario" --out "$dir/multi" --system "$system" --seed "$seed" --domain "$domain" \
    --timeout 30 > /dev/null 2> "$dir/launch.err" || code=$?
  kill "$attacker" 2> /dev/null || true
  wait "$attacker" 2> /dev/null || true
  [ $code -eq 0 ] || fail "$kind: argus-launch exited with $code: $(grep -E 'error' "$dir/launch.err" | head -5)"
  grep -q "argus-test-intruder: $kind" "$dir/intruder.log" || fail "$kind: the intruder did not run: $(cat "$dir/intruder.log")"
  grep -q "refused $expect.*from argus-intruder" "$dir/launch.err" ||
    fail "$kind: no refusal of $expect naming argus-intruder: $(grep -m3 refused "$dir/launch.err")"
  "$sim" --scenario "$scenario" --out "$dir/single" --system "$system" --seed "$seed" --log-level warn > /dev/null
  for file in demands.csv sensors.csv summary.json; do
    cmp -s "$dir/single/$system/$file" "$dir/multi/$system/$file" || fail "$kind: $file differs from argus-sim's"
  done
  /usr/bin/python3 - "$dir/multi/$system/agents.json" "$max_rss_mb" <<'EOF' || fail "$kind: an agent grew: $(cat "$dir/multi/$system/agents.json")"
import json, sys
limit = float(sys.argv[2]) * 1024
assert all(a["max_rss_kb"] < limit for a in json.load(open(sys.argv[1])))
EOF
  echo "$kind: refused ($(grep -c "refused" "$dir/launch.err") refusal lines), the run equals argus-sim's"
}

attack decision-unknown-sensor ours "a decision claiming round .*unknown sensor"
attack decision-future-round ours "a decision claiming round 4294967295: it answers round 4294967295, which has not been ticked"
attack decision-over-k ours "a decision claiming round .*: it fuses 4 sensors where the system allows 3"
attack verdict-satisfied iddfs 'a verdict "satisfied" for round [0-9]*: the first-ranked proposals break'

attack proposal-flood ours "a proposal: sensor 'S99' is not in the scenario"
echo "every attack was refused, named its sender, and left the run as argus-sim runs it"
