#!/usr/bin/env bash
# measurement: image over DDS: the world renders each camera's view and measures the marker from
# the image; the lockstep multi-process run and argus-sim still write identical files (a copy of
# the seed-002 scenario with the source set), and the measurements are the images', not the
# camera model's (the fusion errors differ from the same run measuring from the model).
# Usage: image_measurement_test.sh ARGUS_LAUNCH ARGUS_SIM SOURCE_DIR DOMAIN
set -euo pipefail
launch=$1 sim=$2 source=$3 domain=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed 's/^systems:/measurement:\n  source: image\n\nsystems:/' "$source/deploy/scenarios/bakhtari2008-sim.yaml" \
  > "$work/images.yaml"
grep -q "source: image" "$work/images.yaml" || { echo "FAIL: the measurement source was not set"; exit 1; }
for system in fast fast-heuristic; do
  bash "$(dirname "$0")/launch_equivalence_test.sh" "$launch" "$sim" "$work/images.yaml" "$domain" "$system"
done
"$sim" --scenario "$work/images.yaml" --out "$work/images" --seed 5 --system fast --log-level warn > /dev/null
"$sim" --scenario "$source/deploy/scenarios/bakhtari2008-sim.yaml" --out "$work/model" --seed 5 --system fast \
  --log-level warn > /dev/null
if cmp -s "$work/images/fast/demands.csv" "$work/model/fast/demands.csv"; then
  echo "FAIL: measuring from images changed nothing"
  exit 1
fi
echo "PASS: image measurement, multi-process equals argus-sim"
