#!/usr/bin/env bash
# argus-train: deterministic for a seed, shows progress, writes a policy argus-sim runs with
# --policy; a corrupt or mismatched policy gets a clear error and status 2 from argus-sim and
# argus-launch, before anything runs.
# Usage: argus_train_test.sh ARGUS_TRAIN ARGUS_SIM ARGUS_LAUNCH SOURCE_DIR
set -euo pipefail
train=$1 sim=$2 launch=$3 src=$4
# shellcheck source=../integration/lib.sh
source "$src/tests/integration/lib.sh"
claim_domain  # argus-launch refuses the policy before it joins a domain, but it is given one
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenario=$src/deploy/scenarios/naish2001-straight.yaml

"$train" --scenario "$scenario" --system slow --episodes 12 --seed 4 --out "$work/a.json" 2> "$work/a.err" > "$work/a.txt"
"$train" --scenario "$scenario" --system slow --episodes 12 --seed 4 --out "$work/b.json" 2> /dev/null > /dev/null
"$train" --scenario "$scenario" --system slow --episodes 12 --seed 5 --out "$work/c.json" 2> /dev/null > /dev/null
cmp -s "$work/a.json" "$work/b.json" || fail "two trainings with one seed wrote different policies"
! cmp -s "$work/a.json" "$work/c.json" || fail "another seed wrote the same policy"
grep -q "episode    10/12" "$work/a.err" || fail "no progress shown: $(cat "$work/a.err")"
grep -q "greedy mean v_n" "$work/a.txt" || fail "no summary: $(cat "$work/a.txt")"

"$sim" --scenario "$scenario" --system slow-rl --policy "$work/a.json" --out "$work/run" --log-level warn > /dev/null \
  || fail "argus-sim did not run the trained policy"
grep -q "heuristic+rl" "$work/run/slow-rl/demands.csv" || fail "the learned dispatcher did not run"

head -c 300 "$work/a.json" > "$work/corrupt.json"
set +e
"$sim" --scenario "$scenario" --system slow-rl --policy "$work/corrupt.json" --out "$work/bad" 2> "$work/bad.err" > /dev/null
code=$?
set -e
[ $code -eq 2 ] || fail "a corrupt policy gave argus-sim status $code"
grep -q "corrupt.json: not valid JSON" "$work/bad.err" || fail "message: $(cat "$work/bad.err")"
[ ! -e "$work/bad/slow-rl" ] || fail "results written with a corrupt policy"

python3 - "$work/a.json" "$work/nine.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["axes"] = 2
p["networks"] = p["networks"] * 3  # nine networks: an x-y stage's policy
json.dump(p, open(sys.argv[2], "w"))
PY
set +e
"$launch" --scenario "$scenario" --system slow-rl --policy "$work/nine.json" --out "$work/bad2" --domain "$domain" \
  2> "$work/bad2.err" > /dev/null
code=$?
set -e
[ $code -eq 2 ] || fail "a mismatched policy gave argus-launch status $code"
grep -q "nine.json: axes: the sensors are on rails" "$work/bad2.err" || fail "message: $(cat "$work/bad2.err")"
[ ! -e "$work/bad2" ] || fail "argus-launch started a run with a mismatched policy"

set +e
"$train" --scenario "$scenario" --system slow-agents --episodes 2 --out "$work/d.json" 2> "$work/bad3.err" > /dev/null
code=$?
set -e
{ [ $code -eq 2 ] && grep -q "must use dispatcher: heuristic" "$work/bad3.err"; } || fail "agents system: $code $(cat "$work/bad3.err")"
[ ! -e "$work/d.json" ] || fail "a policy written for a system that cannot learn"
echo "argus-train: all checks passed"
