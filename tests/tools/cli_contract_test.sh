#!/usr/bin/env bash
# Every Argus executable's command line (argus::standard_cli, argus::parse_cli): --version prints
# the version and commit and exits 0; --help shows defaults and the exit statuses and exits 0; a
# missing required flag, a bad value and an unknown argument each exit 2 (bad input) with
# CLI11's message. And what the executables write records the build: summary.json's "argus".
# Usage: cli_contract_test.sh ARGUS_SIM SOURCE_DIR EXECUTABLE...
set -euo pipefail
sim=$1 src=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
status_of() {  # runs "$@" (at most 60 s) with output to $work/out, prints its exit status
  set +e
  timeout 60 "$@" > "$work/out" 2>&1
  local code=$?
  set -e
  echo "$code"
}
for exe in "$@"; do
  name=$(basename "$exe")
  [ "$(status_of "$exe" --version)" = 0 ] || fail "$name --version: exit status is not 0"
  grep -Eq '^argus [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]{12}(-dirty)?|unknown)\)' "$work/out" \
    || fail "$name --version printed: $(cat "$work/out")"
  [ "$(status_of "$exe" --help)" = 0 ] || fail "$name --help: exit status is not 0"
  grep -q "Exit status: 0 done; 1 failure; 2 bad input" "$work/out" || fail "$name --help: no exit-status footer"
  [ "$(status_of "$exe" --no-such-flag)" = 2 ] || fail "$name --no-such-flag: exit status is not 2"
  [ -s "$work/out" ] || fail "$name --no-such-flag: no message"
done
# Defaults in --help, an unexpected argument, a missing required flag and a bad value, on argus-sim.
"$sim" --help > "$work/help"
grep -Eq -- '--log-level.*=info' "$work/help" || fail "argus-sim --help does not show --log-level's default"
[ "$(status_of "$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/x" --no-such-flag)" = 2 ] \
  || fail "argus-sim with an unexpected argument: exit status is not 2"
grep -q -- "--no-such-flag" "$work/out" || fail "the unexpected argument is not named: $(cat "$work/out")"
[ "$(status_of "$sim" --out "$work/x")" = 2 ] || fail "argus-sim without --scenario: exit status is not 2"
grep -q -- "--scenario is required" "$work/out" || fail "missing --scenario: $(cat "$work/out")"
[ "$(status_of "$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/x" --seed minus-one)" = 2 ] \
  || fail "argus-sim --seed minus-one: exit status is not 2"
[ ! -e "$work/x" ] || fail "a refused command line wrote output"
"$sim" --scenario "$src/deploy/scenarios/naish2001-straight.yaml" --out "$work/run" --system slow --log-level warn > /dev/null
/usr/bin/python3 - "$work/run/slow/summary.json" <<'PY' || fail "summary.json does not record the build"
import json, re, sys
build = json.load(open(sys.argv[1]))["argus"]
assert re.fullmatch(r"[0-9]+\.[0-9]+\.[0-9]+", build["version"]), build
assert re.fullmatch(r"[0-9a-f]{12}(-dirty)?|unknown", build["commit"]), build
PY
echo "PASS: $# executables' command lines; summary.json records the build"
