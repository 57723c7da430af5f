#!/usr/bin/env bash
# Fails when a test of the build has no label: every test is `unit` (in-process GoogleTest, no
# other process) or `integration` (it starts processes), tests/CMakeLists.txt.
# Usage: tools/ci/check-labels.sh [BUILD_DIR]   (default build; after it is built, so that the
# discovered GoogleTest tests are listed)
set -euo pipefail
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
build=$root/${1:-build}
(cd "$build" && ctest --show-only=json-v1) | python3 -c '
import json, sys
tests = json.load(sys.stdin)["tests"]
def labels(t):
    return next((p["value"] for p in t.get("properties", []) if p["name"] == "LABELS"), [])
bad = [t["name"] for t in tests if not set(labels(t)) & {"unit", "integration"}]
kinds = {k: sum(k in labels(t) for t in tests) for k in ("unit", "integration")}
if bad:
    sys.exit("check-labels: tests without a label unit or integration: " + ", ".join(bad))
print("check-labels: %d tests labelled (%d unit, %d integration)" % (len(tests), kinds["unit"], kinds["integration"]))
'
