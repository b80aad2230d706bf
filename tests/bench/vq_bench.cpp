// Hand-run benchmark of quantizeVectors (not built by CMake): total and Lloyd time for sizes
// map quantisation sees, on one thread and on all. Build from the repository root, e.g.
//   g++ -O2 -std=c++20 -I. -isystem /usr/include/eigen3 tests/bench/vq_bench.cpp
//       build/offline/liblfm_compress.a build/lfmformat/liblfmformat.a -lpthread -o vq_bench
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "offline/capture/splitmix64.h"
#include "offline/compress/vector_quantizer.h"

namespace {

using lfm::splitMix64;

// Clustered data: `clusters` centres in [−1, 1]^dim, uniform noise of ±0.3 around them.
std::vector<float> clusteredData(size_t count, size_t dim, size_t clusters, uint64_t seed) {
  std::vector<float> centres(clusters * dim), data(count * dim);
  for (float& c : centres) c = float(double(splitMix64(seed) >> 11) * 0x1p-52 - 1.0);
  for (size_t v = 0; v < count; ++v)
    for (size_t i = 0; i < dim; ++i)
      data[v * dim + i] =
          centres[(v % clusters) * dim + i] + float(double(splitMix64(seed) >> 11) * 0x1p-53 - 0.5) * 0.6f;
  return data;
}

void run(size_t count, size_t dim, uint32_t codewords, double target, unsigned threads) {
  const std::vector<float> data = clusteredData(count, dim, codewords * 2, 17);
  lfm::VqOptions options;
  options.max_codewords = codewords;
  options.target_distortion = target;
  options.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  const lfm::Result<lfm::VqResult> r = lfm::quantizeVectors(data.data(), count, dim, options);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.isOk()) {
    std::printf("error: %s\n", r.status().toString().c_str());
    std::exit(1);
  }
  const lfm::VqResult& v = r.value();
  std::printf(
      "%6zu × %4zu  K %4u (asked %4u, target %g)  threads %u: total %.2f s, Lloyd %d it in %.2f s (%.2f it/s), "
      "distortion %.5g\n",
      count, dim, v.codewords(), codewords, target, threads, total, v.lloyd_iterations, v.lloyd_seconds,
      v.lloyd_iterations / v.lloyd_seconds, v.distortion);
}

}  // namespace

int main() {
  for (unsigned threads : {1u, 0u}) {
    run(30000, 63, 256, -1, threads);
    run(5000, 3072, 64, -1, threads);
    run(30000, 63, 4096, 0.01, threads);
  }
}
