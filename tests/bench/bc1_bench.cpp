// Hand-run benchmark of encodeBc1 (not built by CMake): blocks per second on a 2048² atlas of
// map-like content (smooth gradients per 64-texel tile plus noise), every quality, one thread and
// all, with the RMS error of each. Build from the repository root, e.g.
//   g++ -O2 -std=c++20 -I. -isystem /usr/include/stb tests/bench/bc1_bench.cpp
//       offline/compress/bc1_encode.cpp build/lfmformat/liblfmformat.a -lsquish -lpthread
//       -o /tmp/bc1_bench
// Usage: bc1_bench [size (default 2048)]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "lfmformat/bc1_decode.h"
#include "offline/capture/splitmix64.h"
#include "offline/compress/bc1_encode.h"

int main(int argc, char** argv) {
  const uint32_t size = argc > 1 ? uint32_t(std::atoi(argv[1])) : 2048;
  std::vector<uint8_t> rgba(size_t(size) * size * 4);
  uint64_t state = 7;
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      const double u = (x % 64) / 64.0, v = (y % 64) / 64.0, tile = double((x / 64) * 31 + (y / 64) * 17);
      for (int c = 0; c < 3; ++c) {
        const double noise = double(lfm::splitMix64(state) >> 11) * 0x1p-53 - 0.5;
        const double value = 128 + 80 * std::sin(tile + c) * u + 60 * std::cos(tile * 0.7 + c) * v + 6 * noise;
        rgba[(size_t(y) * size + x) * 4 + size_t(c)] = uint8_t(std::lround(std::fmin(255, std::fmax(0, value))));
      }
      rgba[(size_t(y) * size + x) * 4 + 3] = 255;
    }
  const double blocks = double(size / 4) * double(size / 4);
  const struct {
    lfm::Bc1Quality q;
    const char* name;
  } qualities[] = {{lfm::Bc1Quality::ClusterFit, "cluster fit"},
                   {lfm::Bc1Quality::RangeFit, "range fit"},
                   {lfm::Bc1Quality::StbDxt, "stb_dxt"}};
  for (const auto& q : qualities)
    for (unsigned threads : {1u, 0u}) {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<uint8_t> bc1 = lfm::encodeBc1(rgba.data(), size, size, q.q, threads);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::vector<uint8_t> decoded = lfm::decodeBc1ToRgba8(bc1, size, size);
      double sum = 0;
      for (size_t i = 0; i < rgba.size(); ++i)
        if (i % 4 != 3) sum += (double(decoded[i]) - rgba[i]) * (double(decoded[i]) - rgba[i]);
      const double rms = std::sqrt(sum / (double(rgba.size()) * 0.75));
      std::printf("%-12s threads %u: %.3f s, %.0f blocks/s, RMS %.3f (8-bit units), PSNR %.2f dB\n", q.name, threads, s,
                  blocks / s, rms, 20 * std::log10(255 / rms));
    }
}
