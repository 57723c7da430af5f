# shellcheck shell=bash
# What the CI steps share (source it).

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# The commit the lint steps compare with: ARGUS_LINT_BASE, else the one .ci/base records
# (.ci/README.md). Fails if the clone does not have it (a shallow clone: fetch more history).
lint_base() {
  local base=${ARGUS_LINT_BASE:-$(tr -d '[:space:]' < "$root/.ci/base")}
  git -C "$root" cat-file -e "$base^{commit}" 2> /dev/null ||
    { echo "ci: the lint base $base is not in this clone (shallow? git fetch --unshallow)" >&2; exit 2; }
  echo "$base"
}

# The files (paths from the root) that differ between the lint base and the working tree and
# still exist, among those git pathspecs PATTERN... match.
changed_files() {
  local base
  base=$(lint_base)
  git -C "$root" diff --name-only --diff-filter=d "$base" -- "$@"
}
