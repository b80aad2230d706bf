#!/usr/bin/env bash
# Re-blesses the renderer's golden images (tests/renderer/golden_test.cpp): builds
# renderer_vulkan_tests and runs the golden tests with LFM_BLESS_GOLDENS=1, so that each writes
# its PNG into tests/renderer/golden/ instead of comparing. Run it on lavapipe (the tests pick the
# llvmpipe device and skip without it), after checking that the change of the images is intended;
# look at the new PNGs before committing them.
#
# Usage: scripts/bless_goldens.sh            (build directory build/, configured already)
#        BUILD_DIR=build-render scripts/bless_goldens.sh
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "bless_goldens: $build is not a configured build directory (cmake -S $root -B $build)" >&2
  exit 2
fi
cmake --build "$build" --target renderer_vulkan_tests
cd "$build/tests"  # where ctest runs the suite
log=$(mktemp)
trap 'rm -f "$log"' EXIT
LFM_BLESS_GOLDENS=1 ./renderer_vulkan_tests --gtest_filter='*GoldenTest*' | tee "$log"
written=$(grep -c '^blessed ' "$log" || true)
echo "bless_goldens: wrote $written golden image(s) into $root/tests/renderer/golden/"
if [[ "$written" == 0 ]]; then
  echo "bless_goldens: nothing written (no lavapipe device?)" >&2
  exit 1
fi
