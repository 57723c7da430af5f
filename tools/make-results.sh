#!/usr/bin/env bash
# Regenerates docs/results.md: every system of the seed-000/001 scenarios and of the seed-002
# simulated example, run by argus-sim over seeds 1..SEEDS (default 20), the optimality-gap
# study (argus-oracle-gap, 200 instances), aggregated by tools/results/summarize.py.
# Usage: tools/make-results.sh [SEEDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=${1:-20}
[ -x "$root/build/tools/argus-sim" ] && [ -x "$root/build/tools/argus-oracle-gap" ] || "$root/tools/build.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scenario in naish2001-straight naish2001-parabolic bakhtari2008-sim; do
  for seed in $(seq 1 "$seeds"); do
    "$root/build/tools/argus-sim" --scenario "$root/deploy/scenarios/$scenario.yaml" \
      --out "$work/$scenario/seed-$seed" --seed "$seed" --log-level warn > /dev/null
  done
done
"$root/build/tools/argus-oracle-gap" --instances 200 --seed 1 --log-level warn > "$work/gap.txt"
python3 "$root/tools/results/summarize.py" "$work" "$seeds" > "$root/docs/results.md.new"
mv "$root/docs/results.md.new" "$root/docs/results.md"
echo "wrote docs/results.md ($seeds seeds per scenario)"
