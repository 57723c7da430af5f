#!/usr/bin/env bash
# argus-optimize end to end: the written scenario loads and carries the optimised initial
# poses, the search improves on the given configuration and is deterministic for a seed, and
# bad input (probabilities not summing to 1, an unknown system) is refused.
set -euo pipefail
opt=$1 sim=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
scenario=$src/deploy/scenarios/naish2001-straight.yaml

"$opt" --scenario "$scenario" --system slow --out "$work/a.yaml" --max-evaluations 150 --log-level warn > "$work/a.txt" 2> /dev/null
"$opt" --scenario "$scenario" --system slow --out "$work/b.yaml" --max-evaluations 150 --log-level warn > /dev/null 2>&1
cmp -s "$work/a.yaml" "$work/b.yaml" || fail "two runs with one seed wrote different scenarios"
python3 - "$work/a.txt" <<'PY' || fail "the search did not improve v_c: $(cat "$work/a.txt")"
import re, sys
found, given = map(float, re.search(r"v_c ([0-9.]+) \(given configuration ([0-9.]+)\)", open(sys.argv[1]).read()).groups())
assert found > given, (found, given)
PY
"$sim" --scenario "$work/a.yaml" --system slow --out "$work/run" --log-level warn > /dev/null || fail "argus-sim cannot run the written scenario"
grep -q "initial:" "$work/a.yaml" || fail "no initial poses written"
# Written into another directory, the scenario still finds its learned systems' policies (its
# relative policy paths are rewritten from the written file's directory).
"$opt" --scenario "$scenario" --system slow --out "$work/elsewhere/deeper/f.yaml" --max-evaluations 20 --log-level warn \
  > /dev/null 2>&1 || fail "argus-optimize into another directory failed"
"$sim" --scenario "$work/elsewhere/deeper/f.yaml" --system slow-rl --out "$work/run-rl" --log-level warn > /dev/null \
  || fail "argus-sim cannot find the policy of a scenario written elsewhere: $(grep -n policy "$work/elsewhere/deeper/f.yaml")"

set +e
"$opt" --scenario "$scenario" --system slow --out "$work/c.yaml" --trajectory "$scenario:0.7" \
  --trajectory "$src/deploy/scenarios/naish2001-parabolic.yaml:0.2" 2> "$work/bad.err" > /dev/null
code=$?
set -e
[ $code -eq 2 ] || fail "probabilities summing to 0.9 gave status $code"
grep -q "sum to 0.9" "$work/bad.err" || fail "message: $(cat "$work/bad.err")"
[ ! -e "$work/c.yaml" ] || fail "output written for bad input"
set +e
"$opt" --scenario "$scenario" --system turbo --out "$work/d.yaml" 2> "$work/bad2.err" > /dev/null
code=$?
set -e
{ [ $code -eq 2 ] && grep -q "no system named 'turbo'" "$work/bad2.err"; } || fail "unknown system: $code $(cat "$work/bad2.err")"
# A start from a configuration found before: the result is never worse than that configuration.
"$opt" --scenario "$scenario" --system slow --out "$work/e.yaml" --start "$work/a.yaml" --max-evaluations 150 \
  --log-level warn > "$work/e.txt" 2> /dev/null || fail "a --start from a written scenario failed"
python3 - "$work/a.txt" "$work/e.txt" <<'PY' || fail "starting from a found configuration lost v_c: $(cat "$work/e.txt")"
import re, sys
first = float(re.search(r"v_c ([0-9.]+)", open(sys.argv[1]).read()).group(1))
again = float(re.search(r"v_c ([0-9.]+)", open(sys.argv[2]).read()).group(1))
assert again >= first - 1e-12, (again, first)
PY
# Choosing fixed carriages too: the written scenario lists the carriages printed, and argus-sim
# of it scores the v_c printed.
"$opt" --scenario "$scenario" --system slow --out "$work/g.yaml" --start "$work/a.yaml" --max-evaluations 40 \
  --choose-fixed-carriages --log-level warn > "$work/g.txt" 2> /dev/null || fail "--choose-fixed-carriages failed"
"$sim" --scenario "$work/g.yaml" --system slow --out "$work/run-g" --log-level warn > /dev/null \
  || fail "argus-sim cannot run the scenario written with fixed carriages"
python3 - "$work/g.txt" "$work/g.yaml" "$work/run-g/slow/summary.json" <<'PY' || fail "fixed carriages: $(cat "$work/g.txt")"
import json, re, sys
text = open(sys.argv[1]).read()
printed = float(re.search(r"v_c ([0-9.]+)", text).group(1))
fixed = re.search(r"fixed carriages: (.+)", text).group(1).strip()
scenario = open(sys.argv[2]).read()
block = scenario[scenario.index("name: slow\n"):]
block = block[:block.find("- name:")] if "- name:" in block else block
written = re.search(r"fixed_carriages: \[([^\]]*)\]", block)
assert (written.group(1).replace(" ", "") if written else "none") == fixed.replace(" ", ""), (written, fixed)
simulated = json.load(open(sys.argv[3]))["v_c"]
assert abs(simulated - printed) < 1e-5, (simulated, printed)
PY
set +e
"$opt" --scenario "$scenario" --system slow --out "$work/f.yaml" --start "$src/deploy/scenarios/bakhtari2008-sim.yaml:fast" \
  2> "$work/bad3.err" > /dev/null
code=$?
set -e
{ [ $code -eq 2 ] && grep -q "sensor 1 is C1, the scenario's is S1" "$work/bad3.err"; } || fail "foreign start: $code $(cat "$work/bad3.err")"
[ ! -e "$work/f.yaml" ] || fail "output written for a bad start"
echo "argus-optimize: all checks passed"
