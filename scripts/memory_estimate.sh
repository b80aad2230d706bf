#!/usr/bin/env bash
# lfmconvert's up-front memory estimate against the peak it measures (docs/lfmconvert.md, "Memory").
# usage: scripts/memory_estimate.sh [WORK_DIR]   (default /tmp/lfm-memory; tools from build/)
# Prints one row per run: capture, options, estimated peak, measured peak, estimate / measured.
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-/tmp/lfm-memory}
mkdir -p "$work"
synth=build/offline/lfmsynth convert=build/offline/lfmconvert
[ -d "$work/chess" ] || "$synth" --scene chess --out "$work/chess" --quiet
[ -d "$work/sphere" ] || "$synth" --scene sphere --out "$work/sphere" --views 16 --test-views 2 --size 48x48 \
  --spp 4 --segments 12 --quiet
row() {
  local scene=$1; shift
  "$convert" --mesh "$work/$scene/mesh.glb" --cameras "$work/$scene/transforms_train.json" --out "$work/out.lfm" \
    --report "$work/report.json" --quiet "$@" > /dev/null
  python3 - "$scene" "$*" "$work/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[3]))
estimate = r["memory"]["estimated_peak_bytes"] / 2**20
measured = max(s["peak_rss_bytes"] for s in r["stages"]) / 2**20
print(f"| {sys.argv[1]} | {sys.argv[2] or 'defaults'} | {estimate:.0f} | {measured:.0f} | {estimate / measured:.2f} |")
PY
}
echo "| capture | options | estimated MiB | measured MiB | ratio |"
echo "|---|---|---|---|---|"
row chess
for compression in vq+bc1 vq bc1 none; do row chess --max-error 0 --compression "$compression"; done
row chess --max-error 0 --compression none --view-resolution 64
row sphere
row sphere --max-error 0 --view-resolution 256
row sphere --max-error 0 --surface-resolution 40 --compression none
row sphere --max-error 0 --surface-resolution 40 --compression bc1
