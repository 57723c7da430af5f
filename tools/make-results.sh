#!/usr/bin/env bash
# Regenerates docs/results.md: every system of the two seed-000/001 scenarios, run by
# argus-sim over seeds 1..SEEDS (default 20), aggregated by tools/results/summarize.py.
# Usage: tools/make-results.sh [SEEDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=${1:-20}
[ -x "$root/build/tools/argus-sim" ] || "$root/tools/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scenario in naish2001-straight naish2001-parabolic; do
  for seed in $(seq 1 "$seeds"); do
    "$root/build/tools/argus-sim" --scenario "$root/deploy/scenarios/$scenario.yaml" \
      --out "$work/$scenario/seed-$seed" --seed "$seed" --log-level warn > /dev/null
  done
done
python3 "$root/tools/results/summarize.py" "$work" "$seeds" > "$root/docs/results.md.new"
mv "$root/docs/results.md.new" "$root/docs/results.md"
echo "wrote docs/results.md ($seeds seeds per scenario)"
