// lfm_io_bench [TRIANGLES] [ATLAS_MIB]: times serialise, crash-safe write, read+validate and
// directory-only read of a synthetic .lfm of roughly the given size; prints medians of 5 runs.
// Not a test: run it by hand (build/tests/lfm_io_bench) when the container code changes.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lfmformat/crc32.h"
#include "lfmformat/reader.h"
#include "lfmformat/writer.h"

namespace {

// A grid mesh of about `triangles` triangles with frames, 3 PCA terms and BC1 atlases.
lfm::LfmFile makeModel(uint32_t triangles, uint32_t atlas_mib) {
  lfm::LfmFile f;
  const uint32_t side = std::max(2u, uint32_t(std::sqrt(triangles / 2.0)) + 1);
  for (uint32_t y = 0; y < side; ++y)
    for (uint32_t x = 0; x < side; ++x) {
      f.geometry.positions.insert(f.geometry.positions.end(), {float(x) / side, float(y) / side, 0.f});
      f.frames.push_back({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    }
  for (uint32_t y = 0; y + 1 < side; ++y)
    for (uint32_t x = 0; x + 1 < side; ++x) {
      uint32_t a = y * side + x, b = a + 1, c = a + side, d = c + 1;
      f.geometry.indices.insert(f.geometry.indices.end(), {a, b, d, a, d, c});
    }
  const uint32_t t = f.geometry.triangleCount(), v = f.geometry.vertexCount();
  f.terms.resize(3);
  for (uint32_t k = 0; k < 3; ++k) {
    lfm::Atlas a;
    a.format = lfm::TexelFormat::Bc1Rgb;
    a.width = 4096, a.height = 1024 * std::max(1u, atlas_mib / 6), a.tile_width = a.tile_height = 8;
    a.tile_count = a.tileColumns() * (a.height / 8);
    a.texels.assign(lfm::texelBytes(a.format, a.width, a.height), uint8_t(k * 31));
    f.atlases.push_back(std::move(a));
  }
  lfm::Atlas view = f.atlases[0];
  view.usage = lfm::AtlasUsage::View;
  f.atlases.push_back(view);
  for (uint32_t k = 0; k < 3; ++k) {
    for (uint32_t i = 0; i < t * 3; ++i) f.surface_refs.push_back({k, i % f.atlases[k].tile_count});
    for (uint32_t i = 0; i < v; ++i) f.view_refs.push_back({3, i % view.tile_count});
  }
  f.segments.push_back({0, t, 3, {0, 0, 0}, {1, 1, 0}});
  return f;
}

template <typename F>
double medianMs(F&& f) {
  double times[5];
  for (double& ms : times) {
    auto start = std::chrono::steady_clock::now();
    f();
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  std::sort(times, times + 5);
  return times[2];
}

}  // namespace

int main(int argc, char** argv) {
  const uint32_t triangles = argc > 1 ? uint32_t(std::atoi(argv[1])) : 200000;
  const uint32_t atlas_mib = argc > 2 ? uint32_t(std::atoi(argv[2])) : 24;
  const lfm::LfmFile model = makeModel(triangles, atlas_mib);
  const std::string path = "/tmp/lfm_io_bench_" + std::to_string(getpid()) + ".lfm";
  std::vector<uint8_t> bytes;
  const double serialise = medianMs([&] { bytes = lfm::serializeLfm(model).value(); });
  const double write = medianMs([&] { (void)lfm::writeLfmFile(path, model); });
  const double read = medianMs([&] { (void)lfm::readLfm(bytes).value(); });
  const double directory = medianMs([&] { (void)lfm::readDirectory(bytes).value(); });
  lfm::ReadOptions no_crc;
  no_crc.verify_checksums = false;
  const double read_no_crc = medianMs([&] { (void)lfm::readLfm(bytes, no_crc).value(); });
  uint32_t sink = 0;
  const double crc = medianMs([&] { sink ^= lfm::crc32(bytes); });
  std::printf("%u triangles, %u vertices, %zu bytes (%.1f MiB)\n", model.geometry.triangleCount(),
              model.geometry.vertexCount(), bytes.size(), bytes.size() / 1048576.0);
  std::printf("crc32 alone %.1f ms (%.0f MiB/s) | read without checksums %.1f ms [%u]\n", crc,
              bytes.size() / 1048576.0 / (crc / 1000), read_no_crc, sink & 1);
  std::printf("serialise %.1f ms | write (fsync) %.1f ms | read+validate %.1f ms (%.0f MiB/s) | directory %.3f ms\n",
              serialise, write, read, bytes.size() / 1048576.0 / (read / 1000), directory);
  std::filesystem::remove(path);
  return 0;
}
