#!/usr/bin/env bash
# Builds the .lfm reader's libFuzzer harness with clang-14 + ASan/UBSan and runs it.
# usage: scripts/fuzz.sh [SECONDS] [extra libFuzzer flags...]   (default 600 s)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
bash scripts/install-deps.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLFM_FUZZ=ON -DLFM_SANITIZE=ON -DLFM_WERROR=ON >/dev/null
cmake --build build-fuzz --target fuzz_lfm_reader make_fuzz_corpus
mkdir -p fuzz-corpus/lfm_reader build-fuzz/seeds
./build-fuzz/tests/fuzz/make_fuzz_corpus build-fuzz/seeds
# The corpus folder keeps what the fuzzer learns between runs; seeds are regenerated each time.
exec ./build-fuzz/tests/fuzz/fuzz_lfm_reader fuzz-corpus/lfm_reader build-fuzz/seeds \
  -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=512 -max_len=65536 -print_final_stats=1 "$@"
