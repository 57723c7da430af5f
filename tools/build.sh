#!/usr/bin/env bash
# Configures and builds Argus (Ninja, ccache when present): by default a Release build of
# everything in ./build.
# Usage: tools/build.sh [extra cmake -D options...]
# Environment (the CI's other builds, tools/ci/sanitizers.sh):
#   ARGUS_BUILD_DIR      build directory under the source root (default build)
#   ARGUS_BUILD_TYPE     CMAKE_BUILD_TYPE (default Release)
#   ARGUS_BUILD_TARGETS  space-separated targets to build (default: all)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$root/${ARGUS_BUILD_DIR:-build}
# ccache: paths under the clone are hashed relative to it, and the working directory is left
# out of the hash, so that every clone of the repository (a CI's fresh clone in /tmp, a
# worktree) shares the cache entries of the others. The price: debug info of an object taken
# from the cache may name the other clone's build directory.
export CCACHE_BASEDIR=$root CCACHE_NOHASHDIR=true
mkdir -p "$dir"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE="${ARGUS_BUILD_TYPE:-Release}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  "$@" > "$dir.configure.log" || { cat "$dir.configure.log"; exit 1; }
targets=()
read -r -a targets <<< "${ARGUS_BUILD_TARGETS:-}"
cmake --build "$dir" --parallel "$(nproc)" ${targets[@]:+--target "${targets[@]}"}
