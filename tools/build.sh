#!/usr/bin/env bash
# Configures and builds Argus in ./build (Release, Ninja, ccache when present).
# Usage: tools/build.sh [extra cmake -D options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" > "$root/build.configure.log" \
  || { cat "$root/build.configure.log"; exit 1; }
cmake --build "$root/build" --parallel "$(nproc)"
