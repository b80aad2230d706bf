#!/usr/bin/env bash
# README command (1): installs the dependencies, builds the tools, renders the built-in chess
# scene's ground-truth capture into out/chess/, converts it with default settings into
# out/chess.lfm (printing the converter's table: time per stage, sizes, error per term count),
# validates the result, and then shows it: in the lfmview window when a display is available
# (DISPLAY set), otherwise with lfmview's offscreen benchmark against the capture's held-out test
# views (table on stdout, out/chess-bench.{json,csv,png}).
#
#   bash scripts/demo.sh            (LFM_DEMO_BENCHMARK=1 forces the benchmark even with a display)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$(nproc)" --target lfminfo lfmsynth lfmconvert lfmview
mkdir -p out
./build/offline/lfmsynth --scene chess --out out/chess
./build/offline/lfmconvert --mesh out/chess/mesh.glb --cameras out/chess/transforms_train.json \
  --out out/chess.lfm --report out/chess-report.json
./build/offline/lfminfo --validate out/chess.lfm
if [[ -n ${DISPLAY:-} && -z ${LFM_DEMO_BENCHMARK:-} ]]; then
  echo "demo: opening the viewer (drag to rotate, scroll to zoom, 0-3 terms, M mode, S screenshot, Esc quits)"
  exec ./build/app/lfmview out/chess.lfm
fi
echo "demo: no display; running the offscreen benchmark at 1024x768 against the 8 test views"
./build/app/lfmview --benchmark out/chess.lfm --reference out/chess/transforms_test.json --modes multipass \
  --frames 10 --warmup 2 --json out/chess-bench.json --csv out/chess-bench.csv --plot out/chess-bench.png
echo "demo: plot of frame time against PSNR in out/chess-bench.png; rows in out/chess-bench.json and .csv"
