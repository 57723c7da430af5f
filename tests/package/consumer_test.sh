#!/usr/bin/env bash
# A separate project (tests/package/consumer) finds the installed Argus with
# find_package(Argus CONFIG), links Argus::core (and Argus::dds), loads a scenario from the
# installed share dir and runs a learned system whose policy the scenario names by a relative
# path: its mean v_n equals the installed argus-sim's. The version file refuses 0.2 and 1.0.
# Usage: consumer_test.sh SOURCE_DIR PREFIX WORK VERSION WITH_DDS(ON|OFF)
set -euo pipefail
src=$(realpath "$1") prefix=$(realpath "$2") work=$(realpath -m "$3") version=$4 with_dds=$5
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"

configure() {  # BUILD_DIR [CMAKE ARGS...]: configure the consumer against PREFIX alone
  local dir=$1
  shift
  local launcher=()
  if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S "$src/tests/package/consumer" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON "${launcher[@]}" "$@"
}

configure "$work/build" > "$work/configure.log" 2>&1 || fail "configure failed: $(tail -20 "$work/configure.log")"
found=$(sed -n 's/^Argus_DIR:PATH=//p' "$work/build/CMakeCache.txt")
[[ $(realpath "$found") == $(realpath "$prefix")/* ]] || fail "Argus found at $found, not in $prefix"
cmake --build "$work/build" > "$work/build.log" 2>&1 || fail "build failed: $(tail -30 "$work/build.log")"

out=$("$work/build/argus-consumer" naish2001-straight.yaml slow-rl) || fail "argus-consumer failed: $out"
echo "$out"
grep -qx "version argus $version (commit .*)" <<< "$out" || fail "no version line for $version"
grep -qx "scenario naish2001-straight sensors 4 systems [0-9]*" <<< "$out" || fail "scenario line"
mean=$(sed -n 's/^system slow-rl demands [1-9][0-9]* mean_v_n //p' <<< "$out")
[[ -n $mean ]] || fail "no system line"

"$prefix/bin/argus-sim" --scenario "$prefix/share/argus/scenarios/naish2001-straight.yaml" --system slow-rl \
  --out "$work/sim" > /dev/null 2>&1 || fail "the installed argus-sim failed"
/usr/bin/python3 - "$work/sim/slow-rl/summary.json" "$mean" <<'PY' || fail "mean v_n differs from argus-sim's"
import json, sys
summary = json.load(open(sys.argv[1]))
sim, consumer = summary["mean_v_n"], float(sys.argv[2])
print(f"mean v_n: argus-sim {sim!r}, consumer {consumer!r}")
sys.exit(0 if abs(sim - consumer) <= 1e-12 * max(1.0, abs(sim)) else 1)
PY

if [[ $with_dds == ON ]]; then
  dds=$("$work/build/argus-consumer-dds") || fail "argus-consumer-dds failed"
  echo "$dds"
  grep -qx "protocol [0-9]* topics [1-9][0-9]* tick_round 7" <<< "$dds" || fail "DDS consumer output: $dds"
else
  [[ ! -e $work/build/argus-consumer-dds ]] || fail "a DDS consumer was built against a package without DDS"
fi

# The version file: 0.1.z accepts 0.1, refuses another minor and another major.
for wanted in 0.2 1.0; do
  if configure "$work/build-$wanted" -DARGUS_REQUIRED_VERSION="$wanted" > "$work/configure-$wanted.log" 2>&1; then
    fail "find_package(Argus $wanted) accepted version $version"
  fi
  # CMake names the package it considered and the version its version file gave.
  grep -q "ArgusConfig.cmake, version: $version" "$work/configure-$wanted.log" ||
    fail "refusing $wanted: $(cat "$work/configure-$wanted.log")"
done
echo "consumer built against $prefix and checked"
