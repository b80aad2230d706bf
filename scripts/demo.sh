#!/usr/bin/env bash
# README command (1): installs the dependencies, builds the tools, renders the built-in chess
# scene's ground-truth capture into out/chess/, converts it with default settings into
# out/chess.lfm (printing the converter's table: time per stage, sizes, error per term count) and
# validates every checksum and reference of the result. (The viewer issue adds viewing it.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$(nproc)" --target lfminfo lfmsynth lfmconvert
mkdir -p out
./build/offline/lfmsynth --scene chess --out out/chess
./build/offline/lfmconvert --mesh out/chess/mesh.glb --cameras out/chess/transforms_train.json \
  --out out/chess.lfm --report out/chess-report.json
./build/offline/lfminfo --validate out/chess.lfm
