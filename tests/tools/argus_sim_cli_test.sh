#!/usr/bin/env bash
# argus-sim end to end: good runs are byte-identical for a seed; bad scenarios exit non-zero
# with a message naming file, key and reason, and leave no output directory behind.
set -euo pipefail
sim=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/a" --seed 7 --log-level warn > "$work/table"
"$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/b" --seed 7 --log-level warn > /dev/null
for system in fast medium slow rotate-only static non-dispatching; do
  for file in demands.csv sensors.csv summary.json; do
    [ -s "$work/a/$system/$file" ] || fail "missing $system/$file"
    cmp -s "$work/a/$system/$file" "$work/b/$system/$file" || fail "$system/$file differs between runs of one seed"
  done
done
head -1 "$work/a/slow/demands.csv" | grep -q '^demand,t,true_x,true_y,true_z,pred_x,pred_y,pred_z,assigned,v_f,v_p,v_n' \
  || fail "demands.csv header"
head -1 "$work/a/slow/sensors.csv" | grep -q '^demand,sensor,x,y,z,alpha,role,v_s' || fail "sensors.csv header"
grep -q '"mean_v_n"' "$work/a/slow/summary.json" || fail "summary.json keys"
grep -q '^fast ' "$work/table" || fail "summary table on stdout"

"$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/one" --system slow --log-level warn > /dev/null
{ [ -d "$work/one/slow" ] && [ ! -e "$work/one/fast" ]; } || fail "--system runs only that system"

expect_rejected() {  # name, sed edit, expected message fragment
  local name=$1 edit=$2 message=$3
  sed -e "$edit" "$src/deploy/scenarios/naish2001-straight.yaml" > "$work/$name.yaml"
  set +e
  "$sim" --scenario "$work/$name.yaml" --out "$work/out-$name" > /dev/null 2> "$work/$name.err"
  local code=$?
  set -e
  [ $code -ne 0 ] || fail "$name: accepted"
  grep -qF -- "$work/$name.yaml" "$work/$name.err" || fail "$name: message does not name the file: $(cat "$work/$name.err")"
  grep -qF -- "$message" "$work/$name.err" || fail "$name: expected '$message', got: $(cat "$work/$name.err")"
  [ ! -e "$work/out-$name" ] || fail "$name: output directory was created"
}
expect_rejected missing-key '/^  delta:/d' "dispatch: missing required key 'delta'"
expect_rejected wrong-type 's/^  k: 3 /  k: many /' "dispatch.k: must be an integer"
expect_rejected negative-speed 's/max_speed: 0.2,/max_speed: -0.2,/' "systems[1].dynamics.max_speed: must be in [0, 1000]"
expect_rejected k-above-n 's/^  k: 3 /  k: 9 /' "exceeds the number of sensors"
expect_rejected degenerate-path 's/to: \[1.0, 0.125\]/to: [0.0, 0.75]/' "coincide"
expect_rejected nan 's/noise_sigma: 0.02/noise_sigma: .nan/' "overhead.noise_sigma: must be a number, not NaN"
expect_rejected duplicate-id 's/- id: S2/- id: S1/' "duplicate sensor id 'S1'"

set +e
"$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/unknown" --system turbo 2> "$work/unknown.err" > /dev/null
code=$?
set -e
{ [ $code -ne 0 ] && grep -q "no system named 'turbo'" "$work/unknown.err" && [ ! -e "$work/unknown" ]; } || fail "unknown system"

echo "argus-sim CLI: all checks passed"
