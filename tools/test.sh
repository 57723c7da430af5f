#!/usr/bin/env bash
# The test command of the README and the whole CI gate (.ci/run runs it on a clean clone):
# installs what is missing, then, stopping at the first step that fails,
#   - shellcheck   every shell script                                  tools/ci/shellcheck.sh
#   - clang-format the C++ lines changed since .ci/base                 tools/ci/clang-format.sh
#   - build        Release, g++, everything, in ./build                 tools/build.sh
#   - labels       every test labelled unit or integration              tools/ci/check-labels.sh
#   - clang-tidy   the C++ sources changed since .ci/base               tools/ci/clang-tidy.sh
#   - ctest        every test of the Release build, in parallel
#   - asan         clang++ Debug -O1, ASan+UBSan, DDS off: the unit tests  tools/ci/sanitizers.sh asan
#   - tsan         g++ -O1, TSan: the tests of the DDS seam             tools/ci/sanitizers.sh tsan
# and prints each step's time. ARGUS_GATE_STEPS="build ctest" runs only the steps named.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
steps=${ARGUS_GATE_STEPS:-shellcheck clang-format build labels clang-tidy ctest asan tsan}
"$root/tools/install-deps.sh"

times=()
step() {  # NAME COMMAND...
  local name=$1 began
  shift
  [[ " $steps " == *" $name "* ]] || return 0
  echo "=== gate: $name"
  began=$(date +%s)
  "$@"
  times+=("$(printf '%-13s %5d s' "$name" $(($(date +%s) - began)))")
}

ctest_release() { (cd "$root/build" && ctest --output-on-failure --parallel "$(nproc)" --timeout 600); }

began=$(date +%s)
step shellcheck "$root/tools/ci/shellcheck.sh"
step clang-format "$root/tools/ci/clang-format.sh"
step build "$root/tools/build.sh"
step labels "$root/tools/ci/check-labels.sh"
step clang-tidy "$root/tools/ci/clang-tidy.sh"
step ctest ctest_release
step asan "$root/tools/ci/sanitizers.sh" asan
step tsan "$root/tools/ci/sanitizers.sh" tsan
echo "=== gate passed; time per step:"
printf '  %s\n' "${times[@]}"
echo "  total         $(($(date +%s) - began)) s"
