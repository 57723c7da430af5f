# What the integration tests share (source it): failing with a message, and waiting for a
# line in a log with a timeout instead of sleeping and hoping.

fail() { echo "FAIL: $*" >&2; exit 1; }

# Waits until the file LOG holds a line matching PATTERN (grep -E), up to SECONDS; fails with
# the log's tail if it never does.
wait_for_line() {
  local log=$1 pattern=$2 seconds=$3
  for _ in $(seq 1 $((seconds * 10))); do
    grep -Eq "$pattern" "$log" 2> /dev/null && return 0
    sleep 0.1
  done
  fail "no line matching '$pattern' in $log after $seconds s: $(tail -5 "$log" 2> /dev/null)"
}

# Writes OUT: the straight-line scenario renamed NAME, with DEMANDS demand instants (default
# 20: 12 s of wall-clock time in real time; they are 0.6 s apart).
long_scenario() {  # NAME SOURCE_DIR OUT [DEMANDS]
  local name=$1 src=$2 out=$3 demands=${4:-20}
  sed -e "s/^name: naish2001-straight/name: $name/" -e "s/^  first_demand: 0.6 /  first_demand: 0.6\n  demands: $demands\n /" \
    "$src/deploy/scenarios/naish2001-straight.yaml" > "$out"
  grep -q "demands: $demands" "$out" || fail "could not make $out"
}
