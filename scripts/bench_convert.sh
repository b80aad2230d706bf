#!/usr/bin/env bash
# Converter benchmark (issue: converter core): generates a ~6,000-triangle glossy capture (the
# chess piece at 40 facets: 6,160 triangles) from 200 views at 384x384 and converts it with 3 PCA
# terms, timing a randomised truncated SVD of the same matrices alongside (--baseline-svd).
# Prints lfmconvert's table; the JSON report lands in out/bench/report.json.
#   bash scripts/bench_convert.sh [extra lfmconvert options]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build_tools.sh lfmsynth lfmconvert
mkdir -p out/bench
if [[ ! -f out/bench/capture/transforms_train.json ]]; then
  start=$(date +%s%N)
  ./build/offline/lfmsynth --scene chess --segments 40 --views 200 --test-views 8 --size 384x384 --spp 4 \
    --out out/bench/capture
  echo "capture generated in $(( ($(date +%s%N) - start) / 1000000 )) ms"
fi
start=$(date +%s%N)
./build/offline/lfmconvert --mesh out/bench/capture/mesh.glb --cameras out/bench/capture/transforms_train.json \
  --out out/bench/chess.lfm --terms 3 --max-error 0 --min-term-gain 0 --baseline-svd \
  --report out/bench/report.json "$@"
echo "lfmconvert end to end: $(( ($(date +%s%N) - start) / 1000000 )) ms"
