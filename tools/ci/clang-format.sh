#!/usr/bin/env bash
# clang-format 14 (.clang-format) on the C++ lines changed since the lint base (.ci/README.md):
# `git clang-format --diff` formats only the changed lines, so the hand-formatted tree is not
# reformatted wholesale. Fails with the diff to apply (run `git clang-format-14 BASE` to apply it).
set -euo pipefail
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
cd "$root"
base=$(lint_base)
mapfile -t files < <(changed_files '*.cpp' '*.hpp' '*.h' '*.c')
if [ ${#files[@]} -eq 0 ]; then
  echo "clang-format: no C++ file changed since $base"
  exit 0
fi
diff=$(git clang-format-14 --binary clang-format-14 --diff --extensions cpp,hpp,h,c "$base" -- "${files[@]}" || true)
if [ -n "$diff" ] && ! grep -q '^clang-format did not modify any files$\|^no modified files to format$' <<< "$diff"; then
  echo "$diff"
  echo "clang-format: the changed lines above are not formatted as .clang-format says" >&2
  exit 1
fi
echo "clang-format: the changed lines of ${#files[@]} files (since $base) are formatted"
