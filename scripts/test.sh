#!/usr/bin/env bash
# README command (2): installs the dependencies, builds everything with warnings as errors and
# runs every test suite; then rebuilds with ASan/UBSan and runs the CPU suites (label "cpu")
# again. Works from a fresh clone as root; .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLFM_WERROR=ON
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLFM_WERROR=ON -DLFM_SANITIZE=ON
cmake --build build-asan -j "$jobs"
ctest --test-dir build-asan -L cpu --output-on-failure -j "$jobs"
