#!/usr/bin/env bash
# The measurement scripts' set-up: dependencies installed, then the named targets built in
# build/ (RelWithDebInfo, the configuration the documented figures use).
#
#   bash scripts/build_tools.sh TARGET...     (e.g. lfmsynth lfmconvert)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$(nproc)" --target "$@" >/dev/null
