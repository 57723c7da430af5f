#!/usr/bin/env bash
# clang-tidy 14 (.clang-tidy) on the project's own C++ sources (common/src, agents, tools; never
# generated code) that changed since the lint base (.ci/README.md), with the compile commands of
# the Release build (tools/build.sh writes build/compile_commands.json), two files at a time.
# Why not every file: clang-tidy takes 15-20 s of CPU per source here (Eigen, OpenCV and Fast DDS
# headers), about 12 minutes for the 88 sources on two cores, which the CI's budget does not
# hold. Headers are checked through the sources that include them (HeaderFilterRegex).
# Usage: tools/ci/clang-tidy.sh [BUILD_DIR]   (default build)
set -euo pipefail
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
cd "$root"
build=${1:-build}
[ -s "$build/compile_commands.json" ] || { echo "clang-tidy: no $build/compile_commands.json (run tools/build.sh)" >&2; exit 2; }
base=$(lint_base)
mapfile -t files < <(changed_files 'common/src/*.cpp' 'agents/*.cpp' 'tools/*.cpp')
if [ ${#files[@]} -eq 0 ]; then
  echo "clang-tidy: no source of common/src, agents or tools changed since $base"
  exit 0
fi
# run-clang-tidy runs them in parallel and fails when any finding is reported (WarningsAsErrors).
run-clang-tidy-14 -p "$build" -j "$(nproc)" -quiet "${files[@]/#/$root/}" > "$build/clang-tidy.log" 2>&1 ||
  { grep -E 'error:|warning:' "$build/clang-tidy.log" | sort -u; echo "clang-tidy: findings above (full log: $build/clang-tidy.log)" >&2; exit 1; }
echo "clang-tidy: ${#files[@]} sources changed since $base, no findings"
