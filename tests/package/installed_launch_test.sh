#!/usr/bin/env bash
# The installed argus-launch finds its agents beside itself in PREFIX/bin and runs a lockstep
# system from the installed scenario, whose files equal the installed argus-sim's; the
# installed argus-report finds its chart script in PREFIX/share/argus and reports that run.
# The launcher ends its own agents (docs/protocol.md, "Supervision"); `timeout` bounds it.
# Usage: installed_launch_test.sh PREFIX WORK   (the DDS domain is claimed: tests/integration/lib.sh)
set -euo pipefail
prefix=$(realpath "$1") work=$(realpath -m "$2")
# shellcheck source=../integration/lib.sh
source "$(dirname "$0")/../integration/lib.sh"
claim_domain
rm -rf "$work"
mkdir -p "$work"
scenario=$prefix/share/argus/scenarios/naish2001-straight.yaml

# Every agent it would start is the installed one.
"$prefix/bin/argus-launch" --print-commands --scenario "$scenario" --out "$work/x" --system fast \
  --domain "$domain" > "$work/commands.txt" || fail "--print-commands failed"
[[ -s $work/commands.txt ]] || fail "no commands printed"
while read -r role exe _; do
  [[ $exe == "$prefix/bin/argus-"* && -x $exe ]] || fail "$role runs $exe, not an agent of $prefix/bin"
done < "$work/commands.txt"

timeout 120 "$prefix/bin/argus-launch" --scenario "$scenario" --out "$work/run" --system fast --domain "$domain" \
  --log-level warn > "$work/launch.out" 2> "$work/launch.err" || fail "argus-launch failed: $(tail "$work/launch.err")"
[[ -s $work/run/fast/summary.json ]] || fail "no summary.json"
"$prefix/bin/argus-sim" --scenario "$scenario" --system fast --out "$work/sim" > /dev/null 2>&1 || fail "argus-sim failed"
cmp "$work/run/fast/demands.csv" "$work/sim/fast/demands.csv" || fail "the installed cluster's demands differ from argus-sim's"

"$prefix/bin/argus-report" "$work/run" --no-animation --no-camera-images --snapshots 1 --log-level debug \
  > /dev/null 2> "$work/report.err" || fail "argus-report failed: $(tail "$work/report.err")"
grep -q "chart script $prefix/share/argus/report/charts.py" "$work/report.err" ||
  fail "argus-report did not use the installed chart script: $(grep 'chart script' "$work/report.err")"
[[ -s $work/run/report.html ]] || fail "no report.html"
ls "$work/run/"*.png > /dev/null 2>&1 || fail "no chart or snapshot drawn"
echo "installed argus-launch and argus-report ran from $prefix"
