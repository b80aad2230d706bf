#!/usr/bin/env bash
# README command (1): installs the dependencies, builds the tools, renders the built-in chess
# scene's ground-truth capture into out/chess/ (the converter's input), writes the built-in
# sample .lfm to out/sample.lfm and prints what it holds, validating every checksum and
# reference. (Later issues turn this into convert-and-view of out/chess.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$(nproc)" --target lfmsample lfminfo lfmsynth
mkdir -p out
./build/offline/lfmsynth --scene chess --out out/chess
./build/offline/lfmsample out/sample.lfm
./build/offline/lfminfo --validate out/sample.lfm
