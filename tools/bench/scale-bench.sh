#!/usr/bin/env bash
# The DDS cluster at scale (issue 13): 16 and 64 sensor agents as processes on this host.
#   1. Start-up: how long after the world started every agent was ready and matched
#      (OUT/<system>/timing.json, startup_*), with simple multicast discovery
#      (deploy/dds/udp-only.xml) and with a Fast DDS discovery server
#      (deploy/dds/discovery-server.xml, started by argus-launch --discovery-server), and the
#      largest agent's peak memory (OUT/<system>/agents.json) and the server's.
#   2. Real time on the 64-sensor cell deploy/scenarios/cell64-loop.yaml (100 demand instants
#      0.2 s apart), RUNS (3) runs per system, over the discovery server: the demand instants each
#      run missed (coordination "missed" in demands.csv), the judge's fallbacks for the agents,
#      and the largest agent's peak memory.
#   3. One lockstep run of the same cell for comparison: wall-clock time and round latencies.
# Prints markdown tables (progress on stderr). Its discovery server listens on port 20000 + DOMAIN.
# Usage: [RUNS=3] [SYSTEMS="fast fast-agents"] [BUILD=build] [KEEP=DIR] tools/bench/scale-bench.sh [DOMAIN]
#   KEEP=DIR keeps every run's files (results, logs) in DIR instead of a temporary directory.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
domain=${1:-160}
build=${BUILD:-$root/build}
runs=${RUNS:-3}
systems=${SYSTEMS:-fast fast-agents}
launch=$build/tools/argus-launch
work=${KEEP:-$(mktemp -d)}
mkdir -p "$work"
launcher=""
cleanup() {
  # argus-launch stops its agents and its discovery server when it is told to stop.
  if [ -n "$launcher" ] && kill -0 "$launcher" 2> /dev/null; then
    kill -TERM "$launcher" 2> /dev/null || true
    wait "$launcher" 2> /dev/null || true
  fi
  [ -n "${KEEP:-}" ] || rm -rf "$work"
}
trap cleanup EXIT

# The 16-sensor version of the real-time cell, written by tools/cells/make-cells.py's own
# functions (the 64-sensor one ships in deploy/scenarios/).
python3 - "$root/tools/cells/make-cells.py" "$work/cell16-loop.yaml" <<'PY'
import importlib.util, sys
spec = importlib.util.spec_from_file_location("make_cells", sys.argv[1])
cells = importlib.util.module_from_spec(spec)
spec.loader.exec_module(cells)
text = cells.cell("cell16-loop", 16, 3, 0.2, cells.loop_trajectory(2), cells.LOOP_POINTS[0],
                  "The loop of cell64-loop met by 16 sensors.",
                  "16 proximity sensors on two rails, two laps of a rectangle, 100 demand instants 0.2 s apart, k = 3, m = 3.",
                  demands=100)
open(sys.argv[2], "w").write(text)
PY
cell64=$root/deploy/scenarios/cell64-loop.yaml
# A discovery server of its own for this benchmark: the shipped profile with a port from the domain.
server_profile=$work/discovery-server.xml
sed "s#<port>11811</port>#<port>$((20000 + domain))</port>#" "$root/deploy/dds/discovery-server.xml" > "$server_profile"
grep -q "<port>$((20000 + domain))</port>" "$server_profile" || { echo "could not make the server profile" >&2; exit 1; }

# run OUT SCENARIO SYSTEM CLOCK DISCOVERY(simple|server): one argus-launch run; its status in OUT/status.
run() {
  local out=$1 scenario=$2 system=$3 clock=$4 discovery=$5
  local flags=(--scenario "$scenario" --out "$out" --system "$system" --clock "$clock" --domain "$domain" --log-level warn)
  if [ "$discovery" = server ]; then flags+=(--profile "$server_profile" --discovery-server)
  else flags+=(--profile "$root/deploy/dds/udp-only.xml"); fi
  echo "$(date +%T) $system $clock $discovery $(basename "$scenario") -> $out" >&2
  local status=0 start end
  rm -rf "$out"
  start=$(date +%s.%N)
  timeout 600 "$launch" "${flags[@]}" > "$out.stdout" 2> "$out.stderr" &
  launcher=$!
  wait "$launcher" || status=$?
  launcher=""
  end=$(date +%s.%N)
  mkdir -p "$out"
  echo "$status" > "$out/status"
  python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$end" > "$out/wall_s"
}

# Summarises the runs OUT... of SYSTEM as one table row after LABEL.
row() {
  local kind=$1 label=$2 system=$3; shift 3
  python3 - "$kind" "$label" "$system" "$@" <<'PY'
import csv, json, os, sys
kind, label, system, outs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
ready, matched, missed, fallbacks, rss, server_rss, notes, instants = [], [], [], [], 0, 0, [], 0
for out in outs:
    d = os.path.join(out, system)
    status = open(os.path.join(out, "status")).read().strip()
    if status != "0":
        err = open(out + ".stderr").read().strip().splitlines()
        notes.append(f"launcher status {status}: {err[-1] if err else ''}")
    try:
        t = json.load(open(os.path.join(d, "timing.json")))
        ready.append(t["startup_all_ready_s"]); matched.append(t["startup_matched_s"])
        rows = list(csv.DictReader(open(os.path.join(d, "demands.csv"))))
        instants = len(rows)
        missed.append(sum(r["coordination"] == "missed" for r in rows))
        fallbacks.append(sum(r["coordination"].startswith("fallback") for r in rows))
        rss = max(rss, max(a["max_rss_kb"] for a in json.load(open(os.path.join(d, "agents.json")))))
        if os.path.exists(os.path.join(d, "discovery-server.json")):
            server_rss = max(server_rss, json.load(open(os.path.join(d, "discovery-server.json")))["max_rss_kb"])
    except (OSError, KeyError, ValueError) as e:
        notes.append(f"no results ({e.__class__.__name__})")
fmt = lambda xs: ", ".join(f"{x:.1f}" for x in xs) or "–"
note = f" ({'; '.join(notes)})" if notes else ""
server = f"{server_rss / 1024:.1f} MB" if server_rss else "–"
if kind == "startup":
    print(f"| {label} | {fmt(ready)} s | {fmt(matched)} s | {rss / 1024:.1f} MB | {server} | {', '.join(map(str, missed)) or '–'}{note} |")
else:
    judge = ", ".join(map(str, fallbacks)) if system.endswith("agents") else "– (no judge)"
    print(f"| {label} | {len(outs)} × {instants} | {', '.join(map(str, missed)) or '–'} | {judge} | {fmt(matched)} s | "
          f"{rss / 1024:.1f} MB | {server}{note} |")
PY
}

echo "Start-up of the heuristic system (fast) in real time, one run per case: seconds from the world's start until every agent was ready and until the world's endpoints matched theirs (the first tick follows)."
echo
echo "| cell, discovery | every agent ready | matched | largest agent RSS | discovery server RSS | missed of 100 |"
echo "|---|---|---|---|---|---|"
for n in 16 64; do
  scenario=$([ "$n" = 16 ] && echo "$work/cell16-loop.yaml" || echo "$cell64")
  for discovery in simple server; do
    out=$work/startup-$n-$discovery
    run "$out" "$scenario" fast realtime "$discovery"
    label="n = $n, $([ "$discovery" = simple ] && echo "simple (udp-only.xml)" || echo "discovery server (discovery-server.xml)")"
    row startup "$label" fast "$out"
  done
done

echo
echo "Real time on cell64-loop (64 sensor agents, Δ = 0.2 s, 100 demand instants), discovery server, $runs runs per system."
echo
echo "| system | runs × demand instants | missed, per run | judge fallbacks, per run | matched after | largest agent RSS | discovery server RSS |"
echo "|---|---|---|---|---|---|---|"
for system in $systems; do
  outs=()
  for i in $(seq 1 "$runs"); do
    out=$work/rt-$system-$i
    run "$out" "$cell64" "$system" realtime server
    outs+=("$out")
  done
  row realtime "$system" "$system" "${outs[@]}"
done

echo
echo "Lockstep on cell64-loop, discovery server, one run of fast: wall-clock time and round latency (tick -> decision)."
out=$work/lockstep
run "$out" "$cell64" fast lockstep server
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
t = json.load(open(f"{out}/fast/timing.json"))
wall = float(open(f"{out}/wall_s").read())
print(f"\nlockstep fast: launcher status {open(out + '/status').read().strip()}, {wall:.1f} s wall clock for {t['rounds']} rounds "
      f"({t['plan_rounds']} planning); median round {t['median_us'] / 1000:.1f} ms, p99 {t['p99_us'] / 1000:.1f} ms; "
      f"planning rounds median {t['plan_median_us'] / 1000:.1f} ms, p99 {t['plan_p99_us'] / 1000:.1f} ms; "
      f"matched after {t['startup_matched_s']:.1f} s")
PY
