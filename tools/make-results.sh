#!/usr/bin/env bash
# Regenerates docs/results.md: every system of the naish2001a/naish2001b scenarios and of the bakhtari2008
# simulated example, run by argus-sim over seeds 1..SEEDS (default 20), the optimality-gap
# study (argus-oracle-gap, 200 instances), aggregated by tools/results/summarize.py.
# Usage: tools/make-results.sh [SEEDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=${1:-20}
for tool in tools/argus-sim tools/argus-train tools/argus-oracle-gap tools/argus-optimize tools/argus-report tools/argus-calibrate tools/bench/argus-ftm-compare; do
  [ -x "$root/build/$tool" ] || { "$root/tools/build.sh"; break; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Every scenario with bakhtari2008's own judge beside ours: the IDDFS over whole proposals, each
# agent at its own best pose (appended to a copy; the systems list ends each shipped scenario).
mkdir -p "$work/scenarios"
ln -s "$root/deploy/policies" "$work/policies"  # the scenarios' relative policy paths
for scenario in naish2001-straight naish2001-parabolic bakhtari2008-sim cell16-straight cell64-straight-m8 cell64-loop laser-straight; do
  cp "$root/deploy/scenarios/$scenario.yaml" "$work/scenarios/$scenario.yaml"
  case $scenario in bakhtari2008-sim) continue ;; esac
  cat >> "$work/scenarios/$scenario.yaml" <<'YAML'
  - {name: fast-agents-iddfs, dispatcher: multi-agent, dynamics: {max_speed: 2.5, max_rot_speed: 2*pi}, multi_agent: {rules: [at-least-one-per-instant, at-most-k-per-instant], judge: iddfs, joint_positioning: false}}
  - {name: slow-agents-iddfs, dispatcher: multi-agent, dynamics: {max_speed: 0.1, max_rot_speed: pi/3}, multi_agent: {rules: [at-least-one-per-instant, at-most-k-per-instant], judge: iddfs, joint_positioning: false}}
YAML
done
# Every system of SCENARIO_FILE over seeds 1..SEEDS into OUT/seed-N.
run_seeds() {  # SCENARIO_FILE OUT
  for seed in $(seq 1 "$seeds"); do
    "$root/build/tools/argus-sim" --scenario "$1" --out "$2/seed-$seed" --seed "$seed" --log-level warn > /dev/null
  done
}
for scenario in naish2001-straight naish2001-parabolic bakhtari2008-sim cell16-straight cell64-straight-m8 cell64-loop laser-straight; do
  run_seeds "$work/scenarios/$scenario.yaml" "$work/$scenario"
done
# The proximity cells' information fusion as naish2001a has it (Cartesian points, no prior) and
# with the tracker's prior alone, to set beside the default (range and bearing with the prior):
# `fusion: {...}` appended to a copy (fusion is not a key there).
declare -A fusion_variants=([eq6a]="{prior: none, measurements: cartesian}" [cartesian-prior]="{measurements: cartesian}")
for variant in "${!fusion_variants[@]}"; do
  mkdir -p "$work/$variant"
  for scenario in naish2001-straight naish2001-parabolic; do
    cp "$root/deploy/scenarios/$scenario.yaml" "$work/$variant/$scenario.yaml"
    printf 'fusion: %s\n' "${fusion_variants[$variant]}" >> "$work/$variant/$scenario.yaml"
    run_seeds "$work/$variant/$scenario.yaml" "$work/$variant/$scenario"
  done
done
# Aiming at the object (issue 16): the same runs with the tracker and replanning rule of the
# earlier scenarios (CV, q = 0.02, naish2001a's replanning test), with the expected-information
# objective, with the sensors re-aimed at every newer forecast, and with the sensors' fix fed
# back to the tracker (alone, with every-prediction, and with both and the expected
# objective), and with the sensors tracking the object with every frame (alone and with
# every-prediction); sed edits of copies (every key edited
# exists in the shipped files).
declare -A aim_variants=(
  [earlier-tracker]='s/^  model: .*/  model: constant-velocity/; s/^  process_noise: .*/  process_noise: 0.02/; /^  manoeuvre_noise:/d; /^  mode_sojourn:/d; s/^tracker:/tracker:\n  replan_rule: new-outside-planned/'
  [expected-objective]='s/^dispatch:/dispatch:\n  objective: expected/'
  [every-prediction]='s/^tracker:/tracker:\n  replan_rule: every-prediction/'
  [fused-feedback]='s/^tracker:/tracker:\n  feedback: fused/'
  [every-prediction-feedback]='s/^tracker:/tracker:\n  feedback: fused\n  replan_rule: every-prediction/'
  [expected-every-prediction-feedback]='s/^dispatch:/dispatch:\n  objective: expected/; s/^tracker:/tracker:\n  feedback: fused\n  replan_rule: every-prediction/'
  [continuous-feedback]='s/^tracker:/tracker:\n  feedback: continuous/'
  [every-prediction-continuous]='s/^tracker:/tracker:\n  feedback: continuous\n  replan_rule: every-prediction/'
  [noise-free-camera]='s/^overhead:/overhead:\n  noise_free: true/'
)
for variant in "${!aim_variants[@]}"; do
  mkdir -p "$work/$variant"
  [ "$variant" = noise-free-camera ] && continue  # the other cells' reference, below
  for scenario in naish2001-straight naish2001-parabolic; do
    sed "${aim_variants[$variant]}" "$work/scenarios/$scenario.yaml" > "$work/$variant/$scenario.yaml"
    run_seeds "$work/$variant/$scenario.yaml" "$work/$variant/$scenario"
  done
done
# Sensors that track with one faulty sensor: the parabola with continuous feedback, a fault
# appended to a copy (faults is not a key there).
declare -A tracking_faults=(
  [stuck]="  - {sensor: S1, kind: stuck, from: 2.0}"
  [bias]="  - {sensor: S2, kind: bias, from: 0, offset: [0.01, -0.01]}"
  [outliers]="  - {sensor: S3, kind: outliers, from: 0, probability: 0.2, sigma: 0.05}"
)
for fault in "${!tracking_faults[@]}"; do
  mkdir -p "$work/continuous-$fault"
  printf 'faults:\n%s\n' "${tracking_faults[$fault]}" |
    cat "$work/continuous-feedback/naish2001-parabolic.yaml" - > "$work/continuous-$fault/naish2001-parabolic.yaml"
  run_seeds "$work/continuous-$fault/naish2001-parabolic.yaml" "$work/continuous-$fault/naish2001-parabolic"
done
# The same on the other shipped cells, with the options that apply to every cell (sensors that
# track are for planar cells: the 3-D scenario refuses them), and with a noise-free overhead
# camera: what an exact forecast would give these dispatchers.
for variant in earlier-tracker every-prediction fused-feedback continuous-feedback every-prediction-continuous \
  noise-free-camera; do
  for scenario in cell16-straight cell64-straight-m8 cell64-loop laser-straight bakhtari2008-sim; do
    [[ $variant == *continuous* && $scenario == bakhtari2008-sim ]] && continue
    sed "${aim_variants[$variant]}" "$work/scenarios/$scenario.yaml" > "$work/$variant/$scenario.yaml"
    run_seeds "$work/$variant/$scenario.yaml" "$work/$variant/$scenario"
  done
done
"$root/build/tools/argus-oracle-gap" exhaustive --instances 200 --seed 1 --log-level warn > "$work/gap.txt"
# The judge at size: under a 20 ms budget against the exact optimum, m = 3 and m = 8.
"$root/build/tools/argus-oracle-gap" at-size --sizes 8,16,32,64 --instances 20 --budget-ms 20 --log-level warn \
  > "$work/gap-at-size.txt"
"$root/build/tools/argus-oracle-gap" at-size --sizes 16,64 --instants 8 --instances 20 --budget-ms 20 --log-level warn \
  | tail -n +3 >> "$work/gap-at-size.txt"

# bakhtari2008 data fusion: the simulated example with 0, 1 and 2 faulty cameras of 4 (faults
# appended to a copy of the scenario), system `fast`, seeds 1..SEEDS.
bakhtari=$root/deploy/scenarios/bakhtari2008-sim.yaml
declare -A faults=(
  [none]=""
  [bias-1]="  - {sensor: C2, kind: bias, from: 0, offset: [0.01, -0.01, 0.005]}"
  [stuck-1]="  - {sensor: C2, kind: stuck, from: 1.0}"
  [outliers-1]="  - {sensor: C2, kind: outliers, from: 0, probability: 0.5, sigma: 0.02}"
  [bias-2]=$'  - {sensor: C2, kind: bias, from: 0, offset: [0.01, -0.01, 0.005]}\n  - {sensor: C3, kind: bias, from: 0, offset: [-0.01, 0.01, 0.0]}'
)
for tag in "${!faults[@]}"; do
  mkdir -p "$work/faults/$tag"
  cp "$bakhtari" "$work/faults/$tag/scenario.yaml"
  [ -z "${faults[$tag]}" ] || printf 'faults:\n%b\n' "${faults[$tag]}" >> "$work/faults/$tag/scenario.yaml"
  for seed in $(seq 1 "$seeds"); do
    "$root/build/tools/argus-sim" --scenario "$work/faults/$tag/scenario.yaml" --system fast \
      --out "$work/faults/$tag/seed-$seed" --seed "$seed" --log-level warn > /dev/null
  done
done

# Cameras that see images (issue 17): the bakhtari2008 example measured from rendered images
# (measurement: image added to a copy), every system, seeds 1..SEEDS; and argus-calibrate's
# calibration, pipeline survey and camera-model fit.
mkdir -p "$work/images"
sed 's/^systems:/measurement:\n  source: image\n\nsystems:/' "$bakhtari" > "$work/images/bakhtari2008-sim.yaml"
run_seeds "$work/images/bakhtari2008-sim.yaml" "$work/images/bakhtari2008-sim"
"$root/build/tools/argus-calibrate" --scenario "$bakhtari" --runs 100 --log-level warn > "$work/calibrate.md"

# naish2001b: optimised initial configurations (argus-optimize), Table 1 and Figs. 4-5.
straight=$root/deploy/scenarios/naish2001-straight.yaml
parabola=$root/deploy/scenarios/naish2001-parabolic.yaml
mkdir -p "$work/optimized"
# Every search also starts from the configurations found before it; then every search runs
# again from all four (FTM finds local optima: a configuration found for one mix can beat the
# one found for another on that other's own objective).
optimize_mix() {  # P1 P2 TAG [--start FILE ...]
  local p1=$1 p2=$2 tag=$3
  shift 3
  "$root/build/tools/argus-optimize" --scenario "$straight" --system slow --out "$work/optimized/$tag.yaml" \
    --trajectory "$straight:$p1" --trajectory "$parabola:$p2" "$@" --log-level warn 2> /dev/null \
    | head -1 > "$work/optimized/$tag.txt"
}
starts=()
for p in "1.0 0.0" "0.0 1.0" "0.9 0.1" "0.5 0.5"; do
  # shellcheck disable=SC2086  # "P1 P2": two words, split on purpose
  set -- $p
  optimize_mix "$1" "$2" "p$1-$2" "${starts[@]}"
  starts+=(--start "$work/optimized/p$1-$2.yaml")
done
firsts=()
for p in "1.0 0.0" "0.0 1.0" "0.9 0.1" "0.5 0.5"; do
  # shellcheck disable=SC2086  # "P1 P2": two words, split on purpose
  set -- $p
  cp "$work/optimized/p$1-$2.yaml" "$work/optimized/first-p$1-$2.yaml"
  firsts+=(--start "$work/optimized/first-p$1-$2.yaml")
done
for p in "1.0 0.0" "0.0 1.0" "0.9 0.1" "0.5 0.5"; do
  # shellcheck disable=SC2086  # "P1 P2": two words, split on purpose
  set -- $p
  optimize_mix "$1" "$2" "p$1-$2" "${firsts[@]}"
done
for p in "1.0 0.0" "0.9 0.1" "0.5 0.5" "0.0 1.0"; do
  # shellcheck disable=SC2086  # "P1 P2": two words, split on purpose
  set -- $p
  tag=p$1-$2
  # Each configuration then meets both trajectories.
  "$root/build/tools/argus-sim" --scenario "$work/optimized/$tag.yaml" --system slow --out "$work/optimized/$tag-straight" \
    --log-level warn > /dev/null
  # The parabola's path in the same cell, its tracker kept, as the search weighed it.
  python3 "$root/tools/results/scenario_copy.py" trajectory "$work/optimized/$tag.yaml" "$parabola" \
    "$work/optimized/$tag-parabolic.yaml"
  "$root/build/tools/argus-sim" --scenario "$work/optimized/$tag-parabolic.yaml" --system slow \
    --out "$work/optimized/$tag-parabolic" --log-level warn > /dev/null
done
# Table 1: each system from the given configuration, its mirror image and the configurations
# found for the faster systems before it (the slow system also from the (1, 0) search above,
# which is the same problem).
chain=(--start "$work/optimized/p1.0-0.0.yaml")
for system in fast medium slow rotate-only static; do
  "$root/build/tools/argus-optimize" --scenario "$straight" --system "$system" --out "$work/optimized/$system.yaml" \
    "${chain[@]}" --log-level warn 2> /dev/null | head -1 > "$work/optimized/$system.txt"
  "$root/build/tools/argus-sim" --scenario "$work/optimized/$system.yaml" --system "$system" \
    --out "$work/optimized/run-$system" --log-level warn > /dev/null
  chain+=(--start "$work/optimized/$system.yaml:$system")
done
# Table 1 like for like: the same chain on the expected (noise-free) trajectory, as naish2001b's
# simulations in the loop had it, each search also starting from the noisy chain's results.
sed 's/^overhead:/overhead:\n  noise_free: true/' "$straight" > "$work/scenarios/noise-free-straight.yaml"
for system in fast medium slow rotate-only static; do
  "$root/build/tools/argus-optimize" --scenario "$work/scenarios/noise-free-straight.yaml" --system "$system" \
    --out "$work/optimized/noise-free-$system.yaml" "${chain[@]}" --log-level warn 2> /dev/null \
    | head -1 > "$work/optimized/noise-free-$system.txt"
  chain+=(--start "$work/optimized/noise-free-$system.yaml:$system")
done
# Then passes in which every system searches again from every system's latest noise-free result
# (a faster system can take a slower one's configuration, a slower one a faster one's), until a
# pass changes no v_c, at most four more: FTM finds local optima, and a configuration found later
# can lead another system's search higher. Each search starts from its own result too, so no v_c
# falls.
systems=(fast medium slow rotate-only static)
for system in "${systems[@]}"; do
  cp "$work/optimized/noise-free-$system.yaml" "$work/optimized/noise-free-first-$system.yaml"
done
for pass in 2 3 4 5; do
  for system in "${systems[@]}"; do
    cp "$work/optimized/noise-free-$system.yaml" "$work/optimized/noise-free-previous-$system.yaml"
    cp "$work/optimized/noise-free-$system.txt" "$work/optimized/noise-free-previous-$system.txt"
  done
  for system in "${systems[@]}"; do
    starts=()
    for other in "${systems[@]}"; do starts+=(--start "$work/optimized/noise-free-previous-$other.yaml:$other"); done
    "$root/build/tools/argus-optimize" --scenario "$work/scenarios/noise-free-straight.yaml" --system "$system" \
      --out "$work/optimized/noise-free-$system.yaml" "${starts[@]}" --log-level warn 2> /dev/null \
      | head -1 > "$work/optimized/noise-free-$system.txt"
  done
  changed=0
  for system in "${systems[@]}"; do
    [ "$(cut -d' ' -f2 "$work/optimized/noise-free-previous-$system.txt")" = "$(cut -d' ' -f2 "$work/optimized/noise-free-$system.txt")" ] \
      || changed=1
  done
  if [ "$changed" = 0 ]; then
    echo "$pass converged" > "$work/optimized/noise-free-passes.txt"
    break
  fi
  echo "$pass limit" > "$work/optimized/noise-free-passes.txt"
done
for system in "${systems[@]}"; do
  "$root/build/tools/argus-sim" --scenario "$work/optimized/noise-free-$system.yaml" --system "$system" \
    --out "$work/optimized/noise-free-run-$system" --log-level warn > /dev/null
done
# What greedy positioning does to a slow system: the slow system from rotate-only's noise-free
# configuration, instant by instant.
python3 "$root/tools/results/scenario_copy.py" poses "$work/optimized/noise-free-rotate-only.yaml" rotate-only:slow \
  "$work/optimized/noise-free-slow-on-rotate-only.yaml"
"$root/build/tools/argus-sim" --scenario "$work/optimized/noise-free-slow-on-rotate-only.yaml" --system slow \
  --out "$work/optimized/noise-free-run-slow-on-rotate-only" --log-level warn > /dev/null
# Table 1 with the fixed carriages chosen too (argus-optimize --choose-fixed-carriages), from every
# first-pass and final result: the systems whose carriages move (rotate-only and static have none
# to fix, so their searches above are already this one).
for system in fast medium slow; do
  starts=()
  for other in "${systems[@]}"; do
    starts+=(--start "$work/optimized/noise-free-first-$other.yaml:$other" --start "$work/optimized/noise-free-$other.yaml:$other")
  done
  "$root/build/tools/argus-optimize" --scenario "$work/scenarios/noise-free-straight.yaml" --system "$system" \
    --out "$work/optimized/noise-free-choose-$system.yaml" "${starts[@]}" --choose-fixed-carriages --log-level warn \
    2> /dev/null | sed -n '1,2p' > "$work/optimized/noise-free-choose-$system.txt"
  "$root/build/tools/argus-sim" --scenario "$work/optimized/noise-free-choose-$system.yaml" --system "$system" \
    --out "$work/optimized/noise-free-choose-run-$system" --log-level warn > /dev/null
done
# naish2004: a policy per system (static to 0.2 m/s, pi/2 rad/s), trained as naish2004 did from
# the configuration naish2001b's method found for that system (the noisy Table 1 chain above), by
# argus-train on noisy copies of the straight line: ours (the fusion subset positioned jointly
# after the learned actions) and naish2004's (each sensor at its own action's goal). Then the
# learned, heuristic and agent-based dispatchers with the same dynamics and configuration on
# both trajectories, seeds 1..SEEDS.
mkdir -p "$work/rl"
for system in static rotate-only slow medium; do
  optimized=$work/optimized/$system.yaml
  python3 "$root/tools/results/scenario_copy.py" learned "$optimized" "$system" "$work/rl/$system-straight.yaml"
  python3 "$root/tools/results/scenario_copy.py" path "$work/rl/$system-straight.yaml" "$parabola" \
    "$work/rl/$system-parabolic.yaml"
  "$root/build/tools/argus-train" --scenario "$optimized" --system "$system" \
    --episodes 400 --seed 1 --out "$work/rl/$system.json" --curve "$work/rl/$system-curve.csv" --log-level warn \
    2> /dev/null | head -1 > "$work/rl/$system.txt"
  "$root/build/tools/argus-train" --scenario "$optimized" --system "$system" --joint-positioning false \
    --episodes 400 --seed 1 --out "$work/rl/$system-own.json" --log-level warn > /dev/null 2>&1
  for trajectory in straight parabolic; do
    for seed in $(seq 1 "$seeds"); do
      out=$work/rl/naish2001-$trajectory/seed-$seed
      "$root/build/tools/argus-sim" --scenario "$work/rl/$system-$trajectory.yaml" --system "$system-rl" --system "$system" \
        --system "$system-agents" --policy "$work/rl/$system.json" --out "$out" --seed "$seed" --log-level warn > /dev/null
      "$root/build/tools/argus-sim" --scenario "$work/rl/$system-$trajectory.yaml" --system "$system-rl-own" \
        --policy "$work/rl/$system-own.json" --out "$out" --seed "$seed" --log-level warn > /dev/null
    done
  done
done
"$root/build/tools/bench/argus-ftm-compare" > "$work/ftm.md"
# Snapshots of the optimised configurations at the first demand instant (naish2001a Fig. 8 style).
mkdir -p "$root/docs/figures"
for system in medium slow rotate-only static; do
  "$root/build/tools/argus-report" "$work/optimized/run-$system" --at 0 --no-animation --log-level warn > /dev/null
  cp "$work/optimized/run-$system/1-naish2001-straight-$system-demand0.png" "$root/docs/figures/initial-$system.png"
done
# bakhtari2008 Figs. 14-15 analogues (matplotlib: Debian's python3-matplotlib).
/usr/bin/python3 "$root/tools/results/figures.py" fusion "$work/bakhtari2008-sim" "$root/docs/figures"
# naish2004 Figs. 3-4 analogues.
/usr/bin/python3 "$root/tools/results/figures.py" rl "$work/rl" "$root/docs/figures"
python3 "$root/tools/results/summarize.py" "$work" "$seeds" > "$root/docs/results.md.new"
mv "$root/docs/results.md.new" "$root/docs/results.md"
echo "wrote docs/results.md ($seeds seeds per scenario)"
