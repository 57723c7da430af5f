#!/usr/bin/env bash
# argus-launch supervises its agents: an agent that fails is named and the run ends with a
# non-zero status; SIGTERM to the launcher ends every agent (no orphan); a bad scenario
# starts nothing; an agent whose peers never come names what it is missing. Fake agents
# stand in for the failing ones; the real world and tracker run.
# Usage: launch_faults_test.sh ARGUS_LAUNCH AGENTS_DIR SOURCE_DIR
set -euo pipefail
launch=$1 agents=$(cd "$2" && pwd) src=$3
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
claim_domain
work=$(mktemp -d)
cleanup() { stop_groups; rm -rf "$work"; }
trap cleanup EXIT
scenario=$src/deploy/scenarios/naish2001-straight.yaml

make_bin() {  # a bin dir with the real agents but for the given coordinator script
  mkdir -p "$work/$1"
  for agent in argus-world argus-tracker argus-sensor argus-fusion; do ln -sf "$agents/$agent" "$work/$1/$agent"; done
  printf '#!/usr/bin/env bash\n%s\n' "$2" > "$work/$1/argus-coordinator"
  chmod +x "$work/$1/argus-coordinator"
}

# 1. A coordinator that dies: the launcher names it and fails, and nobody is left running.
make_bin crash 'exit 3'
set +e
in_group timeout 120 "$launch" --scenario "$scenario" --out "$work/out1" --system slow --domain "$domain" \
  --bin-dir "$work/crash" --timeout 20 --log-level warn 2> "$work/crash.err" > /dev/null
code=$?
set -e
[ $code -ne 0 ] || fail "a crashed coordinator was not reported"
grep -q "argus-coordinator exited with status 3" "$work/crash.err" || fail "failure not named: $(cat "$work/crash.err")"
group_empty "$spawned" 2 || fail "agents left running after a failure: $(group_pids "$spawned")"

# 2. SIGTERM while the world waits for a coordinator that never answers: all agents end.
make_bin hang 'exec sleep 600'
spawn timeout 120 "$launch" --scenario "$scenario" --out "$work/out2" --system slow --domain "$domain" \
  --bin-dir "$work/hang" --timeout 60 --log-level warn 2> "$work/hang.err" > /dev/null
launcher=$spawned
for _ in $(seq 1 200); do  # wait (at most 20 s) until the world is up
  [ -n "$(group_pids "$launcher" "argus-world ")" ] && break
  sleep 0.1
done
[ -n "$(group_pids "$launcher" "argus-world ")" ] || fail "the world never started"
kill -TERM "$launcher"
set +e
wait "$launcher"
code=$?
set -e
[ $code -eq 130 ] || fail "SIGTERM gave status $code, expected 130: $(cat "$work/hang.err")"
group_empty "$launcher" 2 || fail "orphan agents after SIGTERM: $(group_pids "$launcher" | xargs -r ps -o args= -p)"

# 3. A bad scenario: a clear message, status 2, nothing started, nothing written.
sed -e 's/^  k: 3 /  k: 9 /' "$scenario" > "$work/bad.yaml"
set +e
"$launch" --scenario "$work/bad.yaml" --out "$work/out3" --domain "$domain" 2> "$work/bad.err" > /dev/null
code=$?
set -e
[ $code -eq 2 ] || fail "bad scenario gave status $code"
grep -q "exceeds the number of sensors" "$work/bad.err" || fail "bad scenario message: $(cat "$work/bad.err")"
[ ! -e "$work/out3" ] || fail "output written for a bad scenario"
# 4. An agent whose peers never come: after its --timeout it exits non-zero and names every
#    endpoint still short of its peers (a judge alone: no world, tracker, referee or sensors).
set +e
timeout 60 "$agents/argus-judge" --scenario "$scenario" --system fast-agents --domain "$domain" --timeout 1 \
  2> "$work/alone.err" > /dev/null
code=$?
set -e
[ $code -eq 1 ] || fail "a judge without peers gave status $code: $(cat "$work/alone.err")"
for short in "argus/tick reader: 0 of 1 matched" "argus/proposal reader: 0 of 4 matched" "argus/rank_request writer: 0 of 4 matched"; do
  grep -q "$short" "$work/alone.err" || fail "the judge's timeout does not name '$short': $(cat "$work/alone.err")"
done
echo "argus-launch fault handling: all checks passed"
