#!/usr/bin/env bash
# Every shell script of the repository through shellcheck: zero findings. A finding is fixed, or
# disabled on its line with `# shellcheck disable=SCnnnn  # why`.
# The scripts: every tracked *.sh and .ci/run. Sourced files are followed (-x).
set -euo pipefail
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
cd "$root"
mapfile -t scripts < <(git ls-files '*.sh' .ci/run)
shellcheck -x "${scripts[@]}"
echo "shellcheck: ${#scripts[@]} scripts, no findings"
