#!/usr/bin/env bash
# Builds a libFuzzer harness with clang-14 + ASan/UBSan and runs it.
# usage: scripts/fuzz.sh [TARGET] [SECONDS] [extra libFuzzer flags...]
#   TARGET: lfm_reader (the default), nerf_transforms, colmap_text, colmap_binary or mesh_loader
#   SECONDS: default 600; "scripts/fuzz.sh 600" (no target) fuzzes lfm_reader, as it always did.
# The learned corpus is kept in fuzz-corpus/TARGET/ (git ignores it); seeds are regenerated each
# time. An input that fails belongs in tests/fuzz/regressions/TARGET/ once fixed.
# FUZZ_BUILD_JOBS limits the build's parallelism (default: all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
target=lfm_reader
if [[ $# -gt 0 && ! $1 =~ ^[0-9]+$ && $1 != -* ]]; then
  target=$1
  shift
fi
seconds=${1:-600}
shift || true
# Per target: the largest input worth trying (bigger inputs only slow the search down).
case $target in
  lfm_reader) max_len=65536 ;;
  nerf_transforms | colmap_text | colmap_binary) max_len=8192 ;;
  mesh_loader) max_len=16384 ;;
  *) echo "fuzz.sh: unknown target '$target' (lfm_reader, nerf_transforms, colmap_text, colmap_binary, mesh_loader)" >&2; exit 2 ;;
esac
bash scripts/install-deps.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLFM_FUZZ=ON -DLFM_SANITIZE=ON -DLFM_WERROR=ON >/dev/null
cmake --build build-fuzz -j "${FUZZ_BUILD_JOBS:-$(nproc)}" --target "fuzz_$target" make_fuzz_corpus make_capture_corpus
seeds=build-fuzz/seeds/$target
rm -rf "$seeds"
mkdir -p "fuzz-corpus/$target" "$seeds"
case $target in
  lfm_reader) ./build-fuzz/tests/fuzz/make_fuzz_corpus "$seeds" ;;
  mesh_loader) ./build-fuzz/tests/fuzz/make_capture_corpus "$seeds" ;;
esac
# The capture harnesses write every input to a file: in RAM (tmpfs) that runs about 5x faster.
if [[ -z ${TMPDIR:-} && -d /dev/shm && -w /dev/shm ]]; then
  export TMPDIR=/dev/shm
fi
committed=()
[[ -d tests/fuzz/corpus/$target ]] && committed+=("tests/fuzz/corpus/$target")
# The first folder keeps what the fuzzer learns between runs; the others are only read.
exec "./build-fuzz/tests/fuzz/fuzz_$target" "fuzz-corpus/$target" "$seeds" "${committed[@]}" \
  -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=512 -max_len="$max_len" -print_final_stats=1 "$@"
