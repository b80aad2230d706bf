#!/usr/bin/env bash
# README command (1): installs the dependencies, builds the tools, writes the built-in sample
# .lfm to out/sample.lfm and prints what it holds, validating every checksum and reference.
# (Later issues turn this into convert-and-view on a built-in scene.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$(nproc)" --target lfmsample lfminfo
mkdir -p out
./build/offline/lfmsample out/sample.lfm
./build/offline/lfminfo --validate out/sample.lfm
