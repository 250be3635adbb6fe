#!/usr/bin/env bash
# Renders a small `tetopt study` report in headless Chromium and checks that
# the DOM holds the expected tables and pictures and that a screenshot is
# not blank. Usage: study_html_chromium.sh TETOPT WORKDIR. Without chromium
# it fails under CI=true (CI must not go green on a test it did not run);
# only a local run may skip (exit 77), and it says so on stderr.
set -euo pipefail
tetopt=$1
work=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  if [ "${CI:-}" = true ]; then
    echo "study_html_chromium: FAILED: chromium is not installed and CI=true (scripts/setup.sh installs it)" >&2
    exit 1
  fi
  echo "study_html_chromium: SKIPPED: chromium is not installed (scripts/setup.sh installs it); CI=true makes this a failure" >&2
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$tetopt" generate rand1 --points 150 -o "$work/rand1.mesh"
"$tetopt" study "$work/rand1.mesh" --out "$work/report" --experiments swap,smooth,pipeline,timing --passes 1 \
  --timing-passes 1 2>"$work/study.err"
flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run
       --user-data-dir="$work/profile" --window-size=1400,2000)
timeout 120 "$browser" "${flags[@]}" --dump-dom "file://$work/report/report.html" >"$work/dom.html" 2>"$work/chromium.err" || {
  echo "chromium --dump-dom failed:"; tail -20 "$work/chromium.err"; exit 1; }
fail=0
for id in meshes-table rand1-swap rand1-smooth rand1-pipeline rand1-timing; do
  if ! grep -q "<table id=\"$id\"" "$work/dom.html"; then echo "missing table $id in the rendered DOM"; fail=1; fi
done
# The browser parsed the inline SVGs as SVG elements (the small-multiples pages and the folded histograms).
svgs=$(grep -o '<svg' "$work/dom.html" | wc -l)
if [ "$svgs" -lt 10 ]; then echo "only $svgs inline SVG elements in the rendered DOM"; fail=1; fi
grep -q 'class="paper"' "$work/dom.html" || { echo "no paper rows in the rendered DOM"; fail=1; }
timeout 120 "$browser" "${flags[@]}" --screenshot="$work/shot.png" "file://$work/report/report.html" \
  >/dev/null 2>>"$work/chromium.err" || { echo "chromium --screenshot failed"; tail -20 "$work/chromium.err"; exit 1; }
size=$(stat -c %s "$work/shot.png")
# A blank 1400x2000 page compresses to a few kB; tables and plots to far more.
if [ "$size" -lt 30000 ]; then echo "screenshot is $size bytes: blank page?"; fail=1; fi
echo "rendered: $svgs inline SVGs, screenshot $size bytes"
exit $fail
