#!/usr/bin/env bash
# argus-report on a small run: every expected figure exists and is a PNG of sane size, the
# HTML references only files that exist, and headless Chromium renders it to a screenshot
# that is not blank (skipped, saying so, where Chromium is absent).
# Usage: report_test.sh ARGUS_SIM ARGUS_REPORT SOURCE_DIR
set -euo pipefail
sim=$1 report=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
py=/usr/bin/python3

"$sim" --scenario "$src/deploy/scenarios/naish2001-parabolic.yaml" --out "$work/run" --system slow --system static \
  --log-level warn > /dev/null
"$report" "$work/run" --snapshots 2 --log-level warn > "$work/stdout"
grep -q "Report: .*report.html" "$work/stdout" || fail "no report path printed"
html=$work/run/report.html
[ -s "$html" ] || fail "no report.html"

# Every chart and snapshot, as PNG files of sane size and dimensions.
expected=(1-naish2001-parabolic-v_n.png 1-naish2001-parabolic-v_f.png 1-naish2001-parabolic-v_n_true.png
          1-naish2001-parabolic-slow-sensors.png 1-naish2001-parabolic-static-sensors.png
          1-naish2001-parabolic-slow-demand0.png 1-naish2001-parabolic-slow-demand12.png)
for f in "${expected[@]}"; do
  [ -f "$work/run/$f" ] || fail "missing figure $f"
done
"$py" - "$work/run" <<'PY' || fail "a figure is not a sane PNG"
import struct, sys
from pathlib import Path
for png in Path(sys.argv[1]).glob("*.png"):
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{png.name}: not a PNG"
    width, height = struct.unpack(">II", data[16:24])
    assert 200 <= width <= 4000 and 150 <= height <= 4000, f"{png.name}: {width}x{height}"
    assert len(data) > 5000, f"{png.name}: only {len(data)} bytes"
PY

# Every src/href of the HTML names a file that exists.
"$py" - "$html" <<'PY' || fail "report.html references a missing file"
import re, sys
from pathlib import Path
html = Path(sys.argv[1])
refs = re.findall(r'(?:src|href)="([^"]+)"', html.read_text())
assert refs, "no references at all"
missing = [r for r in refs if not (html.parent / r).exists()]
assert not missing, f"missing: {missing}"
PY
grep -q "<video" "$html" || fail "no animation in the report"

# A camera cell measuring from images: each camera's frame at the chosen instant, with the
# detected ellipse (the caption says so) or the reason there is none.
sed 's/^systems:/measurement:\n  source: image\n\nsystems:/' "$src/deploy/scenarios/bakhtari2008-sim.yaml" > "$work/images.yaml"
"$sim" --scenario "$work/images.yaml" --out "$work/cameras" --system fast --log-level warn > /dev/null
"$report" "$work/cameras" --at 2 --no-animation --log-level warn > /dev/null
for camera in C1 C2 C3 C4; do
  [ -f "$work/cameras/1-bakhtari2008-sim-fast-demand2-$camera.png" ] || fail "no image of camera $camera"
done
grep -q "<h2>Camera images</h2>" "$work/cameras/report.html" || fail "no camera images section"
[ "$(grep -o "fast, demand 2, C[1-4]: ellipse found" "$work/cameras/report.html" | wc -l)" -ge 2 ] \
  || fail "fewer than two cameras show a detected ellipse"

chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIP (screenshot): chromium is not installed; tools/install-deps.sh installs it"
  echo "argus-report: figures and links checked"
  exit 0
fi
timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$work/profile" \
  --window-size=1200,1600 --screenshot="$work/shot.png" "file://$html" > "$work/chromium.log" 2>&1 \
  || fail "chromium failed: $(tail -5 "$work/chromium.log")"
[ -s "$work/shot.png" ] || fail "no screenshot"
"$py" - "$work/shot.png" <<'PY' || fail "the screenshot is blank"
import sys
import matplotlib.image as mpimg
img = mpimg.imread(sys.argv[1])
# A blank page is one colour; the report has text, tables and figures.
assert img.std() > 0.05, f"pixel spread {img.std():.4f}"
assert (img[..., :3].mean(axis=2) < 0.5).mean() > 0.002, "hardly any dark pixels"
PY
echo "argus-report: figures, links and a headless Chromium rendering checked"
