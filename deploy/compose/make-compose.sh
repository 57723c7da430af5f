#!/usr/bin/env bash
# Writes the compose files shipped in deploy/ from the topology argus-launch runs
# (`argus-launch --print-compose`), so they never say other than the launcher. With --check it
# writes nothing: it fails, showing the difference, when a shipped file is not what the launcher
# prints now, or when deploy/compose/ holds a compose file it does not make (ctest
# compose_files_current).
# Usage: deploy/compose/make-compose.sh [--check] [ARGUS_LAUNCH]
#   ARGUS_LAUNCH: the launcher to ask, default build/tools/argus-launch.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
check=false
if [ "${1:-}" = --check ]; then
  check=true
  shift
fi
launch=${1:-$root/build/tools/argus-launch}
[ -x "$launch" ] || { echo "make-compose: no launcher at $launch (build first, or pass its path)" >&2; exit 2; }
# The flags name files relative to the repository root, which is the image's WORKDIR too.
cd "$root"

# Each file: its path, the repository root seen from its directory, and the run it starts.
# Every run shares the host's loopback profile, domain 7 and the world's output under runs/compose.
files=(
  "deploy/docker-compose.yml|..|--scenario deploy/scenarios/naish2001-straight.yaml --system slow"
  "deploy/compose/naish2001-straight-slow.yml|../..|--scenario deploy/scenarios/naish2001-straight.yaml --system slow"
  "deploy/compose/bakhtari2008-sim-fast.yml|../..|--scenario deploy/scenarios/bakhtari2008-sim.yaml --system fast"
)
shared=(--domain 7 --profile deploy/dds/loopback.xml --timeout 60 --log-level info --out runs/compose)

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
made=()
for entry in "${files[@]}"; do
  IFS='|' read -r file compose_root run <<< "$entry"
  made+=("$file")
  read -r -a run_flags <<< "$run"
  "$launch" --print-compose --compose-root "$compose_root" "${run_flags[@]}" "${shared[@]}" > "$scratch/new.yml"
  if ! $check; then
    mkdir -p "$(dirname "$file")"
    mv "$scratch/new.yml" "$file"
    echo "make-compose: wrote $file"
  elif ! diff -u "$file" "$scratch/new.yml"; then
    echo "make-compose: $file is not what argus-launch --print-compose prints (run deploy/compose/make-compose.sh)" >&2
    status=1
  fi
done
# A compose file nobody regenerates would drift from the launcher unnoticed.
for file in deploy/compose/*.yml; do
  if [[ ! " ${made[*]} " == *" $file "* ]]; then
    echo "make-compose: $file is not made by this script: add it to its list or remove it" >&2
    status=1
  fi
done
exit $status
